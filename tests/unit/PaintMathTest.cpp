// The dripping-paint step of the assignment (task 5), on the CPU: the formula per
// texel, and a few steps of a small grid.

#include "effects/paint/PaintMath.h"

#include <gtest/gtest.h>

namespace pfx::paint {
namespace {

Image uniformNoise(std::uint8_t value) {
    Image n(8, 8, 1);
    std::fill(n.pixels.begin(), n.pixels.end(), value);
    return n;
}

TEST(PaintMathTest, TheFormulaPerTexel) {
    const float dt = 0.01f; // a = 1
    // d = 0.6 * 2 - 1 = 0.2 >= 0: r = a e ((1 - d) h.w + d h.z) + h.x - w a e.
    EXPECT_NEAR(stepTexel(0.3f, 0.9f, 0.5f, 1.0f, 0.6f, 0.5f, dt),
                0.5f * (0.8f * 1.0f + 0.2f * 0.5f) + 0.3f - 0.4f * 0.5f, 1e-6f);
    // d = 0.2 * 2 - 1 = -0.6 < 0: |d| = 0.6 and h.y instead of h.z.
    EXPECT_NEAR(stepTexel(0.3f, 0.9f, 0.5f, 1.0f, 0.2f, 0.5f, dt),
                0.5f * (0.4f * 1.0f + 0.6f * 0.9f) + 0.3f - 0.4f * 0.5f, 1e-6f);
}

TEST(PaintMathTest, ResultsStayInZeroToOne) {
    EXPECT_EQ(stepTexel(1.0f, 1.0f, 1.0f, 1.0f, 0.5f, 1.0f, 0.05f), 1.0f);
    EXPECT_EQ(stepTexel(0.0f, 0.0f, 0.0f, 0.0f, 0.5f, 1.0f, 0.05f), 0.0f);
}

TEST(PaintMathTest, ZeroTimeStepIsACopy) {
    for (float hx : {0.0f, 0.25f, 1.0f}) {
        EXPECT_EQ(stepTexel(hx, 1.0f, 0.0f, 0.7f, 0.1f, 0.9f, 0.0f), hx);
    }
}

TEST(PaintMathTest, PaintRunsDownAndNeverUp) {
    Grid g(5, 6);
    g(2, 4) = 1.0f;                        // one drop, near the top (row 0 is the bottom)
    const Image noise = uniformNoise(128); // d about 0: straight down
    Grid s = g;
    for (int i = 0; i < 4; ++i) {
        s = step(s, noise, 0.1f * static_cast<float>(i), 1.0f / 60.0f);
        for (int x = 0; x < 5; ++x) {
            EXPECT_EQ(s.at(x, 5), 0.0f) << "paint above the drop, step " << i;
        }
    }
    float below = 0.0f;
    for (int y = 0; y < 4; ++y) {
        for (int x = 0; x < 5; ++x) {
            below += s.at(x, y);
        }
    }
    EXPECT_GT(below, 0.1f) << "nothing ran down";
}

TEST(PaintMathTest, OutsideTheImageThereIsNoPaint) {
    Grid g(2, 2);
    EXPECT_EQ(g.at(-1, 0), 0.0f);
    EXPECT_EQ(g.at(0, 2), 0.0f);
    g(0, 1) = 1.0f;
    // The top row has nothing above it: its paint only drains.
    const Grid s = step(g, uniformNoise(255), 0.0f, 0.01f);
    EXPECT_NEAR(s.at(0, 1), 1.0f - 0.4f, 1e-6f);
}

TEST(PaintMathTest, NoiseIsSampledBilinearlyWithRepeat) {
    Image n(2, 1, 1);
    n.pixels = {0, 255};
    EXPECT_NEAR(sampleRepeat(n, {0.25f, 0.5f}), 0.0f, 1e-6f); // texel centre 0
    EXPECT_NEAR(sampleRepeat(n, {0.75f, 0.5f}), 1.0f, 1e-6f); // texel centre 1
    EXPECT_NEAR(sampleRepeat(n, {0.5f, 0.5f}), 0.5f, 1e-6f);  // half way
    EXPECT_NEAR(sampleRepeat(n, {1.0f, 0.5f}), 0.5f, 1e-6f);  // wraps to texel 0
    EXPECT_NEAR(sampleRepeat(n, {1.25f, 0.5f}), 0.0f, 1e-6f);
}

} // namespace
} // namespace pfx::paint
