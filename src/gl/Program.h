#pragma once
/// Linked GLSL programs built from a ProgramDesc.
///
/// OpenGL 3.3 has no layout(binding=): after linking, uniform blocks are bound
/// by name to the fixed binding points of kBlockBindings, and every sampler is
/// given the texture unit its desc names (a sampler missing from the desc is an
/// error, so no sampler silently reads unit 0). Uniform locations of the names
/// listed in the desc are looked up once; set() takes the slot index.

#include "gl/Object.h"
#include "gl/ShaderSource.h"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace pfx::gl {

/// Uniform block binding points, the same in every program.
enum BlockBinding : GLuint {
    kFrameBlock = 0,
    kLightsBlock = 1,
    kEffectBlock = 2,
    kMaterialBlock = 3,
    kShadowBlock = 4,
    kAoLensBlock = 5,
};

struct ProgramDesc {
    std::string name;                  ///< for messages and the UI
    std::string vertex;                ///< path in the shader tree, e.g. "scene/scene.vert"
    std::string fragment;
    std::vector<std::string> defines;  ///< "SHADOW_VSM", "CSM_CASCADES 4"
    std::vector<std::pair<std::string, int>> samplers; ///< sampler uniform -> texture unit
    std::vector<std::string> uniforms; ///< plain uniforms, addressed by index in set()

    /// Identifies the program and variant (name + defines).
    std::string key() const;
};

/// The block name -> binding table used at link time.
const std::vector<std::pair<std::string, GLuint>>& blockBindings();

class Program : public Object<ObjectType::Program> {
public:
    Program() = default;

    /// Compiles and links; throws ShaderError with file:line messages.
    static Program build(const ProgramDesc& desc, const ShaderFiles& files);
    /// build() in two halves: start() issues the compiles and the link and returns at
    /// once (a driver with KHR_parallel_shader_compile works on them meanwhile);
    /// finish() waits for them, checks them (throwing as build() does) and reads the
    /// uniforms. A started program must be finished before it is used.
    static Program start(const ProgramDesc& desc, const ShaderFiles& files);
    void finish();
    bool finished() const { return m_pending == nullptr; }

    void use() const;

    void set(int slot, float v) const;
    void set(int slot, int v) const;
    void set(int slot, glm::vec2 v) const;
    void set(int slot, glm::vec3 v) const;
    void set(int slot, glm::vec4 v) const;
    void set(int slot, const glm::mat3& v) const;
    void set(int slot, const glm::mat4& v) const;
    void set(int slot, glm::ivec2 v) const;
    /// Uniform arrays (the slot names the array, e.g. "uKernel").
    void setArray(int slot, const glm::vec2* values, int count) const;
    void setArray(int slot, const glm::vec3* values, int count) const;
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
    struct Pending; ///< the shaders, from start() to finish()
    ProgramDesc m_desc;
    std::uint64_t m_generation = 0;
    std::vector<GLint> m_locations;
    std::shared_ptr<Pending> m_pending;
};

} // namespace pfx::gl
