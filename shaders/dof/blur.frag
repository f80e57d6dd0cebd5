// Depth of field, pass 4 (the assignment's full-screen pass). vUv is (0,0) at the
// bottom-left, (1,1) at the top-right. coc(d) = |d - d0| * s; the 32 offsets
// are scaled by the centre pixel's coc; the centre and the samples are
// averaged, skipping every sample whose own coc is at most half the centre's
// (so sharp objects do not bleed onto the blurred background).
// Improved options: offsets corrected for the aspect ratio, a largest coc,
// and a focus-plane view (in focus green, nearer red, farther blue).

#include "common/frame.glsl"
#include "dof/decode.glsl"

uniform sampler2D uScene;
uniform sampler2D uDistance;
uniform sampler2D uFocus;     // 1x1: d0 (m)
uniform vec2 uOffsets[32];
uniform float uScale;         // s
uniform int uReject;
uniform int uAspect;
uniform float uMaxCoc;        // 0: none
uniform int uFocusPlaneView;

in vec2 vUv;
out vec4 fragColor;

float d0;

float coc(float d) {
    float c = abs(d - d0) * uScale;
    return uMaxCoc > 0.0 ? min(c, uMaxCoc) : c;
}

void main() {
    d0 = texelFetch(uFocus, ivec2(0), 0).r;
    float d = decode(distanceTexel(uDistance, vUv));
    float centre = coc(d);
    vec2 stretch = uAspect == 1 ? vec2(uViewport.y / uViewport.x, 1.0) : vec2(1.0);
    vec3 sum = texture(uScene, vUv).rgb;
    float count = 1.0;
    for (int i = 0; i < 32; ++i) {
        vec2 q = vUv + uOffsets[i] * centre * stretch;
        float c = coc(decode(distanceTexel(uDistance, q)));
        if (uReject == 1 && c <= 0.5 * centre) { // "at least half smaller" (the assignment)
            continue;
        }
        // Level 0 named: a tap some pixels skip has no implicit derivatives (and the
        // scene's colour has no other level).
        sum += textureLod(uScene, q, 0.0).rgb;
        count += 1.0;
    }
    vec3 color = sum / count;
    if (uFocusPlaneView == 1) {
        float inFocus = 1.0 - smoothstep(0.0, 0.004, centre);
        vec3 tint = d < d0 ? vec3(1.0, 0.2, 0.1) : vec3(0.1, 0.3, 1.0);
        color = mix(color, mix(tint, vec3(0.1, 1.0, 0.2), inFocus), 0.45);
    }
    fragColor = vec4(color, 1.0);
}
