// Shadow math on the CPU: the Chebyshev bound and light-bleeding reduction,
// the practical split scheme, and light matrices that hold what they must
// (the spot cone's receivers, each cascade's slice and casters), with
// cascades that move only in whole texels.

#include "effects/shadows/ShadowMath.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace pfx::shadow {
namespace {

TEST(ShadowMathTest, ChebyshevBound) {
    EXPECT_EQ(chebyshev(0.5f, 0.26f, 0.4f, 0.0f), 1.0f); // t < mu: lit
    EXPECT_EQ(chebyshev(0.5f, 0.26f, 0.5f, 0.0f), 1.0f); // t = mu: lit
    // sigma^2 = 0.26 - 0.25 = 0.01; t - mu = 0.1: 0.01 / (0.01 + 0.01).
    EXPECT_NEAR(chebyshev(0.5f, 0.26f, 0.6f, 0.0f), 0.5f, 1e-5f);
    EXPECT_NEAR(chebyshev(0.5f, 0.26f, 0.8f, 0.0f), 0.01f / (0.01f + 0.09f), 1e-5f);
    // The least variance takes over when the moments say (almost) none.
    EXPECT_NEAR(chebyshev(0.5f, 0.25f, 0.6f, 0.01f), 0.5f, 1e-5f);
    EXPECT_EQ(chebyshev(0.5f, 0.25f, 0.6f, 0.0f), 0.0f);
    // Falls as the receiver goes deeper.
    EXPECT_GT(chebyshev(0.5f, 0.26f, 0.55f, 0.0f), chebyshev(0.5f, 0.26f, 0.65f, 0.0f));
}

TEST(ShadowMathTest, LightBleedingReduction) {
    EXPECT_EQ(reduceBleeding(0.7f, 0.0f), 0.7f);
    EXPECT_EQ(reduceBleeding(0.2f, 0.3f), 0.0f);
    EXPECT_NEAR(reduceBleeding(0.65f, 0.3f), 0.5f, 1e-6f);
    EXPECT_EQ(reduceBleeding(1.0f, 0.3f), 1.0f);
}

TEST(ShadowMathTest, PracticalSplits) {
    const auto log = cascadeSplits(1.0f, 100.0f, 4, 1.0f);
    const float expectedLog[4] = {3.16227766f, 10.0f, 31.6227766f, 100.0f};
    const auto uniform = cascadeSplits(1.0f, 100.0f, 4, 0.0f);
    const float expectedUniform[4] = {25.75f, 50.5f, 75.25f, 100.0f};
    const auto half = cascadeSplits(1.0f, 100.0f, 4, 0.5f);
    for (int i = 0; i < 4; ++i) {
        EXPECT_NEAR(log[static_cast<std::size_t>(i)], expectedLog[i], 1e-3f);
        EXPECT_NEAR(uniform[static_cast<std::size_t>(i)], expectedUniform[i], 1e-3f);
        EXPECT_NEAR(half[static_cast<std::size_t>(i)], 0.5f * (expectedLog[i] + expectedUniform[i]),
                    1e-3f);
    }
    EXPECT_EQ(cascadeIndex(log, 2.0f), 0);
    EXPECT_EQ(cascadeIndex(log, 5.0f), 1);
    EXPECT_EQ(cascadeIndex(log, 99.0f), 3);
    EXPECT_EQ(cascadeIndex(log, 500.0f), 3);
}

bool insideClip(const glm::mat4& m, glm::vec3 p) {
    const glm::vec4 c = m * glm::vec4(p, 1.0f);
    return c.w > 0.0f && std::abs(c.x) <= c.w && std::abs(c.y) <= c.w && std::abs(c.z) <= c.w;
}

TEST(ShadowMathTest, SpotMatrixHoldsTheCone) {
    const glm::vec3 pos{0.0f, 6.0f, 0.0f};
    const glm::vec3 dir = glm::normalize(glm::vec3(0.3f, -1.0f, 0.1f));
    const glm::mat4 m = spotViewProjection(pos, dir, 38.0f, 0.1f, 25.0f);
    // Points on rays inside the cone, at distances up to the range.
    const glm::vec3 side = glm::normalize(glm::cross(dir, glm::vec3(0, 0, 1)));
    for (float angle : {0.0f, 20.0f, 37.0f}) {
        const glm::vec3 ray = glm::vec3(glm::rotate(glm::mat4(1.0f), glm::radians(angle), side) *
                                        glm::vec4(dir, 0.0f));
        for (float d : {0.5f, 5.0f, 24.0f}) {
            EXPECT_TRUE(insideClip(m, pos + ray * d)) << angle << " " << d;
        }
    }
    EXPECT_FALSE(insideClip(m, pos - dir * 2.0f)); // behind the lamp
}

TEST(ShadowMathTest, CascadesHoldTheirSliceAndCasters) {
    const glm::mat4 cameraToWorld =
        glm::inverse(glm::lookAt(glm::vec3(3, 2, 10), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0)));
    Bounds casters;
    casters.add({-30, 0, -30});
    casters.add({30, 12, 30});
    const glm::vec3 toSun = glm::normalize(glm::vec3(0.75f, 0.55f, 0.3f));
    const float fov = glm::radians(60.0f);
    const auto splits = cascadeSplits(0.1f, 60.0f, 4, 0.75f);
    float from = 0.1f;
    for (float to : splits) {
        const Cascade c =
            cascadeFor(cameraToWorld, fov, 4.0f / 3.0f, from, to, toSun, 1024, casters);
        for (float z : {from, to}) {
            for (float sx : {-1.0f, 1.0f}) {
                for (float sy : {-1.0f, 1.0f}) {
                    const float ty = std::tan(fov * 0.5f);
                    const glm::vec3 p = glm::vec3(
                        cameraToWorld * glm::vec4(sx * ty * 4.0f / 3.0f * z, sy * ty * z, -z, 1));
                    EXPECT_TRUE(insideClip(c.viewProj, p)) << "slice " << from << ".." << to;
                }
            }
        }
        // Casters between the sun and the slice: a point above the slice towards the sun.
        const glm::vec3 mid = glm::vec3(cameraToWorld * glm::vec4(0, 0, -(from + to) * 0.5f, 1));
        const glm::vec4 above = c.viewProj * glm::vec4(mid + toSun * 10.0f, 1.0f);
        EXPECT_GE(above.z, -1.0f) << "a caster above the slice is clipped";
        from = to;
    }
}

TEST(ShadowMathTest, CascadesMoveOnlyInWholeTexels) {
    const glm::vec3 toSun = glm::normalize(glm::vec3(0.75f, 0.55f, 0.3f));
    Bounds casters;
    casters.add({-30, 0, -30});
    casters.add({30, 12, 30});
    const auto at = [&](glm::vec3 eye) {
        const glm::mat4 m =
            glm::inverse(glm::lookAt(eye, eye + glm::vec3(0.2f, -0.3f, -1.0f), glm::vec3(0, 1, 0)));
        return cascadeFor(m, glm::radians(60.0f), 1.5f, 0.1f, 20.0f, toSun, 512, casters);
    };
    const Cascade a = at({0, 2, 0});
    for (float step : {0.013f, 0.21f, 1.7f, 6.3f}) {
        const Cascade b = at({step, 2.0f, -0.5f * step});
        // The same light-space point lands on positions that differ by whole texels.
        const glm::vec4 p = glm::vec4(1.0f, 0.0f, -3.0f, 1.0f);
        const glm::vec2 ta = (glm::vec2(a.viewProj * p) * 0.5f + 0.5f) * 512.0f;
        const glm::vec2 tb = (glm::vec2(b.viewProj * p) * 0.5f + 0.5f) * 512.0f;
        const glm::vec2 shift = tb - ta;
        EXPECT_NEAR(shift.x, std::round(shift.x), 2e-3f) << step;
        EXPECT_NEAR(shift.y, std::round(shift.y), 2e-3f) << step;
        EXPECT_NEAR(b.texelWorld, a.texelWorld, 1e-6f) << "the cascade changed size";
    }
}

} // namespace
} // namespace pfx::shadow
