// Bloom, pass 1: the bright pass, at half the frame's size. The scene colour's
// 13-tap downsample (filters.glsl) with each of its five boxes through the
// soft-knee threshold (effects/bloom/BloomMath.h, kneeFactor: the same curve),
// then, with uKaris, the boxes weighted by Karis's 1 / (1 + luma) so that a lone
// very bright pixel cannot flicker as a blob over the whole chain.

#include "common/math.glsl"
#include "bloom/filters.glsl"

uniform sampler2D uScene;
uniform vec2 uTexel;     // one texel of the scene colour, uv units
uniform float uThreshold; // linear HDR units
uniform float uKnee;      // threshold * bloom.knee
uniform int uKaris;

in vec2 vUv;
out vec4 fragColor;

// The largest half-float value: what is brighter (or infinite) counts as this much.
const float kMaxHalf = 65504.0;

vec3 threshold(vec3 c) {
    c = clamp(c, vec3(0.0), vec3(kMaxHalf));
    float brightness = max(c.r, max(c.g, c.b));
    float kept = brightness - uThreshold;
    if (uKnee > 0.0) {
        float q = clamp(brightness - uThreshold + uKnee, 0.0, 2.0 * uKnee);
        kept = max(kept, q * q / (4.0 * uKnee));
    }
    return c * (max(kept, 0.0) / max(brightness, 1e-4));
}

void main() {
    vec3 box[5];
    downsampleBoxes(uScene, vUv, uTexel, box);
    vec3 sum = vec3(0.0);
    float weights = 0.0;
    for (int i = 0; i < 5; ++i) {
        vec3 c = threshold(box[i]);
        float w = downsampleBoxWeight(i) * (uKaris == 1 ? 1.0 / (1.0 + luminance(c)) : 1.0);
        sum += c * w;
        weights += w;
    }
    fragColor = vec4(sum / weights, 1.0);
}
