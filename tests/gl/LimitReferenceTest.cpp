// The benchmark's limit reference on the GPU (render/LimitReference.h):
// - every fetch and fill rate it measures is positive and finite, at two sizes
//   in a row (no timing is compared: speed is the benchmark's business);
// - the fetch pass really samples its source: on the known content of every
//   format its output is the mean of the taps the CPU takes at tapOffsets()
//   (clamped at the edges; a filtered format's tap the mean of the 2 x 2
//   texels round a texel corner), which a one-pixel shift of the taps, a
//   dropped tap, a wrong channel or a filtered read that did not blend would
//   break; the test checks that it would;
// - the fill pass writes its constant into every target format;
// - no GL errors (the fixture).

#include "GlTestSupport.h"

#include "render/Embedded.h"
#include "render/LimitReference.h"

#include <glm/common.hpp>

#include <cmath>
#include <cstring>
#include <set>
#include <utility>

namespace pfx::test {
namespace {

using limits::kTexelFormats;

class LimitReferenceTest : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        context(); // current before any GL object
        library = std::make_unique<gl::ShaderLibrary>(
            std::make_shared<gl::MemoryShaderFiles>(embeddedShaders(), "built-in shaders"));
        reference = std::make_unique<LimitReference>(*library, context().info());
    }
    void TearDown() override {
        reference.reset();
        library.reset();
        GlTest::TearDown();
    }

    std::unique_ptr<gl::ShaderLibrary> library;
    std::unique_ptr<LimitReference> reference;
};

/// The fetch pass's output at pixel `p` (rows bottom first), as the CPU computes it
/// with the taps moved by `shift`: the mean of the clamped taps, 0..255. A tap of
/// a filtered format at a texel corner is the mean of the four texels round it
/// (`blend` false: only the first of them, as a nearest read would give).
glm::vec4 expectedFetch(TexelFormat f, glm::ivec2 size, glm::ivec2 p, glm::ivec2 shift = {0, 0},
                        bool blend = true) {
    const auto at = [&](glm::ivec2 q) {
        return LimitReference::sourceTexel(f, glm::clamp(q, glm::ivec2(0), size - 1));
    };
    const bool corner = LimitReference::tapShift(f) == 0.5f;
    glm::vec4 sum(0.0f);
    const std::vector<glm::ivec2> offsets = LimitReference::tapOffsets();
    for (const glm::ivec2 o : offsets) {
        const glm::ivec2 q = p + o + shift;
        if (corner && blend) {
            sum += (at(q) + at(q + glm::ivec2(1, 0)) + at(q + glm::ivec2(0, 1)) +
                    at(q + glm::ivec2(1, 1))) *
                   0.25f;
        } else {
            sum += at(corner ? q + glm::ivec2(1, 1) : q);
        }
    }
    return sum / static_cast<float>(offsets.size()) * 255.0f;
}

/// Pixels of `rgba` (RGBA8, rows bottom first) further than one step from the CPU's
/// fetch output with taps moved by `shift`; `first` describes the first such pixel.
int mismatches(const std::vector<std::byte>& rgba, TexelFormat f, glm::ivec2 size, glm::ivec2 shift,
               std::string* first = nullptr, bool blend = true) {
    int bad = 0;
    for (int y = 0; y < size.y; ++y) {
        for (int x = 0; x < size.x; ++x) {
            const glm::vec4 want = expectedFetch(f, size, {x, y}, shift, blend);
            const std::size_t at = (static_cast<std::size_t>(y) * size.x + x) * 4;
            glm::vec4 got;
            for (int c = 0; c < 4; ++c) {
                got[c] = static_cast<float>(std::to_integer<int>(rgba[at + c]));
            }
            const glm::vec4 d = glm::abs(got - want);
            if (std::max({d.x, d.y, d.z, d.w}) > 1.01f) {
                if (bad++ == 0 && first != nullptr) {
                    *first = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + "): got " +
                             std::to_string(got.x) + " " + std::to_string(got.y) + " " +
                             std::to_string(got.z) + " " + std::to_string(got.w) + ", expected " +
                             std::to_string(want.x) + " " + std::to_string(want.y) + " " +
                             std::to_string(want.z) + " " + std::to_string(want.w);
                }
            }
        }
    }
    return bad;
}

/// The fetch pass's output `target` over format `f`'s source is the CPU's mean of the taps,
/// and the check tells a one-pixel shift of the taps (and, for a filtered format, a read
/// that does not blend) from the right ones.
void expectFetched(const gl::Texture2D& target, TexelFormat f, glm::ivec2 size) {
    const std::vector<std::byte> out = target.read(0, GL_RGBA, GL_UNSIGNED_BYTE);
    ASSERT_EQ(out.size(), static_cast<std::size_t>(size.x) * size.y * 4);
    std::string first;
    EXPECT_EQ(mismatches(out, f, size, {0, 0}, &first), 0) << first;
    for (const glm::ivec2 shift : {glm::ivec2(1, 0), glm::ivec2(0, -1)}) {
        EXPECT_GT(mismatches(out, f, size, shift), size.x * size.y / 2)
            << "shift " << shift.x << ", " << shift.y;
    }
    if (limits::filtered(f)) {
        EXPECT_GT(mismatches(out, f, size, {0, 0}, nullptr, false), size.x * size.y / 2);
    }
}

/// Every texel of the fill pass's target `t` of format `f` holds the fill value (the depth
/// target the triangle's 0.5; channels the format lacks read 0, 0, 1).
void expectFilled(const gl::Texture2D& t, TexelFormat f, glm::ivec2 size) {
    ASSERT_EQ(t.internalFormat(), LimitReference::internalFormat(f));
    ASSERT_EQ(t.size(), size);
    const bool depth = f == TexelFormat::Depth;
    const std::vector<std::byte> bytes = depth ? t.read(0) : t.read(0, GL_RGBA, GL_FLOAT);
    std::vector<float> v(bytes.size() / sizeof(float));
    std::memcpy(v.data(), bytes.data(), bytes.size());
    const int channels = depth ? 1 : 4;
    const int formatChannels = t.info().components;
    const glm::vec4 value = LimitReference::kFillValue;
    ASSERT_EQ(v.size(), static_cast<std::size_t>(size.x * size.y * channels));
    for (std::size_t i = 0; i < v.size(); ++i) {
        const int c = static_cast<int>(i % static_cast<std::size_t>(channels));
        const float want = depth ? 0.5f : c < formatChannels ? value[c] : c == 3 ? 1.0f : 0.0f;
        ASSERT_NEAR(v[i], want, 1.0f / 255.0f) << "value " << i;
    }
}

TEST_F(LimitReferenceTest, RatesArePositiveAndFiniteForEveryFormat) {
    for (const glm::ivec2 size : {glm::ivec2(64, 48), glm::ivec2(96, 64)}) {
        const limits::Rates rates = reference->measure(size);
        for (const TexelFormat f : kTexelFormats) {
            SCOPED_TRACE(std::string(limits::name(f)) + " at " + std::to_string(size.x) + "x" +
                         std::to_string(size.y));
            EXPECT_TRUE(std::isfinite(rates.fetch(f)) && rates.fetch(f) > 0.0) << rates.fetch(f);
            EXPECT_TRUE(std::isfinite(rates.fill(f)) && rates.fill(f) > 0.0) << rates.fill(f);
        }
    }
    EXPECT_GE(reference->repetitions(), 3); // a median of several
}

TEST_F(LimitReferenceTest, FetchPassIsTheMeanOfItsTapsRoundEachPixel) {
    const glm::ivec2 size{37, 23}; // odd sides: the edges clamp differently on each
    for (const TexelFormat f : kTexelFormats) {
        SCOPED_TRACE(std::string(limits::name(f)));
        reference->drawFetch(f, size);
        expectFetched(reference->fetchTarget(), f, size);
    }
}

TEST_F(LimitReferenceTest, TheComputePassesMakeTheSameTapsAndFillsAndHaveRates) {
    if (!reference->hasCompute()) {
        GTEST_SKIP() << "this context has no compute shaders";
    }
    const glm::ivec2 size{37, 23}; // not a multiple of the 8 x 8 work groups
    for (const TexelFormat f : kTexelFormats) {
        SCOPED_TRACE(std::string(limits::name(f)));
        reference->drawFetchCompute(f, size);
        expectFetched(reference->fetchTarget(), f, size);
        if (f == TexelFormat::Depth || limits::filtered(f)) {
            continue; // no compute fill of its own
        }
        reference->drawFillCompute(f, size);
        expectFilled(reference->fillTarget(), f, size);
    }
    const limits::Rates rates = reference->measureCompute({64, 48});
    for (const TexelFormat f : kTexelFormats) {
        SCOPED_TRACE(std::string(limits::name(f)));
        EXPECT_TRUE(std::isfinite(rates.fetch(f)) && rates.fetch(f) > 0.0) << rates.fetch(f);
        if (f == TexelFormat::Depth) {
            EXPECT_EQ(rates.fill(f), 0.0) << "a compute pass stores no depth";
        } else {
            EXPECT_TRUE(std::isfinite(rates.fill(f)) && rates.fill(f) > 0.0) << rates.fill(f);
        }
    }
    // A pass's compute limit takes the raster fill where compute has none.
    const limits::Rates raster = reference->measure({64, 48});
    EXPECT_EQ(limits::merged(rates, raster).fill(TexelFormat::Depth),
              raster.fill(TexelFormat::Depth));
}

TEST_F(LimitReferenceTest, SourcesHoldDifferentValuesAndOnlyTheirChannels) {
    for (const TexelFormat f : kTexelFormats) {
        SCOPED_TRACE(std::string(limits::name(f)));
        std::set<float> values;
        const int channels = gl::formatInfo(LimitReference::internalFormat(f)).components;
        for (int y = 0; y < 8; ++y) {
            for (int x = 0; x < 8; ++x) {
                const glm::vec4 v = LimitReference::sourceTexel(f, {x, y});
                values.insert(v.r);
                for (int c = channels; c < 3; ++c) {
                    EXPECT_EQ(v[c], 0.0f);
                }
                EXPECT_TRUE(v.a == 1.0f || channels == 4);
            }
        }
        EXPECT_GT(values.size(), 16u) << "the content must vary from texel to texel";
    }
}

TEST_F(LimitReferenceTest, FillPassWritesItsConstantIntoEveryTarget) {
    const glm::ivec2 size{16, 8};
    for (const TexelFormat f : kTexelFormats) {
        SCOPED_TRACE(std::string(limits::name(f)));
        reference->drawFill(f, size);
        expectFilled(reference->fillTarget(), f, size);
    }
}

TEST_F(LimitReferenceTest, TapOffsetsAreTheBlockRoundThePixel) {
    const std::vector<glm::ivec2> offsets = LimitReference::tapOffsets();
    ASSERT_EQ(offsets.size(), static_cast<std::size_t>(LimitReference::kTaps));
    std::set<std::pair<int, int>> distinct;
    glm::vec2 mean(0.0f);
    for (const glm::ivec2 o : offsets) {
        distinct.insert({o.x, o.y});
        mean += glm::vec2(o);
        EXPECT_LE(std::max(std::abs(o.x), std::abs(o.y)), LimitReference::kTapSide / 2);
    }
    EXPECT_EQ(distinct.size(), offsets.size());
    EXPECT_TRUE(distinct.count({0, 0}) == 1) << "the pixel itself is a tap";
    mean /= static_cast<float>(offsets.size());
    EXPECT_LE(std::abs(mean.x), 0.5f);
    EXPECT_LE(std::abs(mean.y), 0.5f);
}

} // namespace
} // namespace pfx::test
