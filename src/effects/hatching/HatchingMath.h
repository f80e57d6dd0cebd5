#pragma once
/// CPU twin of the hatching weights (shaders/hatching/weights.glsl), the
/// assignment's task 4: the light intensity i = 5 <N, L>^4 picks a pair of
/// neighbouring hatching tones by its integer part and blends them by its
/// fractional part; all other weights are 0. i = 5 (full light) gives the
/// lightest tone alone, i = 0 the darkest.
///
/// Tones are numbered 0 (lightest, sparse strokes) to 5 (darkest, dense
/// cross-hatching). Texture A holds tones 0, 1, 2 in r, g, b and texture B
/// tones 3, 4, 5, so the weights are two vec3: (w[0], w[1], w[2]) and
/// (w[3], w[4], w[5]).

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cmath>

namespace pfx::hatching {

inline constexpr int kTones = 6;

/// The assignment's intensity: 5 * max(<N, L>, 0)^exponent (exponent 4 in the assignment), in [0,
/// 5].
inline float intensity(float nDotL, float exponent = 4.0f) {
    return 5.0f * std::pow(glm::clamp(nDotL, 0.0f, 1.0f), exponent);
}

struct Weights {
    glm::vec3 a{0.0f}; ///< tones 0, 1, 2
    glm::vec3 b{0.0f}; ///< tones 3, 4, 5

    float tone(int t) const { return t < 3 ? a[t] : b[t - 3]; }
};

/// The weights of the six tones for intensity i (clamped to [0, 5]): the pair
/// k = min(floor(i), 4) of the assignment, i.e. the blend between "brightness
/// levels" k and k + 1 with factor f = i - k, level j showing tone 5 - j.
inline Weights weights(float i) {
    i = glm::clamp(i, 0.0f, 5.0f);
    const float k = std::min(std::floor(i), 4.0f);
    const float f = i - k;
    std::array<float, kTones> w{};
    const int darker = 5 - static_cast<int>(k); // level k
    w[static_cast<std::size_t>(darker)] = 1.0f - f;
    w[static_cast<std::size_t>(darker - 1)] = f; // level k + 1, one tone lighter
    return {{w[0], w[1], w[2]}, {w[3], w[4], w[5]}};
}

/// The stroke intensity of the assignment's fragment shader: sum of dot(weights, rgb).
inline float strokeIntensity(const Weights& w, glm::vec3 texA, glm::vec3 texB) {
    return glm::dot(w.a, texA) + glm::dot(w.b, texB);
}

} // namespace pfx::hatching
