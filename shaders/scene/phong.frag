// Base shading of the park: Phong from the scene's lights with the mesh's
// material, its surface texture modulating ambient and diffuse.

#include "common/frame.glsl"
#include "common/lighting.glsl"
#include "common/material.glsl"

in vec3 vWorldPos;
in vec3 vViewPos;
in vec3 vNormal;
in vec4 vTangent;
in vec2 vUv;

out vec4 fragColor;

void main() {
    vec3 N = normalize(vNormal);
    vec3 V = normalize(uCameraPos.xyz - vWorldPos);
    vec3 texel = materialTexel(vUv);
    PhongMaterial m;
    m.ambient = uMatAmbient.rgb * texel;
    m.diffuse = uMatDiffuse.rgb * texel;
    m.specular = uMatSpecular.rgb;
    m.shininess = uMatSpecular.w;
    vec3 color = shadeLights(vWorldPos, N, V, m, 1.0, 1.0) + materialEmission();
    fragColor = vec4(color, uMatDiffuse.w);
}
