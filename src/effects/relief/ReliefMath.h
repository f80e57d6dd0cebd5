#pragma once
/// CPU twin of the relief search (shaders/relief/search.glsl), after
/// Policarpo, Oliveira and Comba (2005): in tangent space the view ray enters
/// the relief at A (depth 0, the surface's texture coordinate) and leaves it
/// at B (depth 1); a linear search in equal steps finds the first step whose
/// ray depth is at or below the height field, then a binary search narrows the
/// intersection within that step.

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <functional>

namespace pfx::relief {

/// Depth of the height field at a texture coordinate: 0 = the outer surface, 1 = deepest.
using DepthField = std::function<float(glm::vec2)>;

struct Entry {
    glm::vec2 a; ///< texture coordinate at depth 0
    glm::vec2 b; ///< texture coordinate at depth 1
};

/// A and B for a tangent-space view direction `v` (from the eye into the
/// surface, v.z < 0) at surface coordinate `uv`, the relief being `depthScale`
/// deep in texture units.
inline Entry entry(glm::vec3 v, glm::vec2 uv, float depthScale) {
    const float down = v.z < -1e-4f ? -v.z : 1e-4f;
    return {uv, uv + glm::vec2(v.x, v.y) / down * depthScale};
}

struct Hit {
    float t = 1.0f;     ///< ray depth at the hit, 0..1 along A -> B
    glm::vec2 uv{0.0f}; ///< texture coordinate of the hit
};

/// The assignment's search: `linearSteps` equal steps from A to B, then
/// `binarySteps` halvings of the step that first reached the height field.
inline Hit search(const DepthField& depth, const Entry& e, int linearSteps, int binarySteps) {
    const auto at = [&](float t) { return e.a + (e.b - e.a) * t; };
    float lo = 0.0f;
    float hi = 1.0f;
    const float step = 1.0f / static_cast<float>(std::max(linearSteps, 1));
    for (int i = 1; i <= linearSteps; ++i) {
        const float t = step * static_cast<float>(i);
        if (depth(at(t)) <= t) {
            hi = t;
            lo = t - step;
            break;
        }
    }
    for (int i = 0; i < binarySteps; ++i) {
        const float mid = 0.5f * (lo + hi);
        if (depth(at(mid)) <= mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    return {hi, at(hi)};
}

} // namespace pfx::relief
