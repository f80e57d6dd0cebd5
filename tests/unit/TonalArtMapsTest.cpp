#include "scene/TonalArtMaps.h"

#include "core/Error.h"
#include "core/Image.h"
#include "scene/TextureMath.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <random>
#include <string>

namespace {

namespace fs = std::filesystem;

using pfx::Image;
using pfx::kHatchToneDarkness;
using pfx::kHatchTones;
using pfx::loadTonalArtMap;
using pfx::makeTonalArtMap;
using pfx::packTones;
using pfx::TonalArtMap;
using pfx::UsageError;

/// Levels at least this wide are drawn with strokes (the smaller ones may be box-filtered).
constexpr int kMinDrawnSide = 8;

const Image& tone(const TonalArtMap& map, std::size_t level, int t) {
    return map.levels[level][static_cast<std::size_t>(t)];
}

/// A stored (sRGB-encoded) byte in linear light.
double linear(std::uint8_t v) {
    return pfx::texmath::srgbToLinear(static_cast<float>(v) / 255.0f);
}

/// 1 - the mean in linear light: 0 for white paper, 1 for black.
double meanDarkness(const Image& image) {
    double sum = 0.0;
    for (const std::uint8_t p : image.pixels) {
        sum += linear(p);
    }
    return 1.0 - sum / static_cast<double>(image.pixels.size());
}

/// The fraction of pixels whose value satisfies `pick`.
template <class Pick> double fraction(const Image& image, Pick pick) {
    const auto n = std::count_if(image.pixels.begin(), image.pixels.end(), pick);
    return static_cast<double>(n) / static_cast<double>(image.pixels.size());
}

/// The image box-filtered by `factor` x `factor` in linear light (what a downsampled mip level
/// of the sRGB texture would be).
Image boxFiltered(const Image& image, int factor) {
    Image out(image.width / factor, image.height / factor, 1);
    for (int y = 0; y < out.height; ++y) {
        for (int x = 0; x < out.width; ++x) {
            double sum = 0.0;
            for (int j = 0; j < factor; ++j) {
                for (int i = 0; i < factor; ++i) {
                    sum += linear(image.at(x * factor + i, y * factor + j)[0]);
                }
            }
            out.at(x, y)[0] = pfx::texmath::toByte(
                pfx::texmath::linearToSrgb(static_cast<float>(sum / (factor * factor))));
        }
    }
    return out;
}

/// Walking down each column, the strokes crossed (runs of pixels darker than paper, < 250):
/// their mean integrated darkness (sum of 1 - v / 255 over the run, about the stroke's width
/// in pixels times its darkness) and their mean darkest pixel.
struct Crossings {
    double count = 0.0;
    double integrated = 0.0;
    double peak = 0.0;
};

Crossings columnCrossings(const Image& image) {
    Crossings c;
    double integrated = 0.0;
    double peak = 0.0;
    for (int x = 0; x < image.width; ++x) {
        double run = 0.0;
        double darkest = 0.0;
        for (int y = 0; y <= image.height; ++y) {
            const int v = y < image.height ? image.at(x, y)[0] : 255;
            if (v < 250) {
                run += 1.0 - v / 255.0;
                darkest = std::max(darkest, 1.0 - v / 255.0);
            } else if (run > 0.0) {
                c.count += 1.0;
                integrated += run;
                peak += darkest;
                run = 0.0;
                darkest = 0.0;
            }
        }
    }
    if (c.count > 0.0) {
        c.integrated = integrated / c.count;
        c.peak = peak / c.count;
    }
    return c;
}

/// Mean absolute difference between horizontally neighbouring pixels (along the rows) and
/// between vertically neighbouring ones (along the columns), wrapping around.
struct Gradients {
    double alongRows = 0.0;
    double alongColumns = 0.0;
};

Gradients gradients(const Image& image) {
    Gradients g;
    const int w = image.width;
    const int h = image.height;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const int v = image.at(x, y)[0];
            g.alongRows += std::abs(v - image.at((x + 1) % w, y)[0]);
            g.alongColumns += std::abs(v - image.at(x, (y + 1) % h)[0]);
        }
    }
    const double n = static_cast<double>(w) * h;
    g.alongRows /= n;
    g.alongColumns /= n;
    return g;
}

double columnDifference(const Image& image, int a, int b) {
    double sum = 0.0;
    for (int y = 0; y < image.height; ++y) {
        sum += std::abs(int(image.at(a, y)[0]) - int(image.at(b, y)[0]));
    }
    return sum / image.height;
}

double rowDifference(const Image& image, int a, int b) {
    double sum = 0.0;
    for (int x = 0; x < image.width; ++x) {
        sum += std::abs(int(image.at(x, a)[0]) - int(image.at(x, b)[0]));
    }
    return sum / image.width;
}

/// How the wrap-around pairs (last column, first column) and (last row, first row) compare
/// with the interior pairs of neighbours: their rank among them (0 = differs less than every
/// interior pair, 1 = more than every one, ties count half) and the largest interior difference.
struct WrapRank {
    double columnRank = 0.0;
    double rowRank = 0.0;
    double columnEdge = 0.0;
    double rowEdge = 0.0;
    double columnMax = 0.0;
    double rowMax = 0.0;
};

WrapRank wrapRank(const Image& image) {
    const int size = image.width;
    WrapRank w;
    w.columnEdge = columnDifference(image, size - 1, 0);
    w.rowEdge = rowDifference(image, size - 1, 0);
    for (int i = 0; i + 1 < size; ++i) {
        const double c = columnDifference(image, i, i + 1);
        const double r = rowDifference(image, i, i + 1);
        w.columnRank += c < w.columnEdge ? 1.0 : (c == w.columnEdge ? 0.5 : 0.0);
        w.rowRank += r < w.rowEdge ? 1.0 : (r == w.rowEdge ? 0.5 : 0.0);
        w.columnMax = std::max(w.columnMax, c);
        w.rowMax = std::max(w.rowMax, r);
    }
    w.columnRank /= size - 1;
    w.rowRank /= size - 1;
    return w;
}

TEST(TonalArtMaps, HasTheRequestedFormat) {
    for (int size : {32, 64, 256}) {
        const TonalArtMap map = makeTonalArtMap(size, 1u);
        EXPECT_EQ(map.size, size);
        int log2 = 0;
        while ((1 << log2) < size) {
            ++log2;
        }
        ASSERT_EQ(map.levels.size(), static_cast<std::size_t>(log2 + 1)) << "size " << size;
        for (std::size_t l = 0; l < map.levels.size(); ++l) {
            for (int t = 0; t < kHatchTones; ++t) {
                const Image& image = tone(map, l, t);
                const int side = size >> l;
                EXPECT_EQ(image.width, side);
                EXPECT_EQ(image.height, side);
                EXPECT_EQ(image.channels, 1);
                ASSERT_EQ(image.pixels.size(), static_cast<std::size_t>(side) * side)
                    << "size " << size << " level " << l << " tone " << t;
            }
        }
        EXPECT_EQ(map.levels.back()[0].width, 1);
    }
}

TEST(TonalArtMaps, MeanToneDecreasesOnEveryLevel) {
    // Down to the 1 x 1 level; the tones are at least 0.06 apart (targets 0.11 - 0.2 apart).
    for (int size : {64, 256}) {
        for (std::uint32_t seed : {1u, 2u}) {
            const TonalArtMap map = makeTonalArtMap(size, seed);
            for (std::size_t l = 0; l < map.levels.size(); ++l) {
                for (int t = 1; t < kHatchTones; ++t) {
                    EXPECT_GT(meanDarkness(tone(map, l, t)),
                              meanDarkness(tone(map, l, t - 1)) + 0.06)
                        << "size " << size << " seed " << seed << " level " << l << " tone " << t;
                }
            }
        }
    }
}

TEST(TonalArtMaps, LevelZeroHasTheTargetDarkness) {
    for (int size : {32, 64, 256}) {
        const TonalArtMap map = makeTonalArtMap(size, 3u);
        for (int t = 0; t < kHatchTones; ++t) {
            EXPECT_NEAR(meanDarkness(tone(map, 0, t)), kHatchToneDarkness[t], 0.02)
                << "size " << size << " tone " << t;
        }
        // Light to dark: sparse hatching to dense cross-hatching, in roughly even steps.
        EXPECT_LT(kHatchToneDarkness[0], 0.2f);
        EXPECT_GT(kHatchToneDarkness[kHatchTones - 1], 0.9f);
    }
}

TEST(TonalArtMaps, TonesNestPixelByPixel) {
    // Tone t + 1 is tone t with strokes added: no pixel gets lighter, on any level.
    for (int size : {64, 256}) {
        const TonalArtMap map = makeTonalArtMap(size, 4u);
        for (std::size_t l = 0; l < map.levels.size(); ++l) {
            for (int t = 1; t < kHatchTones; ++t) {
                const Image& lighter = tone(map, l, t - 1);
                const Image& darker = tone(map, l, t);
                for (std::size_t i = 0; i < darker.pixels.size(); ++i) {
                    ASSERT_LE(darker.pixels[i], lighter.pixels[i])
                        << "size " << size << " level " << l << " tone " << t << " pixel " << i;
                }
            }
        }
    }
}

TEST(TonalArtMaps, ToneHoldsUnderMinification) {
    // Every level, drawn or filtered, has about the mean of level 0 in linear light (where the
    // GL filters), so a hatched surface keeps its tone at a distance. The 8 x 8 level is the
    // coarsest drawn (one stroke is ~3% of it): it misses its target by up to 0.04.
    for (int size : {32, 64, 256}) {
        for (std::uint32_t seed : {1u, 2u, 3u}) {
            const TonalArtMap map = makeTonalArtMap(size, seed);
            for (int t = 0; t < kHatchTones; ++t) {
                const double base = meanDarkness(tone(map, 0, t));
                for (std::size_t l = 1; l < map.levels.size(); ++l) {
                    EXPECT_NEAR(meanDarkness(tone(map, l, t)), base, 0.05)
                        << "size " << size << " seed " << seed << " level " << l << " tone " << t;
                }
            }
        }
    }
}

TEST(TonalArtMaps, LevelsAreDrawnNotDownsampled) {
    // Level 2 of a 256 map (64 x 64) is drawn with strokes of the same width in pixels as
    // level 0: tone 0 keeps its white paper between the lines and its lines their darkness and
    // width. Box-filtering level 0 by 4 (what a downsampled mip would be) turns the lines into
    // faint grey smears: the same measures tell them apart.
    const TonalArtMap map = makeTonalArtMap(256, 5u);
    const Image& fine = tone(map, 0, 0);
    const Image& drawn = tone(map, 2, 0);
    const Image filtered = boxFiltered(fine, 4);
    const auto paper = [](std::uint8_t v) { return v >= 250; };
    const auto ink = [](std::uint8_t v) { return v < 128; };
    const double finePaper = fraction(fine, paper);
    const double drawnPaper = fraction(drawn, paper);
    EXPECT_GT(drawnPaper, 0.6);
    EXPECT_NEAR(drawnPaper, finePaper, 0.1);
    EXPECT_LT(fraction(filtered, paper), drawnPaper - 0.15);
    // Graphite-dark pixels (the cores of the lines) are as common on level 2 as on level 0.
    const double fineInk = fraction(fine, ink);
    const double drawnInk = fraction(drawn, ink);
    EXPECT_GT(fineInk, 0.02);
    EXPECT_GT(drawnInk, 0.6 * fineInk);
    EXPECT_LT(drawnInk, 1.6 * fineInk);
    EXPECT_LT(fraction(filtered, ink), 0.2 * fineInk);
    // A stroke crossed by a column: the same integrated darkness (width x darkness, ~1 px)
    // and peak on both levels.
    const Crossings fineCross = columnCrossings(fine);
    const Crossings drawnCross = columnCrossings(drawn);
    const Crossings filteredCross = columnCrossings(filtered);
    EXPECT_GT(fineCross.integrated, 0.5);
    EXPECT_LT(fineCross.integrated, 2.0);
    EXPECT_NEAR(drawnCross.integrated / fineCross.integrated, 1.0, 0.25);
    EXPECT_NEAR(drawnCross.peak / fineCross.peak, 1.0, 0.2);
    EXPECT_LT(filteredCross.peak, 0.6 * fineCross.peak);
}

TEST(TonalArtMaps, StrokesAreAntiAliasedPencilLines) {
    // Anti-aliased: many pixels between paper and graphite; pencil: never solid black, and
    // the darkest tone still shows some paper grain.
    const TonalArtMap map = makeTonalArtMap(256, 6u);
    for (int t = 0; t < kHatchTones; ++t) {
        const Image& image = tone(map, 0, t);
        EXPECT_GT(fraction(image, [](std::uint8_t v) { return v > 40 && v < 220; }), 0.04)
            << "tone " << t;
    }
    const Image& lightest = tone(map, 0, 0);
    EXPECT_GT(*std::min_element(lightest.pixels.begin(), lightest.pixels.end()), 0);
    const Image& darkest = tone(map, 0, kHatchTones - 1);
    EXPECT_GT(fraction(darkest, [](std::uint8_t v) { return v > 100; }), 0.03);
}

TEST(TonalArtMaps, LightTonesHatchAlongRowsDarkTonesCrossHatch) {
    // Horizontal strokes change little along a row and a lot from row to row; the vertical
    // (and diagonal) strokes of the dark tones even that out.
    const TonalArtMap map = makeTonalArtMap(256, 7u);
    for (std::size_t l : {std::size_t{0}, std::size_t{2}}) {
        // (Measured: ratios 4 - 10 for tones 0 - 2, 1.1 - 1.6 for tones 3 - 5.)
        for (int t = 0; t < 3; ++t) {
            const Gradients g = gradients(tone(map, l, t));
            EXPECT_GT(g.alongColumns, 3.0 * g.alongRows) << "level " << l << " tone " << t;
        }
        for (int t = 3; t < kHatchTones; ++t) {
            const Gradients g = gradients(tone(map, l, t));
            EXPECT_LT(g.alongColumns, 2.0 * g.alongRows) << "level " << l << " tone " << t;
            EXPECT_LT(g.alongRows, 2.0 * g.alongColumns) << "level " << l << " tone " << t;
        }
    }
}

/// The share of level-1 graphite pixels (< 100) whose 2 x 2 block on level 0, moved by
/// (dx, dy) pixels of level 1, holds graphite (< 160).
double coarseStrokesFound(const Image& coarse, const Image& fine, int dx, int dy) {
    const int side = coarse.width;
    int dark = 0;
    int found = 0;
    for (int y = 0; y < side; ++y) {
        for (int x = 0; x < side; ++x) {
            if (coarse.at(x, y)[0] >= 100) {
                continue;
            }
            ++dark;
            const int bx = 2 * ((x + dx) % side);
            const int by = 2 * ((y + dy) % side);
            const bool ink = fine.at(bx, by)[0] < 160 || fine.at(bx + 1, by)[0] < 160 ||
                             fine.at(bx, by + 1)[0] < 160 || fine.at(bx + 1, by + 1)[0] < 160;
            found += ink ? 1 : 0;
        }
    }
    return dark > 0 ? static_cast<double>(found) / dark : 0.0;
}

TEST(TonalArtMaps, CoarseStrokesReappearOnFinerLevels) {
    // A stroke drawn on level l + 1 is drawn on level l too, at the same place: where level 1
    // has graphite, level 0 has graphite in the matching 2 x 2 block; far more often than in
    // a block elsewhere (the same test with the blocks moved by half the texture and a bit).
    const TonalArtMap map = makeTonalArtMap(256, 8u);
    for (int t : {0, 1}) {
        const Image& coarse = tone(map, 1, t);
        const Image& fine = tone(map, 0, t);
        const double same = coarseStrokesFound(coarse, fine, 0, 0);
        const double elsewhere = coarseStrokesFound(coarse, fine, 64 + 5, 64 + 3);
        EXPECT_GT(same, 0.9) << "tone " << t;
        EXPECT_LT(elsewhere, same - 0.3) << "tone " << t;
    }
}

TEST(TonalArtMaps, TilesSeamlessly) {
    // Hatching is far from uniform from one pair of rows to the next (a stroke on one row, none
    // on the next), so a single pair says little; but a seamless wrap pair is just one more
    // pair of neighbours, so its rank among the interior pairs is spread evenly over [0, 1]
    // (mean 1/2). Strokes cut off at the edges would push it towards 1, a wrap pair that is a
    // copy (u = 0 and u = 1 both drawn) towards 0. Each wrap pair also differs by no more than
    // twice the most any interior pair does (loose: one pair in 32 is the largest by chance).
    double columnRank = 0.0;
    double rowRank = 0.0;
    int count = 0;
    for (int size : {64, 256}) {
        for (std::uint32_t seed : {1u, 2u, 3u}) {
            const TonalArtMap map = makeTonalArtMap(size, seed);
            for (std::size_t l = 0; l < map.levels.size() && (size >> l) >= 32; ++l) {
                for (int t = 0; t < kHatchTones; ++t) {
                    const WrapRank w = wrapRank(tone(map, l, t));
                    const std::string what = "size " + std::to_string(size) + " seed " +
                                             std::to_string(seed) + " level " + std::to_string(l) +
                                             " tone " + std::to_string(t);
                    EXPECT_LE(w.columnEdge, 2.0 * w.columnMax + 1.0) << what;
                    EXPECT_LE(w.rowEdge, 2.0 * w.rowMax + 1.0) << what;
                    columnRank += w.columnRank;
                    rowRank += w.rowRank;
                    ++count;
                }
            }
        }
    }
    ASSERT_GT(count, 50);
    EXPECT_NEAR(columnRank / count, 0.5, 0.15);
    EXPECT_NEAR(rowRank / count, 0.5, 0.15);
}

TEST(TonalArtMaps, WrapLooksLikeAnInteriorPairOnAverage) {
    // Strokes are drawn around the edges: averaged over seeds and tones, the wrap pair of rows
    // (across the horizontal strokes) differs as much as an interior pair, not more.
    constexpr int kSize = 128;
    double rowRatio = 0.0;
    double columnRatio = 0.0;
    int count = 0;
    for (std::uint32_t seed = 1; seed <= 4; ++seed) {
        const TonalArtMap map = makeTonalArtMap(kSize, seed * 7919u);
        for (int t = 0; t < kHatchTones; ++t) {
            const Image& image = tone(map, 0, t);
            double rows = 0.0;
            double columns = 0.0;
            for (int i = 0; i + 1 < kSize; ++i) {
                rows += rowDifference(image, i, i + 1);
                columns += columnDifference(image, i, i + 1);
            }
            rows /= kSize - 1;
            columns /= kSize - 1;
            rowRatio += rowDifference(image, kSize - 1, 0) / (rows + 0.5);
            columnRatio += columnDifference(image, kSize - 1, 0) / (columns + 0.5);
            ++count;
        }
    }
    EXPECT_LT(rowRatio / count, 1.3);
    EXPECT_LT(columnRatio / count, 1.3);
    EXPECT_GT(rowRatio / count, 0.7);
    EXPECT_GT(columnRatio / count, 0.7);
}

TEST(TonalArtMaps, SmallLevelsKeepTheSmallestDrawnLevelsMean) {
    // Below 8 x 8 the levels are box-filtered: each pixel is its 2 x 2 block's mean.
    const TonalArtMap map = makeTonalArtMap(64, 9u);
    for (std::size_t l = 1; l < map.levels.size(); ++l) {
        if ((64 >> l) >= kMinDrawnSide) {
            continue;
        }
        for (int t = 0; t < kHatchTones; ++t) {
            const Image expected = boxFiltered(tone(map, l - 1, t), 2);
            const Image& actual = tone(map, l, t);
            for (std::size_t i = 0; i < actual.pixels.size(); ++i) {
                EXPECT_NEAR(actual.pixels[i], expected.pixels[i], 1)
                    << "level " << l << " tone " << t;
            }
        }
    }
}

TEST(TonalArtMaps, IsDeterministic) {
    const TonalArtMap a = makeTonalArtMap(64, 2024u);
    const TonalArtMap b = makeTonalArtMap(64, 2024u);
    ASSERT_EQ(a.levels.size(), b.levels.size());
    for (std::size_t l = 0; l < a.levels.size(); ++l) {
        for (int t = 0; t < kHatchTones; ++t) {
            EXPECT_EQ(tone(a, l, t).pixels, tone(b, l, t).pixels) << "level " << l << " tone " << t;
        }
    }
}

TEST(TonalArtMaps, DependsOnTheSeed) {
    const TonalArtMap a = makeTonalArtMap(64, 1u);
    const TonalArtMap b = makeTonalArtMap(64, 2u);
    for (int t = 0; t < kHatchTones; ++t) {
        const Image& x = tone(a, 0, t);
        const Image& y = tone(b, 0, t);
        std::size_t differing = 0;
        for (std::size_t i = 0; i < x.pixels.size(); ++i) {
            differing += x.pixels[i] != y.pixels[i] ? 1 : 0;
        }
        EXPECT_GT(differing, x.pixels.size() / 10) << "tone " << t;
    }
}

TEST(TonalArtMaps, BadSizesThrow) {
    for (int size : {-64, 0, 1, 8, 16, 31, 33, 100, 2048, 4096}) {
        EXPECT_THROW((void)makeTonalArtMap(size, 1u), pfx::RuntimeError) << size;
    }
    try {
        (void)makeTonalArtMap(48, 1u);
        ADD_FAILURE() << "size 48 accepted";
    } catch (const pfx::RuntimeError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("internal error: ", 0), 0u) << e.what();
    }
    EXPECT_NO_THROW((void)makeTonalArtMap(32, 1u));
}

TEST(TonalArtMapsPack, ChannelsAreTheTones) {
    const TonalArtMap map = makeTonalArtMap(64, 10u);
    for (std::size_t l : {std::size_t{0}, std::size_t{3}, map.levels.size() - 1}) {
        for (int first : {0, 3}) {
            const Image packed = packTones(map, static_cast<int>(l), first);
            const int side = 64 >> l;
            ASSERT_EQ(packed.width, side);
            ASSERT_EQ(packed.height, side);
            ASSERT_EQ(packed.channels, 3);
            ASSERT_EQ(packed.pixels.size(), static_cast<std::size_t>(side) * side * 3);
            for (int c = 0; c < 3; ++c) {
                const Image& t = tone(map, l, first + c);
                for (int y = 0; y < side; ++y) {
                    for (int x = 0; x < side; ++x) {
                        ASSERT_EQ(packed.at(x, y)[c], t.at(x, y)[0])
                            << "level " << l << " first " << first << " channel " << c;
                    }
                }
            }
        }
    }
}

TEST(TonalArtMapsPack, BadArgumentsThrow) {
    const TonalArtMap map = makeTonalArtMap(32, 11u);
    for (int first : {-1, 1, 2, 4, 5, 6}) {
        EXPECT_THROW((void)packTones(map, 0, first), pfx::RuntimeError) << "first " << first;
    }
    const int levels = static_cast<int>(map.levels.size());
    for (int level : {-1, levels, levels + 3}) {
        EXPECT_THROW((void)packTones(map, level, 0), pfx::RuntimeError) << "level " << level;
    }
    EXPECT_NO_THROW((void)packTones(map, levels - 1, 3));
}

/// A fresh directory per test under the system's temporary directory, removed afterwards.
class TonalArtMapsLoad : public ::testing::Test {
protected:
    void SetUp() override {
        std::random_device random;
        const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
        dir_ = fs::temp_directory_path() /
               ("parkfx_tam_" + test + "_" + std::to_string(random()) + std::to_string(random()));
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }

    fs::path tonePath(int t) const { return dir_ / ("tone" + std::to_string(t + 1) + ".png"); }

    /// Writes tone1.png .. tone6.png of side `side` (grey), each of fixed, distinct content.
    void writeTones(int side) const {
        for (int t = 0; t < kHatchTones; ++t) {
            pfx::savePng(tonePath(t), pattern(side, side, 1, t));
        }
    }

    /// Expects loadTonalArtMap(dir) to throw a UsageError whose message holds every fragment.
    static void expectRefused(const fs::path& dir, std::initializer_list<std::string> fragments) {
        try {
            (void)loadTonalArtMap(dir);
            ADD_FAILURE() << "loadTonalArtMap accepted " << dir;
        } catch (const UsageError& e) {
            const std::string what = e.what();
            for (const std::string& fragment : fragments) {
                EXPECT_NE(what.find(fragment), std::string::npos)
                    << "'" << fragment << "' not in: " << what;
            }
        }
    }

    /// A w x h image with `channels` channels of arbitrary but fixed content.
    static Image pattern(int w, int h, int channels, int salt) {
        Image image(w, h, channels);
        for (std::size_t i = 0; i < image.pixels.size(); ++i) {
            image.pixels[i] = static_cast<std::uint8_t>((i * 37u + i / 7u + salt * 53u) & 0xffu);
        }
        return image;
    }

    fs::path dir_;
};

TEST_F(TonalArtMapsLoad, RoundTripsGeneratedTones) {
    const TonalArtMap made = makeTonalArtMap(64, 12u);
    for (int t = 0; t < kHatchTones; ++t) {
        pfx::savePng(tonePath(t), tone(made, 0, t));
    }
    const TonalArtMap loaded = loadTonalArtMap(dir_);
    EXPECT_EQ(loaded.size, 64);
    ASSERT_EQ(loaded.levels.size(), 1u);
    for (int t = 0; t < kHatchTones; ++t) {
        const Image& image = tone(loaded, 0, t);
        EXPECT_EQ(image.width, 64);
        EXPECT_EQ(image.height, 64);
        EXPECT_EQ(image.channels, 1);
        EXPECT_EQ(image.pixels, tone(made, 0, t).pixels) << "tone " << t;
    }
    // The loaded map packs like a generated one.
    const Image packed = packTones(loaded, 0, 3);
    EXPECT_EQ(packed.at(5, 7)[2], tone(made, 0, 5).at(5, 7)[0]);
}

TEST_F(TonalArtMapsLoad, AcceptsAnySquareSizeAndConvertsColourToGrey) {
    // 40 x 40 is not a power of two; RGB files are read as grey.
    for (int t = 0; t < kHatchTones; ++t) {
        Image rgb(40, 40, 3);
        for (int y = 0; y < 40; ++y) {
            for (int x = 0; x < 40; ++x) {
                const auto v = static_cast<std::uint8_t>((x * 5 + y * 3 + t * 20) & 0xff);
                std::fill(rgb.at(x, y), rgb.at(x, y) + 3, v);
            }
        }
        pfx::savePng(tonePath(t), rgb);
    }
    const TonalArtMap loaded = loadTonalArtMap(dir_);
    EXPECT_EQ(loaded.size, 40);
    ASSERT_EQ(loaded.levels.size(), 1u);
    for (int t = 0; t < kHatchTones; ++t) {
        const Image& image = tone(loaded, 0, t);
        ASSERT_EQ(image.channels, 1);
        ASSERT_EQ(image.width, 40);
        EXPECT_NEAR(image.at(7, 11)[0], (7 * 5 + 11 * 3 + t * 20) & 0xff, 1) << "tone " << t;
    }
}

TEST_F(TonalArtMapsLoad, RefusesAMissingDirectory) {
    const fs::path missing = dir_ / "no_such_maps";
    expectRefused(missing, {missing.string(), "does not exist", "tone1.png", "tone6.png"});
}

TEST_F(TonalArtMapsLoad, RefusesAFileInsteadOfADirectory) {
    const fs::path file = dir_ / "plain_file";
    std::ofstream(file) << "x";
    expectRefused(file, {file.string(), "not a directory", "tone1.png"});
}

TEST_F(TonalArtMapsLoad, RefusesAMissingTone) {
    writeTones(32);
    fs::remove(tonePath(3));
    expectRefused(dir_, {tonePath(3).string(), "does not exist"});
}

TEST_F(TonalArtMapsLoad, RefusesAnEmptyDirectory) {
    expectRefused(dir_, {tonePath(0).string(), "does not exist"});
}

TEST_F(TonalArtMapsLoad, RefusesAToneThatIsNotAnImage) {
    writeTones(32);
    {
        std::ofstream out(tonePath(4), std::ios::binary);
        out << "this is not a PNG file \x01\x02\x03\xff\xfe garbage bytes";
    }
    expectRefused(dir_, {tonePath(4).string(), "not a readable image"});
}

TEST_F(TonalArtMapsLoad, RefusesMismatchedSizes) {
    writeTones(64);
    pfx::savePng(tonePath(2), pattern(32, 32, 1, 2));
    expectRefused(dir_, {tonePath(2).string(), tonePath(0).string(), "32x32", "64x64"});
}

TEST_F(TonalArtMapsLoad, RefusesNonSquareTones) {
    writeTones(32);
    pfx::savePng(tonePath(5), pattern(32, 16, 1, 5));
    expectRefused(dir_, {tonePath(5).string(), "32x16", "square"});
}

TEST_F(TonalArtMapsLoad, RefusesANonSquareFirstTone) {
    for (int t = 0; t < kHatchTones; ++t) {
        pfx::savePng(tonePath(t), pattern(48, 24, 1, t));
    }
    expectRefused(dir_, {tonePath(0).string(), "48x24", "square"});
}

} // namespace
