// The G-buffer's outputs (Renderer::gbufferPass: five render targets) and how
// a surface point is written to them. Everything is inside #ifdef GBUFFER,
// so a shader that also draws the lit scene includes it unconditionally.

#include "common/frame.glsl"

#ifdef GBUFFER

layout(location = 0) out float outDistance; // distance |v| (m)
layout(location = 1) out vec4 outDiffuse; // diffuse colour (linear; stored sRGB)
layout(location = 2) out vec4 outNormal;  // view-space unit normal
layout(location = 3) out vec4 outTangent; // view-space unit tangent, w = handedness
layout(location = 4) out float outPlanar;   // planar depth -z (m)

// A surface point at view-space position viewPos with a world-space normal and
// tangent (w = handedness).
void writeGBuffer(vec3 viewPos, vec3 diffuse, vec3 worldNormal, vec4 worldTangent) {
    outDistance = length(viewPos);
    outPlanar = -viewPos.z;
    outDiffuse = vec4(diffuse, 1.0);
    vec3 n = normalize(mat3(uView) * normalize(worldNormal));
    outNormal = vec4(n, 0.0);
    vec3 t = mat3(uView) * worldTangent.xyz;
    outTangent = vec4(normalize(t - n * dot(n, t)), worldTangent.w);
}

#endif
