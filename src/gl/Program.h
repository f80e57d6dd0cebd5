#pragma once
/// Linked GLSL programs built from a ProgramDesc.
///
/// OpenGL 3.3 has no layout(binding=): after linking, uniform blocks are bound
/// by name to the binding points a BlockBindings table gives them, and every
/// sampler reads the texture unit of its place in the desc's sampler list (a
/// sampler missing from the desc is an error, so none silently reads unit 0).
/// Plain uniforms are looked up once after linking and set through typed
/// handles (Uniform<T>) that a desc hands out as each name is added, so there
/// is one list per program and no order to keep in step.

#include "gl/Object.h"
#include "gl/ShaderSource.h"
#include "gl/TextureUnit.h"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace pfx::gl {

class ProgramCache;

/// A plain uniform of GLSL type T (float, int, glm vectors and matrices), by its place
/// in the desc's uniform list.
template <class T> struct Uniform {
    Uniform() = default;
    /// Adds uniform `name` to `desc` (throws if it is there already) and takes its place.
    Uniform(ProgramDesc& desc, std::string_view name);
    int slot = -1;
};

struct ProgramDesc {
    ProgramDesc() = default;
    ProgramDesc(std::string programName, std::string vertexPath, std::string fragmentPath,
                std::vector<std::string> variantDefines = {})
        : name(std::move(programName)), vertex(std::move(vertexPath)),
          fragment(std::move(fragmentPath)), defines(std::move(variantDefines)) {}

    std::string name;   ///< for messages and the UI
    std::string vertex; ///< path in the shader tree, e.g. "scene/scene.vert"
    std::string fragment;
    /// A compute program instead: its one stage (desktop GLSL 4.30; vertex and fragment
    /// stay empty). Only where GlInfo::hasCompute.
    std::string compute;
    std::vector<std::string> defines;  ///< "SHADOW_VSM", "CSM_CASCADES 4"
    std::vector<std::string> samplers; ///< sampler uniforms: the i-th reads texture unit i
    std::vector<std::string> uniforms; ///< plain uniforms, set through Uniform<T> handles
    /// Drawn in the lit scene with the shading of the view it is drawn for: the renderer
    /// appends the view's shading defines (render/LitScene.h), and the shader lint
    /// compiles it with every combination of them.
    bool shaded = false;

    /// A compute program named `programName` of the shader at `computePath`.
    static ProgramDesc computeProgram(std::string programName, std::string computePath,
                                      std::vector<std::string> variantDefines = {});
    /// Identifies the program and variant (name, stages, defines, samplers, uniforms).
    std::string key() const;
    /// Appends a sampler and returns its unit; throws RuntimeError on a name given twice.
    GLuint addSampler(std::string_view sampler);
    /// Appends a plain uniform and returns its slot; throws RuntimeError on a name given twice.
    int addUniform(std::string_view uniform);
    /// The unit of a sampler already in the list; throws RuntimeError if it is not.
    TextureUnit unitOf(std::string_view sampler) const;
};

/// Uniform block name -> binding point. Each block is claimed once by whoever fills it
/// (the renderer, an effect); a second claim of the same name is an error, and a
/// program that uses a block nobody claimed fails to link.
class BlockBindings {
public:
    /// Claims `block` for `owner` (named in messages) and returns its binding point;
    /// throws RuntimeError when it is claimed already.
    GLuint claim(std::string_view block, std::string_view owner);
    std::optional<GLuint> find(std::string_view block) const;
    /// The binding of a claimed block; throws RuntimeError naming the claimed ones if not.
    GLuint at(std::string_view block) const;
    /// "Frame, Lights, ...", for messages.
    std::string names() const;

private:
    struct Entry {
        std::string block;
        std::string owner;
    };
    std::vector<Entry> m_entries; ///< the binding point is the index
};

class Program : public Object<ObjectType::Program> {
public:
    Program() = default;

    /// Compiles and links; throws ShaderError with file:line messages. With a `cache`, a
    /// binary it holds for these sources and this driver is loaded instead of compiling,
    /// and a program compiled is stored in it.
    static Program build(const ProgramDesc& desc, const ShaderFiles& files,
                         const BlockBindings& blocks = {}, const ShaderTarget& target = {},
                         ProgramCache* cache = nullptr);
    /// build() in two halves: start() issues the compiles and the link and returns at
    /// once (a driver with KHR_parallel_shader_compile works on them meanwhile);
    /// finish() waits for them, checks them (throwing as build() does) and reads the
    /// uniforms. A started program must be finished before it is used.
    static Program start(const ProgramDesc& desc, const ShaderFiles& files,
                         const BlockBindings& blocks = {}, const ShaderTarget& target = {},
                         ProgramCache* cache = nullptr);
    void finish();
    bool finished() const { return m_pending == nullptr; }
    /// A program compiled and stored in its cache this start: its binary is read once more
    /// after its first draws and stored again where the driver's has grown since the link
    /// (a driver may add the code it makes at a first draw). True when it stored again.
    /// Afterwards, and for a program loaded from the cache or without one, does nothing.
    bool storeAgainIfChanged();

    void use() const;

    template <class T> void set(Uniform<T> u, const T& v) const { setValue(location(u.slot), v); }
    /// Uniform arrays (the handle names the array, e.g. "uKernel").
    template <class T> void setArray(Uniform<T> u, std::span<const T> values) const {
        setValues(location(u.slot), values.data(), static_cast<int>(values.size()));
    }
    /// -1 when the uniform is unused (optimised out) in this variant.
    GLint location(int slot) const { return m_locations.at(static_cast<std::size_t>(slot)); }

    const ProgramDesc& desc() const { return m_desc; }
    /// Which build of the library this is (ShaderLibrary numbers every build, first
    /// and hot reload alike): uniforms set once, such as constant arrays, are set
    /// again when it changes. GL names can be reused, so the id cannot tell.
    std::uint64_t generation() const { return m_generation; }
    void setGeneration(std::uint64_t g) { m_generation = g; }

private:
    Program(GLuint id, ProgramDesc desc) : Object(id), m_desc(std::move(desc)) {}
    static void setValue(GLint location, float v);
    static void setValue(GLint location, int v);
    static void setValue(GLint location, glm::vec2 v);
    static void setValue(GLint location, glm::vec3 v);
    static void setValue(GLint location, glm::vec4 v);
    static void setValue(GLint location, glm::ivec2 v);
    static void setValue(GLint location, const glm::mat3& v);
    static void setValue(GLint location, const glm::mat4& v);
    static void setValues(GLint location, const glm::vec2* values, int count);
    static void setValues(GLint location, const glm::vec3* values, int count);

    struct Pending; ///< the shaders and the block table, from start() to finish()
    void compileAndLink(Pending& pending) const;
    ProgramDesc m_desc;
    std::uint64_t m_generation = 0;
    std::vector<GLint> m_locations;
    std::shared_ptr<Pending> m_pending;
    struct Stored; ///< what was stored at the link, for storeAgainIfChanged()
    std::shared_ptr<Stored> m_stored;
};

template <class T>
Uniform<T>::Uniform(ProgramDesc& desc, std::string_view name) : slot(desc.addUniform(name)) {}

} // namespace pfx::gl
