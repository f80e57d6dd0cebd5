#pragma once
/// The interface of one technique.
///
/// A technique declares its parameters (describe) and, in init(), everything
/// else as data through EffectSetup: its passes at their stages of the pass
/// list (render/Pass.h), its named render targets, what it adds to the lit
/// scene (render/LitScene.h: shading defines with their textures and blocks,
/// objects it draws, a replacement of the park's shading), its one-shot
/// actions, part timers and figures for the benchmark. The renderer reads the
/// data; the viewer and the command line read the registry and never change.
/// docs/architecture.md, "How to add a technique", walks through one.

#include "core/Params.h"
#include "render/LitScene.h"
#include "render/Pass.h"

#include <glm/vec2.hpp>

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace pfx {

class Renderer;
class Settings;
class TextureCache;
struct EffectInfo;
struct FrameBlock;
struct Scene;

namespace gl {
class GpuTimer;
class ShaderLibrary;
struct GlInfo;
} // namespace gl

/// A one-shot command of a technique (a button in the panel, and a key in the
/// viewer), e.g. the paint simulation's reset on R.
struct EffectAction {
    std::string label;
    char key = 0; ///< 'R'; 0 for none
    std::function<void()> run;
};

/// What a technique may use and declare while it sets itself up (Effect::init). Made by
/// the renderer for each technique in turn; what it declares counts while that
/// technique is on.
class EffectSetup {
public:
    EffectSetup(Renderer& renderer, int owner, const EffectInfo& info)
        : m_renderer(renderer), m_owner(owner), m_info(info) {}

    gl::ShaderLibrary& shaders();
    const gl::GlInfo& glInfo() const;
    /// Where the CPU-made maps are read from or stored (scene/CachedMaps.h); null for none.
    TextureCache* textureCache() const;
    /// Every setting (techniques may read the lights' and the scene's).
    const Settings& settings() const;
    /// The binding point of a uniform block one of its ShadingOptions declares.
    GLuint blockBinding(std::string_view block) const;

    void addPass(PassDesc pass);
    void addTarget(TargetDesc target);
    void addAction(EffectAction action);
    /// A timer of a part of a pass ("paint.step"), held by the renderer: shown under the
    /// passes and reported by the benchmark, not added to the frame's sum.
    gl::GpuTimer& addPartTimer(std::string name);
    /// A figure the benchmark reports beside the timings ("relief.covered_pixels").
    void addStat(std::string name, std::function<double()> value);
    /// Changes the camera's Frame block before the frame uploads it (the fisheye lens).
    void adjustCamera(std::function<void(FrameBlock&)> adjust);

    /// The lit scene (render/LitScene.h). A shading part's define names one of the
    /// technique's ShadingOptions (its registry entry lists them).
    void addShading(ShadingPart part);
    void addObject(SceneObject object);
    void replaceParkShading(ParkShading shading);

private:
    Renderer& m_renderer;
    int m_owner;
    const EffectInfo& m_info;
};

class Effect {
public:
    virtual ~Effect() = default;
    /// Its parameter group and registry name, e.g. "dof".
    virtual std::string_view name() const = 0;
    virtual void describe(ParamBuilder& b) = 0;
    /// Makes its GL objects and programs and declares its passes and the rest.
    virtual void init(EffectSetup& setup) = 0;
    /// Whether the technique is on (its `<name>.enabled` parameter, usually): its passes'
    /// lit-scene parts, objects and timers count only then.
    virtual bool enabled() const = 0;
    /// Before the first frame and whenever the frame size changes.
    virtual void resize(glm::ivec2 /*size*/) {}
    /// At the start of every frame it is on, before any pass: loads what the parameters
    /// name (a model file). A UsageError here stops the frame before anything is drawn.
    virtual void beginFrame(const Scene& /*scene*/) {}
    /// Starts making, on threads of their own, what its first frame makes on the CPU (maps
    /// of its settings), so that they are made while the park is built; the frame that
    /// needs them waits for them, or makes its own if the settings changed meanwhile.
    virtual void startResources() {}
};

/// A registry entry: how to make the technique, and what is known of it without a GL
/// context: every program it may build (the shader lint compiles each, those with
/// `shaded` set with every combination of the lit scene's shading defines) and the ways
/// it may shade the lit scene.
struct EffectInfo {
    std::string name;
    std::function<std::unique_ptr<Effect>()> create;
    std::function<std::vector<gl::ProgramDesc>()> programs;
    std::vector<ShadingOption> shading;
};

/// The entry of technique E: E::programs() and, where E has one, E::shadingOptions().
template <class E> EffectInfo effectEntry(std::string name) {
    EffectInfo info{std::move(name), [] { return std::make_unique<E>(); }, &E::programs, {}};
    if constexpr (requires { E::shadingOptions(); }) {
        info.shading = E::shadingOptions();
    }
    return info;
}

/// Every technique of parkfx, in pass-list order (src/effects/Registry.cpp).
const std::vector<EffectInfo>& effectRegistry();

} // namespace pfx
