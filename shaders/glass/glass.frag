// The glass object's colour: the red, green and blue of the refraction from
// the cube map along each channel's refracted ray, the reflection along the
// reflected ray, mixed by the Fresnel weight (reflection grows towards
// grazing angles). GLASS_PER_PIXEL: the improved mode traces the rays per
// pixel with Schlick's Fresnel and physical indices (uEta = 1 / IOR per channel).

#include "common/frame.glsl"
#include "common/lens_cut.glsl"
#include "glass/rays.glsl"

uniform samplerCube uEnvironment;
uniform vec3 uEta;
uniform float uIor;

in vec3 vWorldPos;
in vec3 vNormal;
in vec3 vReflect;
in vec3 vRefractR;
in vec3 vRefractG;
in vec3 vRefractB;
in float vFresnel;

out vec4 fragColor;

void main() {
    cutBehindLens();
#ifdef GLASS_PER_PIXEL
    vec3 n = normalize(vNormal);
    vec3 v = normalize(uCameraPos.xyz - vWorldPos);
    vec3 reflectDir = reflectedRay(n, v);
    vec3 refractR = refractedRay(n, v, uEta.r);
    vec3 refractG = refractedRay(n, v, uEta.g);
    vec3 refractB = refractedRay(n, v, uEta.b);
    float fresnel = schlickFresnel(dot(n, v), uIor);
#else
    vec3 reflectDir = vReflect;
    vec3 refractR = vRefractR;
    vec3 refractG = vRefractG;
    vec3 refractB = vRefractB;
    float fresnel = vFresnel;
#endif
    vec3 refraction = vec3(texture(uEnvironment, refractR).r, texture(uEnvironment, refractG).g,
                           texture(uEnvironment, refractB).b);
    vec3 reflection = texture(uEnvironment, reflectDir).rgb;
    fragColor = vec4(mix(refraction, reflection, fresnel), 1.0);
}
