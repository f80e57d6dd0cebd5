#pragma once
/// The lit scene: the park shaded by its lights, the objects techniques draw
/// into it, and the sky, drawn for one view at a time (the camera, a cube
/// face). Techniques add to it as data (render/Effect.h's EffectSetup):
///
/// - a ShadingPart: a #define for the lit programs of the views it applies to,
///   with the textures and uniform blocks those defines read (the shadow maps,
///   the ambient occlusion);
/// - a SceneObject: park instances it draws itself with its own program (the
///   glass, the paint wall, the relief walls), opaque, transparent or into the
///   G-buffer, or a mesh shown in their place in every pass;
/// - a ParkShading: a program that shades the park and the sky instead of
///   Phong (the pencil hatching).
///
/// plan() makes every choice of a view (defines, programs) without drawing; the
/// frame draws what it chose, and the renderer's start runs it for the views of
/// its first frame, so the programs that frame needs are built in the start's
/// batch by the same code.
///
/// Texture units: every program drawn in the lit scene starts its sampler list
/// with the scene's (programDesc()), the surfaces' and each registered shading
/// option's, so they read the same units; its own samplers follow.

#include "gl/Buffer.h"
#include "gl/Program.h"
#include "gl/Texture.h"
#include "render/GpuScene.h"
#include "render/Pass.h"

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace pfx {

class GpuMesh;
struct EffectInfo;
struct FrameContext;
struct SceneView;

namespace gl {
class ShaderLibrary;
}

/// One way a technique may shade the lit scene, known without a GL context (the
/// registry lists them, the shader lint compiles every combination): the define it
/// adds to the lit programs and the sampler uniforms and uniform blocks it binds.
struct ShadingOption {
    std::string define;                ///< "SHADOWS"
    std::vector<std::string> samplers; ///< "uSpotDepth", ...
    std::vector<std::string> blocks;   ///< "Shadow"
};

/// A texture a shading part binds, with the sampler object it is read through (none:
/// the texture's own sampling).
struct SceneTexture {
    std::function<const gl::Texture&()> texture;
    const gl::Sampler* sampler = nullptr;
};

/// One ShadingOption of a technique, as its instance fills it.
struct ShadingPart {
    std::string define; ///< which of the technique's options
    /// Whether it shades `view` this frame (its technique is on).
    std::function<bool(const SceneView&)> applies;
    std::vector<SceneTexture> textures;    ///< one per sampler of the option, in order
    std::vector<const gl::Buffer*> blocks; ///< one per block of the option, in order
};

/// A program of the lit scene, chosen per view: `desc(variant)` for the variant the
/// parameters ask for; a desc with `shaded` set gets the view's shading defines
/// appended. Each combination is built once.
struct ShadedProgram {
    std::function<gl::ProgramDesc(int variant)> desc;
    std::function<int()> variant = [] { return 0; };
    explicit operator bool() const { return static_cast<bool>(desc); }
};

/// What an object's draw gets: the frame, the view, and its program (in use).
struct ObjectDraw {
    FrameContext& ctx;
    const SceneView& view;
    const gl::Program& program;
};

/// Park instances a technique draws itself (by their tags), or a mesh it shows in their
/// place in every pass that draws the scene.
struct SceneObject {
    std::uint32_t tags = 0; ///< the instances (the park's batches leave them out)
    ShadedProgram program;  ///< its program in the lit scene (empty: it has no draw)
    /// Opaque, after the park's batches; not in a view whose `exclude` has its tags.
    std::function<void(const ObjectDraw&)> draw;
    /// Semi-transparent parts, after the sky, with the same program.
    std::function<void(const ObjectDraw&)> drawTransparent = {};
    /// Into the G-buffer with its own program; empty: the G-buffer's program draws them.
    ShadedProgram gbufferProgram = {};
    std::function<void(const ObjectDraw&)> drawGBuffer = {};
    /// Fills `out` and returns true when a mesh stands for the instances this frame.
    std::function<bool(MeshReplacement& out)> replacement = {};
};

/// A program that shades the park's batches (and one the sky) instead of Phong.
struct ParkShading {
    ShadedProgram program;
    std::function<void(const gl::Program&)> use; ///< sets its uniforms and textures
    ShadedProgram sky = {};                      ///< empty: the sky's own program
    std::function<void(const gl::Program&)> useSky = {};
    /// The tags of the batches it shades this frame: 0 (or empty) the whole park and the
    /// sky; else only those batches, the rest and the sky drawn with the default programs.
    std::function<std::uint32_t()> only = {};
};

/// The shading defines of one view, in the order of the shading parts.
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

class LitScene {
public:
    static constexpr int kMaxObjects = 8;
    static constexpr int kMaxParts = 16;

    /// The lit scene's samplers: "uSurfaces", then every registered technique's shading
    /// options' in registry order (samplersOf the registry, made once).
    static const std::vector<std::string>& samplers();
    /// The same for `techniques`; throws RuntimeError naming both when two claim one name.
    static std::vector<std::string> samplersOf(const std::vector<EffectInfo>& techniques);
    /// A program drawn in the lit scene: the scene's samplers come first.
    static gl::ProgramDesc programDesc(std::string name, std::string vertex, std::string fragment);
    /// An object's program: in the lit scene shaded as its view, or (`gbuffer`) with the
    /// GBUFFER define, writing the G-buffer's targets.
    static gl::ProgramDesc objectProgramDesc(std::string name, std::string vertex,
                                             std::string fragment, bool gbuffer);
    /// The unit of the park's surface textures in such programs.
    static gl::TextureUnit surfacesUnit();

    /// `park` and `sky`: the programs of the park's batches and of the sky dome unless a
    /// ParkShading replaces them.
    LitScene(gl::ShaderLibrary& shaders, ShadedProgram park, ShadedProgram sky);

    /// Registrations of technique `owner` (its index; bit `owner` of the masks below).
    void addShading(int owner, const ShadingOption& option, ShadingPart part);
    void addObject(int owner, SceneObject object);
    void setParkShading(int owner, ParkShading shading);

    /// Every choice of drawing one view.
    struct Plan {
        SceneShading shading;
        std::uint32_t parts = 0; ///< bit i: shading part i applies
        const gl::Program* park = nullptr;
        const ParkShading* parkShading = nullptr; ///< null: the default programs
        /// With a ParkShading for some tags only: its program, and those tags (which
        /// `park` then leaves out).
        const gl::Program* parkShaded = nullptr;
        std::uint32_t parkShadedTags = 0;
        const gl::Program* sky = nullptr;
        std::array<const gl::Program*, kMaxObjects> objects{}; ///< null: not drawn
        std::uint32_t exclude = 0; ///< tags the park's batches leave out
    };
    /// The choices for `view` with the techniques of `enabled` on; builds (or, in a
    /// shader batch, starts) the programs it has not built yet.
    Plan plan(const SceneView& view, std::uint32_t enabled);
    /// The G-buffer's choices: per object its own program (null: the G-buffer's draws it).
    struct GBufferPlan {
        std::array<const gl::Program*, kMaxObjects> objects{};
        std::uint32_t exclude = 0;
    };
    GBufferPlan planGBuffer(std::uint32_t enabled);

    /// Draws `view` as `plan` chose into the bound framebuffer (the view's Frame block,
    /// the surfaces and the pass's state set): the park's batches, the objects, the sky
    /// dome `sky`, the objects' transparent parts.
    void draw(FrameContext& ctx, const SceneView& view, const Plan& plan, const GpuMesh& sky);
    /// Draws the camera's view into the bound G-buffer: the objects with their programs,
    /// then the park's batches with `program`.
    void drawGBuffer(FrameContext& ctx, const GBufferPlan& plan, const gl::Program& program);
    const std::vector<SceneObject>& objects() const { return m_objects; }
    /// The meshes the enabled objects show in place of their instances; returns the count.
    std::size_t replacements(std::uint32_t enabled, std::span<MeshReplacement> out) const;

private:
    struct Part {
        int owner;
        ShadingPart part;
        std::vector<gl::TextureUnit> units;
        std::vector<GLuint> blockBindings;
    };
    struct Key {
        int program;
        int variant;
        std::size_t shading;
        bool operator==(const Key&) const = default;
    };
    struct KeyHash {
        std::size_t operator()(const Key& k) const;
    };
    /// Binds the scene's textures and blocks the plan's shading parts read.
    void bindShading(const Plan& plan) const;
    /// Registers a program choice and returns its index.
    int addProgram(ShadedProgram program);
    const gl::Program* resolve(int program, const SceneShading& shading);

    gl::ShaderLibrary& m_shaders;
    std::vector<Part> m_parts;
    std::vector<SceneObject> m_objects;
    std::vector<int> m_objectOwners;
    std::vector<int> m_objectPrograms;        ///< index into m_programs, -1: none
    std::vector<int> m_objectGBufferPrograms; ///< index into m_programs, -1: none
    std::unique_ptr<ParkShading> m_parkShading;
    int m_parkShadingOwner = -1;
    int m_parkShadingProgram = -1;
    int m_parkShadingSky = -1;
    std::vector<ShadedProgram> m_programs; ///< 0: the park's, 1: the sky's
    std::unordered_map<Key, const gl::Program*, KeyHash> m_built;
};

} // namespace pfx
