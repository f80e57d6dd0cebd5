// One step of the dripping paint (assignment, task 5, translated from its HLSL),
// twin of src/effects/paint/PaintMath.h. Input: the previous frame (nearest
// filtering; no paint outside the image, read as 0 here rather than through a
// border colour, which OpenGL ES 3.0 lacks), the noise (linear, repeat).
// h.x this texel, h.y the neighbour up-left, h.z up-right, h.w above; "up"
// is +t, the top of the wall, so the paint runs down.

uniform sampler2D uPrevious;
uniform sampler2D uNoise;
uniform vec2 uTexel;   // 1 / texture size
uniform float uTime;   // simulation time (s)
uniform float uDt;     // simulation step (s)

in vec2 vTexcoord;
out vec4 fragColor;

// The state at t; 0 outside the image.
float state(vec2 t) {
    bool inside = all(greaterThanEqual(t, vec2(0.0))) && all(lessThan(t, vec2(1.0)));
    return inside ? texture(uPrevious, t).r : 0.0;
}

void main() {
    vec4 h;
    h.x = state(vTexcoord);
    h.y = state(vTexcoord + vec2(-uTexel.x, uTexel.y));
    h.z = state(vTexcoord + vec2(uTexel.x, uTexel.y));
    h.w = state(vTexcoord + vec2(0.0, uTexel.y));
    float d = texture(uNoise, vTexcoord + vec2(8.0 * uTime, uTime)).r * 2.0 - 1.0;
    float e = texture(uNoise, vTexcoord).r;
    float a = 100.0 * uDt;
    float w = 0.4;
    float r;
    if (d < 0.0) {
        d = -d;
        r = a * e * ((1.0 - d) * h.w + d * h.y) + h.x - w * a * e;
    } else {
        r = a * e * ((1.0 - d) * h.w + d * h.z) + h.x - w * a * e;
    }
    fragColor = vec4(clamp(r, 0.0, 1.0), 0.0, 0.0, 1.0);
}
