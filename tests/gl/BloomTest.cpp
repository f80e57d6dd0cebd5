// Bloom on the GPU: intensity 0, or a threshold over every pixel, leaves the
// preset's image exactly as with bloom off (while its passes run); a bright
// square on a dark wall brightens the wall round it and not far from it; the
// light it adds spreads the same way left, right, up and down and falls off with
// distance; more levels (and more scatter) spread it wider; the bright pass is
// the CPU twin's soft-knee curve (effects/bloom/BloomMath.h); the Karis average
// tames a lone very bright pixel; the targets follow the frame's size, each level
// half the previous down to 1 x 1; extreme parameters give finite colours.

#include "GlTestSupport.h"

#include "effects/bloom/BloomMath.h"
#include "render/Presets.h"
#include "scene/MeshGen.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace pfx::test {
namespace {

using Sets = std::vector<std::pair<std::string, std::string>>;

/// Square, and a power of two: every level of the chain has an even size, so the
/// chain is as symmetric about the centre as the image.
constexpr glm::ivec2 kSize{256, 256};
constexpr float kWall = 0.05f; ///< the wall's emission: far under every threshold used

glm::mat4 at(glm::vec3 p) {
    return glm::translate(glm::mat4(1.0f), p);
}

/// A dark wall filling the view 30 m ahead and, in front of it at the image's centre,
/// a square of emission `spot` and side `side` metres 10 m from the camera (with the
/// default 60-degree field of view, 0.4 m is about 9 pixels of 256).
std::unique_ptr<Scene> spotScene(glm::vec3 spot, float side = 0.4f) {
    auto s = std::make_unique<Scene>();
    s->add(s->addMesh("wall", meshgen::box({80.0f, 80.0f, 0.5f}, 2.0f)),
           s->addMaterial(emissive(glm::vec3(kWall), "wall")), at({0.0f, 0.0f, -30.0f}));
    s->add(s->addMesh("spot", meshgen::box({side, side, 0.01f}, 0.1f)),
           s->addMaterial(emissive(spot, "spot")), at({0.0f, 0.0f, -10.0f}));
    return s;
}

const CameraPose kAhead{{0.0f, 0.0f, 0.0f}, 0.0f, 0.0f};

/// A float RGB image of a target (rows bottom first, as GL stores them).
struct FloatImage {
    glm::ivec2 size{0};
    std::vector<float> rgba;
    glm::vec3 at(int x, int y) const {
        const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(size.x) +
                               static_cast<std::size_t>(x)) *
                              4;
        return {rgba.at(i), rgba.at(i + 1), rgba.at(i + 2)};
    }
};

FloatImage readTarget(const Renderer& r, const std::string& name) {
    FloatImage f;
    const TargetDesc* desc = r.findTarget(name);
    EXPECT_NE(desc, nullptr) << name;
    const gl::Texture* t = desc != nullptr ? desc->texture() : nullptr;
    EXPECT_NE(t, nullptr) << name << " has no texture";
    if (t == nullptr) {
        return f;
    }
    f.size = t->size();
    const auto raw = t->read(0, GL_RGBA, GL_FLOAT);
    f.rgba.resize(raw.size() / sizeof(float));
    std::memcpy(f.rgba.data(), raw.data(), raw.size());
    return f;
}

/// The light the bloom added: bloom.output minus scene.color, the green channel.
struct Added {
    FloatImage output;
    FloatImage scene;
    float at(int x, int y) const { return output.at(x, y).g - scene.at(x, y).g; }
    double sum() const {
        double s = 0.0;
        for (int y = 0; y < output.size.y; ++y) {
            for (int x = 0; x < output.size.x; ++x) {
                s += at(x, y);
            }
        }
        return s;
    }
};

std::unique_ptr<Renderer> bloomRenderer(std::unique_ptr<Scene> scene, const Sets& sets) {
    auto r = makeRenderer();
    r->setCustomScene(std::move(scene));
    r->params().set("bloom.enabled", "true");
    for (const auto& [k, v] : sets) {
        r->params().set(k, v);
    }
    return r;
}

Added addedLight(std::unique_ptr<Scene> scene, const Sets& sets, glm::ivec2 size = kSize) {
    auto r = bloomRenderer(std::move(scene), sets);
    renderImage(*r, size, kAhead);
    return {readTarget(*r, "bloom.output"), readTarget(*r, "scene.color")};
}

bool ran(const Renderer& r, const std::string& pass) {
    const auto& passes = r.passStats();
    return std::any_of(passes.begin(), passes.end(),
                       [&](const PassStats& p) { return p.name == pass && p.ranLastFrame; });
}

/// Pixels right of the centre of a kSize image are x = 128 + d; their mirror 127 - d.
constexpr int kCentre = kSize.x / 2;

using BloomTest = GlTest;

TEST_F(BloomTest, NoIntensityOrAThresholdOverEverythingLeavesThePresetAsOff) {
    const Preset preset = findPreset("bloom");
    const glm::ivec2 size{160, 120};
    const auto render = [&](const Sets& sets, bool expectPasses) {
        auto r = makeRenderer(preset, sets);
        Image img = renderImage(*r, size, *preset.camera, preset.frames);
        EXPECT_EQ(ran(*r, "bloom.bright"), expectPasses);
        EXPECT_EQ(ran(*r, "bloom.composite"), expectPasses);
        return img;
    };
    const Image off = render({{"bloom.enabled", "false"}}, false);
    const Image on = render({}, true);
    const Image none = render({{"bloom.intensity", "0"}}, true);
    const Image over = render({{"bloom.threshold", "50"}}, true);
    EXPECT_EQ(differingFraction(off, none), 0.0) << saveForInspection(none, "bloom-none");
    EXPECT_EQ(differingFraction(off, over), 0.0) << saveForInspection(over, "bloom-over");
    // The preset does bloom: the glow round its lamps changes a visible part of the image.
    EXPECT_GT(differingFraction(off, on, 2), 0.03) << saveForInspection(on, "bloom-on");
}

TEST_F(BloomTest, BrightensRoundABrightSpotAndNotFarFromIt) {
    const Sets sets = {{"bloom.levels", "4"}, {"bloom.threshold", "1"}};
    auto offRenderer = bloomRenderer(spotScene(glm::vec3(20.0f)), {{"bloom.enabled", "false"}});
    const Image off = renderImage(*offRenderer, kSize, kAhead);
    auto onRenderer = bloomRenderer(spotScene(glm::vec3(20.0f)), sets);
    const Image on = renderImage(*onRenderer, kSize, kAhead);
    // Image rows are top first: the centre row is 128 either way (the image is square).
    const Blob spot = findColor(off, {255, 255, 255}, 10);
    ASSERT_GT(spot.pixels, 30);
    ASSERT_NEAR(spot.center.x, kCentre, 1.0f);
    const int half = static_cast<int>(std::sqrt(static_cast<float>(spot.pixels)) / 2.0f);
    for (const int d : {half + 3, half + 8}) {
        SCOPED_TRACE(d);
        EXPECT_GT(luma(on, kCentre + d, kCentre) - luma(off, kCentre + d, kCentre), 20.0f)
            << saveForInspection(on, "bloom-spot");
        EXPECT_GT(luma(on, kCentre, kCentre - d) - luma(off, kCentre, kCentre - d), 20.0f);
    }
    for (const glm::ivec2 far : {glm::ivec2(4, 4), glm::ivec2(kSize.x - 5, kSize.y - 5)}) {
        EXPECT_LE(std::abs(luma(on, far.x, far.y) - luma(off, far.x, far.y)), 1.0f);
    }
}

TEST_F(BloomTest, SpreadsTheSameWayInEveryDirectionAndFallsOff) {
    const Added a = addedLight(spotScene(glm::vec3(20.0f)), {{"bloom.levels", "6"}});
    float previous = 1e9f;
    for (const int d : {8, 12, 20, 32, 48, 72, 100}) {
        SCOPED_TRACE(d);
        const float right = a.at(kCentre + d, kCentre);
        const float left = a.at(kCentre - 1 - d, kCentre);
        const float up = a.at(kCentre, kCentre + d);
        const float down = a.at(kCentre, kCentre - 1 - d);
        const float tolerance = 0.02f * right + 1e-4f;
        EXPECT_GT(right, 0.0f);
        EXPECT_NEAR(left, right, tolerance);
        EXPECT_NEAR(up, right, tolerance);
        EXPECT_NEAR(down, right, tolerance);
        // The diagonal at the same distance too (the chain is not a cross).
        const int diagonal = static_cast<int>(std::lround(static_cast<float>(d) / std::sqrt(2.0f)));
        EXPECT_NEAR(a.at(kCentre + diagonal, kCentre + diagonal), right, 0.25f * right + 1e-4f);
        EXPECT_LT(right, previous) << "the light does not fall off with distance";
        previous = right;
    }
}

TEST_F(BloomTest, MoreLevelsAndMoreScatterSpreadWider) {
    const auto at48 = [](const Added& a) { return a.at(kCentre + 48, kCentre); };
    const Added two = addedLight(spotScene(glm::vec3(20.0f)), {{"bloom.levels", "2"}});
    const Added six = addedLight(spotScene(glm::vec3(20.0f)), {{"bloom.levels", "6"}});
    EXPECT_GT(at48(six), 5.0f * at48(two) + 1e-4f);
    // Near the spot the narrow chain holds more of the light.
    EXPECT_GT(two.at(kCentre + 8, kCentre), six.at(kCentre + 8, kCentre));
    // The chain moves light, it does not make any: the same sum (within what the
    // image's edges clamp away).
    EXPECT_NEAR(six.sum(), two.sum(), 0.1 * two.sum());
    const Added narrow =
        addedLight(spotScene(glm::vec3(20.0f)), {{"bloom.levels", "6"}, {"bloom.scatter", "0.3"}});
    EXPECT_GT(at48(six), 2.0f * at48(narrow));
}

TEST_F(BloomTest, BrightPassFollowsTheSoftKneeCurve) {
    // A wall of one colour fills the view: every tap of the bright pass's downsample
    // sees that colour, so its texels are the CPU curve of it exactly (to half floats).
    for (const glm::vec3 c : {glm::vec3(0.4f, 0.3f, 0.2f), glm::vec3(1.1f, 0.9f, 0.3f),
                              glm::vec3(0.2f, 1.4f, 0.6f), glm::vec3(3.0f, 2.0f, 1.0f)}) {
        for (const char* karis : {"true", "false"}) {
            SCOPED_TRACE(std::to_string(c.r) + "," + std::to_string(c.g) + " karis " + karis);
            auto s = std::make_unique<Scene>();
            s->add(s->addMesh("wall", meshgen::box({80.0f, 80.0f, 0.5f}, 2.0f)),
                   s->addMaterial(emissive(c, "wall")), at({0.0f, 0.0f, -30.0f}));
            auto r = bloomRenderer(
                std::move(s),
                {{"bloom.threshold", "1"}, {"bloom.knee", "0.5"}, {"bloom.karis", karis}});
            renderImage(*r, {64, 64}, kAhead);
            const glm::vec3 scene = readTarget(*r, "scene.color").at(32, 32);
            const FloatImage bright = readTarget(*r, "bloom.bright");
            ASSERT_EQ(bright.size, glm::ivec2(32, 32));
            const glm::vec3 want = bloom::brightPass(scene, 1.0f, 0.5f);
            const glm::vec3 got = bright.at(16, 16);
            for (int k = 0; k < 3; ++k) {
                EXPECT_NEAR(got[k], want[k], 2e-3f + 2e-3f * want[k]) << "channel " << k;
            }
        }
    }
}

TEST_F(BloomTest, KarisAverageTamesALoneVeryBrightPixel) {
    // A square of about two pixels, 500 times the threshold: a firefly.
    const auto sum = [](const char* karis) {
        return addedLight(spotScene(glm::vec3(500.0f), 0.08f),
                          {{"bloom.karis", karis}, {"bloom.levels", "5"}})
            .sum();
    };
    const double plain = sum("false");
    const double karis = sum("true");
    // The average is normalised: where all five boxes of a downsample see the firefly it
    // keeps its value, so the weights take off the light of the pixels round it only.
    EXPECT_GT(plain, 0.0);
    EXPECT_LT(karis, 0.75 * plain);
    EXPECT_GT(karis, 0.0) << "the firefly still blooms a little";
}

TEST_F(BloomTest, TargetsFollowTheFrameSizeLevelByLevel) {
    auto r = bloomRenderer(spotScene(glm::vec3(20.0f)), {{"bloom.levels", "8"}});
    for (const glm::ivec2 size : {glm::ivec2(200, 150), glm::ivec2(64, 48), glm::ivec2(3, 1),
                                  glm::ivec2(1, 1), glm::ivec2(200, 150)}) {
        SCOPED_TRACE(std::to_string(size.x) + "x" + std::to_string(size.y));
        renderImage(*r, size, kAhead);
        EXPECT_EQ(r->findTarget("bloom.output")->texture()->size(), size);
        glm::ivec2 expected = size;
        for (int k = 0; k < bloom::kMaxLevels; ++k) {
            expected = glm::max(expected / 2, glm::ivec2(1));
            const std::string name = k == 0 ? "bloom.bright" : "bloom.down" + std::to_string(k);
            EXPECT_EQ(r->findTarget(name)->texture()->size(), expected) << name;
            EXPECT_EQ(bloom::levelSize(size, k), expected);
            if (k + 1 < bloom::kMaxLevels) {
                const std::string up = "bloom.up" + std::to_string(k);
                EXPECT_EQ(r->findTarget(up)->texture()->size(), expected) << up;
            }
        }
    }
    // Levels the chain does not use show nothing.
    r->params().set("bloom.levels", "3");
    renderImage(*r, {64, 48}, kAhead);
    EXPECT_NE(r->findTarget("bloom.down2")->texture(), nullptr);
    EXPECT_EQ(r->findTarget("bloom.down3")->texture(), nullptr);
    EXPECT_NE(r->findTarget("bloom.up1")->texture(), nullptr);
    EXPECT_EQ(r->findTarget("bloom.up2")->texture(), nullptr);
}

TEST_F(BloomTest, OneLevelIsTheBrightPassAloneAndStillBlooms) {
    auto r = bloomRenderer(spotScene(glm::vec3(20.0f)), {{"bloom.levels", "1"}});
    renderImage(*r, kSize, kAhead);
    EXPECT_TRUE(ran(*r, "bloom.bright"));
    EXPECT_FALSE(ran(*r, "bloom.downsample"));
    EXPECT_FALSE(ran(*r, "bloom.upsample"));
    EXPECT_TRUE(ran(*r, "bloom.composite"));
    const Added a{readTarget(*r, "bloom.output"), readTarget(*r, "scene.color")};
    EXPECT_GT(a.at(kCentre + 6, kCentre), 0.01f);
    EXPECT_LT(a.at(kCentre + 40, kCentre), 1e-4f) << "one level spreads a few pixels only";
}

TEST_F(BloomTest, ExtremeParametersGiveFiniteColours) {
    const Preset preset = findPreset("bloom");
    for (const Sets& sets : {Sets{{"bloom.threshold", "0"},
                                  {"bloom.intensity", "10"},
                                  {"bloom.levels", "8"},
                                  {"bloom.scatter", "1"}},
                             Sets{{"bloom.threshold", "0"},
                                  {"bloom.knee", "0"},
                                  {"bloom.levels", "1"},
                                  {"bloom.scatter", "0"}},
                             Sets{{"bloom.karis", "false"}, {"bloom.knee", "1"}}}) {
        auto r = makeRenderer(preset, sets);
        renderImage(*r, {96, 72}, *preset.camera, preset.frames);
        const FloatImage out = readTarget(*r, "bloom.output");
        ASSERT_FALSE(out.rgba.empty());
        EXPECT_TRUE(std::all_of(out.rgba.begin(), out.rgba.end(),
                                [](float v) { return std::isfinite(v) && v >= 0.0f; }));
    }
}

} // namespace
} // namespace pfx::test
