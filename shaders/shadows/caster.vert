// Shadow casters seen from a light. The light's projection is not the
// camera's lens, so this is the one vertex shader that does not go through
// projectToClip(): uLightViewProj is the spot light's perspective or a
// cascade's orthographic box.

#include "common/instance.glsl"

uniform mat4 uLightViewProj;

out vec3 vWorldPos;

void main() {
    WorldVertex w = worldVertex();
    vWorldPos = w.position;
    gl_Position = uLightViewProj * vec4(w.position, 1.0);
}
