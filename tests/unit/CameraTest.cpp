// The camera's conventions (yaw 0 looks along -Z, 90 along +X, pitch up),
// fly and orbit controls, and --camera parsing.

#include "core/Camera.h"
#include "core/Error.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace pfx {
namespace {

void expectNear(glm::vec3 a, glm::vec3 b, float eps = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

TEST(CameraTest, YawAndPitchConventions) {
    Camera c(CameraPose{{0, 0, 0}, 0.0f, 0.0f});
    expectNear(c.forward(), {0, 0, -1});
    c.setPose({{0, 0, 0}, 90.0f, 0.0f});
    expectNear(c.forward(), {1, 0, 0});
    expectNear(c.right(), {0, 0, 1});
    c.setPose({{0, 0, 0}, 0.0f, 30.0f});
    EXPECT_GT(c.forward().y, 0.49f);
    // The view matrix puts the forward direction on -Z of view space.
    const glm::vec4 v = c.view() * glm::vec4(c.forward() * 5.0f, 1.0f);
    expectNear(glm::vec3(v), {0, 0, -5}, 1e-4f);
}

TEST(CameraTest, PitchIsClamped) {
    Camera c(CameraPose{{0, 0, 0}, 0.0f, 120.0f});
    EXPECT_FLOAT_EQ(c.pose().pitch, 89.0f);
    c.look(0.0f, 1e6f);
    EXPECT_FLOAT_EQ(c.pose().pitch, -89.0f);
}

TEST(CameraTest, LookAtFacesTheTarget) {
    Camera c;
    c.lookAt({3, 4, 5}, {0, 1, 0});
    expectNear(c.forward(), glm::normalize(glm::vec3(-3, -3, -5)), 1e-5f);
    EXPECT_NEAR(c.orbitDistance(), glm::length(glm::vec3(3, 3, 5)), 1e-4f);
}

TEST(CameraTest, FlyMovesAlongTheView) {
    Camera c(CameraPose{{0, 0, 0}, 90.0f, 0.0f});
    c.fly({0, 0, 1}, 1.0f, false); // forward for a second at the default speed
    expectNear(c.position(), {c.speed(), 0, 0}, 1e-4f);
    c.fly({0, 1, 0}, 0.5f, false); // E: straight up, whatever the pitch
    EXPECT_NEAR(c.position().y, c.speed() * 0.5f, 1e-4f);
    const glm::vec3 before = c.position();
    c.fly({0, 0, 1}, 1.0f, true); // Shift: faster
    EXPECT_GT(glm::length(c.position() - before), c.speed() * 1.5f);
    const float s = c.speed();
    c.changeSpeed(2.0f);
    EXPECT_NEAR(c.speed(), s * 1.44f, 1e-4f);
}

TEST(CameraTest, OrbitKeepsTheTargetAndDistance) {
    Camera c;
    c.lookAt({0, 0, 10}, {0, 0, 0});
    c.setMode(Camera::Mode::Orbit);
    c.orbit(120.0f, -40.0f);
    EXPECT_NEAR(glm::length(c.position() - c.target()), 10.0f, 1e-3f);
    expectNear(c.position() + c.forward() * 10.0f, c.target(), 1e-3f);
    c.zoom(3.0f);
    EXPECT_LT(glm::length(c.position() - c.target()), 10.0f);
    const glm::vec3 t = c.target();
    c.pan(50.0f, 0.0f);
    EXPECT_GT(glm::length(c.target() - t), 0.01f);
}

TEST(CameraTest, ParsesPoses) {
    const CameraPose p = parseCameraPose("1.5,-2,3,45,-10");
    EXPECT_EQ(p.position, glm::vec3(1.5f, -2.0f, 3.0f));
    EXPECT_FLOAT_EQ(p.yaw, 45.0f);
    EXPECT_FLOAT_EQ(p.pitch, -10.0f);
    for (const char* bad :
         {"", "1,2,3,4", "1,2,3,4,5,6", "a,b,c,d,e", "1,2,3,4,90", "1,,3,4,5", "nan,0,0,0,0"}) {
        EXPECT_THROW(parseCameraPose(bad), UsageError) << bad;
    }
}

} // namespace
} // namespace pfx
