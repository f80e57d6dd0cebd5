// The renderer as a whole: reproducible images, no leaked GL objects on
// resize and re-creation, uniform blocks laid out as the C++ mirrors say,
// named targets dumped, minimised windows, GL errors counted.

#include "GlTestSupport.h"

#include "core/Error.h"
#include "effects/hatching/Hatching.h"
#include "effects/relief/Relief.h"
#include "render/Embedded.h"
#include "render/Presets.h"
#include "render/Uniforms.h"
#include "scene/Park.h"

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace pfx::test {
namespace {

constexpr glm::ivec2 kSmall{128, 96};

Image renderPark(int seed) {
    auto r = makeRenderer();
    r->applyPreset(findPreset("park"));
    r->params().set("scene.texture_size", "128");
    r->params().set("scene.seed", std::to_string(seed));
    return renderImage(*r, kSmall, *findPreset("park").camera);
}

using RendererTest = GlTest;

TEST_F(RendererTest, SameSeedGivesTheSameImage) {
    const Image a = renderPark(1);
    const Image b = renderPark(1);
    EXPECT_EQ(differingFraction(a, b), 0.0);
}

TEST_F(RendererTest, OtherSeedGivesAnotherPark) {
    const Image a = renderPark(1);
    const Image b = renderPark(2);
    EXPECT_GT(differingFraction(a, b, 8), 0.01) << saveForInspection(b, "park-seed2");
}

TEST_F(RendererTest, ResizeAndRecreateLeaveNoGlObjectsBehind) {
    const gl::LiveCounts before = gl::liveObjects();
    {
        auto r = makeRenderer();
        const CameraPose pose = *findPreset("park").camera;
        renderImage(*r, kSmall, pose);
        const gl::LiveCounts afterFirst = gl::liveObjects();
        EXPECT_GT(afterFirst.total(), before.total());
        renderImage(*r, {200, 100}, pose);
        renderImage(*r, {64, 64}, pose);
        renderImage(*r, kSmall, pose);
        EXPECT_EQ(gl::liveObjects(), afterFirst) << "resizing changed the number of live objects";
        r->params().set("scene.seed", "5"); // rebuilds the park's GPU scene
        renderImage(*r, kSmall, pose);
        EXPECT_EQ(gl::liveObjects(), afterFirst) << "rebuilding the park leaked";
    }
    const gl::LiveCounts after = gl::liveObjects();
    for (std::size_t i = 0; i < gl::kObjectTypeCount; ++i) {
        EXPECT_EQ(after.counts[i], before.counts[i])
            << gl::objectTypeName(static_cast<gl::ObjectType>(i)) << " objects leaked";
    }
}

TEST_F(RendererTest, MinimisedFrameDrawsNothingAndDoesNotThrow) {
    auto r = makeRenderer();
    FrameInput in;
    in.size = {0, 0};
    EXPECT_NO_THROW(r->render(in));
    EXPECT_EQ(r->size(), glm::ivec2(0));
    in.size = {0, 50};
    EXPECT_NO_THROW(r->render(in));
}

TEST_F(RendererTest, FrameSizeBeyondTheGpuLimitIsAUsageError) {
    auto r = makeRenderer();
    FrameInput in;
    in.size = {context().info().maxTargetSize() + 1, 16};
    EXPECT_THROW(r->render(in), UsageError);
}

/// Offsets the driver reports for the members of a block, by member name.
GLint offsetOf(GLuint program, const char* member) {
    GLuint index = GL_INVALID_INDEX;
    glGetUniformIndices(program, 1, &member, &index);
    if (index == GL_INVALID_INDEX) {
        return -1;
    }
    GLint offset = -1;
    glGetActiveUniformsiv(program, 1, &index, GL_UNIFORM_OFFSET, &offset);
    return offset;
}

TEST_F(RendererTest, UniformBlocksMatchTheirCppMirrors) {
    auto r = makeRenderer();
    const gl::Program& p = r->shaders().get(Renderer::programs()[0]); // phong
    const GLuint id = p.id();
    EXPECT_EQ(offsetOf(id, "uView"), static_cast<GLint>(offsetof(FrameBlock, view)));
    EXPECT_EQ(offsetOf(id, "uProj"), static_cast<GLint>(offsetof(FrameBlock, proj)));
    EXPECT_EQ(offsetOf(id, "uInvProj"), static_cast<GLint>(offsetof(FrameBlock, invProj)));
    EXPECT_EQ(offsetOf(id, "uCameraPos"), static_cast<GLint>(offsetof(FrameBlock, cameraPos)));
    EXPECT_EQ(offsetOf(id, "uProjection"), static_cast<GLint>(offsetof(FrameBlock, projection)));
    EXPECT_EQ(offsetOf(id, "uAmbient"), static_cast<GLint>(offsetof(LightsBlock, ambient)));
    EXPECT_EQ(offsetOf(id, "uSpotRange"), static_cast<GLint>(offsetof(LightsBlock, spotRange)));
    EXPECT_EQ(offsetOf(id, "uPointPosition[0]"),
              static_cast<GLint>(offsetof(LightsBlock, pointPosition)));
    EXPECT_EQ(offsetOf(id, "uPointColor[0]"),
              static_cast<GLint>(offsetof(LightsBlock, pointColor)));
    EXPECT_EQ(offsetOf(id, "uLightCounts"), static_cast<GLint>(offsetof(LightsBlock, counts)));
    EXPECT_EQ(offsetOf(id, "uMatAmbient"), static_cast<GLint>(offsetof(MaterialBlock, ambient)));
    EXPECT_EQ(offsetOf(id, "uMatTexture"), static_cast<GLint>(offsetof(MaterialBlock, texture)));

    // And the block sizes.
    const auto blockSize = [&](const char* name) {
        const GLuint b = glGetUniformBlockIndex(id, name);
        GLint size = 0;
        glGetActiveUniformBlockiv(id, b, GL_UNIFORM_BLOCK_DATA_SIZE, &size);
        return size;
    };
    EXPECT_EQ(blockSize("Frame"), static_cast<GLint>(sizeof(FrameBlock)));
    EXPECT_EQ(blockSize("Material"), static_cast<GLint>(sizeof(MaterialBlock)));
    // The sky's Lights block is the whole struct (phong may drop unused trailing members).
    const gl::Program& sky = r->shaders().get(Renderer::programs()[1]);
    const GLuint lb = glGetUniformBlockIndex(sky.id(), "Lights");
    GLint lightsSize = 0;
    glGetActiveUniformBlockiv(sky.id(), lb, GL_UNIFORM_BLOCK_DATA_SIZE, &lightsSize);
    EXPECT_EQ(lightsSize, static_cast<GLint>(sizeof(LightsBlock)));
}

TEST_F(RendererTest, DumpTargetsWritesEveryTargetWithRawFloats) {
    auto r = makeRenderer();
    renderImage(*r, kSmall, *findPreset("park").camera);
    const auto dir = std::filesystem::path("test-output") / "dump";
    std::filesystem::remove_all(dir);
    const auto files = r->dumpTargets(dir);
    for (const TargetDesc& t : r->targets()) {
        const gl::Texture* tex = t.texture();
        if (tex == nullptr || tex->id() == 0) {
            continue; // an effect that is off has not made its target
        }
        const bool layered = tex->target() != GL_TEXTURE_2D;
        EXPECT_TRUE(std::filesystem::exists(dir / (t.name + (layered ? "-0" : "") + ".png")))
            << t.name;
    }
    EXPECT_TRUE(std::filesystem::exists(dir / "scene.color.png"));
    // The HDR colour is float: its raw copy is a PFM of the frame's size.
    std::ifstream pfm(dir / "scene.color.pfm", std::ios::binary);
    ASSERT_TRUE(pfm.good());
    std::string magic;
    int w = 0;
    int h = 0;
    pfm >> magic >> w >> h;
    EXPECT_EQ(magic, "PF");
    EXPECT_EQ(w, kSmall.x);
    EXPECT_EQ(h, kSmall.y);
    EXPECT_TRUE(std::filesystem::exists(dir / "index.json"));
    const Image depth = loadImage(dir / "scene.depth.png", 4, "depth view");
    EXPECT_GT(lumaStdDev(depth), 5.0) << "the depth view is flat";
}

TEST_F(RendererTest, GlErrorsAreCounted) {
    ASSERT_TRUE(context().debug().installed()) << "llvmpipe has KHR_debug";
    glBindTexture(GL_TEXTURE_2D, 0xdeadbeef); // not a texture name: GL_INVALID_OPERATION
    context().debug().checkErrors();
    EXPECT_GE(context().debug().errorCount(), 1);
    context().debug().clear();
}

TEST_F(RendererTest, TimersReportEveryPass) {
    auto r = makeRenderer();
    r->keepTimerSamples(8);
    renderImage(*r, kSmall, *findPreset("park").camera, 3);
    r->finishTimers();
    const auto all = r->takeTimerSamples();
    double longest = 0.0;
    for (const auto& [passName, samples] : all) {
        const std::string& name = passName; // a lambda may not capture a structured binding
        const auto& stats = r->passStats();
        const auto it = std::find_if(stats.begin(), stats.end(),
                                     [&](const PassStats& p) { return p.name == name; });
        ASSERT_NE(it, stats.end());
        if (!it->ranLastFrame) {
            EXPECT_TRUE(samples.empty()) << name << " did not run but was timed";
            continue;
        }
        // Every frame's result, once the timers are finished (the park ran all three).
        EXPECT_EQ(samples.size(), 3u) << name;
        for (double ms : samples) {
            longest = std::max(longest, ms);
        }
    }
    EXPECT_GT(longest, 0.0) << "no pass took any GPU time: the timers measure nothing";
}

// StartUp::ProgramsAndPark makes the park inside the constructor, while the driver
// compiles (the viewer's and the commands' start); the default start leaves it for later.
TEST_F(RendererTest, StartingWithTheParkMakesItWhileTheProgramsCompile) {
    auto files = std::make_shared<gl::MemoryShaderFiles>(embeddedShaders(), "built-in shaders");
    const Renderer plain(context(), files);
    EXPECT_EQ(plain.startUpTimes().parkMs, 0.0);
    EXPECT_EQ(plain.parksBuilt(), 0);
    EXPECT_GT(plain.startUpTimes().programsMs, 0.0);

    Renderer r(context(), files, StartUp::ProgramsAndPark);
    const StartUpTimes times = r.startUpTimes();
    EXPECT_GT(times.parkMs, 0.0) << "the park was not made in the constructor";
    EXPECT_EQ(r.parksBuilt(), 1);
    EXPECT_EQ(r.scene().instances.size(), buildPark({}).instances.size())
        << "not the park of the default settings";
}

TEST_F(RendererTest, AConfiguredStartMakesTheParkOfItsSettings) {
    auto files = std::make_shared<gl::MemoryShaderFiles>(embeddedShaders(), "built-in shaders");
    Renderer r(context(), files, StartUp::ProgramsAndPark, [](Settings& s) {
        s.params().set("scene.trees", "5");
        s.params().set("scene.seed", "3");
    });
    EXPECT_EQ(r.settings().scene.trees, 5) << "the configure step was not kept";
    EXPECT_EQ(r.parksBuilt(), 1);
    ParkOptions options;
    options.seed = 3;
    options.trees = 5;
    ASSERT_NE(buildPark(options).instances.size(), buildPark({}).instances.size());
    EXPECT_EQ(r.scene().instances.size(), buildPark(options).instances.size())
        << "not the configured park";
    EXPECT_EQ(r.parksBuilt(), 1) << "the constructor made the default park, then this one";
}

/// A configured start of `preset` with `sets` (small surface textures), as `render` makes it.
std::unique_ptr<Renderer>
configuredStart(const Preset& preset,
                const std::vector<std::pair<std::string, std::string>>& sets) {
    auto files = std::make_shared<gl::MemoryShaderFiles>(embeddedShaders(), "built-in shaders");
    return std::make_unique<Renderer>(context(), files, StartUp::ProgramsAndPark, [&](Settings& s) {
        s.applyPreset(preset);
        s.params().set("scene.texture_size", "128");
        for (const auto& [key, value] : sets) {
            s.params().set(key, value);
        }
    });
}

/// A start with a preset (and sets) as `render` makes it, then its first frame.
struct StartCase {
    std::string preset;
    std::vector<std::pair<std::string, std::string>> sets;
};

void PrintTo(const StartCase& c, std::ostream* os) {
    *os << c.preset;
    for (const auto& [key, value] : c.sets) {
        *os << " " << key << "=" << value;
    }
}

class FirstFrameProgramsTest : public GlTest, public ::testing::WithParamInterface<StartCase> {};

// The start-up builds every program the first frame of its settings draws with (the
// scene-shading variants of the camera's view and of the effects' cube faces, the
// G-buffer's of the effects' objects), in its shader batch: the first frame builds none.
TEST_P(FirstFrameProgramsTest, TheStartBuildsTheProgramsOfTheFirstFrameAndNoOthers) {
    const StartCase& c = GetParam();
    const Preset& preset = findPreset(c.preset);
    auto r = configuredStart(preset, c.sets);
    const std::size_t started = r->shaders().size();
    renderImage(*r, {96, 64}, presetCamera(preset));
    EXPECT_EQ(r->shaders().size(), started) << "the first frame built programs of its own";
    // And none that the frame does not use: a plain start, then the settings, builds
    // the rest at the first frame (the plain start's own variants besides).
    auto late = makeRenderer(preset, c.sets);
    renderImage(*late, {96, 64}, presetCamera(preset));
    EXPECT_LE(started, late->shaders().size()) << "the start built programs nothing uses";
}

/// Every built-in preset, and the per-pixel lens's panorama (cube faces from the camera's
/// eye) with the AO through the lens, and the scene-lit hatching.
std::vector<StartCase> startCases() {
    std::vector<StartCase> cases;
    for (const Preset& p : builtinPresets()) {
        cases.push_back({p.name, {}});
    }
    cases.push_back({"all", {{"fisheye.mode", "pixel"}}});
    cases.push_back({"hatching",
                     {{"hatching.light", "scene"},
                      {"ssao.enabled", "true"},
                      {"ssao.view", "lit"},
                      {"shadows.enabled", "true"}}});
    return cases;
}

INSTANTIATE_TEST_SUITE_P(Presets, FirstFrameProgramsTest, ::testing::ValuesIn(startCases()),
                         [](const ::testing::TestParamInfo<StartCase>& test) {
                             std::string name =
                                 test.param.preset + "_" + std::to_string(test.index);
                             std::replace(name.begin(), name.end(), '-', '_');
                             return name;
                         });

template <typename E> const E& effectOf(Renderer& r) {
    for (const auto& e : r.settings().effects) {
        if (const auto* found = dynamic_cast<const E*>(e.get())) {
            return *found;
        }
    }
    throw std::logic_error("no such effect");
}

// The relief walls' and the hatching's procedural maps are made on threads while the park
// is built, and the first frame takes them: the same image as maps made at the first frame.
TEST_F(RendererTest, TheStartMakesTheFirstFramesMaps) {
    const std::vector<std::pair<std::string, std::string>> sets = {
        {"hatching.enabled", "true"}, {"relief.map_size", "128"}, {"hatching.map_size", "128"}};
    const Preset& preset = findPreset("relief");
    auto started = configuredStart(preset, sets);
    const Image a = renderImage(*started, kSmall, presetCamera(preset));
    EXPECT_EQ(effectOf<Relief>(*started).mapsFromStart(), 1);
    EXPECT_EQ(effectOf<Hatching>(*started).mapsFromStart(), 1);
    auto late = makeRenderer(preset, sets); // a plain start: the maps made at the first frame
    const Image b = renderImage(*late, kSmall, presetCamera(preset));
    EXPECT_EQ(effectOf<Relief>(*late).mapsFromStart(), 0);
    EXPECT_EQ(effectOf<Hatching>(*late).mapsFromStart(), 0);
    EXPECT_EQ(differingFraction(a, b), 0.0) << saveForInspection(a, "maps-from-start");
    // Settings changed after the start: the started maps are not the ones asked for.
    started->params().set("relief.map_size", "256");
    started->params().set("hatching.map_size", "256");
    late->params().set("relief.map_size", "256");
    late->params().set("hatching.map_size", "256");
    EXPECT_EQ(differingFraction(renderImage(*started, kSmall, presetCamera(preset)),
                                renderImage(*late, kSmall, presetCamera(preset))),
              0.0);
    auto changed = configuredStart(preset, sets);
    changed->params().set("relief.map_size", "256");
    changed->params().set("hatching.map_size", "256");
    const Image c = renderImage(*changed, kSmall, presetCamera(preset));
    EXPECT_EQ(effectOf<Relief>(*changed).mapsFromStart(), 0) << "maps of another size taken";
    EXPECT_EQ(effectOf<Hatching>(*changed).mapsFromStart(), 0) << "maps of another size taken";
    EXPECT_EQ(differingFraction(c, renderImage(*late, kSmall, presetCamera(preset))), 0.0);
}

TEST_F(RendererTest, ParkLooksLikeALitPark) {
    auto r = makeRenderer();
    r->applyPreset(findPreset("park"));
    r->params().set("scene.texture_size", "128");
    const Image img = renderImage(*r, {256, 192}, *findPreset("park").camera);
    // Sky at the top (blue dominant), lawn at the bottom (green dominant), detail in between.
    const std::uint8_t* sky = img.at(128, 4);
    const std::uint8_t* lawn = img.at(128, 186);
    EXPECT_GT(sky[2], sky[0]);
    EXPECT_GT(lawn[1], lawn[0]);
    EXPECT_GT(lawn[1], lawn[2]);
    EXPECT_GT(lumaStdDev(img), 20.0) << saveForInspection(img, "park");
}

} // namespace
} // namespace pfx::test
