#include "scene/ReliefMaps.h"

#include "core/Error.h"
#include "core/Image.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

namespace {

namespace fs = std::filesystem;

using pfx::Image;
using pfx::kReliefNormalDepth;
using pfx::loadReliefMaps;
using pfx::makeReliefMaps;
using pfx::ReliefMaps;
using pfx::ReliefPattern;
using pfx::reliefPatternName;
using pfx::UsageError;

constexpr ReliefPattern kAllPatterns[] = {ReliefPattern::Bricks, ReliefPattern::Cobblestones,
                                          ReliefPattern::Tiles};
static_assert(std::size(kAllPatterns) == pfx::kReliefPatternCount);

constexpr double kPi = 3.14159265358979323846;

struct Normal {
    double x;
    double y;
    double z;
};

/// The relief map's normal at (x, y), decoded from 8 bits (not renormalised).
Normal decodedNormal(const Image& relief, int x, int y) {
    const std::uint8_t* p = relief.at(x, y);
    return {p[0] / 127.5 - 1.0, p[1] / 127.5 - 1.0, p[2] / 127.5 - 1.0};
}

double storedDepth(const Image& relief, int x, int y) {
    const int w = relief.width;
    const int h = relief.height;
    return relief.at((x % w + w) % w, (y % h + h) % h)[3] / 255.0;
}

/// The normal of z = -k d(u, v) from the stored (8-bit) depth's wrapped central differences.
Normal depthGradientNormal(const Image& relief, int x, int y) {
    const double slope = kReliefNormalDepth * 0.5 * relief.width;
    const double gu = (storedDepth(relief, x + 1, y) - storedDepth(relief, x - 1, y)) * slope;
    const double gv = (storedDepth(relief, x, y + 1) - storedDepth(relief, x, y - 1)) * slope;
    const double inv = 1.0 / std::sqrt(gu * gu + gv * gv + 1.0);
    return {gu * inv, gv * inv, inv};
}

/// Mean absolute difference of channels [c0, c1) between columns a and b.
double columnDifference(const Image& image, int a, int b, int c0, int c1) {
    double sum = 0.0;
    for (int y = 0; y < image.height; ++y) {
        for (int c = c0; c < c1; ++c) {
            sum += std::abs(int(image.at(a, y)[c]) - int(image.at(b, y)[c]));
        }
    }
    return sum / ((c1 - c0) * image.height);
}

/// Mean absolute difference of channels [c0, c1) between rows a and b.
double rowDifference(const Image& image, int a, int b, int c0, int c1) {
    double sum = 0.0;
    for (int x = 0; x < image.width; ++x) {
        for (int c = c0; c < c1; ++c) {
            sum += std::abs(int(image.at(x, a)[c]) - int(image.at(x, b)[c]));
        }
    }
    return sum / ((c1 - c0) * image.width);
}

/// Expects the wrap-around pairs (last column, first column) and (last row, first row) to look
/// like neighbouring interior pairs, as in ProceduralTexturesTest: no more than twice their
/// mean difference plus one level. And the wrap pair is not a copy (an off-by-one sampling,
/// u = 0 and u = 1 both drawn): it differs about as much as the pairs right next to it, (0, 1)
/// and (size - 2, size - 1), which lie in the same kind of place (a flat face differs far
/// less from column to column than the average over the joints does).
void expectTiles(const Image& image, int c0, int c1, const std::string& what) {
    const int size = image.width;
    double columns = 0.0;
    double rows = 0.0;
    for (int i = 0; i + 1 < size; ++i) {
        columns += columnDifference(image, i, i + 1, c0, c1);
        rows += rowDifference(image, i, i + 1, c0, c1);
    }
    columns /= size - 1;
    rows /= size - 1;
    const double columnEdge = columnDifference(image, size - 1, 0, c0, c1);
    const double rowEdge = rowDifference(image, size - 1, 0, c0, c1);
    EXPECT_LE(columnEdge, 2.0 * columns + 1.0) << what;
    EXPECT_LE(rowEdge, 2.0 * rows + 1.0) << what;
    const double columnsNear = 0.5 * (columnDifference(image, 0, 1, c0, c1) +
                                      columnDifference(image, size - 2, size - 1, c0, c1));
    const double rowsNear = 0.5 * (rowDifference(image, 0, 1, c0, c1) +
                                   rowDifference(image, size - 2, size - 1, c0, c1));
    EXPECT_GT(columnEdge, 0.3 * columnsNear) << what;
    EXPECT_GT(rowEdge, 0.3 * rowsNear) << what;
}

class ReliefPatternTest : public ::testing::TestWithParam<ReliefPattern> {};

std::string paramName(const ::testing::TestParamInfo<ReliefPattern>& info) {
    return std::string(reliefPatternName(info.param));
}

TEST(ReliefMapsNames, AreLowercaseAndDistinct) {
    EXPECT_EQ(reliefPatternName(ReliefPattern::Bricks), "bricks");
    EXPECT_EQ(reliefPatternName(ReliefPattern::Cobblestones), "cobblestones");
    EXPECT_EQ(reliefPatternName(ReliefPattern::Tiles), "tiles");
    EXPECT_THROW((void)reliefPatternName(ReliefPattern::Count), pfx::RuntimeError);
}

TEST_P(ReliefPatternTest, HasTheRequestedFormat) {
    for (int size : {64, 256}) {
        const ReliefMaps maps = makeReliefMaps(GetParam(), size, 1u);
        for (const Image* image : {&maps.color, &maps.relief}) {
            EXPECT_EQ(image->width, size);
            EXPECT_EQ(image->height, size);
            EXPECT_EQ(image->channels, 4);
            ASSERT_EQ(image->pixels.size(), static_cast<std::size_t>(size) * size * 4);
        }
        for (std::size_t i = 3; i < maps.color.pixels.size(); i += 4) {
            ASSERT_EQ(maps.color.pixels[i], 255) << "size " << size << " pixel " << i / 4;
        }
    }
}

TEST_P(ReliefPatternTest, NormalsAreUnitAndFaceOut) {
    // Each component is rounded to the nearest of 256 levels (error <= 1/255), so the length
    // is off by at most sqrt(3)/255 ~ 0.007; 0.02 leaves room.
    for (int size : {64, 256}) {
        const ReliefMaps maps = makeReliefMaps(GetParam(), size, 2u);
        for (int y = 0; y < size; ++y) {
            for (int x = 0; x < size; ++x) {
                const Normal n = decodedNormal(maps.relief, x, y);
                const double length = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
                ASSERT_NEAR(length, 1.0, 0.02) << "size " << size << " at " << x << ", " << y;
                ASSERT_GT(n.z, 0.0) << "size " << size << " at " << x << ", " << y;
            }
        }
    }
}

TEST_P(ReliefPatternTest, NormalsMatchTheStoredDepth) {
    // The normals come from the float depth; the test recomputes them from the 8-bit depth.
    // Rounding the depth moves each central difference by up to 1/255 (typically ~0.0016), a
    // slope error of k * size / 2 times that: at 256 px at most 0.03 (1.7 degrees), typically
    // ~0.7 degrees, less where the surface is steep; the 8-bit normal adds < 0.5 degrees. So
    // the mean must stay well under 2 degrees, and errors over 15 degrees are (next to) absent.
    for (int size : {64, 256}) {
        const ReliefMaps maps = makeReliefMaps(GetParam(), size, 3u);
        double sum = 0.0;
        int large = 0;
        double worst = 0.0;
        for (int y = 0; y < size; ++y) {
            for (int x = 0; x < size; ++x) {
                const Normal n = decodedNormal(maps.relief, x, y);
                const Normal g = depthGradientNormal(maps.relief, x, y);
                const double length = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
                const double c = (n.x * g.x + n.y * g.y + n.z * g.z) / length;
                const double angle = std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / kPi;
                sum += angle;
                worst = std::max(worst, angle);
                if (angle > 15.0) {
                    ++large;
                }
            }
        }
        const double mean = sum / (static_cast<double>(size) * size);
        EXPECT_LT(mean, 2.0) << "size " << size;
        EXPECT_LE(large, size * size / 1000) << "size " << size << ", worst " << worst;
    }
}

TEST_P(ReliefPatternTest, NormalsShowTheRelief) {
    // Not a flat map: a good part of the texels is tilted by more than 20 degrees (joint walls,
    // bevels, stone rims), and the tilts face every way (the relief is not a ramp).
    const ReliefMaps maps = makeReliefMaps(GetParam(), 256, 4u);
    int tilted = 0;
    double sumX = 0.0;
    double sumY = 0.0;
    for (int y = 0; y < 256; ++y) {
        for (int x = 0; x < 256; ++x) {
            const Normal n = decodedNormal(maps.relief, x, y);
            tilted += n.z < std::cos(20.0 * kPi / 180.0) ? 1 : 0;
            sumX += n.x;
            sumY += n.y;
        }
    }
    EXPECT_GT(tilted, 256 * 256 / 50);
    EXPECT_NEAR(sumX / (256.0 * 256.0), 0.0, 0.02);
    EXPECT_NEAR(sumY / (256.0 * 256.0), 0.0, 0.02);
}

TEST_P(ReliefPatternTest, DepthUsesTheRange) {
    for (int size : {64, 256}) {
        const ReliefMaps maps = makeReliefMaps(GetParam(), size, 5u);
        int lo = 255;
        int hi = 0;
        for (std::size_t i = 3; i < maps.relief.pixels.size(); i += 4) {
            lo = std::min<int>(lo, maps.relief.pixels[i]);
            hi = std::max<int>(hi, maps.relief.pixels[i]);
        }
        EXPECT_LT(lo / 255.0, 0.15) << "size " << size;
        EXPECT_GT(hi / 255.0, 0.6) << "size " << size;
    }
}

TEST_P(ReliefPatternTest, TilesSeamlessly) {
    for (int size : {64, 256}) {
        for (std::uint32_t seed : {1u, 2u, 3u}) {
            const ReliefMaps maps = makeReliefMaps(GetParam(), size, seed);
            const std::string where =
                "size " + std::to_string(size) + " seed " + std::to_string(seed);
            expectTiles(maps.color, 0, 3, "colour, " + where);
            expectTiles(maps.relief, 0, 3, "normal, " + where);
            expectTiles(maps.relief, 3, 4, "depth, " + where);
        }
    }
}

TEST_P(ReliefPatternTest, IsDeterministic) {
    const ReliefMaps a = makeReliefMaps(GetParam(), 64, 2024u);
    const ReliefMaps b = makeReliefMaps(GetParam(), 64, 2024u);
    EXPECT_EQ(a.color.pixels, b.color.pixels);
    EXPECT_EQ(a.relief.pixels, b.relief.pixels);
}

TEST_P(ReliefPatternTest, DependsOnTheSeed) {
    const ReliefMaps a = makeReliefMaps(GetParam(), 64, 1u);
    const ReliefMaps b = makeReliefMaps(GetParam(), 64, 2u);
    std::size_t colour = 0;
    std::size_t depth = 0;
    for (std::size_t i = 0; i < a.color.pixels.size(); i += 4) {
        colour +=
            std::equal(&a.color.pixels[i], &a.color.pixels[i] + 3, &b.color.pixels[i]) ? 0 : 1;
        depth += a.relief.pixels[i + 3] != b.relief.pixels[i + 3] ? 1 : 0;
    }
    const std::size_t texels = a.color.pixels.size() / 4;
    EXPECT_GT(colour, texels / 2);
    EXPECT_GT(depth, texels / 4);
}

INSTANTIATE_TEST_SUITE_P(AllPatterns, ReliefPatternTest, ::testing::ValuesIn(kAllPatterns),
                         paramName);

TEST(ReliefMapsSize, BadSizesThrow) {
    for (int size : {-16, 0, 1, 8, 15, 17, 100, 3000, 4096}) {
        EXPECT_THROW((void)makeReliefMaps(ReliefPattern::Bricks, size, 1u), pfx::RuntimeError)
            << size;
    }
    EXPECT_NO_THROW((void)makeReliefMaps(ReliefPattern::Tiles, 16, 1u));
    EXPECT_THROW((void)makeReliefMaps(ReliefPattern::Count, 64, 1u), pfx::RuntimeError);
}

/// A fresh directory per test under the system's temporary directory, removed afterwards.
class ReliefMapsLoad : public ::testing::Test {
protected:
    void SetUp() override {
        std::random_device random;
        const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
        dir_ = fs::temp_directory_path() / ("parkfx_relief_" + test + "_" +
                                            std::to_string(random()) + std::to_string(random()));
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }

    /// Expects loadReliefMaps(dir) to throw a UsageError whose message holds every fragment.
    static void expectRefused(const fs::path& dir, std::initializer_list<std::string> fragments) {
        try {
            (void)loadReliefMaps(dir);
            ADD_FAILURE() << "loadReliefMaps accepted " << dir;
        } catch (const UsageError& e) {
            const std::string what = e.what();
            for (const std::string& fragment : fragments) {
                EXPECT_NE(what.find(fragment), std::string::npos)
                    << "'" << fragment << "' not in: " << what;
            }
        }
    }

    /// A w x h image with `channels` channels of arbitrary but fixed content.
    static Image pattern(int w, int h, int channels) {
        Image image(w, h, channels);
        for (std::size_t i = 0; i < image.pixels.size(); ++i) {
            image.pixels[i] = static_cast<std::uint8_t>((i * 37u + i / 7u) & 0xffu);
        }
        return image;
    }

    fs::path dir_;
};

TEST_F(ReliefMapsLoad, RoundTripsGeneratedMaps) {
    const ReliefMaps made = makeReliefMaps(ReliefPattern::Cobblestones, 64, 9u);
    pfx::savePng(dir_ / "color.png", made.color);
    pfx::savePng(dir_ / "relief.png", made.relief);
    const ReliefMaps loaded = loadReliefMaps(dir_);
    EXPECT_EQ(loaded.color.width, 64);
    EXPECT_EQ(loaded.color.height, 64);
    EXPECT_EQ(loaded.color.channels, 4);
    EXPECT_EQ(loaded.relief.width, 64);
    EXPECT_EQ(loaded.relief.height, 64);
    EXPECT_EQ(loaded.relief.channels, 4);
    EXPECT_EQ(loaded.color.pixels, made.color.pixels);
    EXPECT_EQ(loaded.relief.pixels, made.relief.pixels);
}

TEST_F(ReliefMapsLoad, AcceptsAnySizeAndAnRgbColourMap) {
    // Neither square nor a power of two; the colour map has no alpha (it reads as 255).
    const Image color = pattern(40, 24, 3);
    const Image relief = pattern(40, 24, 4);
    pfx::savePng(dir_ / "color.png", color);
    pfx::savePng(dir_ / "relief.png", relief);
    const ReliefMaps loaded = loadReliefMaps(dir_);
    ASSERT_EQ(loaded.color.width, 40);
    ASSERT_EQ(loaded.color.height, 24);
    ASSERT_EQ(loaded.color.channels, 4);
    for (int y = 0; y < 24; ++y) {
        for (int x = 0; x < 40; ++x) {
            for (int c = 0; c < 3; ++c) {
                ASSERT_EQ(loaded.color.at(x, y)[c], color.at(x, y)[c]);
            }
            ASSERT_EQ(loaded.color.at(x, y)[3], 255);
        }
    }
    EXPECT_EQ(loaded.relief.pixels, relief.pixels);
}

TEST_F(ReliefMapsLoad, RefusesAMissingDirectory) {
    const fs::path missing = dir_ / "no_such_maps";
    expectRefused(missing, {missing.string(), "does not exist"});
}

TEST_F(ReliefMapsLoad, RefusesAFileInsteadOfADirectory) {
    const fs::path file = dir_ / "plain_file";
    std::ofstream(file) << "x";
    expectRefused(file, {file.string(), "not a directory"});
}

TEST_F(ReliefMapsLoad, RefusesAMissingColourMap) {
    pfx::savePng(dir_ / "relief.png", pattern(16, 16, 4));
    expectRefused(dir_, {(dir_ / "color.png").string()});
}

TEST_F(ReliefMapsLoad, RefusesAMissingReliefMap) {
    pfx::savePng(dir_ / "color.png", pattern(16, 16, 4));
    expectRefused(dir_, {(dir_ / "relief.png").string(), "does not exist"});
}

TEST_F(ReliefMapsLoad, RefusesAReliefMapThatIsNotAnImage) {
    pfx::savePng(dir_ / "color.png", pattern(16, 16, 4));
    {
        std::ofstream out(dir_ / "relief.png", std::ios::binary);
        out << "this is not a PNG file \x01\x02\x03\xff\xfe garbage bytes";
    }
    expectRefused(dir_, {(dir_ / "relief.png").string(), "not a readable image"});
}

TEST_F(ReliefMapsLoad, RefusesAReliefMapWithoutDepth) {
    pfx::savePng(dir_ / "color.png", pattern(16, 16, 4));
    pfx::savePng(dir_ / "relief.png", pattern(16, 16, 3));
    expectRefused(dir_, {(dir_ / "relief.png").string(), "alpha"});
}

TEST_F(ReliefMapsLoad, RefusesMismatchedSizes) {
    pfx::savePng(dir_ / "color.png", pattern(64, 64, 4));
    pfx::savePng(dir_ / "relief.png", pattern(32, 16, 4));
    expectRefused(
        dir_, {(dir_ / "color.png").string(), (dir_ / "relief.png").string(), "64x64", "32x16"});
}

} // namespace
