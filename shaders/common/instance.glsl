// The scene's vertex layout: per-vertex position, normal, tangent, uv, and
// per-instance model matrix and normal matrix (src/render/GpuScene.cpp,
// GpuMesh.cpp). Every shader that draws the park's meshes includes this.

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

struct WorldVertex {
    vec3 position;
    vec3 normal;  // unit
    vec4 tangent; // xyz unit, w = handedness
    vec2 uv;
};

WorldVertex worldVertex() {
    mat4 model = mat4(aModel0, aModel1, aModel2, aModel3);
    mat3 normalMatrix = mat3(aNormal0, aNormal1, aNormal2);
    WorldVertex w;
    w.position = (model * vec4(aPosition, 1.0)).xyz;
    w.normal = normalize(normalMatrix * aNormal);
    w.tangent = vec4(normalize(mat3(model) * aTangent.xyz), aTangent.w);
    w.uv = aUv;
    return w;
}
