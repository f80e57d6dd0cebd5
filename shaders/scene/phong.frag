// Base shading of the park: Phong from the scene's lights with the mesh's
// material, its surface texture modulating ambient and diffuse. Variants
// (defines set by enabled effects for the camera view):
//   SSAO_LIGHTING: the screen-space AO darkens the ambient and diffuse light.
//   SHADOWS: the spot lamp's and the sun's shadow maps (common/shadow.glsl).

#include "common/frame.glsl"
#include "common/lens_cut.glsl"
#include "common/math.glsl"
#include "common/surface.glsl"

in vec3 vWorldPos;
in vec3 vViewPos;
in vec3 vNormal;
in vec4 vTangent;
in vec2 vUv;

out vec4 fragColor;

void main() {
    cutBehindLens();
    vec3 N = normalize(vNormal);
    vec3 V = normalize(uCameraPos.xyz - vWorldPos);
    int cascade = 0;
    vec3 color = shadeParkSurface(vWorldPos, N, V, parkMaterial(vUv), -vViewPos.z, cascade) +
                 materialEmission();
#ifdef SHADOWS
    if (uShadowSunParams.w > 0.5 && uShadowSunParams.x > 0.5) {
        // Cascade debug view: the cascade's colour, as bright as the shaded point.
        color = mix(color, cascadeColor(cascade) * (0.25 + luminance(color)), 0.7);
    }
#endif
    fragColor = vec4(color, uMatDiffuse.w);
}
