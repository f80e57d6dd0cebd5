#pragma once
/// The interface of one technique, and the render-time context it sees.
///
/// An effect declares its parameters (describe), and in init() asks for its
/// programs, registers the passes it contributes at their stage of the pass
/// list and names the render targets the buffers panel may show. Adding a
/// technique means adding an Effect and one line in the registry; the viewer
/// and the command line read the registry and never change.

#include "core/Params.h"
#include "gl/Program.h"
#include "gl/Texture.h"

#include <glm/vec2.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace pfx::gl {
class GpuTimer;
}

namespace pfx {

class Renderer;
class Settings;
struct FrameContext;
struct FrameBlock;
struct MeshReplacement;
struct Scene;
struct SceneView;

namespace gl {
class ShaderLibrary;
struct GlInfo;
} // namespace gl

/// A timer of a part of a pass (GpuTimer::Kind::Part) and its name, e.g. "relief".
struct PartTimer {
    const char* name = "";
    gl::GpuTimer* timer = nullptr;
};

/// Stages of the ordered pass list (DESIGN "Rendering model").
enum class Stage {
    ShadowMaps = 10,
    Environment = 20,
    Simulation = 30,
    GBuffer = 40,
    AmbientOcclusion = 50,
    Main = 60,
    Post = 70,
    Present = 80,
};

/// What enabled effects add to the lit scene's shading program for one view:
/// variant #defines (string literals) that switch on their parts of
/// shaders/scene/phong.frag (shadows, ambient occlusion).
class SceneShading {
public:
    static constexpr int kMaxDefines = 8;
    void define(std::string_view literal);
    std::size_t count() const { return m_count; }
    std::string_view at(std::size_t i) const { return m_defines[i]; }
    /// Identifies the combination (hash of the defines in order).
    std::size_t key() const;

private:
    std::array<std::string_view, kMaxDefines> m_defines{};
    std::size_t m_count = 0;
};

/// Texel formats a full-screen pass reads or writes, as the benchmark's limit
/// reference measures them (fetch rate per read format, fill rate per target format).
/// The ...Linear ones are reads of that format through bilinear filtering (a
/// linear-filtered texture read with texture()), which on many GPUs take twice
/// a nearest read's time for 64-bit texels; as targets they are their format.
enum class TexelFormat { Rgba8, Rgba16F, Rg16F, Rg32F, R32F, R8, Rgba16FLinear, R32FLinear, Depth };

/// One full-screen draw of a pass, as the benchmark's limit reference counts it:
/// the fragments it shades, the format it writes, and the texture taps each fragment
/// makes per format it reads (the shader's fetches for the current parameters).
struct FullscreenWork {
    std::string what;  ///< "x blur", "ao"
    double pixels = 0; ///< fragments shaded
    TexelFormat target = TexelFormat::Rgba8;
    std::vector<std::pair<TexelFormat, double>> taps; ///< per fragment
};

/// One pass of the frame: run when enabled(), timed by its own GPU timer.
struct PassDesc {
    std::string name;
    Stage stage = Stage::Main;
    std::function<bool()> enabled;
    std::function<void(FrameContext&)> run;
    /// Full-screen passes: what their last run did, for the limit reference
    /// (empty function: not a full-screen pass). `size` is the frame's size.
    std::function<std::vector<FullscreenWork>(glm::ivec2 size)> work = {};
};

/// How a named render target is shown (buffers panel, --dump-targets).
enum class TargetChannels { Rgb, R, G, B, A, RG };

struct TargetDesc {
    std::string name;                ///< "scene.color", "shadows.moments"
    std::function<const gl::Texture*()> texture; ///< current texture (targets are re-created on resize)
    glm::vec2 range{0.0f, 1.0f};     ///< values mapped to black..white in the PNG view
    TargetChannels channels = TargetChannels::Rgb;
    bool linearColor = false;        ///< scene colour: sRGB-encode for display
    std::string note;                ///< what the values mean
};

/// What an effect may use while it sets itself up.
struct EffectSetup {
    gl::ShaderLibrary& shaders;
    const gl::GlInfo& glInfo;
    const Settings& settings; ///< every setting (effects may read the lights')
    std::function<void(PassDesc)> addPass;
    std::function<void(TargetDesc)> addTarget;
};

/// A one-shot command of an effect (a UI button, and a key in the viewer),
/// e.g. the paint simulation's reset on R.
struct EffectAction {
    std::string label;
    char key = 0; ///< 'R'; 0 for none
    std::function<void()> run;
};

class Effect {
public:
    virtual ~Effect() = default;
    /// Its parameter group and registry name, e.g. "dof".
    virtual std::string_view name() const = 0;
    virtual void describe(ParamBuilder& b) = 0;
    virtual void init(EffectSetup& setup) = 0;
    /// Whether the technique is on (its `<name>.enabled` parameter, usually).
    virtual bool enabled() const = 0;
    /// Called before the first frame and whenever the frame size changes.
    virtual void resize(glm::ivec2 /*size*/) {}
    virtual std::vector<EffectAction> actions() { return {}; }

    // Hooks into the lit scene, called only while enabled():

    /// At the start of every frame, before any pass: loads what the parameters name (a
    /// model file). A UsageError here stops the frame before anything is drawn.
    virtual void beginFrame(const Scene& /*scene*/) {}
    /// Scene tags whose instances this effect draws itself (the park's batches skip them).
    virtual std::uint32_t ownedTags() const { return 0; }
    /// Fills `out` and returns true when the effect shows another mesh in place of its
    /// owned instances: every pass that draws the scene then draws that mesh instead.
    virtual bool replacesOwnedMesh(MeshReplacement& /*out*/) const { return false; }
    /// Draws this effect's objects into a lit scene view (the camera, a cube face),
    /// after the park's opaque batches and before the sky.
    virtual void drawInScene(FrameContext& /*ctx*/, const SceneView& /*view*/) {}
    /// Draws its owned objects into the G-buffer (bound, with the camera's Frame
    /// block) and returns true; false leaves them to the G-buffer's plain program.
    virtual bool drawInGBuffer(FrameContext& /*ctx*/) { return false; }
    /// Draws its semi-transparent objects, after the sky (blended over everything opaque).
    virtual void drawTransparent(FrameContext& /*ctx*/, const SceneView& /*view*/) {}
    /// Adjusts the camera's Frame block (the fisheye lens sets its projection here).
    virtual void adjustCamera(FrameBlock& /*frame*/, glm::ivec2 /*size*/) const {}
    /// True when this effect makes the camera image itself (so the main pass is skipped).
    virtual bool replacesMainPass() const { return false; }
    /// True when this effect reads the G-buffer (the renderer then fills it each frame).
    virtual bool needsGBuffer() const { return false; }
    /// Adds shading variant defines for `view` (e.g. ambient occlusion only for the camera).
    virtual void shadeScene(SceneShading& /*shading*/, const SceneView& /*view*/) const {}
    /// Binds what those defines read (textures, uniform blocks) before the lit scene is drawn.
    virtual void bindShading(const SceneView& /*view*/) const {}
    /// A program that replaces the park's lit-scene program in every view (the
    /// pencil hatching), built with `shading`'s defines; nullptr keeps Phong.
    /// Its textures are bound in bindShading().
    virtual const gl::Program* sceneProgram(const SceneShading& /*shading*/) { return nullptr; }
    /// A program that replaces the sky dome's (same vertex stage); nullptr keeps the sky.
    virtual const gl::Program* skyProgram() { return nullptr; }
    // The start's program building: with the settings it starts with, the renderer
    // starts in its shader batch every program the first frame will draw with.
    /// Views other than the camera's in which this effect's passes draw the lit scene
    /// (their kind and fromCameraEye set: its cube faces).
    virtual void sceneViews(std::vector<SceneView>& /*views*/) const {}
    /// Starts the programs this effect draws the scene with under `shading` (its
    /// sceneProgram()'s, its own objects' lit ones); true when it replaces the park's lit
    /// program (sceneProgram() would not return nullptr).
    virtual bool startScenePrograms(const SceneShading& /*shading*/) { return false; }
    /// Starts the programs it fills the G-buffer with (called when the G-buffer is filled).
    virtual void startGBufferPrograms() {}
    /// Starts making, on threads of their own, what its first frame makes on the CPU (maps
    /// of its settings), so that they are made while the park is built; the frame that
    /// needs them waits for them, or makes its own if the settings changed meanwhile.
    virtual void startResources() {}
    /// Figures the benchmark reports beside the timings (e.g. pixels a pass covered).
    virtual std::vector<std::pair<std::string, double>> stats() const { return {}; }
    /// Timers of parts of a pass, shown under the passes and reported by the benchmark,
    /// not added to the frame's sum. Held by the effect (polled every frame, no allocation).
    virtual std::span<const PartTimer> partTimers() const { return {}; }
};

/// A registry entry: how to make the effect and every program variant it may
/// use (for the shader lint test, which runs without GL).
struct EffectInfo {
    std::string name;
    std::function<std::unique_ptr<Effect>()> create;
    std::function<std::vector<gl::ProgramDesc>()> programVariants;
};

/// Every technique of parkfx, in pass-list order (src/effects/Registry.cpp).
const std::vector<EffectInfo>& effectRegistry();

} // namespace pfx
