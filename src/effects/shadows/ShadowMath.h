#pragma once
/// CPU twins of the shadow techniques (task 6): the Chebyshev upper bound of
/// variance shadow maps with its light-bleeding reduction, the practical
/// split scheme of cascaded shadow maps, the spot light's frustum, and each
/// cascade's stable, texel-snapped light matrix.

#include "scene/Mesh.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <vector>

namespace pfx::shadow {

/// p_max(t) = sigma^2 / (sigma^2 + (t - mu)^2) for t > mu, 1 otherwise, with
/// mu = m1, sigma^2 = max(m2 - m1^2, minVariance).
float chebyshev(float m1, float m2, float t, float minVariance);

/// Light-bleeding reduction: p mapped through linstep(amount, 1, p).
float reduceBleeding(float p, float amount);

/// The practical split scheme: the far distance of each of `count` cascades
/// between near and far, lambda blending logarithmic (1) and uniform (0) splits.
std::vector<float> cascadeSplits(float nearPlane, float farPlane, int count, float lambda);
/// The same into `splits`, whose room is reused (the frame's form).
void cascadeSplits(float nearPlane, float farPlane, int count, float lambda,
                   std::vector<float>& splits);

/// The spot light's view-projection: from `position` along `direction`, a
/// square frustum just wider than the cone (half-angle `coneDegrees`).
glm::mat4 spotViewProjection(glm::vec3 position, glm::vec3 direction, float coneDegrees,
                             float nearPlane, float farPlane);

struct Cascade {
    glm::mat4 view{1.0f};
    glm::mat4 proj{1.0f};
    glm::mat4 viewProj{1.0f};
    float texelWorld = 0.0f; ///< world size of one shadow-map texel
    float depthNear = 0.0f;  ///< the orthographic depth range (m along the light)
    float depthFar = 0.0f;
};

/// The cascade for the camera frustum slice between view distances `from` and
/// `to` (planar depth), given the camera's inverse view matrix, its vertical
/// field of view and aspect: an orthographic box along `toSun` (towards the
/// light) round the slice's bounding sphere (so rotating the camera never
/// changes its size), its centre snapped to whole texels of a `resolution`
/// map (so moving the camera never makes shadows shimmer), deep enough to
/// hold every caster of `casters`.
Cascade cascadeFor(const glm::mat4& cameraToWorld, float fovY, float aspect, float from, float to,
                   glm::vec3 toSun, int resolution, const Bounds& casters, bool snap = true);

/// The cascade index (0 = nearest) for planar view depth z, given the splits.
int cascadeIndex(const std::vector<float>& splits, float z);

} // namespace pfx::shadow
