// The G-buffer (one pass, four render targets) for screen-space techniques:
// distance from the camera, diffuse colour, view-space normal and tangent.
// Built with GBUFFER defined (common/gbuffer.glsl).

#include "common/frame.glsl"
#include "common/gbuffer.glsl"
#include "common/lens_cut.glsl"
#include "common/lighting.glsl"
#include "common/material.glsl"

in vec3 vWorldPos;
in vec3 vViewPos;
in vec3 vNormal;
in vec4 vTangent;
in vec2 vUv;

void main() {
    cutBehindLens();
    writeGBuffer(vViewPos, uMatDiffuse.rgb * materialTexel(vUv), vNormal, vTangent);
}
