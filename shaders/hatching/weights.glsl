// The hatching weights (assignment, task 4), twin of
// src/effects/hatching/HatchingMath.h: i = 5 <N,L>^4 in [0, 5]; its integer
// part k (at most 4) picks the pair of neighbouring tones, its fractional part
// the blend. Tones 0 (lightest) .. 5 (darkest): wA holds 0, 1, 2 and wB 3, 4, 5.

#include "common/frame.glsl"

// The assignment's light: directional, along the view's axis (towards the viewer).
vec3 cameraAxisLight() { return normalize(uInvView[2].xyz); }

float hatchIntensity(float nDotL, float exponent) {
    return 5.0 * pow(clamp(nDotL, 0.0, 1.0), exponent);
}

void hatchWeights(float i, out vec3 wA, out vec3 wB) {
    i = clamp(i, 0.0, 5.0);
    float k = min(floor(i), 4.0);
    float f = i - k;
    float w[6] = float[6](0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    int darker = 5 - int(k);
    w[darker] = 1.0 - f;
    w[darker - 1] = f;
    wA = vec3(w[0], w[1], w[2]);
    wB = vec3(w[3], w[4], w[5]);
}
