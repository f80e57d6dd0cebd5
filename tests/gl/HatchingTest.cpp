// Pencil hatching on the GPU (task 4):
// - with six uniform grey tones loaded from files, a flat quad at a known
//   angle to the camera's axis shows exactly the blend of the two tones the
//   assignment's weights pick (and the lightest tone when it faces the camera);
// - on a lit sphere the brightness falls with the angle to the light;
// - a far view keeps the mean tone of a near view, and keeps its strokes
//   (the drawn mip levels) where mipmaps filtered from level 0 wash them out;
// - the scene's lights darken the strokes when they go out;
// - the outline draws ink along a silhouette;
// - the improved mode's broken tiles do not repeat and keep the tone.

#include "GlTestSupport.h"

#include "core/Error.h"
#include "scene/MeshGen.h"
#include "scene/TextureMath.h"
#include "scene/TonalArtMaps.h"

#include <glm/gtc/matrix_transform.hpp>

#include <array>
#include <cmath>
#include <filesystem>

namespace pfx::test {
namespace {

constexpr glm::ivec2 kSize{256, 192};

float srgbToLinear(float c) {
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}
float linearToSrgb(float c) {
    return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

/// tone1.png .. tone6.png in a temporary directory: either uniform greys or a
/// generated map's level 0.
std::filesystem::path writeTones(const std::string& name,
                                 const std::array<std::uint8_t, kHatchTones>& greys) {
    const auto dir = std::filesystem::temp_directory_path() / ("parkfx-tones-" + name);
    std::filesystem::create_directories(dir);
    for (int t = 0; t < kHatchTones; ++t) {
        Image img(64, 64, 1);
        std::fill(img.pixels.begin(), img.pixels.end(), greys[static_cast<std::size_t>(t)]);
        savePng(dir / ("tone" + std::to_string(t + 1) + ".png"), img);
    }
    return dir;
}

std::filesystem::path writeGeneratedLevelZero() {
    const auto dir = std::filesystem::temp_directory_path() / "parkfx-tones-level0";
    std::filesystem::create_directories(dir);
    const TonalArtMap map = makeTonalArtMap(256, 11u); // the effect's seed
    for (int t = 0; t < kHatchTones; ++t) {
        savePng(dir / ("tone" + std::to_string(t + 1) + ".png"),
                map.levels[0][static_cast<std::size_t>(t)]);
    }
    return dir;
}

/// A 6 x 6 m quad at the origin whose normal makes `angle` degrees with +Z
/// (the camera's axis below), tilted about X.
std::unique_ptr<Scene> tiltedQuad(float angle) {
    Material m;
    m.name = "paper";
    const glm::mat4 model =
        glm::rotate(glm::mat4(1.0f), glm::radians(90.0f - angle), glm::vec3(1, 0, 0));
    return singleMeshScene(meshgen::grid({6.0f, 6.0f}, {6, 6}), m, model);
}

std::unique_ptr<Renderer> hatchingRenderer(std::unique_ptr<Scene> scene) {
    auto r = makeRenderer();
    r->setCustomScene(std::move(scene));
    r->params().set("hatching.enabled", "true");
    r->params().set("hatching.ink", "0,0,0");
    r->params().set("hatching.paper", "1,1,1");
    return r;
}

double meanLuma(const Image& img, glm::ivec2 lo, glm::ivec2 hi) {
    double sum = 0.0;
    for (int y = lo.y; y < hi.y; ++y) {
        for (int x = lo.x; x < hi.x; ++x) {
            sum += luma(img, x, y);
        }
    }
    return sum / static_cast<double>((hi.x - lo.x) * (hi.y - lo.y));
}

/// The mean light of a grey window, in linear light [0, 1] (what the eye averages over strokes
/// too fine to see apart): each pixel's luma decoded from sRGB.
double meanLight(const Image& img, glm::ivec2 lo, glm::ivec2 hi) {
    double sum = 0.0;
    for (int y = lo.y; y < hi.y; ++y) {
        for (int x = lo.x; x < hi.x; ++x) {
            sum += pfx::texmath::srgbToLinear(luma(img, x, y) / 255.0f);
        }
    }
    return sum / static_cast<double>((hi.x - lo.x) * (hi.y - lo.y));
}

double lumaStdDevIn(const Image& img, glm::ivec2 lo, glm::ivec2 hi) {
    const double mean = meanLuma(img, lo, hi);
    double sum = 0.0;
    for (int y = lo.y; y < hi.y; ++y) {
        for (int x = lo.x; x < hi.x; ++x) {
            sum += (luma(img, x, y) - mean) * (luma(img, x, y) - mean);
        }
    }
    return std::sqrt(sum / static_cast<double>((hi.x - lo.x) * (hi.y - lo.y)));
}

using HatchingTest = GlTest;

TEST_F(HatchingTest, AKnownAngleShowsTheBlendOfTheTwoTonesTheWeightsPick) {
    const std::array<std::uint8_t, kHatchTones> greys = {235, 200, 160, 120, 80, 40};
    const auto dir = writeTones("uniform", greys);
    const CameraPose camera = lookAt({0.0f, 0.0f, 4.0f}, {0.0f, 0.0f, 0.0f});
    const auto centre = [&](float angle, const char* weights) {
        auto r = hatchingRenderer(tiltedQuad(angle));
        r->params().set("hatching.tones", dir.string());
        r->params().set("hatching.weights", weights);
        const Image img = renderImage(*r, kSize, camera);
        return meanLuma(img, kSize / 2 - 8, kSize / 2 + 8);
    };
    // Facing the camera: i = 5, the lightest tone alone.
    EXPECT_NEAR(centre(0.0f, "vertex"), greys[0], 2.0);
    // cos^4 = 0.5: i = 2.5, half tone 2 and half tone 3 (blended in linear light).
    const float angle = glm::degrees(std::acos(std::pow(0.5f, 0.25f)));
    const float blend =
        0.5f * srgbToLinear(greys[2] / 255.0f) + 0.5f * srgbToLinear(greys[3] / 255.0f);
    const double expected = 255.0 * linearToSrgb(blend);
    EXPECT_NEAR(centre(angle, "vertex"), expected, 2.5);
    EXPECT_NEAR(centre(angle, "fragment"), expected, 2.5);
    // cos^4 = 0.65: i = 3.25, three quarters of tone 2 and a quarter of tone 1.
    const float light = glm::degrees(std::acos(std::pow(0.65f, 0.25f)));
    const float lightBlend =
        0.75f * srgbToLinear(greys[2] / 255.0f) + 0.25f * srgbToLinear(greys[1] / 255.0f);
    EXPECT_NEAR(centre(light, "vertex"), 255.0 * linearToSrgb(lightBlend), 2.5);
    // cos^4 = 0.1: i = 0.5, half tone 5 and half tone 4.
    const float dark = glm::degrees(std::acos(std::pow(0.1f, 0.25f)));
    const float darkBlend =
        0.5f * srgbToLinear(greys[5] / 255.0f) + 0.5f * srgbToLinear(greys[4] / 255.0f);
    EXPECT_NEAR(centre(dark, "vertex"), 255.0 * linearToSrgb(darkBlend), 2.5);
}

TEST_F(HatchingTest, BrightnessFallsWithTheAngleToTheLight) {
    Material m;
    m.name = "paper";
    auto r = hatchingRenderer(singleMeshScene(meshgen::sphere(1.0f, 96, 48), m));
    const glm::vec3 eye{0.0f, 0.0f, 3.5f};
    const Image img = renderImage(*r, kSize, lookAt(eye, {0.0f, 0.0f, 0.0f}));
    // Each pixel's ray meets the sphere at a point whose normal's angle to the
    // light (the camera's axis, +Z) is known: bin the pixels by i = 5 cos^4.
    const float aspect = static_cast<float>(kSize.x) / static_cast<float>(kSize.y);
    const float tanHalf = std::tan(glm::radians(60.0f) * 0.5f); // camera.fov
    std::array<double, 5> sum{};
    std::array<int, 5> count{};
    for (int y = 0; y < kSize.y; ++y) {
        for (int x = 0; x < kSize.x; ++x) {
            const float ndcX = ((static_cast<float>(x) + 0.5f) / kSize.x * 2.0f - 1.0f);
            const float ndcY = 1.0f - (static_cast<float>(y) + 0.5f) / kSize.y * 2.0f;
            const glm::vec3 dir =
                glm::normalize(glm::vec3(ndcX * tanHalf * aspect, ndcY * tanHalf, -1.0f));
            const float b = glm::dot(eye, dir);
            const float disc = b * b - (glm::dot(eye, eye) - 1.0f);
            if (disc <= 0.0f) {
                continue;
            }
            const glm::vec3 n = glm::normalize(eye + dir * (-b - std::sqrt(disc)));
            const float i = 5.0f * std::pow(std::max(n.z, 0.0f), 4.0f);
            const int bin = std::min(static_cast<int>(i), 4);
            // Stay clear of the bins' edges, where per-vertex weights smear.
            if (std::abs(i - std::round(i)) < 0.15f) {
                continue;
            }
            sum[static_cast<std::size_t>(bin)] += luma(img, x, y);
            ++count[static_cast<std::size_t>(bin)];
        }
    }
    double previous = -1.0;
    for (int bin = 0; bin < 5; ++bin) {
        ASSERT_GT(count[static_cast<std::size_t>(bin)], 50) << "bin " << bin;
        const double mean =
            sum[static_cast<std::size_t>(bin)] / count[static_cast<std::size_t>(bin)];
        EXPECT_GT(mean, previous + 8.0)
            << "i in [" << bin << ", " << bin + 1 << "): not lighter than the bin below; "
            << saveForInspection(img, "hatching-sphere");
        previous = mean;
    }
}

TEST_F(HatchingTest, AFarViewKeepsTheToneAndTheStrokes) {
    const float angle = glm::degrees(std::acos(std::pow(0.5f, 0.25f))); // i = 2.5
    const auto measure = [&](const std::string& tones, float distance) {
        auto r = hatchingRenderer(tiltedQuad(angle));
        r->params().set("hatching.tones", tones);
        r->params().set("hatching.scale", "2");
        const Image img = renderImage(*r, kSize, lookAt({0.0f, 0.0f, distance}, {0, 0, 0}));
        // The quad's middle: 80% of its projected height, which is 6 m * cos(angle).
        const float tanHalf = std::tan(glm::radians(30.0f));
        const int half = static_cast<int>(0.4f * 6.0f * std::cos(glm::radians(angle)) /
                                          (distance * tanHalf) * kSize.y * 0.5f);
        // Near, the quad fills the frame: the window stops at the image's edges.
        const glm::ivec2 lo = glm::max(kSize / 2 - glm::ivec2(half), glm::ivec2(0));
        const glm::ivec2 hi = glm::min(kSize / 2 + glm::ivec2(half), kSize);
        return std::pair<double, double>{meanLight(img, lo, hi), lumaStdDevIn(img, lo, hi)};
    };
    const auto [nearMean, nearSpread] = measure("", 3.0f);
    const auto [farMean, farSpread] = measure("", 30.0f);
    // The levels are matched in linear light, where the GL filters them: near and far give
    // the same light. (Matched in stored sRGB values, the coarse levels' thin anti-aliased
    // strokes made far about 0.09 darker: 0.30 against 0.39.)
    EXPECT_NEAR(farMean, nearMean, 0.03)
        << "the tone changed with distance: near " << nearMean << ", far " << farMean;
    // The same level 0 loaded from files, its mipmaps filtered by the GL: at a
    // distance the strokes blur into grey; the drawn levels keep them.
    const auto [filteredMean, filteredSpread] = measure(writeGeneratedLevelZero().string(), 30.0f);
    EXPECT_GT(farSpread, filteredSpread * 1.25)
        << "drawn levels " << farSpread << ", filtered " << filteredSpread << " (mean "
        << filteredMean << "), near " << nearSpread;
}

TEST_F(HatchingTest, BrokenTilesDoNotRepeatAndKeepTheTone) {
    // A face-on quad (the lightest tone), the map one tile per metre and the camera where a
    // metre is exactly 64 pixels: without the improved mode the image repeats every 64
    // pixels; with it, it does not, and its mean light stays.
    const float distance =
        static_cast<float>(kSize.y) * 0.5f / (64.0f * std::tan(glm::radians(30.0f)));
    const auto render = [&](bool breakTiles) {
        auto r = hatchingRenderer(tiltedQuad(0.0f));
        r->params().set("hatching.scale", "1");
        r->params().set("hatching.weights", "fragment");
        r->params().set("hatching.break_tiles", breakTiles ? "true" : "false");
        return renderImage(*r, kSize, lookAt({0.0f, 0.0f, distance}, {0, 0, 0}));
    };
    const auto repeatDifference = [](const Image& img) {
        double sum = 0.0;
        int n = 0;
        for (int y = 32; y < 160; ++y) {
            for (int x = 32; x < 160; ++x) {
                sum += std::abs(luma(img, x, y) - luma(img, x + 64, y));
                ++n;
            }
        }
        return sum / n;
    };
    const Image tiled = render(false);
    const Image broken = render(true);
    const double tiledRepeat = repeatDifference(tiled);
    const double brokenRepeat = repeatDifference(broken);
    EXPECT_LT(tiledRepeat, 2.0) << "the plain map should repeat every tile";
    EXPECT_GT(brokenRepeat, 5.0 * std::max(tiledRepeat, 1.0))
        << "with hatching.break_tiles the tile still repeats: " << brokenRepeat << " against "
        << tiledRepeat;
    const double tiledLight = meanLight(tiled, {32, 32}, {224, 160});
    const double brokenLight = meanLight(broken, {32, 32}, {224, 160});
    EXPECT_NEAR(brokenLight, tiledLight, 0.03);
    EXPECT_GT(lumaStdDevIn(broken, {32, 32}, {224, 160}),
              0.9 * lumaStdDevIn(tiled, {32, 32}, {224, 160}))
        << "the blend washed the strokes out; repeat " << tiledRepeat << ", " << brokenRepeat;
}

TEST_F(HatchingTest, TheScenesLightsSetTheToneInTheImprovedMode) {
    Material m;
    m.name = "paper";
    const auto render = [&](const char* intensity) {
        auto r = hatchingRenderer(singleMeshScene(meshgen::grid({20.0f, 20.0f}, {20, 20}), m));
        r->params().set("hatching.light", "scene");
        r->params().set("light.position", "0,6,0");
        r->params().set("light.intensity", intensity);
        const Image img = renderImage(*r, kSize, lookAt({0.0f, 4.0f, 6.0f}, {0, 0, 0}));
        return meanLuma(img, {64, 100}, {192, 180});
    };
    const double lit = render("1");
    const double dark = render("0");
    EXPECT_GT(lit, dark + 40.0) << "lit " << lit << ", light off " << dark;
}

TEST_F(HatchingTest, TheOutlineInksTheSilhouette) {
    Material m;
    m.name = "paper";
    // A box face-on: its front face is fully lit (the lightest tone), so only
    // an outline can make its border dark.
    const auto render = [&](bool outline) {
        auto r = hatchingRenderer(singleMeshScene(meshgen::box({2.0f, 2.0f, 2.0f}), m));
        r->params().set("hatching.outline", outline ? "true" : "false");
        return renderImage(*r, kSize, lookAt({0.0f, 0.0f, 5.0f}, {0, 0, 0}));
    };
    const Image with = render(true);
    const Image without = render(false);
    // The face's left edge, halfway up: the darkest pixel within a few pixels of it.
    const float tanHalf = std::tan(glm::radians(30.0f));
    const int edge = static_cast<int>(kSize.x * 0.5f - 1.0f / (4.0f * tanHalf) * kSize.y * 0.5f);
    const auto darkest = [&](const Image& img) {
        float d = 255.0f;
        for (int x = edge - 3; x <= edge + 3; ++x) {
            d = std::min(d, luma(img, x, kSize.y / 2));
        }
        return d;
    };
    EXPECT_LT(darkest(with), 40.0f) << saveForInspection(with, "hatching-outline");
    EXPECT_GT(darkest(without), 120.0f) << saveForInspection(without, "hatching-no-outline");
}

TEST_F(HatchingTest, BadToneFilesAreRefusedAndTheLastGoodKept) {
    auto r = hatchingRenderer(tiltedQuad(0.0f));
    renderImage(*r, {64, 48}, lookAt({0, 0, 4}, {0, 0, 0}));
    try {
        // A file parameter is read when it is set: refused there, or by the frame.
        r->params().set("hatching.tones", "/no/such/tones");
        renderImage(*r, {64, 48}, lookAt({0, 0, 4}, {0, 0, 0}));
        FAIL() << "a missing tones directory was accepted";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("hatching.tones"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("/no/such/tones"), std::string::npos) << e.what();
    }
    EXPECT_EQ(r->params().require("hatching.tones").toString(), "");
    EXPECT_NO_THROW(renderImage(*r, {64, 48}, lookAt({0, 0, 4}, {0, 0, 0})));
}

} // namespace
} // namespace pfx::test
