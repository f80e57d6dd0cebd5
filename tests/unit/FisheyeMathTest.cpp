// The CPU twin of the assignment's fisheye formula (projection.glsl) and of its
// per-pixel inverse: the image radius is a sin(theta/2), the axis maps to
// the centre, the r -> 0 limit is finite and continuous, w = 1 and
// z = 2|v|/far - 1, and the inverse undoes the projection.

#include "effects/fisheye/FisheyeMath.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pfx::fisheye {
namespace {

constexpr float kPi = 3.14159265358979f;

glm::vec3 direction(float thetaDeg, float phiDeg) {
    const float t = thetaDeg * kPi / 180.0f;
    const float p = phiDeg * kPi / 180.0f;
    return {std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), -std::cos(t)};
}

TEST(FisheyeMathTest, AxisMapsToTheCentre) {
    const glm::vec2 c = lensPosition({0.0f, 0.0f, -7.0f}, 4.0f);
    EXPECT_FLOAT_EQ(c.x, 0.0f);
    EXPECT_FLOAT_EQ(c.y, 0.0f);
}

TEST(FisheyeMathTest, ImageRadiusIsASinHalfTheta) {
    for (float a : {1.0f, 1.4142f, 4.0f}) {
        for (float theta : {1.0f, 20.0f, 45.0f, 90.0f, 135.0f, 170.0f}) {
            for (float phi : {0.0f, 37.0f, 90.0f, 200.0f}) {
                const glm::vec3 v = direction(theta, phi) * 3.5f;
                const glm::vec2 p = lensPosition(v, a);
                EXPECT_NEAR(glm::length(p), a * std::sin(theta * kPi / 360.0f), 1e-5f);
                // The image point lies in the direction of v.xy.
                if (theta > 0.5f) {
                    EXPECT_NEAR(std::atan2(p.y, p.x), std::atan2(v.y, v.x), 1e-4f);
                }
            }
        }
    }
}

TEST(FisheyeMathTest, LimitAtTheAxisIsFiniteAndContinuous) {
    const float a = 4.0f;
    const float len = 2.0f;
    const float atAxis = scale({0.0f, 0.0f, -len}, a);
    EXPECT_TRUE(std::isfinite(atAxis));
    EXPECT_NEAR(atAxis, a / (2.0f * len), 1e-6f);
    for (float r : {1e-7f, 1e-5f, 1e-3f}) {
        const float near = scale({r, 0.0f, -std::sqrt(len * len - r * r)}, a);
        EXPECT_NEAR(near, atAxis, 1e-3f) << r;
    }
}

TEST(FisheyeMathTest, ClipPositionHasUnitWAndLinearDepth) {
    const glm::vec4 c = clipPosition({1.0f, 2.0f, -10.0f}, 4.0f, 400.0f, {800.0f, 600.0f});
    EXPECT_FLOAT_EQ(c.w, 1.0f);
    EXPECT_NEAR(c.z, 2.0f * std::sqrt(105.0f) / 400.0f - 1.0f, 1e-6f);
    // Aspect kept: a circle of directions stays round in pixels.
    const glm::vec2 viewport{800.0f, 600.0f};
    const glm::vec2 right = pixelPosition(direction(40.0f, 0.0f), 1.5f, 400.0f, viewport);
    const glm::vec2 up = pixelPosition(direction(40.0f, 90.0f), 1.5f, 400.0f, viewport);
    EXPECT_NEAR(right.x - 400.0f, up.y - 300.0f, 1e-3f);
}

TEST(FisheyeMathTest, FieldOfViewFitPutsTheEdgeOnTheShorterSide) {
    EXPECT_NEAR(aForFieldOfView(180.0f), std::sqrt(2.0f), 1e-6f);
    for (float fov : {90.0f, 180.0f, 240.0f}) {
        const float a = aForFieldOfView(fov);
        EXPECT_NEAR(imageRadius(fov * 0.5f * kPi / 180.0f, a), 1.0f, 1e-6f);
    }
}

TEST(FisheyeMathTest, InverseUndoesTheProjection) {
    const float a = 1.4142f;
    for (float theta : {0.0f, 10.0f, 80.0f, 150.0f}) {
        for (float phi : {0.0f, 45.0f, 260.0f}) {
            const glm::vec3 d = direction(theta, phi);
            const auto back = directionAt(lensPosition(d, a), a);
            ASSERT_TRUE(back.has_value());
            EXPECT_NEAR(glm::dot(*back, d), 1.0f, 1e-5f) << theta << " " << phi;
        }
    }
    EXPECT_FALSE(directionAt({a * 1.01f, 0.0f}, a).has_value());
}

} // namespace
} // namespace pfx::fisheye
