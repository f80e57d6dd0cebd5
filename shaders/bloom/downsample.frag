// Bloom, pass 2: each level of the chain from the one before, half its size:
// the 13-tap downsample (filters.glsl), its boxes weighted 0.5 and 4 x 0.125.

#include "bloom/filters.glsl"

uniform sampler2D uSource;
uniform vec2 uTexel; // one texel of uSource, uv units

in vec2 vUv;
out vec4 fragColor;

void main() {
    vec3 box[5];
    downsampleBoxes(uSource, vUv, uTexel, box);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < 5; ++i) {
        sum += box[i] * downsampleBoxWeight(i);
    }
    fragColor = vec4(sum, 1.0);
}
