// The park's vertex shader: world position, normal and tangent per vertex,
// per-instance model matrices, and the clip position from the shared
// projectToClip() so every lens applies.

#include "common/projection.glsl"

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aTangent;
layout(location = 3) in vec2 aUv;
layout(location = 4) in vec4 aModel0; // per instance: model matrix columns
layout(location = 5) in vec4 aModel1;
layout(location = 6) in vec4 aModel2;
layout(location = 7) in vec4 aModel3;
layout(location = 8) in vec3 aNormal0; // per instance: inverse-transpose of the model's 3x3
layout(location = 9) in vec3 aNormal1;
layout(location = 10) in vec3 aNormal2;

out vec3 vWorldPos;
out vec3 vViewPos;
out vec3 vNormal;
out vec4 vTangent;
out vec2 vUv;

void main() {
    mat4 model = mat4(aModel0, aModel1, aModel2, aModel3);
    mat3 normalMatrix = mat3(aNormal0, aNormal1, aNormal2);
    vec4 world = model * vec4(aPosition, 1.0);
    vWorldPos = world.xyz;
    vNormal = normalize(normalMatrix * aNormal);
    vTangent = vec4(normalize(mat3(model) * aTangent.xyz), aTangent.w);
    vUv = aUv;
    vViewPos = (uView * world).xyz;
    gl_Position = projectToClip(vViewPos);
}
