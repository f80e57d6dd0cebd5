// The glass object. The assignment's mode: the reflected ray, three refracted rays (one
// per colour channel) and the Fresnel weight per vertex, in world space (the
// cube map's space). Improved mode: only the surface is passed on; the
// fragment shader traces per pixel.

#include "common/instance.glsl"
#include "common/projection.glsl"
#include "glass/rays.glsl"

uniform vec3 uEta; // refraction coefficients for red, green, blue

out vec3 vWorldPos;
out vec3 vNormal;
out vec3 vReflect;
out vec3 vRefractR;
out vec3 vRefractG;
out vec3 vRefractB;
out float vFresnel;

void main() {
    WorldVertex w = worldVertex();
    vWorldPos = w.position;
    vNormal = w.normal;
    vec3 n = w.normal;
    vec3 v = normalize(uCameraPos.xyz - w.position);
    vReflect = reflectedRay(n, v);
    vRefractR = refractedRay(n, v, uEta.r);
    vRefractG = refractedRay(n, v, uEta.g);
    vRefractB = refractedRay(n, v, uEta.b);
    vFresnel = squaredFresnel(dot(n, v));
    gl_Position = projectToClip((uView * vec4(w.position, 1.0)).xyz);
}
