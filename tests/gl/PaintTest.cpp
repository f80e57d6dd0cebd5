// The dripping paint on the GPU (task 5):
// - with dt = 0 a step is an exact copy of its input (catches half-texel
//   shifts and flips of the quad or the image);
// - one step of a small known image equals the CPU twin's;
// - over many steps the paint's centroid and its lowest row move down the
//   wall, and nothing ever appears above the image's topmost paint;
// - a reset (the R action) restores the image exactly, and reset_every
//   starts the same run again;
// - bad image files are refused and the last good image kept;
// - the wall shows the paint colour.

#include "GlTestSupport.h"

#include "core/Error.h"
#include "effects/paint/PaintMath.h"
#include "render/Presets.h"
#include "render/Settings.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace pfx::test {
namespace {

/// Writes a grey PNG of `w` x `h`: `paint(x, y)` (y = image row, top first) in 0..255.
template <class F>
std::filesystem::path writeImage(const std::string& name, int w, int h, F paint) {
    const auto path = std::filesystem::temp_directory_path() / ("parkfx-paint-" + name + ".png");
    Image img(w, h, 1);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            img.at(x, y)[0] = static_cast<std::uint8_t>(paint(x, y));
        }
    }
    savePng(path, img);
    return path;
}

/// The image as the simulation holds it: 0..1, GL rows (row 0 = the image's bottom row).
paint::Grid asGrid(const std::filesystem::path& file) {
    const Image img = loadImage(file, 1, "test image");
    paint::Grid g(img.width, img.height);
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            g(x, img.height - 1 - y) = static_cast<float>(img.at(x, y)[0]) / 255.0f;
        }
    }
    return g;
}

paint::Grid readState(const Renderer& r, glm::ivec2 size) {
    const auto bytes = r.findTarget("paint.state")->texture()->read(0, GL_RED, GL_FLOAT);
    paint::Grid g(size.x, size.y);
    std::memcpy(g.values.data(), bytes.data(), g.values.size() * sizeof(float));
    return g;
}

Image readNoise(const Renderer& r) {
    const gl::Texture& t = *r.findTarget("paint.noise")->texture();
    const auto bytes = t.read(0, GL_RED, GL_UNSIGNED_BYTE);
    Image img(t.size().x, t.size().y, 1);
    std::memcpy(img.pixels.data(), bytes.data(), img.pixels.size());
    return img; // rows in GL order, as PaintMath expects
}

std::unique_ptr<Renderer> paintRenderer(const std::filesystem::path& image) {
    auto r = makeRenderer();
    r->params().set("scene.texture_size", "128");
    r->params().set("scene.trees", "0");
    r->params().set("scene.bushes", "0");
    r->params().set("paint.enabled", "true");
    r->params().set("paint.image", image.string());
    return r;
}

void frame(Renderer& r) {
    renderImage(r, {32, 24}, CameraPose{});
}

float maxDifference(const paint::Grid& a, const paint::Grid& b) {
    float d = 0.0f;
    for (std::size_t i = 0; i < a.values.size(); ++i) {
        d = std::max(d, std::abs(a.values[i] - b.values[i]));
    }
    return d;
}

using PaintTest = GlTest;

TEST_F(PaintTest, AStepWithZeroTimeIsAnExactCopy) {
    // Odd, non-square, every texel different from its neighbours: any shift or flip shows.
    const auto file =
        writeImage("copy", 37, 23, [](int x, int y) { return (x * 7 + y * 31) % 256; });
    auto r = paintRenderer(file);
    r->params().set("paint.speed", "0");
    for (int i = 0; i < 3; ++i) {
        frame(*r);
    }
    const paint::Grid original = asGrid(file);
    EXPECT_EQ(maxDifference(readState(*r, {37, 23}), original), 0.0f);
}

TEST_F(PaintTest, OneStepEqualsTheCpuTwin) {
    const auto file = writeImage("twin", 32, 24, [](int x, int y) {
        return ((x / 4 + y / 3) % 3 == 0) ? 255 : (x * 5) % 64;
    });
    auto r = paintRenderer(file);
    frame(*r);
    const Image noise = readNoise(*r);
    const float dt = 1.0f / 60.0f; // renderImage's step, speed 1
    const paint::Grid one = paint::step(asGrid(file), noise, 0.0f, dt);
    EXPECT_LT(maxDifference(readState(*r, {32, 24}), one), 0.01f);
    frame(*r);
    const paint::Grid two = paint::step(one, noise, dt, dt);
    EXPECT_LT(maxDifference(readState(*r, {32, 24}), two), 0.02f);
}

TEST_F(PaintTest, PaintRunsDownAndNeverUp) {
    // A band of paint across the upper part of the image (image rows 10..17).
    const auto file =
        writeImage("band", 48, 48, [](int, int y) { return y >= 10 && y < 18 ? 255 : 0; });
    auto r = paintRenderer(file);
    const auto stats = [](const paint::Grid& g) {
        double mass = 0.0;
        double moment = 0.0;
        int lowest = g.height;
        int highest = -1;
        for (int y = 0; y < g.height; ++y) {
            for (int x = 0; x < g.width; ++x) {
                const float v = g.at(x, y);
                mass += v;
                moment += static_cast<double>(v) * y;
                if (v > 0.05f) {
                    lowest = std::min(lowest, y);
                    highest = std::max(highest, y);
                }
            }
        }
        return std::tuple<double, int, int>{mass > 0 ? moment / mass : 0.0, lowest, highest};
    };
    const auto [startCentroid, startLowest, startHighest] = stats(asGrid(file));
    const int topRow = 47 - 10; // GL row of the image's topmost paint
    for (int i = 0; i < 40; ++i) {
        frame(*r);
        const paint::Grid g = readState(*r, {48, 48});
        for (int y = topRow + 1; y < 48; ++y) {
            for (int x = 0; x < 48; ++x) {
                ASSERT_EQ(g.at(x, y), 0.0f) << "paint above the image's paint at step " << i + 1;
            }
        }
    }
    const auto [centroid, lowest, highest] = stats(readState(*r, {48, 48}));
    EXPECT_LT(centroid, startCentroid - 3.0) << "the paint's centroid did not move down";
    EXPECT_LT(lowest, startLowest - 3) << "the paint's lowest row did not move down";
    (void)startHighest;
    (void)highest;
}

TEST_F(PaintTest, ResetRestoresTheImageExactly) {
    const auto file =
        writeImage("reset", 40, 30, [](int x, int y) { return (x + 2 * y) % 5 == 0 ? 255 : 0; });
    auto r = paintRenderer(file);
    for (int i = 0; i < 20; ++i) {
        frame(*r);
    }
    const paint::Grid original = asGrid(file);
    ASSERT_GT(maxDifference(readState(*r, {40, 30}), original), 0.1f) << "nothing moved";
    const auto& actions = r->actions();
    const auto reset = std::find_if(actions.begin(), actions.end(),
                                    [](const EffectAction& a) { return a.key == 'R'; });
    ASSERT_NE(reset, actions.end()) << "no action on R";
    EXPECT_EQ(reset->label, "reset paint");
    reset->run();
    r->params().set("paint.paused", "true");
    frame(*r);
    EXPECT_EQ(maxDifference(readState(*r, {40, 30}), original), 0.0f);
}

TEST_F(PaintTest, ResetEveryStartsTheSameRunAgain) {
    const auto file =
        writeImage("again", 32, 32, [](int x, int y) { return (x / 3 + y / 5) % 2 ? 255 : 0; });
    auto r = paintRenderer(file);
    r->params().set("paint.reset_every", "5");
    for (int i = 0; i < 5; ++i) {
        frame(*r);
    }
    const paint::Grid five = readState(*r, {32, 32});
    for (int i = 0; i < 5; ++i) {
        frame(*r);
    }
    EXPECT_EQ(maxDifference(readState(*r, {32, 32}), five), 0.0f);
    EXPECT_GT(maxDifference(five, asGrid(file)), 0.1f);
}

TEST_F(PaintTest, BadImagesAreRefusedAndTheLastGoodKept) {
    const auto good = writeImage("good", 16, 16, [](int x, int) { return x * 16; });
    auto r = paintRenderer(good);
    frame(*r);
    const auto notImage = std::filesystem::temp_directory_path() / "parkfx-paint-not-an-image.png";
    std::ofstream(notImage) << "not a png";
    const auto empty = std::filesystem::temp_directory_path() / "parkfx-paint-empty.png";
    std::ofstream{empty};
    for (const std::string& bad :
         {std::string("/no/such/paint.png"), notImage.string(), empty.string()}) {
        try {
            // A file parameter is read when it is set: refused there, or by the frame.
            r->params().set("paint.image", bad);
            frame(*r);
            FAIL() << "accepted " << bad;
        } catch (const UsageError& e) {
            EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("paint.image"), std::string::npos) << e.what();
        }
        EXPECT_EQ(r->params().require("paint.image").toString(), good.string());
        EXPECT_NO_THROW(frame(*r));
    }
}

TEST_F(PaintTest, TheWallShowsThePaintColour) {
    const Preset preset = findPreset("paint");
    const auto render = [&](bool enabled) {
        auto r = makeRenderer();
        r->applyPreset(preset);
        r->params().set("scene.texture_size", "128");
        r->params().set("paint.enabled", enabled ? "true" : "false");
        r->params().set("paint.paint_color", "0,0,1");
        return renderImage(*r, {256, 160}, *preset.camera, 1);
    };
    const Blob painted = findColor(render(true), {0, 0, 255}, 30);
    EXPECT_GT(painted.pixels, 150) << "no paint-coloured pixels on the wall";
    EXPECT_EQ(findColor(render(false), {0, 0, 255}, 30).pixels, 0);
}

} // namespace
} // namespace pfx::test
