// Relief walls: the surface frame (normal, tangent with handedness) and the
// texture coordinates the fragment shader searches from.

#include "common/instance.glsl"
#include "common/projection.glsl"

out vec3 vWorldPos;
out vec3 vViewPos;
out vec3 vNormal;
out vec4 vTangent;
out vec2 vUv;

void main() {
    WorldVertex w = worldVertex();
    vWorldPos = w.position;
    vNormal = w.normal;
    vTangent = w.tangent;
    vUv = w.uv;
    vViewPos = (uView * vec4(w.position, 1.0)).xyz;
    gl_Position = projectToClip(vViewPos);
}
