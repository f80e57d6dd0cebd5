#include "gl/Program.h"

#include "gl/ShaderError.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>

namespace pfx::gl {
namespace {

/// A compiled shader stage, deleted once the program is linked.
class Shader : public Object<ObjectType::Shader> {
public:
    explicit Shader(GLenum stage) : Object(glCreateShader(stage)) {}
};

std::string infoLog(GLuint object, bool program) {
    GLint length = 0;
    if (program) {
        glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
    } else {
        glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
    }
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    if (program) {
        glGetProgramInfoLog(object, length, nullptr, log.data());
    } else {
        glGetShaderInfoLog(object, length, nullptr, log.data());
    }
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) {
        log.pop_back();
    }
    return log;
}

/// A stage whose compile has been issued; its status is read by check() (a driver with
/// KHR_parallel_shader_compile compiles it on a thread of its own meanwhile).
struct StartedShader {
    Shader shader;
    std::string path;
    std::vector<std::string> files; ///< for the log's file:line
};

StartedShader compile(GLenum stage, const ProgramDesc& desc, const std::string& path,
                      const ShaderFiles& files) {
    ExpandedShader source = expandShader(files, path, desc.defines);
    Shader shader(stage);
    const char* text = source.text.c_str();
    glShaderSource(shader.id(), 1, &text, nullptr);
    glCompileShader(shader.id());
    return {std::move(shader), path, std::move(source.files)};
}

void check(const StartedShader& s, const ProgramDesc& desc) {
    GLint ok = GL_FALSE;
    glGetShaderiv(s.shader.id(), GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        throw ShaderError("program '" + desc.name + "': " + s.path + " failed to compile:\n" +
                          translateLog(infoLog(s.shader.id(), false), s.files));
    }
}

/// Every sampler type of GLSL 3.30.
bool isSamplerType(GLenum type) {
    switch (type) {
    case GL_SAMPLER_1D:
    case GL_SAMPLER_2D:
    case GL_SAMPLER_3D:
    case GL_SAMPLER_CUBE:
    case GL_SAMPLER_1D_SHADOW:
    case GL_SAMPLER_2D_SHADOW:
    case GL_SAMPLER_1D_ARRAY:
    case GL_SAMPLER_2D_ARRAY:
    case GL_SAMPLER_1D_ARRAY_SHADOW:
    case GL_SAMPLER_2D_ARRAY_SHADOW:
    case GL_SAMPLER_2D_MULTISAMPLE:
    case GL_SAMPLER_2D_MULTISAMPLE_ARRAY:
    case GL_SAMPLER_CUBE_SHADOW:
    case GL_SAMPLER_BUFFER:
    case GL_SAMPLER_2D_RECT:
    case GL_SAMPLER_2D_RECT_SHADOW:
    case GL_INT_SAMPLER_1D:
    case GL_INT_SAMPLER_2D:
    case GL_INT_SAMPLER_3D:
    case GL_INT_SAMPLER_CUBE:
    case GL_INT_SAMPLER_1D_ARRAY:
    case GL_INT_SAMPLER_2D_ARRAY:
    case GL_INT_SAMPLER_2D_MULTISAMPLE:
    case GL_INT_SAMPLER_2D_MULTISAMPLE_ARRAY:
    case GL_INT_SAMPLER_BUFFER:
    case GL_INT_SAMPLER_2D_RECT:
    case GL_UNSIGNED_INT_SAMPLER_1D:
    case GL_UNSIGNED_INT_SAMPLER_2D:
    case GL_UNSIGNED_INT_SAMPLER_3D:
    case GL_UNSIGNED_INT_SAMPLER_CUBE:
    case GL_UNSIGNED_INT_SAMPLER_1D_ARRAY:
    case GL_UNSIGNED_INT_SAMPLER_2D_ARRAY:
    case GL_UNSIGNED_INT_SAMPLER_2D_MULTISAMPLE:
    case GL_UNSIGNED_INT_SAMPLER_2D_MULTISAMPLE_ARRAY:
    case GL_UNSIGNED_INT_SAMPLER_BUFFER:
    case GL_UNSIGNED_INT_SAMPLER_2D_RECT: return true;
    default: return false;
    }
}

/// Restores the program in use when it goes out of scope (building one must not
/// change what later set() calls write to).
class CurrentProgramGuard {
public:
    CurrentProgramGuard() { glGetIntegerv(GL_CURRENT_PROGRAM, &m_previous); }
    ~CurrentProgramGuard() {
        // The previous program may have been deleted meanwhile (it was only kept
        // alive by being current): then nothing is restored.
        const auto previous = static_cast<GLuint>(m_previous);
        glUseProgram(previous != 0 && glIsProgram(previous) == GL_TRUE ? previous : 0);
    }
    CurrentProgramGuard(const CurrentProgramGuard&) = delete;
    CurrentProgramGuard& operator=(const CurrentProgramGuard&) = delete;

private:
    GLint m_previous = 0;
};

} // namespace

std::string ProgramDesc::key() const {
    std::string k = name + "|" + vertex + "|" + fragment;
    for (const std::string& d : defines) {
        k += "|d:" + d;
    }
    for (const auto& [sampler, unit] : samplers) {
        k += "|s:" + sampler + "=" + std::to_string(unit);
    }
    for (const std::string& u : uniforms) {
        k += "|u:" + u;
    }
    return k;
}

const std::vector<std::pair<std::string, GLuint>>& blockBindings() {
    static const std::vector<std::pair<std::string, GLuint>> table = {
        {"Frame", kFrameBlock},       {"Lights", kLightsBlock}, {"Effect", kEffectBlock},
        {"Material", kMaterialBlock}, {"Shadow", kShadowBlock},   {"AoLens", kAoLensBlock},
    };
    return table;
}

struct Program::Pending {
    StartedShader vertex;
    StartedShader fragment;
};

Program Program::build(const ProgramDesc& desc, const ShaderFiles& files) {
    Program program = start(desc, files);
    program.finish();
    return program;
}

Program Program::start(const ProgramDesc& desc, const ShaderFiles& files) {
    auto pending = std::make_shared<Pending>(
        Pending{compile(GL_VERTEX_SHADER, desc, desc.vertex, files),
                compile(GL_FRAGMENT_SHADER, desc, desc.fragment, files)});
    Program program(glCreateProgram(), desc);
    const GLuint id = program.id();
    glAttachShader(id, pending->vertex.shader.id());
    glAttachShader(id, pending->fragment.shader.id());
    glLinkProgram(id);
    program.m_pending = std::move(pending);
    return program;
}

void Program::finish() {
    if (!m_pending) {
        return;
    }
    const std::shared_ptr<Pending> pending = std::move(m_pending);
    const ProgramDesc& desc = m_desc;
    const GLuint id = this->id();
    check(pending->vertex, desc);
    check(pending->fragment, desc);
    GLint ok = GL_FALSE;
    glGetProgramiv(id, GL_LINK_STATUS, &ok);
    glDetachShader(id, pending->vertex.shader.id());
    glDetachShader(id, pending->fragment.shader.id());
    if (ok != GL_TRUE) {
        throw ShaderError("program '" + desc.name + "' failed to link:\n" + infoLog(id, true));
    }

    // Uniform blocks by name.
    GLint blockCount = 0;
    glGetProgramiv(id, GL_ACTIVE_UNIFORM_BLOCKS, &blockCount);
    for (GLint b = 0; b < blockCount; ++b) {
        char name[128] = {};
        glGetActiveUniformBlockName(id, static_cast<GLuint>(b), sizeof(name), nullptr, name);
        const auto& table = blockBindings();
        const auto it = std::find_if(table.begin(), table.end(),
                                     [&](const auto& e) { return e.first == name; });
        if (it == table.end()) {
            throw ShaderError("program '" + desc.name + "': uniform block '" + name +
                              "' has no binding point (known: Frame, Lights, Effect, Material, "
                              "Shadow)");
        }
        glUniformBlockBinding(id, static_cast<GLuint>(b), it->second);
    }

    // Samplers: each active one must have a unit in the desc; set once.
    const CurrentProgramGuard keepCurrent;
    glUseProgram(id);
    GLint uniformCount = 0;
    glGetProgramiv(id, GL_ACTIVE_UNIFORMS, &uniformCount);
    for (GLint u = 0; u < uniformCount; ++u) {
        char name[128] = {};
        GLint size = 0;
        GLenum type = 0;
        glGetActiveUniform(id, static_cast<GLuint>(u), sizeof(name), nullptr, &size, &type, name);
        if (!isSamplerType(type)) {
            continue;
        }
        const auto it = std::find_if(desc.samplers.begin(), desc.samplers.end(),
                                     [&](const auto& s) { return s.first == name; });
        if (it == desc.samplers.end()) {
            throw ShaderError("program '" + desc.name + "': sampler '" + name +
                              "' has no texture unit in its ProgramDesc");
        }
        glUniform1i(glGetUniformLocation(id, name), it->second);
    }

    m_locations.clear();
    m_locations.reserve(desc.uniforms.size());
    for (const std::string& u : desc.uniforms) {
        m_locations.push_back(glGetUniformLocation(id, u.c_str()));
    }
}

void Program::use() const { glUseProgram(id()); }

void Program::set(int slot, float v) const { glUniform1f(location(slot), v); }
void Program::set(int slot, int v) const { glUniform1i(location(slot), v); }
void Program::set(int slot, glm::vec2 v) const { glUniform2fv(location(slot), 1, &v.x); }
void Program::set(int slot, glm::vec3 v) const { glUniform3fv(location(slot), 1, &v.x); }
void Program::set(int slot, glm::vec4 v) const { glUniform4fv(location(slot), 1, &v.x); }
void Program::set(int slot, const glm::mat3& v) const {
    glUniformMatrix3fv(location(slot), 1, GL_FALSE, glm::value_ptr(v));
}
void Program::set(int slot, glm::ivec2 v) const { glUniform2iv(location(slot), 1, &v.x); }
void Program::setArray(int slot, const glm::vec2* values, int count) const {
    glUniform2fv(location(slot), count, &values->x);
}
void Program::setArray(int slot, const glm::vec3* values, int count) const {
    glUniform3fv(location(slot), count, &values->x);
}
void Program::set(int slot, const glm::mat4& v) const {
    glUniformMatrix4fv(location(slot), 1, GL_FALSE, glm::value_ptr(v));
}

} // namespace pfx::gl
