#pragma once
/// View-volume culling: the planes of a view-projection matrix (perspective or
/// orthographic; Gribb and Hartmann's extraction), tested against bounding spheres.
/// A sphere is culled only when it lies wholly outside one plane, so nothing that
/// could touch the view is ever left out (some spheres near the corners are kept
/// that a finer test would drop).

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace pfx {

/// Row `i` of `m` (glm's matrices are column-major: m[column][row]).
inline glm::vec4 matrixRow(const glm::mat4& m, int i) {
    return {m[0][i], m[1][i], m[2][i], m[3][i]};
}

struct Sphere {
    glm::vec3 centre{0.0f};
    float radius = 0.0f;
};

class Frustum {
public:
    /// Everything inside `viewProj`'s clip volume (-w <= x, y, z <= w), planes
    /// pointing inwards, normalised so distances are in world units.
    static Frustum fromViewProj(const glm::mat4& viewProj) {
        Frustum f;
        const glm::vec4 row0 = matrixRow(viewProj, 0);
        const glm::vec4 row1 = matrixRow(viewProj, 1);
        const glm::vec4 row2 = matrixRow(viewProj, 2);
        const glm::vec4 row3 = matrixRow(viewProj, 3);
        f.m_planes = {row3 + row0, row3 - row0, row3 + row1, row3 - row1, row3 + row2, row3 - row2};
        f.m_count = 6;
        for (glm::vec4& p : f.m_planes) {
            const float len = glm::length(glm::vec3(p));
            p = len > 0.0f ? p / len : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f); // degenerate: keep all
        }
        return f;
    }

    /// A view that is no frustum (the fisheye lens): everything within `range` of
    /// `eye` and within `halfAngle` (radians) of the unit `axis` it looks along.
    static Frustum cone(const glm::vec3& eye, const glm::vec3& axis, float halfAngle, float range) {
        Frustum f;
        f.m_eye = eye;
        f.m_axis = axis;
        f.m_halfAngle = halfAngle;
        f.m_cosHalf = std::cos(halfAngle);
        f.m_sinHalf = std::sin(halfAngle);
        f.m_range = range;
        f.m_count = 0;
        return f;
    }

    bool intersects(const Sphere& s) const {
        for (int i = 0; i < m_count; ++i) {
            const glm::vec4& p = m_planes[static_cast<std::size_t>(i)];
            if (glm::dot(glm::vec3(p), s.centre) + p.w < -s.radius) {
                return false;
            }
        }
        if (m_range <= 0.0f) {
            return true;
        }
        const glm::vec3 d = s.centre - m_eye;
        const float distance = glm::length(d);
        if (distance <= s.radius) {
            return true; // the eye is inside
        }
        if (distance > m_range + s.radius) {
            return false;
        }
        // angle(d, axis) - asin(r / distance) <= halfAngle, without inverse trigonometry
        // (this runs for every instance of every lens view): with a = asin(r / distance)
        // in [0, pi/2), it holds at once when halfAngle + a reaches pi, else it is
        // cos(angle) >= cos(halfAngle + a), cosine falling over [0, pi].
        const float sinA = s.radius / distance;
        const float cosA = std::sqrt(std::max(0.0f, 1.0f - sinA * sinA));
        if (m_halfAngle >= 1.57079633f && sinA >= m_sinHalf) {
            return true;
        }
        return glm::dot(d, m_axis) >= (m_cosHalf * cosA - m_sinHalf * sinA) * distance;
    }

private:
    std::array<glm::vec4, 6> m_planes{};
    int m_count = 0;
    glm::vec3 m_eye{0.0f};
    glm::vec3 m_axis{0.0f, 0.0f, -1.0f};
    float m_halfAngle = 0.0f;
    float m_cosHalf = 1.0f;
    float m_sinHalf = 0.0f;
    float m_range = 0.0f; ///< 0: no cone
};

} // namespace pfx
