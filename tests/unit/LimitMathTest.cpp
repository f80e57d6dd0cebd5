// The limit reference's arithmetic (render/LimitMath.h) on known rates and work:
// a draw is bound by the slower of writing its pixels and making its taps, the
// taps of every format it reads add up, a pass's draws add up, a rate that was
// not measured makes the limit unknown rather than zero or infinite; the fetch
// rate has the fill time taken out; a filtered read has its own rate; the
// median and the pass's ratio.

#include "render/LimitMath.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pfx::limits {
namespace {

/// Fill 2 px/ns for RGBA8, 1 for RG32F; fetch 8 taps/ns for RGBA8, 4 for RGBA16F,
/// 2 for R32F; the other formats unmeasured.
Rates knownRates() {
    Rates r;
    r.fillPxPerNs[index(TexelFormat::Rgba8)] = 2.0;
    r.fillPxPerNs[index(TexelFormat::Rg32F)] = 1.0;
    r.fetchTapsPerNs[index(TexelFormat::Rgba8)] = 8.0;
    r.fetchTapsPerNs[index(TexelFormat::Rgba16F)] = 4.0;
    r.fetchTapsPerNs[index(TexelFormat::R32F)] = 2.0;
    return r;
}

FullscreenWork draw(double pixels, TexelFormat target,
                    std::vector<std::pair<TexelFormat, double>> taps) {
    return {"draw", pixels, target, std::move(taps)};
}

TEST(LimitMathTest, FetchBoundDrawTakesItsTapsTime) {
    // 1e6 px * 16 taps / 4 taps/ns = 4e6 ns; writing them: 1e6 / 2 = 5e5 ns.
    const FullscreenWork w = draw(1e6, TexelFormat::Rgba8, {{TexelFormat::Rgba16F, 16.0}});
    EXPECT_DOUBLE_EQ(limitMs(w, knownRates()), 4.0);
}

TEST(LimitMathTest, FillBoundDrawTakesItsWritingTime) {
    // 1e6 px * 1 tap / 8 taps/ns = 1.25e5 ns; writing RG32F: 1e6 / 1 = 1e6 ns.
    const FullscreenWork w = draw(1e6, TexelFormat::Rg32F, {{TexelFormat::Rgba8, 1.0}});
    EXPECT_DOUBLE_EQ(limitMs(w, knownRates()), 1.0);
    // No taps at all: the fill alone.
    EXPECT_DOUBLE_EQ(limitMs(draw(1e6, TexelFormat::Rgba8, {}), knownRates()), 0.5);
}

TEST(LimitMathTest, TapsOfEveryFormatAddUp) {
    // RGBA8: 8 taps / 8 = 1 ns per px; R32F: 4 taps / 2 = 2 ns per px: 3 ns per px,
    // more than either format alone (a max instead of a sum would give 2).
    const FullscreenWork w =
        draw(1e6, TexelFormat::Rgba8, {{TexelFormat::Rgba8, 8.0}, {TexelFormat::R32F, 4.0}});
    EXPECT_DOUBLE_EQ(limitMs(w, knownRates()), 3.0);
    EXPECT_DOUBLE_EQ(tapsPerPixel(w), 12.0);
}

TEST(LimitMathTest, DrawsOfAPassAddUpEachBoundOnItsOwn) {
    // x blur: fetch bound, 4 ms; y blur at a quarter of the pixels, fill bound on RG32F:
    // max(2.5e5 / 1, 2.5e5 * 1 / 8) = 0.25 ms.
    const std::vector<FullscreenWork> blur = {
        draw(1e6, TexelFormat::Rgba8, {{TexelFormat::Rgba16F, 16.0}}),
        draw(2.5e5, TexelFormat::Rg32F, {{TexelFormat::Rgba8, 1.0}})};
    EXPECT_DOUBLE_EQ(limitMs(blur, knownRates()), 4.25);
    // Taps per pixel over the pass, weighted by pixels: (16e6 + 2.5e5) / 1.25e6.
    EXPECT_DOUBLE_EQ(tapsPerPixel(blur), 13.0);
    EXPECT_DOUBLE_EQ(limitMs(std::vector<FullscreenWork>{}, knownRates()), 0.0);
    EXPECT_DOUBLE_EQ(tapsPerPixel(std::vector<FullscreenWork>{}), 0.0);
}

TEST(LimitMathTest, AnUnmeasuredRateMakesTheLimitUnknown) {
    const Rates r = knownRates();
    // R8 was not measured: neither as a target nor as a read format.
    EXPECT_TRUE(std::isnan(limitMs(draw(1e6, TexelFormat::R8, {}), r)));
    EXPECT_TRUE(std::isnan(limitMs(draw(1e6, TexelFormat::Rgba8, {{TexelFormat::Depth, 1.0}}), r)));
    // ... unless the draw makes no taps of it, or shades nothing.
    EXPECT_DOUBLE_EQ(limitMs(draw(1e6, TexelFormat::Rgba8, {{TexelFormat::Depth, 0.0}}), r), 0.5);
    EXPECT_DOUBLE_EQ(limitMs(draw(0.0, TexelFormat::R8, {{TexelFormat::Depth, 4.0}}), r), 0.0);
    // One unknown draw makes the pass unknown.
    EXPECT_TRUE(std::isnan(limitMs(std::vector<FullscreenWork>{draw(1e6, TexelFormat::Rgba8, {}),
                                                               draw(1e6, TexelFormat::R8, {})},
                                   r)));
}

TEST(LimitMathTest, FetchRateTakesTheFillTimeOut) {
    // 16e6 taps in a 5 ms pass whose pixels alone take 1 ms: 16e6 / 4e6 ns.
    EXPECT_DOUBLE_EQ(fetchRate(16e6, 5.0, 1.0), 4.0);
    // Timer noise: the fetch pass no slower than the fill: the taps keep a share of it.
    EXPECT_DOUBLE_EQ(fetchRate(16e6, 1.0, 2.0), 16e6 / (kMinFetchShare * 1e6));
    // An unknown fill time takes nothing out.
    EXPECT_DOUBLE_EQ(fetchRate(16e6, 4.0, kUnknown), 4.0);
    // No time: not measured.
    EXPECT_EQ(fetchRate(16e6, 0.0, 0.0), 0.0);
    EXPECT_EQ(fetchRate(16e6, kUnknown, 0.0), 0.0);
    EXPECT_DOUBLE_EQ(perNs(3e6, 2.0), 1.5);
    EXPECT_EQ(perNs(3e6, kUnknown), 0.0);
}

TEST(LimitMathTest, MedianOfOddEvenAndNoSamples) {
    EXPECT_DOUBLE_EQ(median({5.0, 1.0, 3.0}), 3.0);
    EXPECT_DOUBLE_EQ(median({4.0, 1.0, 3.0, 100.0}), 3.5);
    EXPECT_DOUBLE_EQ(median({7.0}), 7.0);
    EXPECT_TRUE(std::isnan(median({})));
}

TEST(LimitMathTest, PassLimitRatioIsMeasuredOverLimit) {
    const std::vector<FullscreenWork> ao = {
        draw(1e6, TexelFormat::Rgba8, {{TexelFormat::Rgba16F, 16.0}})};
    const PassLimit p = passLimit("ssao.ao", ao, knownRates(), 10.0);
    EXPECT_EQ(p.name, "ssao.ao");
    EXPECT_DOUBLE_EQ(p.limitMs, 4.0);
    EXPECT_DOUBLE_EQ(p.measuredMs, 10.0);
    EXPECT_DOUBLE_EQ(p.ratio, 2.5);
    EXPECT_DOUBLE_EQ(p.tapsPerPixel, 16.0);
    ASSERT_EQ(p.draws.size(), 1u);
    // No timing, or no limit: no ratio.
    EXPECT_TRUE(std::isnan(passLimit("x", ao, knownRates(), kUnknown).ratio));
    EXPECT_TRUE(std::isnan(passLimit("x", ao, Rates{}, 10.0).ratio));
}

TEST(LimitMathTest, AFilteredReadHasItsOwnFetchRateAndItsFormatsFill) {
    Rates r = knownRates();
    r.fetchTapsPerNs[index(TexelFormat::Rgba16FLinear)] = 2.0; // half the nearest rate
    EXPECT_TRUE(filtered(TexelFormat::Rgba16FLinear));
    EXPECT_FALSE(filtered(TexelFormat::Rgba16F));
    EXPECT_EQ(stored(TexelFormat::Rgba16FLinear), TexelFormat::Rgba16F);
    EXPECT_EQ(stored(TexelFormat::R32FLinear), TexelFormat::R32F);
    EXPECT_EQ(stored(TexelFormat::R8), TexelFormat::R8);
    // 1e6 px * 16 taps: 4 ms nearest, 8 ms filtered.
    EXPECT_DOUBLE_EQ(limitMs(draw(1e6, TexelFormat::Rgba8, {{TexelFormat::Rgba16F, 16.0}}), r),
                     4.0);
    EXPECT_DOUBLE_EQ(
        limitMs(draw(1e6, TexelFormat::Rgba8, {{TexelFormat::Rgba16FLinear, 16.0}}), r), 8.0);
    // Unmeasured filtered rate: unknown, not the nearest one.
    EXPECT_TRUE(
        std::isnan(limitMs(draw(1e6, TexelFormat::Rgba8, {{TexelFormat::R32FLinear, 1.0}}), r)));
    // As a target it is its stored format.
    EXPECT_DOUBLE_EQ(r.fill(TexelFormat::R32FLinear), r.fill(TexelFormat::R32F));
}

TEST(LimitMathTest, EveryFormatHasItsOwnIndexAndName) {
    for (std::size_t i = 0; i < kTexelFormatCount; ++i) {
        EXPECT_EQ(index(kTexelFormats[i]), i);
        for (std::size_t j = 0; j < i; ++j) {
            EXPECT_NE(name(kTexelFormats[i]), name(kTexelFormats[j]));
        }
    }
    EXPECT_EQ(name(TexelFormat::Rgba16F), "RGBA16F");
    EXPECT_EQ(name(TexelFormat::R32FLinear), "R32F_LINEAR");
    EXPECT_EQ(name(TexelFormat::Depth), "DEPTH");
}

} // namespace
} // namespace pfx::limits
