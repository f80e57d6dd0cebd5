// The hatching weights of the assignment (task 4): i = 5 <N,L>^4; the integer part
// picks the pair of neighbouring tones, the fractional part blends them, all
// other weights 0; i = 5 is the lightest tone alone.

#include "effects/hatching/HatchingMath.h"

#include <gtest/gtest.h>

namespace pfx::hatching {
namespace {

int nonZero(const Weights& w) {
    int n = 0;
    for (int t = 0; t < kTones; ++t) {
        n += w.tone(t) != 0.0f ? 1 : 0;
    }
    return n;
}

TEST(HatchingMathTest, IntensityIsFiveTimesTheFourthPower) {
    EXPECT_FLOAT_EQ(intensity(1.0f), 5.0f);
    EXPECT_FLOAT_EQ(intensity(0.0f), 0.0f);
    EXPECT_FLOAT_EQ(intensity(0.5f), 5.0f / 16.0f);
    EXPECT_FLOAT_EQ(intensity(-0.7f), 0.0f) << "surfaces facing away are unlit";
    EXPECT_FLOAT_EQ(intensity(0.5f, 2.0f), 1.25f);
}

TEST(HatchingMathTest, AtMostTwoNeighbouringTonesSumToOne) {
    for (int k = 0; k <= 500; ++k) {
        const float i = 0.01f * static_cast<float>(k);
        const Weights w = weights(i);
        float sum = 0.0f;
        int first = -1;
        int last = -1;
        for (int t = 0; t < kTones; ++t) {
            EXPECT_GE(w.tone(t), 0.0f) << "i = " << i;
            sum += w.tone(t);
            if (w.tone(t) != 0.0f) {
                first = first < 0 ? t : first;
                last = t;
            }
        }
        EXPECT_NEAR(sum, 1.0f, 1e-6f) << "i = " << i;
        EXPECT_LE(nonZero(w), 2) << "i = " << i;
        EXPECT_LE(last - first, 1) << "i = " << i << ": the two tones must be neighbours";
    }
}

TEST(HatchingMathTest, TheIntegerPartPicksThePairAndTheFractionBlends) {
    // i in [k, k+1): tones 5-k (weight 1-f) and 4-k (weight f).
    for (int k = 0; k < 5; ++k) {
        const Weights w = weights(static_cast<float>(k) + 0.25f);
        EXPECT_FLOAT_EQ(w.tone(5 - k), 0.75f) << "k = " << k;
        EXPECT_FLOAT_EQ(w.tone(4 - k), 0.25f) << "k = " << k;
        EXPECT_EQ(nonZero(w), 2) << "k = " << k;
    }
}

TEST(HatchingMathTest, TheEndsAreWellDefined) {
    const Weights lit = weights(5.0f);
    EXPECT_FLOAT_EQ(lit.tone(0), 1.0f) << "full light: the lightest tone";
    EXPECT_EQ(nonZero(lit), 1);
    const Weights dark = weights(0.0f);
    EXPECT_FLOAT_EQ(dark.tone(5), 1.0f) << "no light: the darkest tone";
    EXPECT_EQ(nonZero(dark), 1);
    EXPECT_FLOAT_EQ(weights(7.0f).tone(0), 1.0f) << "clamped";
    EXPECT_FLOAT_EQ(weights(-1.0f).tone(5), 1.0f) << "clamped";
}

TEST(HatchingMathTest, StrokeIntensityIsTheSumOfTheTwoDotProducts) {
    const Weights w = weights(2.5f); // tones 3 and 2, half each
    const glm::vec3 a{0.9f, 0.8f, 0.6f};
    const glm::vec3 b{0.4f, 0.3f, 0.2f};
    EXPECT_FLOAT_EQ(strokeIntensity(w, a, b), 0.5f * 0.6f + 0.5f * 0.4f);
}

TEST(HatchingMathTest, MoreLightMeansLighterStrokes) {
    // With tones getting darker from 0 to 5, the stroke intensity rises with <N,L>.
    const glm::vec3 a{0.9f, 0.78f, 0.64f};
    const glm::vec3 b{0.5f, 0.36f, 0.2f};
    float previous = -1.0f;
    for (int k = 0; k <= 20; ++k) {
        const float s = strokeIntensity(weights(intensity(0.05f * static_cast<float>(k))), a, b);
        EXPECT_GE(s, previous);
        previous = s;
    }
    EXPECT_FLOAT_EQ(previous, 0.9f);
}

} // namespace
} // namespace pfx::hatching
