#include "scene/Frustum.h"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <gtest/gtest.h>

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
} // namespace pfx
