// Depth of field on the CPU: the 32 offsets are exactly the assignment's, the
// 8-bit encoding round-trips within one step, coc = |d - d0| s, and dmin /
// dmax are the nearest and farthest points of the box.

#include "effects/dof/DofMath.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

namespace pfx::dof {
namespace {

// The assignment's table, as text (typed from the assignment, not from DofMath.h).
const char* kAssignmentOffsets =
    "-0.18739064 0.32457009 -0.12072340 -0.20909910 0.40601942 0.34069073 "
    "-0.15457620 0.056261148 0.077416219 -0.43904927 0.053590287 0.30392551 "
    "-0.60999221 -0.22201918 0.087604932 -0.073509291 0.39825967 0.094389275 "
    "-0.18909506 0.20042911 -0.16704133 -0.55795676 0.12249254 0.16453603 "
    "-0.48221043 0.056362342 0.13524430 -0.31353170 -0.043583177 0.74829435 "
    "-0.067014404 -0.044076078 0.35016176 -0.17585780 0.23117460 0.11610025 "
    "-0.46366262 0.30495578 -0.010788819 -0.18523592 0.18424729 0.42713308 "
    "-0.32282057 -0.037732307 0.41358548 -0.55554169 -0.040507469 0.13530438 "
    "-0.29319274 -0.31076604 0.28428185 -0.067376055 0.61147833 0.047527857 "
    "-0.12650430 0.18444775 -0.21871497 -0.45740339 0.25559866 0.25068942 "
    "-0.80733979 0.22473846 0.014091305 -0.054705754";

TEST(DofMathTest, OffsetsAreExactlyTheAssignments) {
    std::istringstream in(kAssignmentOffsets);
    for (std::size_t i = 0; i < kOffsets.size(); ++i) {
        float x = 0.0f;
        float y = 0.0f;
        ASSERT_TRUE(in >> x >> y);
        EXPECT_EQ(kOffsets[i].x, x) << i;
        EXPECT_EQ(kOffsets[i].y, y) << i;
    }
    float extra = 0.0f;
    EXPECT_FALSE(in >> extra) << "the assignment has exactly 32 offsets";
}

TEST(DofMathTest, EightBitEncodingRoundTripsWithinOneStep) {
    const float dmin = 2.5f;
    const float dmax = 90.0f;
    const float step = (dmax - dmin) / 255.0f;
    for (float d = dmin; d <= dmax; d += 0.37f) {
        const float stored = std::round(encode(d, dmin, dmax) * 255.0f) / 255.0f;
        EXPECT_LE(std::abs(decode(stored, dmin, dmax) - d), step * 0.5f + 1e-4f) << d;
    }
    EXPECT_EQ(encode(dmin - 5.0f, dmin, dmax), 0.0f);
    EXPECT_EQ(encode(dmax + 5.0f, dmin, dmax), 1.0f); // the white clear: farthest
}

TEST(DofMathTest, CircleOfConfusion) {
    EXPECT_FLOAT_EQ(coc(12.0f, 10.0f, 0.01f), 0.02f);
    EXPECT_FLOAT_EQ(coc(8.0f, 10.0f, 0.01f), 0.02f);
    EXPECT_FLOAT_EQ(coc(10.0f, 10.0f, 0.01f), 0.0f);
    EXPECT_FLOAT_EQ(coc(30.0f, 10.0f, 0.0f), 0.0f);
}

TEST(DofMathTest, RangeOfTheBoxFromTheCamera) {
    Bounds box;
    box.add({-1, 0, -1});
    box.add({1, 2, 1});
    const Range outside = distanceRange(box, {0, 1, 5});
    EXPECT_NEAR(outside.dmin, 4.0f, 1e-5f);
    EXPECT_NEAR(outside.dmax, std::sqrt(1.0f + 1.0f + 36.0f), 1e-5f);
    const Range inside = distanceRange(box, {0, 1, 0});
    EXPECT_EQ(inside.dmin, 0.0f);
    EXPECT_NEAR(inside.dmax, std::sqrt(3.0f), 1e-5f);
}

} // namespace
} // namespace pfx::dof
