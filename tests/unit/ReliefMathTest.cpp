// The CPU twin of the relief search: on known height fields (a step, a ramp,
// the outer surface, a thin ridge) it finds the first intersection within
// the tolerance its linear and binary step counts allow.

#include "effects/relief/ReliefMath.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace pfx::relief {
namespace {

// A ray entering at u = 0.2 and reaching depth 1 at u = 0.8 (v constant).
const Entry kRay{{0.2f, 0.5f}, {0.8f, 0.5f}};

TEST(ReliefMathTest, EntryAndExitPoints) {
    const glm::vec3 v = glm::normalize(glm::vec3(0.3f, -0.2f, -0.5f));
    const Entry e = entry(v, {1.0f, 2.0f}, 0.06f);
    EXPECT_EQ(e.a, glm::vec2(1.0f, 2.0f));
    EXPECT_NEAR(e.b.x - e.a.x, v.x / -v.z * 0.06f, 1e-6f);
    EXPECT_NEAR(e.b.y - e.a.y, v.y / -v.z * 0.06f, 1e-6f);
}

TEST(ReliefMathTest, FindsAStepWithinTheStepsTolerance) {
    // Deep (1) left of u = 0.5, raised to depth 0.3 from there: the ray (depth t at
    // u = 0.2 + 0.6 t) first meets the field at the step, t = 0.5.
    const DepthField step = [](glm::vec2 uv) { return uv.x < 0.5f ? 1.0f : 0.3f; };
    for (int linear : {4, 8, 32}) {
        for (int binary : {0, 4, 8}) {
            const Hit h = search(step, kRay, linear, binary);
            const float tolerance =
                (1.0f / static_cast<float>(linear)) / std::exp2(static_cast<float>(binary));
            EXPECT_GE(h.t, 0.5f - 1e-6f) << linear << "/" << binary; // never in front of the step
            EXPECT_LE(h.t, 0.5f + tolerance + 1e-6f) << linear << "/" << binary;
        }
    }
}

TEST(ReliefMathTest, FindsARampsIntersection) {
    // depth = u: 0.2 + 0.6 t <= t from t = 0.5 on.
    const DepthField ramp = [](glm::vec2 uv) { return uv.x; };
    const Hit coarse = search(ramp, kRay, 8, 0);
    const Hit fine = search(ramp, kRay, 8, 10);
    EXPECT_NEAR(fine.t, 0.5f, 1.0f / 8.0f / 1024.0f + 1e-6f);
    EXPECT_NEAR(fine.uv.x, 0.5f, 0.6f / 8.0f / 1024.0f + 1e-6f);
    EXPECT_GE(coarse.t, 0.5f);
    EXPECT_LE(coarse.t, 0.5f + 1.0f / 8.0f);
}

TEST(ReliefMathTest, TheOuterSurfaceIsHitAtOnce) {
    const DepthField flat = [](glm::vec2) { return 0.0f; };
    const Hit h = search(flat, kRay, 16, 8);
    EXPECT_LE(h.t, 1.0f / 16.0f / 256.0f + 1e-6f);
}

TEST(ReliefMathTest, MoreLinearStepsCatchThinFeatures) {
    // A ridge at the outer surface, 0.01 wide, in a deep field: the ray passes
    // its place at t = 0.6..0.617. Coarse steps jump over it, fine ones do not.
    const DepthField ridge = [](glm::vec2 uv) {
        return (uv.x >= 0.56f && uv.x <= 0.57f) ? 0.0f : 1.0f;
    };
    EXPECT_GT(search(ridge, kRay, 4, 8).t, 0.9f) << "4 steps should miss the ridge";
    EXPECT_LT(search(ridge, kRay, 128, 8).t, 0.62f) << "128 steps should find it";
}

TEST(ReliefMathTest, NothingHitMeansTheFarEnd) {
    const DepthField none = [](glm::vec2) { return 2.0f; }; // deeper than the relief
    const Hit h = search(none, kRay, 16, 4);
    EXPECT_EQ(h.t, 1.0f);
    EXPECT_EQ(h.uv, kRay.b);
}

} // namespace
} // namespace pfx::relief
