#include "scene/Frustum.h"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace pfx {
namespace {

// A camera at the origin looking down -Z, 90 degrees, near 1, far 100.
glm::mat4 camera() {
    return glm::perspective(glm::radians(90.0f), 1.0f, 1.0f, 100.0f) *
           glm::lookAt(glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, -1.0f), glm::vec3(0.0f, 1.0f, 0.0f));
}

TEST(FrustumTest, KeepsWhatIsInsideAndWhatTouchesAPlane) {
    const Frustum f = Frustum::fromViewProj(camera());
    EXPECT_TRUE(f.intersects({{0.0f, 0.0f, -10.0f}, 0.5f}));
    // Centre just outside the right plane (x = -z), but the sphere reaches in.
    EXPECT_TRUE(f.intersects({{11.0f, 0.0f, -10.0f}, 1.0f}));
    // Straddling the near and the far plane.
    EXPECT_TRUE(f.intersects({{0.0f, 0.0f, -0.5f}, 0.6f}));
    EXPECT_TRUE(f.intersects({{0.0f, 0.0f, -100.5f}, 1.0f}));
}

TEST(FrustumTest, CullsWhatIsWhollyOutsideAnyPlane) {
    const Frustum f = Frustum::fromViewProj(camera());
    EXPECT_FALSE(f.intersects({{0.0f, 0.0f, 10.0f}, 1.0f}));    // behind
    EXPECT_FALSE(f.intersects({{13.0f, 0.0f, -10.0f}, 1.0f}));  // right (distance 3/sqrt2 > 1)
    EXPECT_FALSE(f.intersects({{0.0f, -13.0f, -10.0f}, 1.0f})); // below
    EXPECT_FALSE(f.intersects({{0.0f, 0.0f, -102.0f}, 1.0f}));  // beyond far
    EXPECT_FALSE(f.intersects({{0.0f, 0.0f, -0.2f}, 0.5f}));    // before near
}

TEST(FrustumTest, PlaneDistancesAreInWorldUnits) {
    const Frustum f = Frustum::fromViewProj(camera());
    // Right plane x = -z, normal (-1, 0, -1)/sqrt2: the centre (12, 0, -10) is
    // 2/sqrt2 = 1.414 outside it.
    EXPECT_TRUE(f.intersects({{12.0f, 0.0f, -10.0f}, 1.42f}));
    EXPECT_FALSE(f.intersects({{12.0f, 0.0f, -10.0f}, 1.40f}));
}

TEST(FrustumTest, WorksForAnOrthographicLightView) {
    const glm::mat4 light =
        glm::ortho(-5.0f, 5.0f, -5.0f, 5.0f, 0.0f, 50.0f) *
        glm::lookAt(glm::vec3(0.0f, 20.0f, 0.0f), glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, -1.0f));
    const Frustum f = Frustum::fromViewProj(light);
    EXPECT_TRUE(f.intersects({{4.0f, 0.0f, 4.0f}, 0.5f}));
    EXPECT_TRUE(f.intersects({{5.5f, 0.0f, 0.0f}, 1.0f}));
    EXPECT_FALSE(f.intersects({{7.0f, 0.0f, 0.0f}, 1.0f}));
    EXPECT_FALSE(f.intersects({{0.0f, -40.0f, 0.0f}, 1.0f})); // below the far plane
}

TEST(FrustumTest, TheLensConeKeepsItsAngleAndRange) {
    // Looking down -Z with a 100-degree half angle: points a little behind the
    // eye's plane are seen; straight behind is not.
    const Frustum f =
        Frustum::cone(glm::vec3(0.0f), {0.0f, 0.0f, -1.0f}, glm::radians(100.0f), 50.0f);
    EXPECT_TRUE(f.intersects({{10.0f, 0.0f, 1.0f}, 0.1f}));
    EXPECT_FALSE(f.intersects({{0.0f, 0.0f, 10.0f}, 1.0f}));
    // Straight behind, but large enough to reach into the cone.
    EXPECT_TRUE(f.intersects({{0.0f, 0.0f, 10.0f}, 9.9f}));
    EXPECT_TRUE(f.intersects({{0.0f, 0.0f, 0.0f}, 0.1f})); // around the eye
    EXPECT_FALSE(f.intersects({{0.0f, 0.0f, -52.0f}, 1.0f}));
}

} // namespace
TEST(FrustumTest, TheLensConeDecidesAsTheAngleFormulaDoes) {
    // The cone test avoids acos/asin; it must decide as angle - asin(r / d) <= half does,
    // for narrow and wide lenses (half angles past 90 degrees), except within a hair of
    // the boundary.
    std::uint32_t state = 12345u;
    const auto next = [&] {
        state = state * 1664525u + 1013904223u;
        return static_cast<float>(state >> 8) / 16777216.0f;
    };
    int disagreements = 0;
    int checked = 0;
    for (const float halfDegrees : {20.0f, 50.0f, 89.0f, 90.0f, 100.0f, 135.0f, 170.0f}) {
        const float half = glm::radians(halfDegrees);
        const glm::vec3 eye(1.0f, 2.0f, 3.0f);
        const glm::vec3 axis = glm::normalize(glm::vec3(0.3f, -0.2f, -1.0f));
        const pfx::Frustum cone = pfx::Frustum::cone(eye, axis, half, 1000.0f);
        for (int i = 0; i < 20000; ++i) {
            const glm::vec3 d(next() * 2.0f - 1.0f, next() * 2.0f - 1.0f, next() * 2.0f - 1.0f);
            if (glm::length(d) < 1e-3f) {
                continue;
            }
            const pfx::Sphere s{eye + glm::normalize(d) * (1.0f + next() * 50.0f), next() * 10.0f};
            const float distance = glm::length(s.centre - eye);
            if (distance <= s.radius) {
                continue;
            }
            const float angle =
                std::acos(std::clamp(glm::dot((s.centre - eye) / distance, axis), -1.0f, 1.0f));
            const float margin = angle - std::asin(s.radius / distance) - half;
            if (std::abs(margin) < 1e-4f) {
                continue; // on the boundary: either answer is right
            }
            ++checked;
            disagreements += cone.intersects(s) != (margin <= 0.0f) ? 1 : 0;
        }
    }
    EXPECT_GT(checked, 100000);
    EXPECT_EQ(disagreements, 0);
}

} // namespace pfx
