// Relief mapping (assignment, task 7; Policarpo, Oliveira, Comba 2005). The view
// direction from the eye to the point is taken into tangent space (T, B, N);
// A and B, where it meets depth 0 and depth 1, give a segment in texture space
// that a linear then a binary search walks to the first point of the height
// field; the colour, normal and lighting use that point's coordinates.
// Modes: relief, bump (the same maps' normals without the search), flat;
// the split view shows relief on the left half, bump on the right.
// Lighting: each wall its own light (directional, point, spot: the assignment's
// extra) or the scene's lights with their shadows and the AO. Improved:
// self-shadowing, and depth correction (the depth of the hit point).
// With GBUFFER defined it writes the G-buffer instead (the hit point's
// distance, colour, normal and tangent), so SSAO and DoF see the relief.

#include "common/gbuffer.glsl"
#include "common/lens.glsl"
#include "common/lens_cut.glsl"
#include "common/lighting.glsl"
#include "common/visibility.glsl"
uniform sampler2DArray uReliefColor; // one texture set a layer (sRGB colour)
uniform sampler2DArray uReliefMap;   // rgb: tangent-space normal, a: depth
uniform float uLayer;
uniform float uDepthScale;           // depth of the relief in texture units (m here)
uniform int uLinearSteps;
uniform int uBinarySteps;
uniform int uMode;                   // 0 relief, 1 bump, 2 flat
uniform int uSplit;
uniform int uLighting;               // 0 the wall's own light, 1 the scene's lights
uniform int uOwnType;                // 0 directional, 1 point, 2 spot
uniform int uOwnOn;
uniform vec3 uOwnPosition;
uniform vec3 uOwnDirection;          // directional: towards the light; spot: the cone's axis
uniform vec3 uOwnColor;
uniform vec2 uOwnCone;               // cos(outer), cos(inner)
uniform vec3 uOwnAmbient;
uniform float uOpacity;
uniform int uSelfShadow;
uniform int uDepthCorrection;

in vec3 vWorldPos;
in vec3 vViewPos;
in vec3 vNormal;
in vec4 vTangent;
in vec2 vUv;

#ifndef GBUFFER
out vec4 fragColor;
#endif

float reliefDepthAt(vec2 uv) { return texture(uReliefMap, vec3(uv, uLayer)).a; }

#include "relief/search.glsl"

// The wall's own light at P: direction towards it, and its colour there.
vec3 ownLight(vec3 P, out vec3 L) {
    if (uOwnType == 0) {
        L = normalize(uOwnDirection);
        return uOwnColor;
    }
    vec3 toLight = uOwnPosition - P;
    float dist = length(toLight);
    L = toLight / dist;
    vec3 c = uOwnColor / (1.0 + 0.05 * dist * dist);
    if (uOwnType == 2) {
        c *= smoothstep(uOwnCone.x, uOwnCone.y, dot(-L, normalize(uOwnDirection)));
    }
    return c;
}

void main() {
    cutBehindLens();
    vec3 N = normalize(vNormal);
    vec3 T = normalize(vTangent.xyz - N * dot(N, vTangent.xyz));
    vec3 B = cross(N, T) * vTangent.w;
    vec3 V = normalize(vWorldPos - uCameraPos.xyz); // from the eye
    vec3 Vt = vec3(dot(V, T), dot(V, B), dot(V, N));
    int mode = uMode;
    if (uSplit == 1) {
        mode = gl_FragCoord.x < 0.5 * uViewport.x ? 0 : 1;
    }

    vec2 uv = vUv;
    float t = 0.0;
    if (mode == 0) {
        vec2 a;
        vec2 b;
        reliefEntry(Vt, vUv, uDepthScale, a, b);
        ReliefHit hit = reliefSearch(a, b, uLinearSteps, uBinarySteps);
        uv = hit.uv;
        t = hit.t;
    }
    // The hit point: t of the relief's depth along the view ray.
    vec3 P = vWorldPos + V * (t * uDepthScale / max(-Vt.z, 1e-4));
    vec3 nT = texture(uReliefMap, vec3(uv, uLayer)).rgb * 2.0 - 1.0;
    vec3 n = mode == 2 ? N : normalize(T * nT.x + B * nT.y + N * nT.z);
    vec3 albedo = texture(uReliefColor, vec3(uv, uLayer)).rgb;
    vec3 Pv = (uView * vec4(P, 1.0)).xyz;
#ifdef GBUFFER
    writeGBuffer(Pv, albedo, n, vec4(T, vTangent.w)); // the hit point: SSAO sees the joints
#else
    vec3 toEye = -V;

    PhongMaterial m;
    m.ambient = albedo;
    m.diffuse = albedo;
    m.specular = vec3(0.25);
    m.shininess = 24.0;
    occludeMaterial(m, P); // the AO, when SSAO is on
    vec3 color;
    if (uLighting == 0) {
        vec3 L;
        vec3 light = ownLight(P, L) * float(uOwnOn);
        float self = 1.0;
        if (uSelfShadow == 1 && mode == 0) {
            vec3 Lt = vec3(dot(L, T), dot(L, B), dot(L, N));
            self = reliefSelfShadow(uv, t, Lt, uDepthScale, 16);
        }
        color = uOwnAmbient * m.ambient + phongTerm(n, toEye, L, light, m) * self;
    } else {
        LightVisibility lit = lightVisibility(P, n, -Pv.z);
        if (uSelfShadow == 1 && mode == 0 && uSunDirection.w > 0.5) {
            vec3 Lt = vec3(dot(uSunDirection.xyz, T), dot(uSunDirection.xyz, B),
                           dot(uSunDirection.xyz, N));
            lit.sun *= reliefSelfShadow(uv, t, Lt, uDepthScale, 16);
        }
        color = shadeLights(P, n, toEye, m, lit.sun, lit.spot);
    }
    fragColor = vec4(color, uOpacity);
#endif
    if (uDepthCorrection == 1 && mode == 0) {
        vec4 clip = lensClip(Pv);
        gl_FragDepth = clamp(clip.z / clip.w * 0.5 + 0.5, 0.0, 1.0);
    } else {
        gl_FragDepth = gl_FragCoord.z;
    }
}
