#include "effects/ssao/SsaoMath.h"

#include "core/Rng.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace pfx::ssao {
namespace {

constexpr float kPi = 3.14159265358979f;

/// A uniformly distributed direction in the upper hemisphere.
glm::vec3 uniformHemisphere(Rng& rng) {
    const float z = rng.uniform();
    const float phi = 2.0f * kPi * rng.uniform();
    const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    return {r * std::cos(phi), r * std::sin(phi), std::max(z, 1e-3f)};
}

/// A standard normal sample (Box-Muller).
float gaussian(Rng& rng) {
    const float u1 = std::max(rng.uniform(), 1e-7f);
    const float u2 = rng.uniform();
    return std::sqrt(-2.0f * std::log(u1)) * std::cos(2.0f * kPi * u2);
}

} // namespace

std::vector<glm::vec3> kernel(int count, Distribution distribution, std::uint32_t seed) {
    Rng rng(seed);
    std::vector<glm::vec3> out;
    out.reserve(static_cast<std::size_t>(count));
    if (distribution == Distribution::Normal) {
        // The angle from the normal normally distributed (sigma 30 degrees, folded
        // to one side and kept under 88 degrees), the azimuth uniform: rays
        // gather round the normal, where occluders matter most.
        const float sigma = kPi / 6.0f;
        const float maxTheta = kPi * 0.5f * 0.98f;
        while (static_cast<int>(out.size()) < count) {
            const float theta = std::abs(gaussian(rng)) * sigma;
            if (theta >= maxTheta) {
                continue;
            }
            const float phi = 2.0f * kPi * rng.uniform();
            out.push_back({std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                           std::cos(theta)});
        }
        return out;
    }
    // Poisson disc on the hemisphere: accept a candidate only if it is at
    // least `minAngle` from every accepted one; relax the angle when stuck.
    float minCos = std::cos(std::min(1.2f, 2.5f / std::sqrt(static_cast<float>(count))));
    int failures = 0;
    while (static_cast<int>(out.size()) < count) {
        const glm::vec3 c = uniformHemisphere(rng);
        const bool farEnough = std::all_of(
            out.begin(), out.end(), [&](const glm::vec3& o) { return glm::dot(o, c) < minCos; });
        if (farEnough) {
            out.push_back(c);
            failures = 0;
        } else if (++failures > 200) {
            minCos = std::min(0.9999f, minCos + (1.0f - minCos) * 0.1f);
            failures = 0;
        }
    }
    return out;
}

std::vector<glm::vec3> byAzimuth(std::vector<glm::vec3> directions) {
    std::stable_sort(directions.begin(), directions.end(),
                     [](const glm::vec3& a, const glm::vec3& b) {
                         return std::atan2(a.y, a.x) < std::atan2(b.y, b.x);
                     });
    return directions;
}

glm::ivec2 blockGridSize(glm::ivec2 frame, glm::ivec2 block) {
    return (frame + block - glm::ivec2(1)) / block;
}

glm::ivec2 representativePixel(glm::ivec2 b, glm::ivec2 block, glm::ivec2 frame) {
    return glm::min(b * block + block / 2, frame - glm::ivec2(1));
}

} // namespace pfx::ssao
