// Pencil hatching (assignment, task 4), fragment stage: both tonal-art-map
// textures sampled (trilinear: every mip level is drawn with strokes of the
// same pixel width, so the tone holds at a distance), the stroke intensity
// dot(wA, rgbA) + dot(wB, rgbB), and the colour mixed from the dark material
// colour (the unlit colour) to the paper white by it.
// Improved, each switchable: the weights per fragment instead of per vertex;
// the light from the park's lights with their shadows (and the AO) instead of
// the camera axis; the ink tinted by each material's colour; the map's tiles
// broken up (two lookups at offsets that change with a low-frequency noise,
// blended, after Quilez's "texture repetition"), so the repeat does not show
// as a regular pattern of dashes.

#include "common/lens_cut.glsl"
#include "common/lighting.glsl"
#include "common/material.glsl"
#include "common/math.glsl"
#include "common/noise.glsl"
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
uniform int uBreakTiles;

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

// The stroke intensity at map coordinate st with the tone weights wA, wB.
float strokesAt(vec2 st, vec2 dx, vec2 dy, vec3 wA, vec3 wB) {
    return dot(wA, textureGrad(uHatchA, st, dx, dy).rgb) +
           dot(wB, textureGrad(uHatchB, st, dx, dy).rgb);
}

// Offset i of the map: whole eighths of a tile, so whole texels on every drawn mip
// level (8 x 8 and up) and the strokes stay as sharp as the unshifted map's.
vec2 tileOffset(float i) {
    return floor(vec2(hash12(vec2(i, 1.0)), hash12(vec2(i, 2.0))) * 8.0) / 8.0;
}

// Improved: the map shifted by a random offset per patch of about a
// tile, neighbouring patches blended over a band where the strokes cross (the
// gradients of the unshifted coordinate keep the mip level continuous).
float untiledStrokes(vec2 st, vec3 wA, vec3 wB) {
    vec2 dx = dFdx(st);
    vec2 dy = dFdy(st);
    float l = valueNoise(st * 0.125) * 8.0;
    float ia = floor(l);
    float f = l - ia;
    vec2 offA = tileOffset(ia);
    vec2 offB = tileOffset(ia + 1.0);
    float a = strokesAt(st + offA, dx, dy, wA, wB);
    float b = strokesAt(st + offB, dx, dy, wA, wB);
    return mix(a, b, smoothstep(0.35, 0.65, f - 0.1 * (a - b)));
}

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
    float strokes = uBreakTiles == 1
                        ? untiledStrokes(st, wA, wB)
                        : dot(wA, texture(uHatchA, st).rgb) + dot(wB, texture(uHatchB, st).rgb);
    vec3 ink = uTint == 1 ? uMatDiffuse.rgb * materialTexel(vUv) * 0.45 : uInk;
    vec3 color = mix(ink, uPaper, saturate(strokes));
    // Glowing lamp globes stay paper-white.
    color = mix(color, uPaper, saturate(luminance(materialEmission())));
    fragColor = vec4(color, 1.0);
}
