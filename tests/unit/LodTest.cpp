// Level of detail (scene/Lod.h): a sphere's size in pixels bounds how far the image
// of any of its points moves when the point moves by up to its radius, in
// perspective views (on the axis and at the corners), orthographic views and
// through the fisheye lens; and the faces of the UV sphere and of the cone lie
// within the depth errors their levels of detail are chosen by.

#include "scene/Lod.h"
#include "effects/fisheye/FisheyeMath.h"
#include "scene/MeshGen.h"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

namespace pfx {
namespace {

constexpr glm::ivec2 kSize{640, 480};

glm::mat4 lookDownZ() {
    return glm::lookAt(glm::vec3(1.0f, 2.0f, 3.0f), glm::vec3(1.0f, 2.0f, -7.0f),
                       glm::vec3(0.0f, 1.0f, 0.0f));
}

/// Points of the sphere, each with the point 0.9 of the radius nearer the centre
/// (a coarser mesh's faces lie inside the sphere).
std::vector<std::pair<glm::vec3, glm::vec3>> movedPoints(const Sphere& s) {
    std::vector<std::pair<glm::vec3, glm::vec3>> out;
    for (int i = 0; i < 72; ++i) {
        for (int j = 1; j < 36; ++j) {
            const float phi = glm::radians(5.0f * static_cast<float>(i));
            const float theta = glm::radians(5.0f * static_cast<float>(j));
            const glm::vec3 n{std::sin(theta) * std::cos(phi), std::cos(theta),
                              std::sin(theta) * std::sin(phi)};
            out.emplace_back(s.centre + s.radius * n, s.centre + 0.1f * s.radius * n);
        }
    }
    return out;
}

/// The largest image movement among movedPoints(s), where `toPixels` maps a world
/// point to pixels; per unit of the movement's length over the radius.
float largestMovement(const Sphere& s, const std::function<glm::vec2(glm::vec3)>& toPixels) {
    float most = 0.0f;
    for (const auto& [from, to] : movedPoints(s)) {
        const float moved = glm::length(to - from) / s.radius;
        most = std::max(most, glm::length(toPixels(to) - toPixels(from)) / moved);
    }
    return most;
}

glm::vec2 pixelsOf(const glm::mat4& viewProj, glm::vec3 p) {
    const glm::vec4 clip = viewProj * glm::vec4(p, 1.0f);
    return glm::vec2(clip) / clip.w * 0.5f * glm::vec2(kSize);
}

TEST(LodTest, PerspectiveSizeBoundsTheImageMovementAndIsCloseToIt) {
    for (float fov : {30.0f, 60.0f, 90.0f}) {
        const glm::mat4 vp =
            glm::perspective(glm::radians(fov), 640.0f / 480.0f, 0.1f, 500.0f) * lookDownZ();
        const LodView lod = LodView::fromViewProj(vp, kSize);
        const float f = 240.0f / std::tan(glm::radians(fov) * 0.5f);
        for (const glm::vec3 offset :
             {glm::vec3(0.0f, 0.0f, -20.0f), glm::vec3(6.0f, 4.0f, -12.0f),
              glm::vec3(-5.0f, 3.0f, -8.0f), glm::vec3(0.0f, 0.0f, -200.0f)}) {
            for (float radius : {0.05f, 0.5f, 2.0f}) {
                const Sphere s{glm::vec3(1.0f, 2.0f, 3.0f) + offset, radius};
                const float moved =
                    largestMovement(s, [&](glm::vec3 p) { return pixelsOf(vp, p); });
                const float bound = lod.radiusPixels(s);
                EXPECT_GE(bound, moved) << fov << " deg, radius " << radius;
                // Not much larger: the bound is a usable size (within 2x of f r / depth
                // and of the actual movement, for spheres small against their distance).
                const float depth = -offset.z;
                if (radius / depth < 0.05f) {
                    EXPECT_LT(bound, 2.0f * moved) << fov << " deg, radius " << radius;
                    EXPECT_GT(bound, f * radius / depth);
                }
            }
        }
    }
}

TEST(LodTest, SpheresThatReachTheEyeOrBehindItAreAsLargeAsCanBe) {
    const glm::mat4 vp = glm::perspective(glm::radians(60.0f), 1.0f, 0.1f, 500.0f) * lookDownZ();
    const LodView lod = LodView::fromViewProj(vp, kSize);
    constexpr float kAll = std::numeric_limits<float>::infinity();
    EXPECT_EQ(lod.radiusPixels({{1.0f, 2.0f, 2.5f}, 1.0f}), kAll);  // holds the eye
    EXPECT_EQ(lod.radiusPixels({{1.0f, 2.0f, 13.0f}, 1.0f}), kAll); // behind it
    EXPECT_EQ(lod.radiusPixels({{9.0f, 2.0f, 2.5f}, 1.0f}), kAll);  // beside it, reaching back
    const LodView lens = LodView::lens({0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f}, 100.0f);
    EXPECT_EQ(lens.radiusPixels({{0.0f, 0.0f, -0.5f}, 1.0f}), kAll);
    EXPECT_EQ(lens.radiusPixels({{0.0f, 0.0f, 10.0f}, 1.0f}), kAll); // right behind the lens
}

TEST(LodTest, OrthographicSizeIsTheRadiusInPixels) {
    // 40 m across 640 pixels: 16 pixels a metre.
    const glm::mat4 vp = glm::ortho(-20.0f, 20.0f, -15.0f, 15.0f, 0.0f, 100.0f) * lookDownZ();
    const LodView lod = LodView::fromViewProj(vp, kSize);
    for (const glm::vec3 c : {glm::vec3(0.0f, 0.0f, -10.0f), glm::vec3(15.0f, -9.0f, -90.0f)}) {
        const Sphere s{c, 0.75f};
        EXPECT_NEAR(lod.radiusPixels(s), 12.0f, 1e-3f);
        EXPECT_GE(lod.radiusPixels(s) * 1.0001f,
                  largestMovement(s, [&](glm::vec3 p) { return pixelsOf(vp, p); }));
    }
}

TEST(LodTest, LensSizeBoundsTheImageMovementOverTheWholeImageCircle) {
    // The assignment's lens at a = sqrt 2 (180 degrees across the shorter side) on 640 x 480.
    const float a = std::sqrt(2.0f);
    const float shorter = 480.0f;
    const LodView lod = LodView::lens({0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f}, a * shorter / 4.0f);
    const auto toPixels = [&](glm::vec3 p) {
        return fisheye::lensPosition(p, a) * 0.5f * shorter; // view space = world space here
    };
    for (float theta : {0.0f, 30.0f, 60.0f, 90.0f, 120.0f}) {
        const float t = glm::radians(theta);
        const glm::vec3 dir{std::sin(t), 0.3f * std::sin(t), -std::cos(t)};
        for (float radius : {0.1f, 1.0f}) {
            const Sphere s{12.0f * glm::normalize(dir), radius};
            const float moved = largestMovement(s, toPixels);
            EXPECT_GE(lod.radiusPixels(s), moved) << theta << " deg, radius " << radius;
            EXPECT_LT(lod.radiusPixels(s), 2.5f * moved) << theta << " deg, radius " << radius;
        }
    }
}

TEST(LodTest, LensSizeIsTheAngleFormulasWithoutInverseTrigonometry) {
    // radiusPixels computes cos(theta / 2), theta = acos(depth / d) + asin(r / d), by the
    // angle sum and half-angle formulas; it must match the direct formula.
    const float pixels = 300.0f;
    const LodView lod = LodView::lens({0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f}, pixels);
    for (float degrees = 0.0f; degrees <= 180.0f; degrees += 7.5f) {
        const float t = glm::radians(degrees);
        for (const float radius : {0.05f, 0.5f, 3.0f}) {
            const Sphere s{10.0f * glm::vec3(std::sin(t), 0.0f, -std::cos(t)), radius};
            const float distance = 10.0f;
            const float theta =
                std::acos(std::clamp(std::cos(t), -1.0f, 1.0f)) + std::asin(radius / distance);
            const float half = std::cos(std::min(theta, 3.14159265f) * 0.5f);
            const float got = lod.radiusPixels(s);
            if (half <= 2e-4f) {
                EXPECT_TRUE(std::isinf(got) || got > 1e4f) << degrees << " deg, r " << radius;
                continue;
            }
            const float want = pixels * radius / ((distance - radius) * half);
            EXPECT_NEAR(got, want, want * 1e-3f) << degrees << " deg, r " << radius;
        }
    }
}

TEST(LodTest, SphereFacesLieWithinTheirDepthError) {
    for (const glm::ivec2 cells : {glm::ivec2(8, 4), glm::ivec2(16, 8), glm::ivec2(32, 16)}) {
        const MeshData m = meshgen::sphere(1.0f, cells.x, cells.y);
        const float error = meshgen::sphereDepthError(cells.x, cells.y);
        float deepest = 0.0f;
        for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
            const glm::vec3 a = m.vertices[m.indices[t]].position;
            const glm::vec3 b = m.vertices[m.indices[t + 1]].position;
            const glm::vec3 c = m.vertices[m.indices[t + 2]].position;
            // Sample each face: how far inside the unit sphere it reaches.
            for (int i = 0; i <= 8; ++i) {
                for (int j = 0; i + j <= 8; ++j) {
                    const glm::vec3 p = a + (b - a) * (static_cast<float>(i) / 8.0f) +
                                        (c - a) * (static_cast<float>(j) / 8.0f);
                    deepest = std::max(deepest, 1.0f - glm::length(p));
                }
            }
        }
        EXPECT_LE(deepest, error * 1.0001f) << cells.x << " x " << cells.y;
        EXPECT_GT(deepest, error * 0.5f) << cells.x << " x " << cells.y << ": the bound is tight";
    }
    // Halving the cells quadruples the error, near enough.
    EXPECT_NEAR(meshgen::sphereDepthError(16, 8) / meshgen::sphereDepthError(32, 16), 4.0f, 0.1f);
}

TEST(LodTest, ConeFacesLieWithinTheirDepthErrorWhateverTheStacks) {
    for (const glm::ivec2 cells : {glm::ivec2(6, 1), glm::ivec2(12, 1), glm::ivec2(24, 6)}) {
        const float height = 2.5f;
        const MeshData m = meshgen::cone(1.0f, height, cells.x, cells.y);
        const float error = meshgen::coneDepthError(cells.x);
        float deepest = 0.0f;
        for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
            const glm::vec3 a = m.vertices[m.indices[t]].position;
            const glm::vec3 b = m.vertices[m.indices[t + 1]].position;
            const glm::vec3 c = m.vertices[m.indices[t + 2]].position;
            if (a.y == 0.0f && b.y == 0.0f && c.y == 0.0f) {
                continue; // the base disc: as far inside as its rim
            }
            for (int i = 0; i <= 8; ++i) {
                for (int j = 0; i + j <= 8; ++j) {
                    const glm::vec3 p = a + (b - a) * (static_cast<float>(i) / 8.0f) +
                                        (c - a) * (static_cast<float>(j) / 8.0f);
                    const float radius = 1.0f - p.y / height; // the true cone's at p's height
                    deepest = std::max(deepest, radius - std::hypot(p.x, p.z));
                }
            }
        }
        EXPECT_LE(deepest, error * 1.0001f) << cells.x << " slices";
        EXPECT_GT(deepest, error * 0.99f) << cells.x << " slices: the bound is tight";
    }
    EXPECT_NEAR(meshgen::sphereDepthError(16, 8) / meshgen::sphereDepthError(32, 16), 4.0f, 0.1f);
}

} // namespace
} // namespace pfx
