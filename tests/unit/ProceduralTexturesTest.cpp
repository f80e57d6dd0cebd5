#include "scene/ProceduralTextures.h"

#include "core/Error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iterator>
#include <set>
#include <string>

namespace {

using pfx::Image;
using pfx::makeSurfaceTexture;
using pfx::Surface;
using pfx::surfaceName;

constexpr Surface kAllSurfaces[] = {Surface::Grass,   Surface::Bark,  Surface::Foliage,
                                    Surface::Wood,    Surface::Stone, Surface::Gravel,
                                    Surface::Plaster, Surface::Metal, Surface::Water};
static_assert(std::size(kAllSurfaces) == pfx::kSurfaceCount);

struct ChannelStats {
    double mean[3] = {0.0, 0.0, 0.0};
    double stddev[3] = {0.0, 0.0, 0.0};
};

ChannelStats stats(const Image& image) {
    ChannelStats s;
    double sumSq[3] = {0.0, 0.0, 0.0};
    const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
    for (std::size_t p = 0; p < n; ++p) {
        for (int c = 0; c < 3; ++c) {
            const double v = image.pixels[p * 4 + c];
            s.mean[c] += v;
            sumSq[c] += v * v;
        }
    }
    for (int c = 0; c < 3; ++c) {
        s.mean[c] /= static_cast<double>(n);
        s.stddev[c] =
            std::sqrt(std::max(0.0, sumSq[c] / static_cast<double>(n) - s.mean[c] * s.mean[c]));
    }
    return s;
}

/// Mean absolute RGB difference between columns a and b.
double columnDifference(const Image& image, int a, int b) {
    double sum = 0.0;
    for (int y = 0; y < image.height; ++y) {
        for (int c = 0; c < 3; ++c) {
            sum += std::abs(int(image.at(a, y)[c]) - int(image.at(b, y)[c]));
        }
    }
    return sum / (3.0 * image.height);
}

/// Mean absolute RGB difference between rows a and b.
double rowDifference(const Image& image, int a, int b) {
    double sum = 0.0;
    for (int x = 0; x < image.width; ++x) {
        for (int c = 0; c < 3; ++c) {
            sum += std::abs(int(image.at(x, a)[c]) - int(image.at(x, b)[c]));
        }
    }
    return sum / (3.0 * image.width);
}

double meanAbsoluteDifference(const Image& a, const Image& b) {
    double sum = 0.0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        sum += std::abs(int(a.pixels[i]) - int(b.pixels[i]));
    }
    return sum / static_cast<double>(a.pixels.size());
}

class SurfaceTexture : public ::testing::TestWithParam<Surface> {};

std::string paramName(const ::testing::TestParamInfo<Surface>& info) {
    return std::string(surfaceName(info.param));
}

TEST_P(SurfaceTexture, HasTheRequestedFormat) {
    for (int size : {16, 64, 128}) {
        const Image image = makeSurfaceTexture(GetParam(), size, 1u);
        EXPECT_EQ(image.width, size);
        EXPECT_EQ(image.height, size);
        EXPECT_EQ(image.channels, 4);
        ASSERT_EQ(image.pixels.size(), static_cast<std::size_t>(size) * size * 4);
    }
}

TEST_P(SurfaceTexture, AlphaIsOpaque) {
    const Image image = makeSurfaceTexture(GetParam(), 128, 3u);
    for (std::size_t i = 3; i < image.pixels.size(); i += 4) {
        ASSERT_EQ(image.pixels[i], 255) << "pixel " << i / 4;
    }
}

TEST_P(SurfaceTexture, IsDeterministic) {
    const Image a = makeSurfaceTexture(GetParam(), 64, 2024u);
    const Image b = makeSurfaceTexture(GetParam(), 64, 2024u);
    EXPECT_EQ(a.pixels, b.pixels);
}

TEST_P(SurfaceTexture, DependsOnTheSeed) {
    const Image a = makeSurfaceTexture(GetParam(), 64, 1u);
    const Image b = makeSurfaceTexture(GetParam(), 64, 2u);
    std::size_t differing = 0;
    for (std::size_t i = 0; i < a.pixels.size(); i += 4) {
        if (a.pixels[i] != b.pixels[i] || a.pixels[i + 1] != b.pixels[i + 1] ||
            a.pixels[i + 2] != b.pixels[i + 2]) {
            ++differing;
        }
    }
    EXPECT_GT(differing, a.pixels.size() / 4 / 2);
    EXPECT_GT(meanAbsoluteDifference(a, b), 1.0);
}

TEST_P(SurfaceTexture, TilesSeamlessly) {
    // The wrap-around pair (last column, first column) must look like any pair of
    // neighbouring columns: no more than twice their mean difference, plus one level of
    // slack for textures that are nearly flat from column to column. Rows likewise.
    for (int size : {64, 256}) {
        for (std::uint32_t seed : {1u, 2u, 3u}) {
            const Image image = makeSurfaceTexture(GetParam(), size, seed);
            double columns = 0.0;
            double rows = 0.0;
            for (int i = 0; i + 1 < size; ++i) {
                columns += columnDifference(image, i, i + 1);
                rows += rowDifference(image, i, i + 1);
            }
            columns /= size - 1;
            rows /= size - 1;
            const double columnEdge = columnDifference(image, size - 1, 0);
            const double rowEdge = rowDifference(image, size - 1, 0);
            EXPECT_LE(columnEdge, 2.0 * columns + 1.0) << "size " << size << " seed " << seed;
            EXPECT_LE(rowEdge, 2.0 * rows + 1.0) << "size " << size << " seed " << seed;
            // ... and the last column is a neighbour of the first, not a copy of it (which
            // would be a sampling off by one pixel).
            EXPECT_GT(columnEdge, 0.1 * columns) << "size " << size << " seed " << seed;
            EXPECT_GT(rowEdge, 0.1 * rows) << "size " << size << " seed " << seed;
        }
    }
}

TEST_P(SurfaceTexture, WrapLooksLikeAnInteriorPairOnAverage) {
    // A stricter look at the same: averaged over several seeds (which evens out the luck of
    // a plank joint or a brush line falling on the edge), the wrap-around pair differs about
    // as much as an interior pair. A seam in one layer of the texture raises this ratio.
    constexpr int kSize = 256;
    constexpr int kSeeds = 6;
    double columnRatio = 0.0;
    double rowRatio = 0.0;
    for (std::uint32_t seed = 1; seed <= kSeeds; ++seed) {
        const Image image = makeSurfaceTexture(GetParam(), kSize, seed * 7919u);
        double columns = 0.0;
        double rows = 0.0;
        for (int i = 0; i + 1 < kSize; ++i) {
            columns += columnDifference(image, i, i + 1);
            rows += rowDifference(image, i, i + 1);
        }
        columns /= kSize - 1;
        rows /= kSize - 1;
        columnRatio += columnDifference(image, kSize - 1, 0) / (columns + 0.5);
        rowRatio += rowDifference(image, kSize - 1, 0) / (rows + 0.5);
    }
    EXPECT_LT(columnRatio / kSeeds, 1.3);
    EXPECT_LT(rowRatio / kSeeds, 1.3);
}

TEST_P(SurfaceTexture, IsNotFlat) {
    const ChannelStats s = stats(makeSurfaceTexture(GetParam(), 128, 5u));
    for (int c = 0; c < 3; ++c) {
        EXPECT_GT(s.stddev[c], 2.5) << "channel " << c;
    }
}

TEST_P(SurfaceTexture, BrightnessIsPlausible) {
    const ChannelStats s = stats(makeSurfaceTexture(GetParam(), 128, 6u));
    const double mean = (s.mean[0] + s.mean[1] + s.mean[2]) / 3.0;
    EXPECT_GT(mean, 15.0);
    EXPECT_LT(mean, 235.0);
    // Nothing saturates into pure black or white on average.
    for (int c = 0; c < 3; ++c) {
        EXPECT_GT(s.mean[c], 5.0);
        EXPECT_LT(s.mean[c], 250.0);
    }
}

TEST_P(SurfaceTexture, SmallSizeIsADownscaledLook) {
    // A 16x16 texture has about the colour of the 256x256 one (features are set in texture
    // space, not pixels), so mip levels and small sizes agree.
    const ChannelStats small = stats(makeSurfaceTexture(GetParam(), 16, 8u));
    const ChannelStats large = stats(makeSurfaceTexture(GetParam(), 256, 8u));
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(small.mean[c], large.mean[c], 15.0) << "channel " << c;
    }
}

INSTANTIATE_TEST_SUITE_P(AllSurfaces, SurfaceTexture, ::testing::ValuesIn(kAllSurfaces), paramName);

ChannelStats surfaceStats(Surface s) {
    return stats(makeSurfaceTexture(s, 128, 11u));
}

constexpr int kR = 0;
constexpr int kG = 1;
constexpr int kB = 2;

TEST(SurfaceHue, GreensAreGreen) {
    for (Surface s : {Surface::Grass, Surface::Foliage}) {
        const ChannelStats st = surfaceStats(s);
        EXPECT_GT(st.mean[kG], st.mean[kR]) << surfaceName(s);
        EXPECT_GT(st.mean[kG], st.mean[kB]) << surfaceName(s);
    }
}

TEST(SurfaceHue, WaterIsBlueGreen) {
    const ChannelStats st = surfaceStats(Surface::Water);
    EXPECT_GE(st.mean[kB], st.mean[kR]);
    EXPECT_GT(st.mean[kG], st.mean[kR]);
}

TEST(SurfaceHue, WoodAndBarkAreBrown) {
    for (Surface s : {Surface::Bark, Surface::Wood}) {
        const ChannelStats st = surfaceStats(s);
        EXPECT_GT(st.mean[kR], st.mean[kB]) << surfaceName(s);
        EXPECT_GE(st.mean[kR], st.mean[kG]) << surfaceName(s);
    }
}

TEST(SurfaceHue, MineralsAreNeutralOrWarm) {
    for (Surface s : {Surface::Gravel, Surface::Stone, Surface::Plaster}) {
        const ChannelStats st = surfaceStats(s);
        const double hi = std::max({st.mean[kR], st.mean[kG], st.mean[kB]});
        const double lo = std::min({st.mean[kR], st.mean[kG], st.mean[kB]});
        EXPECT_GE(st.mean[kR], st.mean[kB] - 3.0) << surfaceName(s);
        EXPECT_LT((hi - lo) / hi, 0.35) << surfaceName(s) << " is too saturated";
    }
}

TEST(SurfaceHue, MetalIsDark) {
    const ChannelStats st = surfaceStats(Surface::Metal);
    EXPECT_LT((st.mean[kR] + st.mean[kG] + st.mean[kB]) / 3.0, 90.0);
}

TEST(SurfaceTextures, SurfacesDifferFromEachOther) {
    for (std::size_t i = 0; i < std::size(kAllSurfaces); ++i) {
        const Image a = makeSurfaceTexture(kAllSurfaces[i], 32, 1u);
        for (std::size_t j = i + 1; j < std::size(kAllSurfaces); ++j) {
            const Image b = makeSurfaceTexture(kAllSurfaces[j], 32, 1u);
            EXPECT_GT(meanAbsoluteDifference(a, b), 5.0)
                << surfaceName(kAllSurfaces[i]) << " vs " << surfaceName(kAllSurfaces[j]);
        }
    }
}

TEST(SurfaceTextures, BadSizesThrow) {
    for (int size : {0, -16, 1, 8, 15, 17, 100, 255, 3000, 4096, 1 << 20}) {
        try {
            (void)makeSurfaceTexture(Surface::Grass, size, 1u);
            ADD_FAILURE() << "size " << size << " was accepted";
        } catch (const pfx::RuntimeError& e) {
            EXPECT_EQ(std::string(e.what()).rfind("internal error", 0), 0u) << e.what();
        }
    }
    EXPECT_NO_THROW((void)makeSurfaceTexture(Surface::Water, 16, 1u));
    EXPECT_NO_THROW((void)makeSurfaceTexture(Surface::Water, 32, 1u));
}

TEST(SurfaceTextures, InvalidSurfaceThrows) {
    EXPECT_THROW((void)makeSurfaceTexture(Surface::Count, 16, 1u), pfx::RuntimeError);
    EXPECT_THROW((void)surfaceName(Surface::Count), pfx::RuntimeError);
}

TEST(SurfaceNames, AreTheLowercaseNames) {
    EXPECT_EQ(surfaceName(Surface::Grass), "grass");
    EXPECT_EQ(surfaceName(Surface::Bark), "bark");
    EXPECT_EQ(surfaceName(Surface::Foliage), "foliage");
    EXPECT_EQ(surfaceName(Surface::Wood), "wood");
    EXPECT_EQ(surfaceName(Surface::Stone), "stone");
    EXPECT_EQ(surfaceName(Surface::Gravel), "gravel");
    EXPECT_EQ(surfaceName(Surface::Plaster), "plaster");
    EXPECT_EQ(surfaceName(Surface::Metal), "metal");
    EXPECT_EQ(surfaceName(Surface::Water), "water");
    std::set<std::string> names;
    for (Surface s : kAllSurfaces) {
        const std::string name(surfaceName(s));
        for (char ch : name) {
            EXPECT_TRUE(std::islower(static_cast<unsigned char>(ch))) << name;
        }
        names.insert(name);
    }
    EXPECT_EQ(names.size(), std::size(kAllSurfaces));
}

} // namespace

namespace {

/// Mean absolute difference between each texel and its neighbour `step` texels on (wrapping).
double neighbourDifference(const Image& img, int dx, int dy) {
    double sum = 0.0;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            const int nx = (x + dx + img.width) % img.width;
            const int ny = (y + dy + img.height) % img.height;
            sum += std::abs(int(img.at(x, y)[0]) - int(img.at(nx, ny)[0]));
        }
    }
    return sum / (static_cast<double>(img.width) * img.height);
}

} // namespace

TEST(NoiseTexture, CellsPerAxisStretchTheNoise) {
    // 64 cells across and 1 up: tall streaks, much closer to their vertical neighbours
    // than to their horizontal ones; the square cells are the same both ways.
    const Image tall = pfx::makeNoiseTexture(128, 64, 1, 3, 5u);
    EXPECT_GT(neighbourDifference(tall, 1, 0), 4.0 * neighbourDifference(tall, 0, 1));
    const Image square = pfx::makeNoiseTexture(128, 16, 16, 3, 5u);
    const double ratio = neighbourDifference(square, 1, 0) / neighbourDifference(square, 0, 1);
    EXPECT_GT(ratio, 0.7);
    EXPECT_LT(ratio, 1.4);
    // Tiles: across the seam (the last column to the first) neighbours are as close as
    // anywhere else.
    double seam = 0.0;
    for (int y = 0; y < tall.height; ++y) {
        seam += std::abs(int(tall.at(tall.width - 1, y)[0]) - int(tall.at(0, y)[0]));
    }
    EXPECT_LT(seam / tall.height, 2.0 * neighbourDifference(tall, 1, 0));
}

TEST(NoiseTexture, RefusesCellsItCannotTile) {
    EXPECT_THROW((void)pfx::makeNoiseTexture(128, 3, 1, 1, 5u), pfx::RuntimeError);
    EXPECT_THROW((void)pfx::makeNoiseTexture(128, 4, 0, 1, 5u), pfx::RuntimeError);
    EXPECT_THROW((void)pfx::makeNoiseTexture(128, 64, 1, 4, 5u), pfx::RuntimeError);
    EXPECT_NO_THROW((void)pfx::makeNoiseTexture(64, 64, 1, 3, 5u));
}
