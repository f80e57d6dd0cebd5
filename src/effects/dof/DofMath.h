#pragma once
/// CPU side of the depth of field (task 3): the assignment's 32 sample offsets,
/// the distance encoding of the assignment's 8-bit mode and its decoding, the
/// circle of confusion, and dmin / dmax of the scene's box from the camera.

#include "scene/Mesh.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace pfx::dof {

/// The assignment's offsets (x, y), scaled by the centre pixel's circle of confusion.
inline constexpr std::array<glm::vec2, 32> kOffsets = {{
    {-0.18739064f, 0.32457009f},    {-0.12072340f, -0.20909910f},  {0.40601942f, 0.34069073f},
    {-0.15457620f, 0.056261148f},   {0.077416219f, -0.43904927f},  {0.053590287f, 0.30392551f},
    {-0.60999221f, -0.22201918f},   {0.087604932f, -0.073509291f}, {0.39825967f, 0.094389275f},
    {-0.18909506f, 0.20042911f},    {-0.16704133f, -0.55795676f},  {0.12249254f, 0.16453603f},
    {-0.48221043f, 0.056362342f},   {0.13524430f, -0.31353170f},   {-0.043583177f, 0.74829435f},
    {-0.067014404f, -0.044076078f}, {0.35016176f, -0.17585780f},   {0.23117460f, 0.11610025f},
    {-0.46366262f, 0.30495578f},    {-0.010788819f, -0.18523592f}, {0.18424729f, 0.42713308f},
    {-0.32282057f, -0.037732307f},  {0.41358548f, -0.55554169f},   {-0.040507469f, 0.13530438f},
    {-0.29319274f, -0.31076604f},   {0.28428185f, -0.067376055f},  {0.61147833f, 0.047527857f},
    {-0.12650430f, 0.18444775f},    {-0.21871497f, -0.45740339f},  {0.25559866f, 0.25068942f},
    {-0.80733979f, 0.22473846f},    {0.014091305f, -0.054705754f},
}};

/// The assignment's encoding of distance d: (d - dmin) / (dmax - dmin), clamped to [0, 1].
inline float encode(float d, float dmin, float dmax) {
    return std::clamp((d - dmin) / std::max(dmax - dmin, 1e-6f), 0.0f, 1.0f);
}

/// decode(): the distance restored from the encoded value.
inline float decode(float encoded, float dmin, float dmax) {
    return dmin + encoded * (dmax - dmin);
}

/// coc(d) = |d - d0| * s.
inline float coc(float d, float d0, float s) {
    return std::abs(d - d0) * s;
}

struct Range {
    float dmin = 0.0f;
    float dmax = 1.0f;
};

/// Distances from `eye` to the nearest and farthest point of `box` (dmin = 0
/// when the eye is inside).
inline Range distanceRange(const Bounds& box, glm::vec3 eye) {
    const glm::vec3 nearest = glm::clamp(eye, box.min, box.max);
    Range r;
    r.dmin = glm::distance(eye, nearest);
    const glm::vec3 farthest{eye.x < box.center().x ? box.max.x : box.min.x,
                             eye.y < box.center().y ? box.max.y : box.min.y,
                             eye.z < box.center().z ? box.max.z : box.min.z};
    r.dmax = std::max(glm::distance(eye, farthest), r.dmin + 1e-3f);
    return r;
}

} // namespace pfx::dof
