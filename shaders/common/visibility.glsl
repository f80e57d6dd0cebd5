// What the scene's lighting variants change for every lit shader: the
// ambient occlusion (SSAO_LIGHTING) darkens a material's ambient and diffuse
// light, and the shadow maps (SHADOWS) hide the sun and the spot lamp. With
// neither defined both are no-ops. SSAO_THROUGH_LENS (with SSAO_LIGHTING): the
// view is not the camera's image but looks from its eye (the per-pixel
// fisheye's panorama faces); the AO, of the camera's image, is read where the
// lens shows the point.

#include "common/frame.glsl"
#include "common/lens.glsl"
#include "common/lighting.glsl"
// (empty unless SHADOWS is defined)
#include "common/shadow.glsl"

#ifdef SSAO_LIGHTING
uniform sampler2D uAmbientOcclusion; // r: strength * AO at this pixel
#endif

#ifdef SSAO_THROUGH_LENS
// Mirrored by Ssao::AoLensBlock.
layout(std140) uniform AoLens {
    mat4 uAoCameraView; // the camera's view matrix
    vec4 uAoLens;       // fisheye a, image width, height (px), unused
};
#endif

// The camera image's pixel that shows world point P.
ivec2 aoPixel(vec3 P) {
#ifdef SSAO_THROUGH_LENS
    vec3 v = (uAoCameraView * vec4(P, 1.0)).xyz;
    vec2 size = uAoLens.yz;
    float shorter = min(size.x, size.y);
    vec2 ndc = v.xy * fisheyeScale(v, uAoLens.x) * (shorter / size); // as lensClip()
    return ivec2(clamp((ndc * 0.5 + 0.5) * size, vec2(0.0), size - 1.0));
#else
    return ivec2(gl_FragCoord.xy);
#endif
}

// Darkens m's ambient fully and its diffuse by half with the AO at world point P.
void occludeMaterial(inout PhongMaterial m, vec3 P) {
#ifdef SSAO_LIGHTING
    float ao = clamp(texelFetch(uAmbientOcclusion, aoPixel(P), 0).r, 0.0, 1.0);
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
