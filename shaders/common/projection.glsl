// The one projection of parkfx. Every vertex shader calls projectToClip()
// with the view-space position, so the fisheye lens bends the whole scene
// (park, sky, relief walls, paint wall, glass). Vertex shaders only: it
// writes gl_ClipDistance[0] where the platform has it (PLATFORM_CLIP_DISTANCE,
// gl/Platform.h); without it the same distance goes to the fragment shader as
// vLensCut, which cuts there (lens_cut.glsl).
//
// Fisheye (assignment, task 1): with v the view-space position, the viewing
// direction -Z, theta the angle between v and -Z and r the distance of v from
// the axis, the clip position is
//     p.xy = v.xy * a * sin(theta / 2) / r,   p.z = |v| / far (as OpenGL NDC: 2|v|/far - 1),
//     p.w = 1,
// so a point's image radius is a * sin(theta / 2) (the equisolid lens) in
// units of half the shorter side of the viewport (circles stay round).

#include "common/lens.glsl"

#ifndef PLATFORM_CLIP_DISTANCE
out float vLensCut;
#endif

/// What is kept: clipDistance >= 0.
void setLensCut(float clipDistance) {
#ifdef PLATFORM_CLIP_DISTANCE
    gl_ClipDistance[0] = clipDistance;
#else
    vLensCut = clipDistance;
#endif
}

vec4 projectToClip(vec3 viewPos) {
    if (!fisheyeProjection()) {
        setLensCut(1.0);
        return uProj * vec4(viewPos, 1.0);
    }
    vec4 p = lensClip(viewPos);
    // Triangles that reach round behind the camera would be smeared across the
    // image (their vertices land on opposite sides of the image circle): clip
    // what lies beyond the largest angle the viewport shows (and beyond 175 deg).
    float a = uProjection.z;
    float len = length(viewPos);
    float shorter = min(uViewport.x, uViewport.y);
    float corner = length(uViewport.xy) / shorter;
    float thetaMax = min(2.0 * asin(min(1.0, corner / max(a, 1e-6))), radians(175.0));
    setLensCut(-viewPos.z / max(len, 1e-20) - cos(thetaMax));
    return p;
}
