#pragma once
/// CPU twin of the fisheye lens of shaders/common/projection.glsl (the
/// assignment's per-vertex formula) and of its inverse used by the per-pixel mode
/// (shaders/fisheye/remap.frag). Lens units: 1 = half the viewport's shorter side.

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace pfx::fisheye {

/// The `a` whose image circle spans `fovDegrees` across the viewport's
/// shorter side: the edge (radius 1) is at theta = fov/2, so a sin(fov/4) = 1.
inline float aForFieldOfView(float fovDegrees) {
    const float quarter = fovDegrees * 0.25f * 3.14159265358979f / 180.0f;
    return 1.0f / std::sin(quarter);
}

/// Image radius of a point at angle theta from the viewing axis.
inline float imageRadius(float theta, float a) {
    return a * std::sin(theta * 0.5f);
}

/// a sin(theta/2) / r, and its limit a / (2|v|) as r -> 0 in front of the camera.
inline float scale(glm::vec3 v, float a) {
    const float r = std::hypot(v.x, v.y);
    const float len = glm::length(v);
    if (r < 1e-6f * std::max(len, 1e-6f)) {
        return v.z <= 0.0f ? a * 0.5f / std::max(len, 1e-20f) : 0.0f;
    }
    const float theta = std::atan2(r, -v.z);
    return a * std::sin(theta * 0.5f) / r;
}

/// Lens position of view-space point v (the viewing direction is -Z).
inline glm::vec2 lensPosition(glm::vec3 v, float a) {
    return glm::vec2(v.x, v.y) * scale(v, a);
}

/// The clip position projectToClip() writes: w = 1, z = 2|v|/far - 1, xy in NDC.
inline glm::vec4 clipPosition(glm::vec3 v, float a, float farPlane, glm::vec2 viewport) {
    const float shorter = std::min(viewport.x, viewport.y);
    const glm::vec2 p = lensPosition(v, a) * glm::vec2(shorter / viewport.x, shorter / viewport.y);
    return {p.x, p.y, 2.0f * glm::length(v) / farPlane - 1.0f, 1.0f};
}

/// Pixel (x right, y up, origin at the bottom-left corner of the image) where
/// view-space point v lands.
inline glm::vec2 pixelPosition(glm::vec3 v, float a, float farPlane, glm::vec2 viewport) {
    const glm::vec4 c = clipPosition(v, a, farPlane, viewport);
    return (glm::vec2(c.x, c.y) * 0.5f + 0.5f) * viewport;
}

/// The inverse (per-pixel mode): the unit view-space direction seen at lens
/// position `lens`, or nothing outside the image circle (radius a, theta = 180).
inline std::optional<glm::vec3> directionAt(glm::vec2 lens, float a) {
    const float r = glm::length(lens);
    if (r > a) {
        return std::nullopt;
    }
    const float theta = 2.0f * std::asin(std::min(r / a, 1.0f));
    if (r < 1e-12f) {
        return glm::vec3(0.0f, 0.0f, -1.0f);
    }
    const glm::vec2 d = lens / r * std::sin(theta);
    return glm::vec3(d.x, d.y, -std::cos(theta));
}

} // namespace pfx::fisheye
