// Pencil hatching (assignment, task 4), fragment stage: both tonal-art-map
// textures sampled (trilinear: every mip level is drawn with strokes of the
// same pixel width, so the tone holds at a distance), the stroke intensity
// dot(wA, rgbA) + dot(wB, rgbB), and the colour mixed from the dark material
// colour (the unlit colour) to the paper white by it.
// Improved, each switchable: the weights per fragment instead of per vertex;
// the light from the park's lights with their shadows (and the AO) instead of
// the camera axis; the ink tinted by each material's colour.

#include "common/lens_cut.glsl"
#include "common/lighting.glsl"
#include "common/material.glsl"
#include "common/math.glsl"
#include "common/visibility.glsl"
#include "hatching/weights.glsl"

uniform sampler2D uHatchA; // tones 0, 1, 2 (lightest) in r, g, b
uniform sampler2D uHatchB; // tones 3, 4, 5 (darkest)
uniform float uScale;      // texture repeats per unit of the meshes' texture coordinates
uniform vec3 uInk;         // the assignment's fixed material colour (dark)
uniform vec3 uPaper;       // white in the assignment
uniform float uExponent;   // 4 in the assignment
uniform float uSceneExponent;
uniform int uPerFragment;
uniform int uTint;

in vec3 vWorldPos;
in vec3 vViewPos;
in vec3 vNormal;
in vec2 vUv;
in vec3 vWeightsA;
in vec3 vWeightsB;

out vec4 fragColor;

#ifdef SCENE_LIGHT
// The park's lights on a white surface here, shadows and AO included: 0..1.
// A program of its own (hatching.light = scene): some rasterisers run both
// sides of a branch, so the camera-light program leaves this code out.
float sceneLightAt(vec3 P, vec3 N) {
    PhongMaterial m;
    m.ambient = vec3(1.0);
    m.diffuse = vec3(1.0);
    m.specular = vec3(0.0);
    m.shininess = 1.0;
    occludeMaterial(m, P);
    LightVisibility lit = lightVisibility(P, N, -vViewPos.z);
    return saturate(luminance(shadeLights(P, N, normalize(uCameraPos.xyz - P), m, lit.sun,
                                          lit.spot)));
}
#endif

void main() {
    cutBehindLens();
    vec3 N = normalize(vNormal);
    vec3 wA = vWeightsA;
    vec3 wB = vWeightsB;
#ifdef SCENE_LIGHT
    hatchWeights(5.0 * pow(sceneLightAt(vWorldPos, N), uSceneExponent), wA, wB);
#else
    if (uPerFragment == 1) {
        hatchWeights(hatchIntensity(dot(N, cameraAxisLight()), uExponent), wA, wB);
    }
#endif
    vec2 st = vUv * uScale;
    float strokes = dot(wA, texture(uHatchA, st).rgb) + dot(wB, texture(uHatchB, st).rgb);
    vec3 ink = uTint == 1 ? uMatDiffuse.rgb * materialTexel(vUv) * 0.45 : uInk;
    vec3 color = mix(ink, uPaper, saturate(strokes));
    // Glowing lamp globes stay paper-white.
    color = mix(color, uPaper, saturate(luminance(materialEmission())));
    fragColor = vec4(color, 1.0);
}
