// SSAO on the CPU: the kernel's directions lie in the hemisphere round the
// normal and are spread as their distribution says; the block grid covers
// the frame and each block's representative pixel lies inside it.

#include "effects/ssao/SsaoMath.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace pfx::ssao {
namespace {

constexpr float kPi = 3.14159265358979f;

TEST(SsaoMathTest, KernelDirectionsAreUnitAndInTheHemisphere) {
    for (Distribution d : {Distribution::Poisson, Distribution::Normal}) {
        for (int n : {1, 8, 64, 128}) {
            const auto k = kernel(n, d, 7);
            ASSERT_EQ(k.size(), static_cast<std::size_t>(n));
            for (const glm::vec3& v : k) {
                EXPECT_NEAR(glm::length(v), 1.0f, 1e-5f);
                EXPECT_GT(v.z, 0.0f);
            }
        }
    }
}

TEST(SsaoMathTest, DirectionsFollowTheirDistribution) {
    for (Distribution d : {Distribution::Poisson, Distribution::Normal}) {
        const auto k = kernel(128, d, 11);
        glm::vec3 mean{0.0f};
        int quadrants[4] = {0, 0, 0, 0};
        for (const glm::vec3& v : k) {
            mean += v;
            quadrants[(v.x > 0 ? 1 : 0) + (v.y > 0 ? 2 : 0)]++;
        }
        mean /= 128.0f;
        if (d == Distribution::Poisson) {
            EXPECT_NEAR(mean.z, 0.5f, 0.08f); // uniform over the hemisphere: E[z] = 1/2
        } else {
            // Angles ~ |N(0, 30 deg)|: E[cos theta] = exp(-sigma^2 / 2) = 0.87.
            EXPECT_NEAR(mean.z, 0.87f, 0.05f);
        }
        EXPECT_LT(std::hypot(mean.x, mean.y), 0.12f); // no side preferred
        for (int q : quadrants) {
            EXPECT_GT(q, 16); // every quadrant of azimuth used
        }
    }
}

// The height-field march takes the rays by azimuth, each pixel from its own start: the
// same directions (the count of hits is the same), ascending, and spread round the circle
// about evenly (what makes neighbouring pixels march alike).
TEST(SsaoMathTest, ByAzimuthReordersTheSameDirectionsRoundTheCircle) {
    for (Distribution d : {Distribution::Poisson, Distribution::Normal}) {
        for (int n : {1, 16, 128}) {
            const auto k = kernel(n, d, 0x55a0u);
            const auto sorted = byAzimuth(k);
            ASSERT_EQ(sorted.size(), k.size());
            for (const glm::vec3& v : k) {
                EXPECT_EQ(std::count(sorted.begin(), sorted.end(), v),
                          std::count(k.begin(), k.end(), v));
            }
            float worst = 0.0f;
            for (std::size_t i = 0; i < sorted.size(); ++i) {
                const float azimuth = std::atan2(sorted[i].y, sorted[i].x);
                if (i > 0) {
                    EXPECT_GE(azimuth, std::atan2(sorted[i - 1].y, sorted[i - 1].x));
                }
                const float even = -kPi + 2.0f * kPi * (static_cast<float>(i) + 0.5f) /
                                              static_cast<float>(sorted.size());
                worst = std::max(worst, std::abs(azimuth - even));
            }
            if (n > 1) { // within 60 degrees of an even spread (unsorted: up to 180)
                EXPECT_LT(worst, kPi / 3.0f) << "n " << n;
            }
        }
    }
}

TEST(SsaoMathTest, PoissonKeepsDirectionsApart) {
    const auto poisson = kernel(32, Distribution::Poisson, 3);
    const auto normal = kernel(32, Distribution::Normal, 3);
    const auto closest = [](const std::vector<glm::vec3>& k) {
        float best = 1e9f;
        for (std::size_t i = 0; i < k.size(); ++i) {
            for (std::size_t j = i + 1; j < k.size(); ++j) {
                best = std::min(best, std::acos(std::clamp(glm::dot(k[i], k[j]), -1.0f, 1.0f)));
            }
        }
        return best;
    };
    EXPECT_GT(closest(poisson), 0.2f);
    EXPECT_GT(closest(poisson), closest(normal));
}

TEST(SsaoMathTest, BlockGridCoversTheFrame) {
    const glm::ivec2 frame{257, 193};
    for (int bx : {1, 2, 4, 8}) {
        for (int by : {1, 2, 4, 8}) {
            const glm::ivec2 block{bx, by};
            const glm::ivec2 grid = blockGridSize(frame, block);
            EXPECT_GE(grid.x * bx, frame.x);
            EXPECT_LT((grid.x - 1) * bx, frame.x);
            EXPECT_GE(grid.y * by, frame.y);
            for (int y = 0; y < frame.y; y += 7) {
                for (int x = 0; x < frame.x; x += 5) {
                    const glm::ivec2 b = blockOf({x, y}, block);
                    ASSERT_LT(b.x, grid.x);
                    ASSERT_LT(b.y, grid.y);
                    const glm::ivec2 rep = representativePixel(b, block, frame);
                    EXPECT_EQ(blockOf(rep, block), b);
                    EXPECT_LT(rep.x, frame.x);
                    EXPECT_LT(rep.y, frame.y);
                }
            }
        }
    }
}

} // namespace
} // namespace pfx::ssao
