// The G-buffer (one pass, four render targets) for screen-space techniques:
// distance from the camera, diffuse colour, view-space normal and tangent.

#include "common/frame.glsl"
#include "common/lighting.glsl"
#include "common/material.glsl"

in vec3 vWorldPos;
in vec3 vViewPos;
in vec3 vNormal;
in vec4 vTangent;
in vec2 vUv;

layout(location = 0) out vec2 outDepth;   // r: distance |v| (m), g: planar depth -z (m)
layout(location = 1) out vec4 outDiffuse; // diffuse colour (linear; stored sRGB)
layout(location = 2) out vec4 outNormal;  // view-space unit normal
layout(location = 3) out vec4 outTangent; // view-space unit tangent, w = handedness

void main() {
    outDepth = vec2(length(vViewPos), -vViewPos.z);
    outDiffuse = vec4(uMatDiffuse.rgb * materialTexel(vUv), 1.0);
    vec3 n = normalize(mat3(uView) * normalize(vNormal));
    outNormal = vec4(n, 0.0);
    vec3 t = mat3(uView) * vTangent.xyz;
    t = normalize(t - n * dot(n, t));
    outTangent = vec4(t, vTangent.w);
}
