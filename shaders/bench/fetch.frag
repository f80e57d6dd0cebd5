// The limit reference's fetch pass (src/render/LimitReference.h): TAP_SIDE x
// TAP_SIDE taps with texture() (the source's own filter) on the block of
// pixels from TAP_FIRST to TAP_FIRST + TAP_SIDE - 1 round this one, as a blur
// reads its neighbourhood. Their mean is the output, so none can be dropped.
// uShift 0.5 (a linear-filtered source) moves every tap to a texel corner, so
// that each blends four texels.

uniform sampler2D uSource;
uniform vec2 uTexel; // 1 / the source's size
uniform float uShift; // texels

out vec4 fragColor;

void main() {
    vec4 sum = vec4(0.0);
    for (int j = 0; j < TAP_SIDE; ++j) {
        for (int i = 0; i < TAP_SIDE; ++i) {
            vec2 offset = vec2(float(i + (TAP_FIRST)), float(j + (TAP_FIRST))) + uShift;
            sum += texture(uSource, (gl_FragCoord.xy + offset) * uTexel);
        }
    }
    fragColor = sum * (1.0 / float(TAP_SIDE * TAP_SIDE));
}
