#pragma once
/// CPU twins of the glass shaders (shaders/glass/rays.glsl): the assignment's
/// reflected and refracted rays, total internal reflection, and the two
/// Fresnel weights. n: unit normal; v: unit vector from the surface to the
/// eye; d = <n, v>.

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>

namespace pfx::glass {

/// The assignment's reflected ray 2 n <n, v> - v.
inline glm::vec3 reflected(glm::vec3 n, glm::vec3 v) {
    return 2.0f * glm::dot(n, v) * n - v;
}

/// Whether the assignment's refraction has a negative square root (total internal reflection).
inline bool totalInternalReflection(glm::vec3 n, glm::vec3 v, float r) {
    const float d = glm::dot(n, v);
    return 1.0f - r * r * (1.0f - d * d) < 0.0f;
}

/// The assignment's refracted ray (r d - sqrt(1 - r^2 (1 - d^2))) n - r v; the
/// reflected ray where the root's argument is negative (never NaN).
inline glm::vec3 refracted(glm::vec3 n, glm::vec3 v, float r) {
    const float d = glm::dot(n, v);
    const float k = 1.0f - r * r * (1.0f - d * d);
    if (k < 0.0f) {
        return reflected(n, v);
    }
    return (r * d - std::sqrt(k)) * n - r * v;
}

/// The assignment's Fresnel weight of the reflection: (1 - d)^2 (0 head-on, 1 at grazing).
inline float squaredFresnel(float d) {
    const float x = 1.0f - std::clamp(d, 0.0f, 1.0f);
    return x * x;
}

/// Schlick's approximation with F0 from the index of refraction (improved mode).
inline float schlickFresnel(float d, float ior) {
    const float f0 = ((ior - 1.0f) / (ior + 1.0f)) * ((ior - 1.0f) / (ior + 1.0f));
    const float x = 1.0f - std::clamp(d, 0.0f, 1.0f);
    return f0 + (1.0f - f0) * x * x * x * x * x;
}

/// Colour = mix(refraction, reflection, F).
inline glm::vec3 mixFresnel(glm::vec3 refraction, glm::vec3 reflection, float f) {
    return refraction + (reflection - refraction) * f;
}

} // namespace pfx::glass
