#include "scene/Noise.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <set>
#include <vector>

namespace {

using pfx::noise::fbm;
using pfx::noise::hash;
using pfx::noise::hashToUnit;
using pfx::noise::perlin;
using pfx::noise::worley;

struct Point {
    float x;
    float y;
    float z;
};

/// Deterministic test points in [0, range) with 12 fractional bits, so that adding a period
/// (a small integer) is exact in float and the periodic samples must match bit for bit.
std::vector<Point> dyadicPoints(int count, float range, std::uint32_t seed) {
    std::vector<Point> points;
    std::uint32_t h = seed;
    const auto steps = static_cast<std::uint32_t>(range * 4096.0f);
    for (int i = 0; i < count; ++i) {
        h = hash(h + 1u);
        const float x = static_cast<float>(h % steps) / 4096.0f;
        h = hash(h + 1u);
        const float y = static_cast<float>(h % steps) / 4096.0f;
        h = hash(h + 1u);
        const float z = static_cast<float>(h % 4096u) / 1024.0f;
        points.push_back({x, y, z});
    }
    return points;
}

/// Arbitrary (non-dyadic) points in [-range, range).
std::vector<Point> randomPoints(int count, float range, std::uint32_t seed) {
    std::vector<Point> points;
    std::uint32_t h = seed;
    for (int i = 0; i < count; ++i) {
        h = hash(h + 0x9e3779b9u);
        const float x = (hashToUnit(h) * 2.0f - 1.0f) * range;
        h = hash(h + 0x9e3779b9u);
        const float y = (hashToUnit(h) * 2.0f - 1.0f) * range;
        h = hash(h + 0x9e3779b9u);
        const float z = hashToUnit(h) * 8.0f;
        points.push_back({x, y, z});
    }
    return points;
}

double variance(const std::vector<float>& values) {
    double sum = 0.0;
    double sumSq = 0.0;
    for (float v : values) {
        sum += v;
        sumSq += static_cast<double>(v) * v;
    }
    const double n = static_cast<double>(values.size());
    const double mean = sum / n;
    return sumSq / n - mean * mean;
}

TEST(NoiseHash, KnownValuesAreStable) {
    // lowbias32 reference values (computed independently): the same on every platform, so
    // the same seed builds the same park everywhere.
    EXPECT_EQ(hash(0u), 0u);
    EXPECT_EQ(hash(1u), 0x688990c0u);
    EXPECT_EQ(hash(2u), 0xd1132181u);
    EXPECT_EQ(hash(12345u), 0x912efcf7u);
    EXPECT_EQ(hash(0xdeadbeefu), 0xe628c683u);
    EXPECT_EQ(hash(0xffffffffu), 0x6768824au);
}

TEST(NoiseReference, ValuesAreStable) {
    // Reference values of this implementation (the same with GCC and Clang, -O0 to -O3): a
    // change here changes every texture of every park, so it must be deliberate.
    EXPECT_NEAR(perlin(0.3f, 0.7f, 0.0f, 8, 1u), -0.324721634f, 1e-5f);
    EXPECT_NEAR(perlin(5.25f, -2.5f, 1.75f, 16, 42u), 0.551460266f, 1e-5f);
    EXPECT_NEAR(fbm(1.5f, 2.25f, 4, 4, 7u), 0.00599471945f, 1e-5f);
    const pfx::noise::Cell c = worley(3.3f, 1.1f, 8, 5u);
    EXPECT_NEAR(c.f1, 0.381088644f, 1e-5f);
    EXPECT_NEAR(c.f2, 0.846140563f, 1e-5f);
    EXPECT_EQ(c.id, 0x23fbc22fu);
}

TEST(NoiseHash, AvalanchesAndIsUniform) {
    // Flipping one input bit flips about half of the output bits.
    double flipped = 0.0;
    int trials = 0;
    for (std::uint32_t x = 0; x < 2000; ++x) {
        const std::uint32_t base = hash(x * 2654435761u);
        for (int bit = 0; bit < 32; ++bit) {
            const std::uint32_t other = hash((x * 2654435761u) ^ (1u << bit));
            flipped += static_cast<double>(std::popcount(base ^ other));
            ++trials;
        }
    }
    EXPECT_NEAR(flipped / trials, 16.0, 0.3);

    double sum = 0.0;
    std::set<std::uint32_t> distinct;
    for (std::uint32_t x = 0; x < 20000; ++x) {
        const float u = hashToUnit(hash(x));
        ASSERT_GE(u, 0.0f);
        ASSERT_LT(u, 1.0f);
        sum += u;
        distinct.insert(hash(x));
    }
    EXPECT_NEAR(sum / 20000.0, 0.5, 0.01);
    EXPECT_EQ(distinct.size(), 20000u); // the hash is a bijection
}

TEST(NoiseHashToUnit, CoversTheUnitInterval) {
    EXPECT_EQ(hashToUnit(0u), 0.0f);
    EXPECT_LT(hashToUnit(0xffffffffu), 1.0f);
    EXPECT_GT(hashToUnit(0xffffffffu), 0.9999f);
}

TEST(NoisePerlin, IsPeriodicInXAndY) {
    for (int period : {1, 2, 4, 8, 32, 256, 6}) {
        const auto p = static_cast<float>(period);
        for (const Point& q :
             dyadicPoints(500, 2.0f * p, 7u + static_cast<std::uint32_t>(period))) {
            const float v = perlin(q.x, q.y, q.z, period, 42u);
            ASSERT_EQ(v, perlin(q.x + p, q.y, q.z, period, 42u)) << "period " << period;
            ASSERT_EQ(v, perlin(q.x, q.y + p, q.z, period, 42u)) << "period " << period;
            ASSERT_EQ(v, perlin(q.x - p, q.y - 3.0f * p, q.z, period, 42u)) << "period " << period;
        }
    }
}

TEST(NoisePerlin, IsPeriodicForArbitraryPoints) {
    for (int period : {4, 16, 64}) {
        const auto p = static_cast<float>(period);
        for (const Point& q : randomPoints(2000, p, 3u)) {
            const float v = perlin(q.x, q.y, q.z, period, 9u);
            ASSERT_NEAR(v, perlin(q.x + p, q.y, q.z, period, 9u), 2e-4f);
            ASSERT_NEAR(v, perlin(q.x, q.y + p, q.z, period, 9u), 2e-4f);
        }
    }
}

TEST(NoisePerlin, IsNotPeriodicWithASmallerPeriod) {
    // Period 8 must not secretly repeat every 4.
    int differing = 0;
    for (const Point& q : dyadicPoints(500, 8.0f, 5u)) {
        if (std::fabs(perlin(q.x, q.y, 0.0f, 8, 1u) - perlin(q.x + 4.0f, q.y, 0.0f, 8, 1u)) >
            1e-3f) {
            ++differing;
        }
    }
    EXPECT_GT(differing, 400);
}

TEST(NoisePerlin, StaysInRange) {
    float lo = 0.0f;
    float hi = 0.0f;
    for (std::uint32_t seed : {0u, 1u, 77u, 0xdeadbeefu}) {
        for (const Point& q : randomPoints(50000, 40.0f, seed)) {
            for (float z : {0.0f, q.z}) {
                const float v = perlin(q.x, q.y, z, 16, seed);
                ASSERT_TRUE(std::isfinite(v));
                lo = std::fmin(lo, v);
                hi = std::fmax(hi, v);
            }
        }
    }
    EXPECT_GE(lo, -1.01f);
    EXPECT_LE(hi, 1.01f);
    // ... and uses a good part of it.
    EXPECT_LT(lo, -0.6f);
    EXPECT_GT(hi, 0.6f);
}

TEST(NoisePerlin, IsDeterministicAndDependsOnTheSeed) {
    int differing = 0;
    const auto points = randomPoints(2000, 30.0f, 11u);
    for (const Point& q : points) {
        const float a = perlin(q.x, q.y, q.z, 32, 1234u);
        ASSERT_EQ(a, perlin(q.x, q.y, q.z, 32, 1234u));
        if (std::fabs(a - perlin(q.x, q.y, q.z, 32, 1235u)) > 1e-3f) {
            ++differing;
        }
    }
    EXPECT_GT(differing, 1800);
}

TEST(NoisePerlin, IsNotConstant) {
    std::vector<float> values;
    std::vector<float> slice;
    for (const Point& q : randomPoints(20000, 30.0f, 21u)) {
        values.push_back(perlin(q.x, q.y, q.z, 32, 5u));
        slice.push_back(perlin(q.x, q.y, 0.0f, 32, 5u));
    }
    EXPECT_GT(variance(values), 0.02);
    EXPECT_GT(variance(slice), 0.02);
}

TEST(NoisePerlin, IsContinuous) {
    // Neighbouring samples differ by little (no lattice jumps).
    for (const Point& q : randomPoints(5000, 20.0f, 31u)) {
        const float a = perlin(q.x, q.y, q.z, 8, 3u);
        const float b = perlin(q.x + 1e-3f, q.y, q.z, 8, 3u);
        const float c = perlin(q.x, q.y, q.z + 1e-3f, 8, 3u);
        ASSERT_LT(std::fabs(a - b), 0.02f);
        ASSERT_LT(std::fabs(a - c), 0.02f);
    }
}

TEST(NoiseFbm, IsPeriodic) {
    for (int period : {2, 4, 16}) {
        const auto p = static_cast<float>(period);
        for (const Point& q : dyadicPoints(500, 2.0f * p, 13u)) {
            const float v = fbm(q.x, q.y, 5, period, 99u);
            ASSERT_NEAR(v, fbm(q.x + p, q.y, 5, period, 99u), 1e-4f) << "period " << period;
            ASSERT_NEAR(v, fbm(q.x, q.y + p, 5, period, 99u), 1e-4f) << "period " << period;
            ASSERT_NEAR(fbm(q.x, q.y, 3, period, 99u, 0.7f),
                        fbm(q.x + p, q.y - p, 3, period, 99u, 0.7f), 1e-4f);
        }
    }
}

TEST(NoiseFbm, PeriodsOfTheirOwnPerAxis) {
    // x repeats every 8 and y every 2; x does not repeat every 2.
    int differs = 0;
    for (const Point& q : dyadicPoints(500, 16.0f, 21u)) {
        const float v = fbm(q.x, q.y, 3, 8, 2, 5u);
        ASSERT_NEAR(v, fbm(q.x + 8.0f, q.y, 3, 8, 2, 5u), 1e-4f);
        ASSERT_NEAR(v, fbm(q.x, q.y + 2.0f, 3, 8, 2, 5u), 1e-4f);
        if (std::fabs(v - fbm(q.x + 2.0f, q.y, 3, 8, 2, 5u)) > 1e-3f) {
            ++differs;
        }
    }
    EXPECT_GT(differs, 400);
    // Equal periods are the one-period noise.
    for (const Point& q : randomPoints(200, 16.0f, 22u)) {
        ASSERT_EQ(fbm(q.x, q.y, 4, 4, 4, 9u), fbm(q.x, q.y, 4, 4, 9u));
        ASSERT_EQ(perlin(q.x, q.y, q.z, 4, 4, 9u), perlin(q.x, q.y, q.z, 4, 9u));
    }
}

TEST(NoiseFbm, RangeVarianceAndSeeds) {
    std::vector<float> values;
    int differing = 0;
    for (const Point& q : randomPoints(20000, 16.0f, 17u)) {
        const float v = fbm(q.x, q.y, 4, 8, 3u);
        ASSERT_GE(v, -1.0f);
        ASSERT_LE(v, 1.0f);
        ASSERT_EQ(v, fbm(q.x, q.y, 4, 8, 3u));
        values.push_back(v);
        if (std::fabs(v - fbm(q.x, q.y, 4, 8, 4u)) > 1e-3f) {
            ++differing;
        }
    }
    EXPECT_GT(variance(values), 0.01);
    EXPECT_GT(differing, 19000);
}

TEST(NoiseFbm, NotZeroAtTheLatticePoints) {
    // Gradient noise is 0 on its lattice; the per-octave shifts keep fbm from being 0 there.
    int nonZero = 0;
    for (int i = 0; i < 64; ++i) {
        if (std::fabs(fbm(static_cast<float>(i % 8), static_cast<float>(i / 8), 4, 8, 1u)) >
            1e-3f) {
            ++nonZero;
        }
    }
    EXPECT_GT(nonZero, 56);
}

TEST(NoiseWorley, F1IsAtMostF2) {
    for (const Point& q : randomPoints(20000, 40.0f, 19u)) {
        const pfx::noise::Cell c = worley(q.x, q.y, 16, 8u);
        ASSERT_GE(c.f1, 0.0f);
        ASSERT_LE(c.f1, c.f2);
        ASSERT_LT(c.f1, 1.42f); // the nearest point is never beyond its own cell's corner
        ASSERT_TRUE(std::isfinite(c.f2));
    }
}

TEST(NoiseWorley, IsPeriodic) {
    for (int period : {2, 8, 64, 12}) {
        const auto p = static_cast<float>(period);
        for (const Point& q : dyadicPoints(500, 2.0f * p, 23u)) {
            const pfx::noise::Cell a = worley(q.x, q.y, period, 5u);
            const pfx::noise::Cell b = worley(q.x + p, q.y, period, 5u);
            const pfx::noise::Cell c = worley(q.x, q.y - p, period, 5u);
            ASSERT_EQ(a.f1, b.f1);
            ASSERT_EQ(a.f2, b.f2);
            ASSERT_EQ(a.id, b.id);
            ASSERT_EQ(a.f1, c.f1);
            ASSERT_EQ(a.f2, c.f2);
            ASSERT_EQ(a.id, c.id);
        }
    }
}

TEST(NoiseWorley, CellsHaveDistinctIdsAndDependOnTheSeed) {
    std::set<std::uint32_t> ids;
    int differing = 0;
    for (int y = 0; y < 16; ++y) {
        for (int x = 0; x < 16; ++x) {
            // One sample at the centre of each cell.
            const auto fx = static_cast<float>(x) + 0.5f;
            const auto fy = static_cast<float>(y) + 0.5f;
            const pfx::noise::Cell a = worley(fx, fy, 16, 1u);
            ids.insert(a.id);
            const pfx::noise::Cell b = worley(fx, fy, 16, 2u);
            if (a.f1 != b.f1) {
                ++differing;
            }
            EXPECT_EQ(a.id, worley(fx, fy, 16, 1u).id);
        }
    }
    // 256 sample points hit most of the 256 cells (several points can share a nearest cell).
    EXPECT_GT(ids.size(), 150u);
    EXPECT_GT(differing, 240);
}

TEST(NoiseWorley, MeanDistanceIsPlausible) {
    double sum = 0.0;
    const auto points = randomPoints(20000, 32.0f, 29u);
    for (const Point& q : points) {
        sum += worley(q.x, q.y, 32, 3u).f1;
    }
    // One point per unit cell: the mean distance to the nearest is about 0.5 (0.5 for a
    // Poisson process of unit density; jittered grids are a little lower).
    EXPECT_NEAR(sum / static_cast<double>(points.size()), 0.45, 0.08);
}

} // namespace
