// The one projection of parkfx. Every vertex shader calls projectToClip()
// with the view-space position, so the fisheye lens bends the whole scene
// (park, sky, relief walls, paint wall, glass). Vertex shaders only: it
// writes gl_ClipDistance[0].
//
// Fisheye (brief, task 1): with v the view-space position, the viewing
// direction -Z, theta the angle between v and -Z and r the distance of v from
// the axis, the clip position is
//     p.xy = v.xy * a * sin(theta / 2) / r,   p.z = |v| / far (as OpenGL NDC: 2|v|/far - 1),
//     p.w = 1,
// so a point's image radius is a * sin(theta / 2) (the equisolid lens) in
// units of half the shorter side of the viewport (circles stay round).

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

vec4 projectToClip(vec3 viewPos) {
    if (!fisheyeProjection()) {
        gl_ClipDistance[0] = 1.0;
        return uProj * vec4(viewPos, 1.0);
    }
    float a = uProjection.z;
    float len = length(viewPos);
    // Keep circles round: NDC units are half the viewport's side, the lens's are
    // half the shorter side.
    float shorter = min(uViewport.x, uViewport.y);
    vec2 toNdc = vec2(shorter / uViewport.x, shorter / uViewport.y);
    vec4 p;
    p.xy = viewPos.xy * fisheyeScale(viewPos, a) * toNdc;
    p.z = 2.0 * len / farPlane() - 1.0;
    p.w = 1.0;
    // Triangles that reach round behind the camera would be smeared across the
    // image (their vertices land on opposite sides of the image circle): clip
    // what lies beyond the largest angle the viewport shows (and beyond 175 deg).
    float corner = length(uViewport.xy) / shorter;
    float thetaMax = min(2.0 * asin(min(1.0, corner / max(a, 1e-6))), radians(175.0));
    gl_ClipDistance[0] = -viewPos.z / max(len, 1e-20) - cos(thetaMax);
    return p;
}
