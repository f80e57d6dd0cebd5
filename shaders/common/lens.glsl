// The camera's lens as pure functions, usable in any stage: perspective, or
// the assignment's fisheye (see projection.glsl, which vertex shaders use and
// which adds the fisheye's clip distance). Fragment shaders that move a
// surface point (relief mapping's depth correction) project it with lensClip().

#include "common/frame.glsl"

const float kProjectionPerspective = 0.0;
const float kProjectionFisheye = 1.0;

bool fisheyeProjection() { return uProjection.w == kProjectionFisheye; }

// Image-plane scale of the fisheye: a * sin(theta/2) / r, with its limit
// a / (2 |v|) as r -> 0 in front of the camera (no division by zero, no NaN).
float fisheyeScale(vec3 v, float a) {
    float r = length(v.xy);
    float len = length(v);
    if (r < 1e-6 * max(len, 1e-6)) {
        return v.z <= 0.0 ? a * 0.5 / max(len, 1e-20) : 0.0;
    }
    float theta = atan(r, -v.z); // in [0, pi]
    return a * sin(theta * 0.5) / r;
}

// The clip position of a view-space point through the current lens.
vec4 lensClip(vec3 viewPos) {
    if (!fisheyeProjection()) {
        return uProj * vec4(viewPos, 1.0);
    }
    // Keep circles round: NDC units are half the viewport's side, the lens's are
    // half the shorter side.
    float shorter = min(uViewport.x, uViewport.y);
    vec2 toNdc = vec2(shorter / uViewport.x, shorter / uViewport.y);
    vec4 p;
    p.xy = viewPos.xy * fisheyeScale(viewPos, uProjection.z) * toNdc;
    p.z = 2.0 * length(viewPos) / farPlane() - 1.0;
    p.w = 1.0;
    return p;
}
