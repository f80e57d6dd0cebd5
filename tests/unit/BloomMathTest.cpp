// The bloom's CPU twin (effects/bloom/BloomMath.h): the soft knee is 0 under the
// knee, the part over the threshold above it, and meets both with their value and
// slope; knee 0 is the hard threshold; the bright pass scales a colour without
// changing its hue; Karis's weight; each level is half the previous down to 1 x 1;
// the levels' shares of the bloom sum to 1.

#include "effects/bloom/BloomMath.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pfx::bloom {
namespace {

/// What the bright pass keeps of a pixel of brightness b, in linear units.
float kept(float b, float t, float k) {
    return b * kneeFactor(b, t, k);
}

TEST(BloomMathTest, KneeIsZeroBelowAndTheExcessAbove) {
    const float t = 1.0f;
    const float k = 0.5f;
    for (float b = 0.0f; b <= t - k; b += 0.05f) {
        EXPECT_EQ(kept(b, t, k), 0.0f) << b;
    }
    for (float b = t + k; b < 20.0f; b += 0.25f) {
        EXPECT_NEAR(kept(b, t, k), b - t, 1e-5f) << b;
    }
    // Inside the knee: the quadratic (b - t + k)^2 / 4k, over nothing, under the excess
    // plus the knee.
    for (float b = t - k + 0.01f; b < t + k; b += 0.05f) {
        const float q = b - t + k;
        EXPECT_NEAR(kept(b, t, k), q * q / (4.0f * k), 1e-5f) << b;
        EXPECT_GT(kept(b, t, k), 0.0f);
        EXPECT_GE(kept(b, t, k), b - t - 1e-6f);
    }
}

TEST(BloomMathTest, KneeMeetsBothLinesWithTheirSlope) {
    const float t = 2.0f;
    const float k = 0.6f;
    const float h = 1e-3f;
    const auto slope = [&](float b) { return (kept(b + h, t, k) - kept(b - h, t, k)) / (2 * h); };
    EXPECT_NEAR(kept(t - k, t, k), 0.0f, 1e-6f);
    EXPECT_NEAR(slope(t - k), 0.0f, 0.01f);
    EXPECT_NEAR(kept(t + k, t, k), k, 1e-5f);
    EXPECT_NEAR(slope(t + k), 1.0f, 0.01f);
    // Never decreasing: a brighter pixel never blooms less.
    float last = 0.0f;
    for (float b = 0.0f; b < 5.0f; b += 0.01f) {
        EXPECT_GE(kept(b, t, k), last - 1e-6f) << b;
        last = kept(b, t, k);
    }
}

TEST(BloomMathTest, NoKneeIsTheHardThreshold) {
    EXPECT_EQ(kept(0.99f, 1.0f, 0.0f), 0.0f);
    EXPECT_NEAR(kept(1.5f, 1.0f, 0.0f), 0.5f, 1e-6f);
    // Threshold 0: everything blooms, whole.
    EXPECT_NEAR(kneeFactor(0.3f, 0.0f, 0.0f), 1.0f, 1e-6f);
    EXPECT_EQ(kneeFactor(0.0f, 0.0f, 0.0f), 0.0f); // black stays black, no division by 0
}

TEST(BloomMathTest, BrightPassKeepsTheHue) {
    const glm::vec3 c{3.0f, 1.5f, 0.75f};
    const glm::vec3 b = brightPass(c, 1.0f, 0.5f);
    // The largest channel loses the threshold; the others keep their ratio to it.
    EXPECT_NEAR(b.r, 2.0f, 1e-5f);
    EXPECT_NEAR(b.g / b.r, 0.5f, 1e-5f);
    EXPECT_NEAR(b.b / b.r, 0.25f, 1e-5f);
    // The knee is a fraction of the threshold: at threshold 4, knee 0.5 starts at 2.
    EXPECT_EQ(brightPass(glm::vec3(1.99f), 4.0f, 0.5f), glm::vec3(0.0f));
    EXPECT_GT(brightPass(glm::vec3(2.2f), 4.0f, 0.5f).r, 0.0f);
}

TEST(BloomMathTest, KarisWeightIsOneOverOnePlusLuma) {
    EXPECT_FLOAT_EQ(karisWeight(glm::vec3(0.0f)), 1.0f);
    EXPECT_FLOAT_EQ(karisWeight(glm::vec3(1.0f)), 0.5f);
    // A firefly's weighted colour stays near 1, whatever its brightness.
    for (const float v : {10.0f, 100.0f, 10000.0f}) {
        EXPECT_LT(v * karisWeight(glm::vec3(v)), 1.0f) << v;
    }
}

TEST(BloomMathTest, EachLevelIsHalfThePreviousDownToOnePixel) {
    EXPECT_EQ(levelSize({1920, 1080}, 0), glm::ivec2(960, 540));
    EXPECT_EQ(levelSize({1920, 1080}, 1), glm::ivec2(480, 270));
    EXPECT_EQ(levelSize({1920, 1080}, kMaxLevels - 1), glm::ivec2(7, 4));
    EXPECT_EQ(levelSize({5, 3}, 0), glm::ivec2(2, 1));
    EXPECT_EQ(levelSize({5, 3}, 1), glm::ivec2(1, 1));
    EXPECT_EQ(levelSize({1, 1}, 0), glm::ivec2(1, 1));
    EXPECT_EQ(levelSize({1, 1}, kMaxLevels - 1), glm::ivec2(1, 1));
}

TEST(BloomMathTest, LevelSharesSumToOne) {
    for (int levels = 1; levels <= kMaxLevels; ++levels) {
        for (const float scatter : {0.0f, 0.3f, 0.7f, 1.0f}) {
            float sum = 0.0f;
            for (int k = 0; k < levels; ++k) {
                sum += levelShare(k, levels, scatter);
            }
            EXPECT_NEAR(sum, 1.0f, 1e-5f) << levels << " levels, scatter " << scatter;
        }
    }
    // Scatter 0: all in the first level; 1: all in the widest.
    EXPECT_EQ(levelShare(0, 6, 0.0f), 1.0f);
    EXPECT_EQ(levelShare(5, 6, 1.0f), 1.0f);
    EXPECT_EQ(levelShare(2, 6, 1.0f), 0.0f);
}

} // namespace
} // namespace pfx::bloom
