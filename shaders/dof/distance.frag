// Depth of field, pass 2: the distance of each visible point from the camera.
// The assignment's mode: into an 8-bit texture's red channel as (d - dmin)/(dmax - dmin)
// (cleared to white = farthest). DOF_FLOAT: the distance itself, 32-bit float.

#include "common/frame.glsl"
#include "common/lens_cut.glsl"

uniform vec2 uRange; // dmin, dmax (m)

in vec3 vViewPos;
out vec4 fragDistance;

void main() {
    cutBehindLens();
    float d = length(vViewPos);
#ifdef DOF_FLOAT
    fragDistance = vec4(d, 0.0, 0.0, 1.0);
#else
    fragDistance = vec4(clamp((d - uRange.x) / max(uRange.y - uRange.x, 1e-6), 0.0, 1.0), 0.0,
                        0.0, 1.0);
#endif
}
