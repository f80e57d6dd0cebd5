#pragma once
/// The renderer: one scene, an explicit ordered pass list, the same code for
/// the window and for headless runs.
///
/// Each frame: upload the Frame and Lights blocks, run every enabled pass in
/// stage order (shadow maps, environment, simulation, G-buffer, AO, main,
/// post, present), each timed by its own GPU timer, and leave the final
/// 8-bit sRGB image in output(). The renderer owns the shared targets (scene
/// colour and depth, output); effects own theirs.

#include "core/Camera.h"
#include "core/Image.h"
#include "core/Params.h"
#include "gl/Context.h"
#include "gl/Framebuffer.h"
#include "gl/GpuTimer.h"
#include "gl/ShaderLibrary.h"
#include "render/BaseSettings.h"
#include "render/ShadingVariants.h"
#include "render/Effect.h"
#include "render/GpuMesh.h"
#include "render/GpuScene.h"
#include "render/Settings.h"
#include "render/Uniforms.h"
#include "scene/Scene.h"

#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <unordered_map>
#include <string>
#include <vector>

namespace pfx {

struct Preset;

/// What the caller supplies for one frame.
struct FrameInput {
    glm::ivec2 size{0};           ///< 0 in either side (a minimised window): nothing is drawn
    CameraPose camera;
    double time = 0.0;            ///< animation time, s
    float dt = 1.0f / 60.0f;      ///< frame time, s (fixed in headless runs)
    std::optional<glm::ivec2> cursor; ///< pixel under the mouse, origin bottom-left
};

/// A view the lit scene is drawn for: the camera, or one face of a cube map.
struct SceneView {
    enum class Kind { Camera, CubeFace };
    Kind kind = Kind::Camera;
    glm::mat4 view{1.0f};
    glm::mat4 proj{1.0f};
    glm::vec3 eye{0.0f};
    glm::ivec2 size{0};
    glm::vec4 projection{0.0f};      ///< near, far, fisheye a, mode: as FrameBlock::projection
    std::uint32_t exclude = kTagNone; ///< tags left out (the glass object in its own cube map)
    /// A cube face seen from the camera's eye (the per-pixel fisheye's panorama): what it
    /// shows, the camera's image shows too, so screen-space results of the camera apply.
    bool fromCameraEye = false;

    /// Seen through the fisheye lens (no frustum; fine meshes needed).
    bool lens() const { return projection.w != 0.0f; }
};

/// The G-buffer of the camera view, filled when an enabled effect needs it.
struct GBuffer {
    gl::Texture2D distance; ///< R32F: distance |v| from the camera (m), read per pixel
    /// R32F: planar depth -z (m), filtered linearly: SSAO reads heights between pixels.
    /// Apart from the distance so that its many filtered reads fetch 4 bytes, not 8.
    gl::Texture2D planar;
    gl::Texture2D diffuse; ///< SRGB8_ALPHA8: diffuse colour (material times texture)
    gl::Texture2D normal;  ///< RGBA16F: view-space unit normal
    gl::Texture2D tangent; ///< RGBA16F: view-space unit tangent, w = handedness
    gl::Texture2D zbuffer; ///< DEPTH24 of the pass
    gl::Framebuffer fbo;
};

/// The shared targets every pass can use.
struct SharedTargets {
    glm::ivec2 size{0};
    gl::Texture2D color;  ///< linear HDR scene colour, RGBA16F
    gl::Texture2D depth;  ///< depth of the main pass, DEPTH24
    gl::Framebuffer sceneFbo;
    gl::Texture2D output; ///< the final image, RGBA8 sRGB-encoded
    gl::Framebuffer outputFbo;
    GBuffer gbuffer;
    /// What the present pass encodes: the scene colour, or a post pass's result
    /// (reset to &color every frame; post passes point it at their output).
    const gl::Texture2D* presentSource = nullptr;
};

/// What a pass sees while it runs.
struct FrameContext {
    Renderer& renderer;
    const FrameInput& input;
    const FrameBlock& frame;  ///< the camera's
    const SceneView& camera;
    const Scene& scene;
    const GpuScene& gpuScene;
    SharedTargets& targets;
    gl::ShaderLibrary& shaders;
    DrawCount draws;
    /// While a lit scene is drawn: the shading defines of that view (effects drawing
    /// into it pick matching variants of their own programs).
    const SceneShading* shading = nullptr;

    /// Draws the scene's batches accepted by `filter` with the program in use.
    void drawScene(const DrawFilter& filter);
    /// How `view` selects what it draws: the volume to cull with (its frustum, or for
    /// the fisheye lens, no frustum, the cone of its widest angle cut by the far plane;
    /// none when render.culling is off) and the view to pick levels of detail for
    /// (none when render.lod is off).
    ViewSelection viewSelection(const SceneView& view) const;
    /// The same for a light's view-projection onto a shadow map of `size` texels.
    ViewSelection viewSelection(const glm::mat4& viewProj, glm::ivec2 size) const;
    /// The lit scene (park, effects' objects, sky) for `view` into the bound framebuffer.
    void drawLitScene(const SceneView& view);
    /// The sky dome with the sky program (into whatever framebuffer is bound).
    void drawSky();
    /// One triangle over the viewport (common/fullscreen.vert).
    void drawFullscreen();
    /// A 4-vertex triangle strip for a shader that makes the quad's corners from
    /// gl_VertexID (paint/quad.vert), no vertex buffer.
    void drawQuad();
};

struct PassStats {
    std::string name;
    Stage stage = Stage::Main;
    bool ranLastFrame = false;
    std::optional<double> gpuMs; ///< most recent timer result
};

struct FrameStats {
    double cpuMs = 0.0;
    int drawCalls = 0;
    int instancesDrawn = 0; ///< scene instances drawn, every view of the frame
    int instancesCulled = 0; ///< left out by culling
    long long triangles = 0; ///< scene triangles drawn, every view of the frame
    std::uint64_t frameIndex = 0;
};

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
    /// when given, runs once the programs are started, before the park is made.
    Renderer(gl::Context& context, std::shared_ptr<const gl::ShaderFiles> shaders,
             StartUp startUp = StartUp::Programs, const ConfigureSettings& configure = {});
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    Settings& settings() { return *m_settings; }
    ParamSet& params() { return m_settings->params(); }
    const ParamSet& params() const { return m_settings->params(); }
    /// Resets every parameter to its default, then applies the preset's.
    void applyPreset(const Preset& preset) { m_settings->applyPreset(preset); }

    /// Renders one frame into output(); throws UsageError when the size exceeds the GPU's limits.
    void render(const FrameInput& input);

    const gl::Texture2D& output() const { return m_targets.output; }
    glm::ivec2 size() const { return m_targets.size; }
    /// The last frame's output as an image, top row first (a read-back: not for the frame loop).
    Image readOutput() const;

    const std::vector<PassStats>& passStats() const { return m_passStats; }
    /// The enabled effects' part timers (a span inside a pass), last results.
    std::vector<PassStats> partStats() const;
    const FrameStats& frameStats() const { return m_frameStats; }
    /// Keeps up to `count` timer results per pass and part for the take*Samples() calls
    /// (the benchmark; 0, the default, keeps only the last result, which the stats show).
    void keepTimerSamples(std::size_t count);
    /// Every kept timer result per pass since the last call (the benchmark's samples).
    std::vector<std::pair<std::string, std::vector<double>>> takeTimerSamples();
    /// The same for every effect's part timers (not to be added to the passes' sum).
    std::vector<std::pair<std::string, std::vector<double>>> takePartSamples();
    /// The full-screen passes that ran last frame and what they did (the limit reference).
    std::vector<std::pair<std::string, std::vector<FullscreenWork>>> fullscreenWork() const;
    /// Copies output() to the window's framebuffer (the viewer).
    void blitOutputToDefault(glm::ivec2 windowSize) const;
    /// Waits for the GPU and all outstanding timer queries (the benchmark's end).
    void finishTimers();

    const std::vector<TargetDesc>& targets() const { return m_targetDescs; }
    const TargetDesc* findTarget(const std::string& name) const;
    /// Renders target `desc` (layer / cube face `layer`) as 8-bit colour into an image.
    Image viewTarget(const TargetDesc& desc, int layer);
    /// Renders it into `dst` (the buffers panel); dst's size is kept.
    void viewTargetInto(const TargetDesc& desc, int layer, gl::Texture2D& dst);
    /// Writes every target: PNG views, raw float files for float targets, index.json.
    std::vector<std::filesystem::path> dumpTargets(const std::filesystem::path& dir);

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
    int parksBuilt() const { return m_parksBuilt; }
    const LightsBlock& lights() const { return m_lightsData; }
    const FrameBlock& frame() const { return m_frameData; }
    const GpuMesh& skyDome() const { return m_skyDome; }
    const gl::Program& skyProgram() const { return *m_skyProgram; }
    /// The sky's program this frame: an enabled effect's replacement, else skyProgram().
    const gl::Program& activeSkyProgram() const;
    const gl::VertexArray& emptyVao() const { return m_emptyVao; }
    /// Projection of the current camera settings at `size`.
    glm::mat4 projection(glm::ivec2 size) const;

    /// Draws the lit scene for `view` into the bound framebuffer (which the caller cleared):
    /// the park's batches (less the tags enabled effects own and view.exclude), each
    /// enabled effect's drawInScene(), the sky. Views other than the camera get their
    /// own Frame block for the call.
    void drawLitScene(FrameContext& ctx, const SceneView& view);
    /// The Frame block of `view` at the current frame's time.
    FrameBlock frameBlockFor(const SceneView& view) const;
    /// Effects enabled this frame.
    const std::vector<Effect*>& enabledEffects() const { return m_enabled; }
    /// What the enabled effects show in place of their owned meshes this frame.
    std::span<const MeshReplacement> meshReplacements() const {
        return {m_replacements.data(), m_replacementCount};
    }

    /// Every program variant of the base renderer (for the shader lint).
    static std::vector<gl::ProgramDesc> programVariants();
    /// The lit scene's program with shading variant `defines` (effects list theirs).
    static gl::ProgramDesc sceneProgramDesc(const std::vector<std::string>& defines = {});
    /// The texture units of the lit scene's shading (surfaces, AO, shadow maps), for
    /// effects whose programs draw into the lit scene and read the same shading.
    static std::vector<std::pair<std::string, int>> sceneSamplers();

private:
    struct Pass {
        PassDesc desc;
        std::unique_ptr<gl::GpuTimer> timer;
    };

    void rebuildSceneIfNeeded();
    void resizeTargets(glm::ivec2 size);
    SceneView cameraView(const FrameInput& input) const;
    void updateUniforms(const FrameInput& input, const SceneView& camera);
    void mainPass(FrameContext& ctx);
    void gbufferPass(FrameContext& ctx);
    void allocateGBuffer(glm::ivec2 size);
    const gl::Program& sceneProgramFor(const SceneShading& shading);
    /// In the start-up's shader batch: the lit-scene programs (and the G-buffer's of the
    /// effects' own objects) that the enabled effects' views will use, as the frame picks
    /// them, so that the first frame builds none.
    void startFramePrograms();
    void presentPass(FrameContext& ctx);
    void addPass(PassDesc desc);

    gl::Context& m_context;
    gl::ShaderLibrary m_shaders;
    std::unique_ptr<Settings> m_settings;

    std::unique_ptr<Scene> m_scene;
    std::unique_ptr<GpuScene> m_gpuScene;
    bool m_customScene = false;
    SceneSettings m_builtScene{-1, -1, -1, -1};
    int m_parksBuilt = 0;
    gl::Texture2DArray m_surfaces;
    int m_surfaceSide = 0;
    float m_surfaceAnisotropy = 0.0f;
    GpuMesh m_skyDome;
    gl::VertexArray m_emptyVao;

    SharedTargets m_targets;
    std::vector<TargetDesc> m_targetDescs;
    FrameBlock m_frameData;
    LightsBlock m_lightsData;
    gl::UniformBlock<FrameBlock> m_frameBlock;
    gl::UniformBlock<LightsBlock> m_lightsBlock;
    gl::Buffer m_viewBlocks;       ///< Frame blocks of the non-camera views, one slot each
    std::size_t m_viewStride = 0;
    int m_viewSlot = 0;            ///< next free slot this frame
    std::vector<Effect*> m_enabled;
    std::uint32_t m_ownedTags = 0;
    /// The enabled effects' replacements of their owned meshes this frame.
    std::array<MeshReplacement, 4> m_replacements{};
    std::size_t m_replacementCount = 0;

    std::vector<Pass> m_passes;
    std::size_t m_keptSamples = 0; ///< keepTimerSamples()
    std::vector<PassStats> m_passStats;
    FrameStats m_frameStats;
    StartUpTimes m_startUpTimes;

    gl::Framebuffer m_viewFbo;
    gl::Sampler m_viewSampler; ///< reads depth targets as values, whatever their compare mode

    // The base programs, resolved once (references stay valid across reloads).
    const gl::Program* m_sceneProgram = nullptr;
    const gl::Program* m_gbufferProgram = nullptr;
    ShadingVariants m_sceneVariants;
    const gl::Program* m_skyProgram = nullptr;
    const gl::Program* m_presentProgram = nullptr;
    const gl::Program* m_viewProgram = nullptr;
};

} // namespace pfx
