#pragma once
/// Level of detail: how large a bounding sphere looks in a view, in pixels, so
/// that an object that looks small can be drawn with a coarser mesh whose
/// surface stays within half a pixel of the fine one's (Scene::lods).
///
/// The size is an upper bound of how far, in pixels, the image of a point of the
/// sphere moves when the point moves by the sphere's radius: the radius times the
/// largest magnification of the view anywhere in the sphere. A perspective view of
/// f pixels per unit of tangent magnifies by f d / w^2 at distance d and depth w;
/// the fisheye lens, whose image radius is a sin(theta / 2) half shorter sides, by
/// at most (a / 2) / cos(theta / 2) half shorter sides per radian (tangentially;
/// radially less), over the distance; an orthographic view by its pixels per metre.

#include "scene/Frustum.h"

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pfx {

class LodView {
public:
    /// The view of `viewProj` (perspective or orthographic) onto `size` pixels.
    static LodView fromViewProj(const glm::mat4& viewProj, glm::ivec2 size) {
        const glm::vec4 row0 = matrixRow(viewProj, 0);
        const glm::vec4 row1 = matrixRow(viewProj, 1);
        const glm::vec4 row3 = matrixRow(viewProj, 3);
        LodView v;
        // Pixels per unit of x / w and y / w: per metre (orthographic) or per unit of
        // tangent (perspective).
        v.m_pixels = std::max(glm::length(glm::vec3(row0)) * 0.5f * static_cast<float>(size.x),
                              glm::length(glm::vec3(row1)) * 0.5f * static_cast<float>(size.y));
        const float depthScale = glm::length(glm::vec3(row3));
        if (depthScale < 1e-6f) {
            v.m_kind = Kind::Orthographic;
            return v;
        }
        v.m_kind = Kind::Perspective;
        // w is the depth along the view axis (scaled): the plane w = 0 holds the eye,
        // the centre of projection, which the matrix sends to (0, 0, c, 0).
        v.m_depthRow = row3 / depthScale;
        const glm::vec4 eye = glm::inverse(viewProj) * glm::vec4(0.0f, 0.0f, 1.0f, 0.0f);
        v.m_eye = std::abs(eye.w) > 0.0f ? glm::vec3(eye) / eye.w : glm::vec3(0.0f);
        return v;
    }

    /// The fisheye lens at `eye` looking along the unit `axis`, with `pixelsPerRadian`
    /// at the image centre (a / 2 half shorter sides).
    static LodView lens(const glm::vec3& eye, const glm::vec3& axis, float pixelsPerRadian) {
        LodView v;
        v.m_kind = Kind::Lens;
        v.m_eye = eye;
        v.m_depthRow = glm::vec4(axis, -glm::dot(axis, eye));
        v.m_pixels = pixelsPerRadian;
        return v;
    }

    /// An upper bound of how far (pixels) the image of a point of `s` moves when the
    /// point moves by `s.radius` (infinite when the sphere reaches the eye, or behind
    /// it in a perspective view).
    float radiusPixels(const Sphere& s) const {
        constexpr float kAll = std::numeric_limits<float>::infinity();
        if (m_kind == Kind::Orthographic) {
            return s.radius * m_pixels;
        }
        const float distance = glm::length(s.centre - m_eye);
        const float depth = glm::dot(glm::vec3(m_depthRow), s.centre) + m_depthRow.w;
        if (distance <= s.radius) {
            return kAll;
        }
        if (m_kind == Kind::Lens) {
            // The largest angle from the axis a point of the sphere has, theta =
            // acos(c) + asin(r / distance), and the lens's tangential magnification there,
            // cos(theta / 2): from cos(theta) by the angle sum and the half angle, without
            // inverse trigonometry (this runs for every instance of the lens view).
            const float c = std::clamp(depth / distance, -1.0f, 1.0f);
            const float sinA = s.radius / distance;
            const float cosA = std::sqrt(std::max(0.0f, 1.0f - sinA * sinA));
            if (c <= -cosA) { // theta >= pi: the sphere reaches round behind the eye
                return kAll;
            }
            const float cosTheta = c * cosA - std::sqrt(std::max(0.0f, 1.0f - c * c)) * sinA;
            const float half = std::sqrt(std::max(0.0f, 0.5f * (1.0f + cosTheta)));
            if (half <= 1e-4f) {
                return kAll;
            }
            return m_pixels * s.radius / ((distance - s.radius) * half);
        }
        if (depth <= s.radius) {
            return kAll;
        }
        const float nearest = depth - s.radius;
        return m_pixels * s.radius * (distance + s.radius) / (nearest * nearest);
    }

private:
    enum class Kind { Orthographic, Perspective, Lens };
    Kind m_kind = Kind::Orthographic;
    glm::vec4 m_depthRow{0.0f};
    glm::vec3 m_eye{0.0f};
    float m_pixels = 0.0f;
};

} // namespace pfx
