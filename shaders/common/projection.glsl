// The one projection of parkfx. Every shader that projects vertices calls
// projectToClip(viewPos) with the view-space position, so a lens added here
// applies to the whole scene (park, sky, shadows' receivers, cube faces).

#include "common/frame.glsl"

const float kProjectionPerspective = 0.0;

vec4 projectToClip(vec3 viewPos) {
    return uProj * vec4(viewPos, 1.0);
}
