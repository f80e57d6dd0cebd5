// Bloom, passes 3 and 4: a texture of this target's size plus a smaller one
// tent-filtered up (filters.glsl), each weighted:
//   upsample, from the smallest level up: up_k = (1 - s) down_k + s tent(up_k+1),
//     s = bloom.scatter; level k ends with the share (1 - s) s^k of the bloom
//     (BloomMath.h, levelShare), the shares sum to 1, so the chain moves light
//     outwards without adding any;
//   composite, at the frame's size: out = scene + intensity tent(up_0), before the
//     present pass, so the bloom is in linear HDR units under the scene's exposure.

#include "bloom/filters.glsl"

uniform sampler2D uDetail; // this target's size: down_k, or the scene
uniform sampler2D uWide;   // half the size: up_k+1 (or the last level), or up_0
uniform vec2 uTexel;       // one texel of uWide, uv units
uniform vec2 uWeights;     // of the detail and of the wide texture

in vec2 vUv;
out vec4 fragColor;

void main() {
    vec3 detail = texelFetch(uDetail, ivec2(gl_FragCoord.xy), 0).rgb;
    vec3 wide = upsampleTent(uWide, vUv, uTexel);
    fragColor = vec4(uWeights.x * detail + uWeights.y * wide, 1.0);
}
