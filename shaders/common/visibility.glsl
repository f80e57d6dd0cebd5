// What the scene's lighting variants change for every lit shader: the
// ambient occlusion (SSAO_LIGHTING) darkens a material's ambient and diffuse
// light, and the shadow maps (SHADOWS) hide the sun and the spot lamp. With
// neither defined both are no-ops.

#include "common/frame.glsl"
#include "common/lighting.glsl"
// (empty unless SHADOWS is defined)
#include "common/shadow.glsl"

#ifdef SSAO_LIGHTING
uniform sampler2D uAmbientOcclusion; // r: strength * AO at this pixel
#endif

// Darkens m's ambient fully and its diffuse by half with this pixel's AO.
void occludeMaterial(inout PhongMaterial m) {
#ifdef SSAO_LIGHTING
    float ao = clamp(texelFetch(uAmbientOcclusion, ivec2(gl_FragCoord.xy), 0).r, 0.0, 1.0);
    m.ambient *= 1.0 - ao;
    m.diffuse *= 1.0 - 0.5 * ao;
#endif
}

struct LightVisibility {
    float sun;   // 0 in the sun's shadow .. 1 lit
    float spot;  // the same for the spot lamp
    int cascade; // the sun's cascade at this point (the debug colours)
};

// The lights' visibility at world point P with normal N, viewDepth the planar
// depth in the view being drawn.
LightVisibility lightVisibility(vec3 P, vec3 N, float viewDepth) {
    LightVisibility v;
    v.sun = 1.0;
    v.spot = 1.0;
    v.cascade = 0;
#ifdef SHADOWS
    v.spot = spotShadow(P, N);
    v.sun = sunShadow(P, N, viewDepth, cameraView(), v.cascade);
#endif
    return v;
}
