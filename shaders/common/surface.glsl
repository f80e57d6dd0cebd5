// The park's own surface shading: Phong from the scene's lights with the
// mesh's material and texture, the shadows and the AO. scene/phong.frag
// shades every park mesh with it; effects that draw a park object themselves
// use it for the parts they leave as they are (the paint wall's other faces).

#include "common/lighting.glsl"
#include "common/material.glsl"
#include "common/visibility.glsl"

// The mesh's material at texture coordinate uv.
PhongMaterial parkMaterial(vec2 uv) {
    vec3 texel = materialTexel(uv);
    PhongMaterial m;
    m.ambient = uMatAmbient.rgb * texel;
    m.diffuse = uMatDiffuse.rgb * texel;
    m.specular = uMatSpecular.rgb;
    m.shininess = uMatSpecular.w;
    return m;
}

// m lit at P (normal N, V towards the eye, viewDepth the planar depth in this
// view), with the AO and the shadows; `cascade` is the sun's cascade there.
vec3 shadeParkSurface(vec3 P, vec3 N, vec3 V, PhongMaterial m, float viewDepth,
                      out int cascade) {
    occludeMaterial(m, P);
    LightVisibility lit = lightVisibility(P, N, viewDepth);
    cascade = lit.cascade;
    return shadeLights(P, N, V, m, lit.sun, lit.spot);
}
