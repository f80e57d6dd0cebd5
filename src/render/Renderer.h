#pragma once
/// The renderer: one scene, an explicit ordered pass list, the same code for
/// the window and for headless runs.
///
/// Each frame: upload the Frame and Lights blocks, run every enabled pass in
/// stage order (shadow maps, environment, simulation, G-buffer, AO, main,
/// post, present), each timed by its own GPU timer, and leave the final
/// 8-bit sRGB image in output(). Its one job is the pass list and the frame;
/// the lit scene (LitScene), the park (SceneCache), the lights (Lights), the
/// timings (FrameProfiler) and the targets' views (TargetInspector) are its
/// parts. The renderer owns the shared targets (scene colour and depth,
/// G-buffer, output); techniques own theirs.

#include "core/Image.h"
#include "core/Params.h"
#include "gl/Context.h"
#include "gl/Framebuffer.h"
#include "gl/ShaderLibrary.h"
#include "render/Effect.h"
#include "render/FrameContext.h"
#include "render/FrameProfiler.h"
#include "render/GpuMesh.h"
#include "render/LitScene.h"
#include "render/SceneCache.h"
#include "render/Settings.h"
#include "render/TargetInspector.h"
#include "render/Uniforms.h"

#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace pfx {

struct Preset;

/// What a Renderer does before its constructor returns.
enum class StartUp {
    Programs,        ///< builds its programs; the park waits for prepare() or render()
    ProgramsAndPark, ///< also makes the park of its settings (the defaults, or what the
                     ///< constructor's configure made of them) while the driver compiles
                     ///< them (the first frame's wait: the longer, not the sum)
};

/// Changes a Renderer's settings before it makes its park (the preset and --set a
/// command starts with, so that StartUp::ProgramsAndPark makes that park, not the
/// default one to throw away).
using ConfigureSettings = std::function<void(Settings&)>;

/// Where a Renderer's constructor spent its time (the benchmark's start-up report).
struct StartUpTimes {
    double programsMs = 0.0; ///< the programs: started, then waited for
    double parkMs = 0.0;     ///< of which the park and its textures (StartUp::ProgramsAndPark)
};

class Renderer {
public:
    /// `shaders` is where programs come from (embedded copy or a directory); `configure`,
    /// when given, runs once the techniques are set up, before the first frame's programs
    /// are chosen and the park is made.
    Renderer(gl::Context& context, std::shared_ptr<const gl::ShaderFiles> shaders,
             StartUp startUp = StartUp::Programs, const ConfigureSettings& configure = {});
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    Settings& settings() { return *m_settings; }
    const Settings& settings() const { return *m_settings; }
    ParamSet& params() { return m_settings->params(); }
    const ParamSet& params() const { return m_settings->params(); }
    /// Resets every parameter to its default, then applies the preset's.
    void applyPreset(const Preset& preset);

    /// Renders one frame into output(); throws UsageError when the size exceeds the GPU's limits.
    void render(const FrameInput& input);

    const gl::Texture2D& output() const { return m_targets.output; }
    glm::ivec2 size() const { return m_targets.size; }
    /// The last frame's output as an image, top row first (a read-back: not for the frame loop).
    Image readOutput() const;
    /// Copies output() to the window's framebuffer (the viewer).
    void blitOutputToDefault(glm::ivec2 windowSize) const;

    // The timings (FrameProfiler).
    const std::vector<PassStats>& passStats() const { return m_profiler.passStats(); }
    /// The enabled techniques' part timers (a span inside a pass), last results.
    std::vector<PassStats> partStats() const { return m_profiler.partStats(m_enabled); }
    const FrameStats& frameStats() const { return m_profiler.frameStats(); }
    /// Keeps up to `count` timer results per pass and part for the take*Samples() calls
    /// (the benchmark; 0, the default, keeps only the last result, which the stats show).
    void keepTimerSamples(std::size_t count) { m_profiler.keepSamples(count); }
    /// Every kept timer result per pass since the last call (the benchmark's samples).
    std::vector<std::pair<std::string, std::vector<double>>> takeTimerSamples() {
        return m_profiler.takePassSamples();
    }
    /// The same for every part timer (not to be added to the passes' sum).
    std::vector<std::pair<std::string, std::vector<double>>> takePartSamples() {
        return m_profiler.takePartSamples();
    }
    /// Waits for the GPU and all outstanding timer queries (the benchmark's end).
    void finishTimers() { m_profiler.finish(); }
    /// The full-screen passes that ran last frame and what they did (the limit reference).
    std::vector<std::pair<std::string, std::vector<FullscreenWork>>> fullscreenWork() const;
    /// The enabled techniques' figures for the benchmark (EffectSetup::addStat).
    std::vector<std::pair<std::string, double>> stats() const;
    /// Every technique's one-shot actions (the panel's buttons, the viewer's keys).
    const std::vector<EffectAction>& actions() const { return m_actions; }

    // The named render targets (TargetInspector).
    const std::vector<TargetDesc>& targets() const { return m_inspector.targets(); }
    const TargetDesc* findTarget(const std::string& name) const { return m_inspector.find(name); }
    /// Renders target `desc` (layer / cube face `layer`) as 8-bit colour into an image.
    Image viewTarget(const TargetDesc& desc, int layer) { return m_inspector.view(desc, layer); }
    /// Renders it into `dst` (the buffers panel); dst's size is kept.
    void viewTargetInto(const TargetDesc& desc, int layer, gl::Texture2D& dst) {
        m_inspector.viewInto(desc, layer, dst);
    }
    /// Writes every target: PNG views, raw float files for float targets, index.json.
    std::vector<std::filesystem::path> dumpTargets(const std::filesystem::path& dir) {
        return m_inspector.dump(dir);
    }

    gl::ShaderLibrary& shaders() { return m_shaders; }
    gl::Context& context() { return m_context; }
    const gl::Context& context() const { return m_context; }
    /// Builds the park (or uploads the custom scene) now if the settings changed.
    void prepare();
    const StartUpTimes& startUpTimes() const { return m_startUpTimes; }
    /// Replaces the park with `scene` (test scenes); scene.* settings stop applying.
    void setCustomScene(std::unique_ptr<Scene> scene);
    /// The scene being drawn; prepare() or render() builds it first.
    const Scene& scene();
    const GpuScene& gpuScene();
    /// How many times the park has been generated (a change of scene.* makes it again).
    int parksBuilt() const { return m_scene.parksBuilt(); }
    const LightsBlock& lights() const { return m_lightsData; }
    const FrameBlock& frame() const { return m_frameData; }
    /// Projection of the current camera settings at `size`.
    glm::mat4 projection(glm::ivec2 size) const;

    /// Every program the renderer's own passes may build (for the shader lint).
    static std::vector<gl::ProgramDesc> programs();

private:
    friend class EffectSetup;
    friend struct FrameContext;

    struct Pass {
        PassDesc desc;
    };

    void addPass(PassDesc desc);
    SceneView cameraView(const FrameInput& input) const;
    FrameBlock frameBlockFor(const SceneView& view) const;
    void updateUniforms(const FrameInput& input, const SceneView& camera);
    /// Which techniques are on (bit = index in the settings' list).
    void updateEnabled();
    /// A pass that makes the camera's image itself runs (the main pass then does not).
    bool cameraImageMade() const;
    /// A pass that reads the G-buffer runs (the G-buffer pass then fills it).
    bool gbufferRead() const;
    void drawLitScene(FrameContext& ctx, const SceneView& view);
    void gbufferPass(FrameContext& ctx);
    void mainPass(FrameContext& ctx);
    void presentPass(FrameContext& ctx);
    /// The start's dry run of the first frame's choices: every program the enabled passes'
    /// lit-scene views and the G-buffer will draw with is asked for (in the start's shader
    /// batch), by the same LitScene::plan the frame runs.
    void startFramePrograms();

    gl::Context& m_context;
    gl::ShaderLibrary m_shaders;
    std::unique_ptr<Settings> m_settings;
    SceneCache m_scene;
    LitScene m_lit;
    SharedTargets m_targets;
    FrameBlock m_frameData;
    LightsBlock m_lightsData;
    gl::UniformBlock<FrameBlock> m_frameBlock;
    gl::UniformBlock<LightsBlock> m_lightsBlock;
    gl::Buffer m_viewBlocks; ///< Frame blocks of the non-camera views, one slot each
    std::size_t m_viewStride = 0;
    int m_viewSlot = 0;          ///< next free slot this frame
    std::uint32_t m_enabled = 0; ///< bit i: technique i is on this frame
    std::array<MeshReplacement, 4> m_replacements{};
    std::size_t m_replacementCount = 0;

    std::vector<Pass> m_passes;
    const PassDesc* m_running = nullptr; ///< the pass in progress
    FrameProfiler m_profiler;
    TargetInspector m_inspector;
    StartUpTimes m_startUpTimes;
    bool m_storedAgain = false; ///< the programs stored again after the first frame
    std::vector<EffectAction> m_actions;
    std::vector<std::pair<int, std::function<void(FrameBlock&)>>> m_cameraAdjusts;
    struct Stat {
        int owner;
        std::string name;
        std::function<double()> value;
    };
    std::vector<Stat> m_stats;

    GpuMesh m_skyDome;
    gl::VertexArray m_emptyVao;
    const gl::Program* m_gbufferProgram = nullptr;
    const gl::Program* m_presentProgram = nullptr;
    gl::TextureUnit m_presentSource;
};

} // namespace pfx
