// Pencil hatching (assignment, task 4), vertex stage: the clip position (through
// the shared projectToClip, so the fisheye applies), the texture coordinates,
// and the six tone weights in two vec3 from i = 5 <N,L>^4 with the light along
// the camera's axis.

#include "common/instance.glsl"
#include "common/projection.glsl"
#include "hatching/weights.glsl"

uniform float uExponent; // 4 in the assignment

out vec3 vWorldPos;
out vec3 vViewPos;
out vec3 vNormal;
out vec2 vUv;
out vec3 vWeightsA; // tones 0, 1, 2
out vec3 vWeightsB; // tones 3, 4, 5

void main() {
    WorldVertex w = worldVertex();
    vWorldPos = w.position;
    vNormal = w.normal;
    vUv = w.uv;
    vViewPos = (uView * vec4(w.position, 1.0)).xyz;
    gl_Position = projectToClip(vViewPos);
    hatchWeights(hatchIntensity(dot(normalize(w.normal), cameraAxisLight()), uExponent),
                 vWeightsA, vWeightsB);
}
