// CPU twins of the glass's rays: the assignment's reflection equals GLSL's
// reflect(), its refraction equals GLSL's refract() and obeys Snell's law,
// total internal reflection falls back to the reflected ray without NaN, and
// the Fresnel weights behave as the assignment and Schlick say.

#include "effects/glass/GlassMath.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace pfx::glass {
namespace {

constexpr float kPi = 3.14159265358979f;
const glm::vec3 kN{0.0f, 0.0f, 1.0f};

/// Unit vector to the eye at angle `deg` from the normal.
glm::vec3 eyeAt(float deg) {
    const float a = deg * kPi / 180.0f;
    return {std::sin(a), 0.0f, std::cos(a)};
}

TEST(GlassMathTest, ReflectionIsGlslReflectOfTheIncidentRay) {
    for (float deg : {0.0f, 30.0f, 60.0f, 89.0f}) {
        const glm::vec3 v = eyeAt(deg);
        const glm::vec3 r = reflected(kN, v);
        const glm::vec3 g = glm::reflect(-v, kN);
        EXPECT_NEAR(glm::distance(r, g), 0.0f, 1e-6f);
        EXPECT_NEAR(glm::length(r), 1.0f, 1e-6f);
        EXPECT_NEAR(glm::dot(r, kN), glm::dot(v, kN), 1e-6f); // angle in = angle out
    }
}

TEST(GlassMathTest, RefractionIsGlslRefractAndObeysSnell) {
    for (float r : {1.0f / 1.5f, 0.9f, 1.0f, 1.13f}) {
        for (float deg : {0.0f, 15.0f, 40.0f, 55.0f}) {
            const glm::vec3 v = eyeAt(deg);
            ASSERT_FALSE(totalInternalReflection(kN, v, r)) << r << " " << deg;
            const glm::vec3 t = refracted(kN, v, r);
            EXPECT_NEAR(glm::distance(t, glm::refract(-v, kN, r)), 0.0f, 1e-5f);
            EXPECT_NEAR(glm::length(t), 1.0f, 1e-5f);
            // Snell: sin(transmitted) = r sin(incident); the ray goes through the surface.
            EXPECT_NEAR(glm::length(glm::cross(kN, t)), r * glm::length(glm::cross(kN, v)), 1e-5f);
            EXPECT_LT(glm::dot(t, kN), 0.0f);
        }
    }
}

TEST(GlassMathTest, TotalInternalReflectionFallsBackToTheReflection) {
    const float r = 1.15f; // the assignment's red coefficient
    const float critical = std::asin(1.0f / r) * 180.0f / kPi;
    const glm::vec3 beyond = eyeAt(critical + 2.0f);
    EXPECT_TRUE(totalInternalReflection(kN, beyond, r));
    EXPECT_EQ(refracted(kN, beyond, r), reflected(kN, beyond));
    EXPECT_FALSE(totalInternalReflection(kN, eyeAt(critical - 2.0f), r));
    for (float deg = 0.0f; deg <= 90.0f; deg += 0.5f) {
        const glm::vec3 t = refracted(kN, eyeAt(deg), r);
        EXPECT_TRUE(std::isfinite(t.x) && std::isfinite(t.y) && std::isfinite(t.z)) << deg;
    }
}

TEST(GlassMathTest, ChannelsBendDifferently) {
    const glm::vec3 v = eyeAt(35.0f);
    const glm::vec3 red = refracted(kN, v, 1.15f);
    const glm::vec3 blue = refracted(kN, v, 1.13f);
    EXPECT_GT(glm::length(red - blue), 0.005f);
}

TEST(GlassMathTest, FresnelWeights) {
    EXPECT_FLOAT_EQ(squaredFresnel(1.0f), 0.0f); // head-on: all refraction
    EXPECT_FLOAT_EQ(squaredFresnel(0.0f), 1.0f); // grazing: all reflection
    EXPECT_FLOAT_EQ(squaredFresnel(0.5f), 0.25f);
    for (float d = 0.05f; d <= 1.0f; d += 0.05f) {
        EXPECT_LT(squaredFresnel(d), squaredFresnel(d - 0.05f));
        EXPECT_LE(schlickFresnel(d, 1.5f), schlickFresnel(d - 0.05f, 1.5f));
    }
    EXPECT_NEAR(schlickFresnel(1.0f, 1.5f), 0.04f, 1e-6f);
    EXPECT_NEAR(schlickFresnel(0.0f, 1.5f), 1.0f, 1e-6f);
    EXPECT_EQ(mixFresnel(glm::vec3(1, 0, 0), glm::vec3(0, 0, 1), 0.25f),
              glm::vec3(0.75f, 0, 0.25f));
}

} // namespace
} // namespace pfx::glass
