#include "gl/Program.h"

#include "core/Error.h"
#include "gl/ProgramCache.h"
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

StartedShader compile(GLenum stage, const std::string& path, const ExpandedShader& source) {
    Shader shader(stage);
    const char* text = source.text.c_str();
    glShaderSource(shader.id(), 1, &text, nullptr);
    glCompileShader(shader.id());
    return {std::move(shader), path, source.files};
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
    case GL_UNSIGNED_INT_SAMPLER_2D_RECT:
        return true;
    default:
        return false;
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

ProgramDesc ProgramDesc::computeProgram(std::string programName, std::string computePath,
                                        std::vector<std::string> variantDefines) {
    ProgramDesc desc(std::move(programName), "", "", std::move(variantDefines));
    desc.compute = std::move(computePath);
    return desc;
}

std::string ProgramDesc::key() const {
    std::string k = name + "|" + vertex + "|" + fragment;
    if (!compute.empty()) {
        k += "|c:" + compute;
    }
    for (const std::string& d : defines) {
        k += "|d:" + d;
    }
    for (const std::string& s : samplers) {
        k += "|s:" + s;
    }
    for (const std::string& u : uniforms) {
        k += "|u:" + u;
    }
    return k;
}

TextureUnit::TextureUnit(ProgramDesc& desc, std::string_view name) : index(desc.addSampler(name)) {}

GLuint ProgramDesc::addSampler(std::string_view sampler) {
    if (std::find(samplers.begin(), samplers.end(), sampler) != samplers.end()) {
        throw RuntimeError("internal error: program '" + name + "' lists sampler '" +
                           std::string(sampler) + "' twice");
    }
    samplers.emplace_back(sampler);
    return static_cast<GLuint>(samplers.size() - 1);
}

int ProgramDesc::addUniform(std::string_view uniform) {
    if (std::find(uniforms.begin(), uniforms.end(), uniform) != uniforms.end()) {
        throw RuntimeError("internal error: program '" + name + "' lists uniform '" +
                           std::string(uniform) + "' twice");
    }
    uniforms.emplace_back(uniform);
    return static_cast<int>(uniforms.size() - 1);
}

TextureUnit ProgramDesc::unitOf(std::string_view sampler) const {
    const auto it = std::find(samplers.begin(), samplers.end(), sampler);
    if (it == samplers.end()) {
        throw RuntimeError("internal error: program '" + name + "' has no sampler '" +
                           std::string(sampler) + "'");
    }
    return TextureUnit(static_cast<GLuint>(it - samplers.begin()));
}

GLuint BlockBindings::claim(std::string_view block, std::string_view owner) {
    for (const Entry& e : m_entries) {
        if (e.block == block) {
            throw RuntimeError("internal error: uniform block '" + std::string(block) +
                               "' is claimed by both " + e.owner + " and " + std::string(owner));
        }
    }
    m_entries.push_back({std::string(block), std::string(owner)});
    return static_cast<GLuint>(m_entries.size() - 1);
}

std::optional<GLuint> BlockBindings::find(std::string_view block) const {
    for (std::size_t i = 0; i < m_entries.size(); ++i) {
        if (m_entries[i].block == block) {
            return static_cast<GLuint>(i);
        }
    }
    return std::nullopt;
}

GLuint BlockBindings::at(std::string_view block) const {
    if (const auto b = find(block)) {
        return *b;
    }
    throw RuntimeError("internal error: uniform block '" + std::string(block) +
                       "' has no binding point (claimed: " + names() + ")");
}

std::string BlockBindings::names() const {
    std::string out;
    for (const Entry& e : m_entries) {
        out += (out.empty() ? "" : ", ") + e.block;
    }
    return out.empty() ? "none" : out;
}

/// One stage's expanded source, kept from start() until the program is linked.
struct StageSource {
    GLenum stage = 0;
    std::string path;
    ExpandedShader source;
};

struct Program::Stored {
    ProgramCache* cache;
    std::uint64_t sourceHash;
    GLenum format;
    std::vector<std::uint8_t> bytes;
};

bool Program::storeAgainIfChanged() {
    if (!m_stored) {
        return false;
    }
    const std::shared_ptr<Stored> stored = std::move(m_stored);
    const ProgramBinary binary = readProgramBinary(id());
    if (binary.bytes.empty() ||
        (binary.format == stored->format && binary.bytes == stored->bytes)) {
        return false;
    }
    stored->cache->storeAgain(m_desc.key(), stored->sourceHash, binary);
    return true;
}

struct Program::Pending {
    std::vector<StageSource> sources; ///< vertex and fragment, or compute
    BlockBindings blocks;
    ProgramCache* cache = nullptr;
    std::uint64_t sourceHash = 0;
    bool fromCache = false; ///< the link is glProgramBinary's, not the compiler's
    std::vector<StartedShader> shaders;
};

Program Program::build(const ProgramDesc& desc, const ShaderFiles& files,
                       const BlockBindings& blocks, const ShaderTarget& target,
                       ProgramCache* cache) {
    Program program = start(desc, files, blocks, target, cache);
    program.finish();
    return program;
}

void Program::compileAndLink(Pending& pending) const {
    const GLuint id = this->id();
    for (const StageSource& s : pending.sources) {
        pending.shaders.push_back(compile(s.stage, s.path, s.source));
        glAttachShader(id, pending.shaders.back().shader.id());
    }
    if (pending.cache != nullptr) {
        keepProgramBinary(id);
    }
    glLinkProgram(id);
}

Program Program::start(const ProgramDesc& desc, const ShaderFiles& files,
                       const BlockBindings& blocks, const ShaderTarget& target,
                       ProgramCache* cache) {
    auto pending = std::make_shared<Pending>();
    if (!desc.compute.empty()) {
        ShaderTarget computeTarget = target;
        computeTarget.compute = true;
        pending->sources.push_back(
            {GL_COMPUTE_SHADER, desc.compute,
             expandShader(files, desc.compute, desc.defines, computeTarget)});
    } else {
        pending->sources.push_back({GL_VERTEX_SHADER, desc.vertex,
                                    expandShader(files, desc.vertex, desc.defines, target)});
        pending->sources.push_back({GL_FRAGMENT_SHADER, desc.fragment,
                                    expandShader(files, desc.fragment, desc.defines, target)});
    }
    pending->blocks = blocks;
    pending->cache = cache;
    Program program(glCreateProgram(), desc);
    if (cache != nullptr) {
        std::vector<std::string_view> texts;
        for (const StageSource& s : pending->sources) {
            texts.push_back(s.source.text);
        }
        pending->sourceHash = hashSources(texts);
        if (auto binary = cache->load(desc.key(), pending->sourceHash)) {
            loadProgramBinary(program.id(), *binary);
            pending->fromCache = true;
        }
    }
    if (!pending->fromCache) {
        program.compileAndLink(*pending);
    }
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
    GLint ok = GL_FALSE;
    if (pending->fromCache) {
        glGetProgramiv(id, GL_LINK_STATUS, &ok);
        if (ok != GL_TRUE) { // the driver would not take its own binary back: compile
            pending->cache->refused();
            pending->fromCache = false;
            compileAndLink(*pending);
        }
    }
    if (!pending->fromCache) {
        for (const StartedShader& s : pending->shaders) {
            check(s, desc);
        }
        glGetProgramiv(id, GL_LINK_STATUS, &ok);
        for (const StartedShader& s : pending->shaders) {
            glDetachShader(id, s.shader.id());
        }
        if (ok != GL_TRUE) {
            throw ShaderError("program '" + desc.name + "' failed to link:\n" + infoLog(id, true));
        }
        if (pending->cache != nullptr) {
            const ProgramBinary binary = readProgramBinary(id);
            if (!binary.bytes.empty()) {
                pending->cache->store(desc.key(), pending->sourceHash, binary);
                m_stored = std::make_shared<Stored>(
                    Stored{pending->cache, pending->sourceHash, binary.format, binary.bytes});
            }
        }
    }

    // Uniform blocks by name.
    GLint blockCount = 0;
    glGetProgramiv(id, GL_ACTIVE_UNIFORM_BLOCKS, &blockCount);
    for (GLint b = 0; b < blockCount; ++b) {
        char name[128] = {};
        glGetActiveUniformBlockName(id, static_cast<GLuint>(b), sizeof(name), nullptr, name);
        const std::optional<GLuint> binding = pending->blocks.find(name);
        if (!binding) {
            throw ShaderError("program '" + desc.name + "': uniform block '" + name +
                              "' has no binding point (claimed: " + pending->blocks.names() + ")");
        }
        glUniformBlockBinding(id, static_cast<GLuint>(b), *binding);
    }

    // Samplers: each active one must be in the desc, and reads the unit of its place there.
    GLint maxUnits = 0;
    glGetIntegerv(GL_MAX_TEXTURE_IMAGE_UNITS, &maxUnits);
    if (static_cast<GLint>(desc.samplers.size()) > maxUnits) {
        throw ShaderError("program '" + desc.name + "' reads " +
                          std::to_string(desc.samplers.size()) + " textures; this GPU has " +
                          std::to_string(maxUnits) + " texture units");
    }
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
        const auto it = std::find(desc.samplers.begin(), desc.samplers.end(), name);
        if (it == desc.samplers.end()) {
            throw ShaderError("program '" + desc.name + "': sampler '" + name +
                              "' is not in its ProgramDesc");
        }
        glUniform1i(glGetUniformLocation(id, name), static_cast<GLint>(it - desc.samplers.begin()));
    }

    m_locations.clear();
    m_locations.reserve(desc.uniforms.size());
    for (const std::string& u : desc.uniforms) {
        m_locations.push_back(glGetUniformLocation(id, u.c_str()));
    }
}

void Program::use() const {
    glUseProgram(id());
}

void Program::setValue(GLint location, float v) {
    glUniform1f(location, v);
}
void Program::setValue(GLint location, int v) {
    glUniform1i(location, v);
}
void Program::setValue(GLint location, glm::vec2 v) {
    glUniform2fv(location, 1, &v.x);
}
void Program::setValue(GLint location, glm::vec3 v) {
    glUniform3fv(location, 1, &v.x);
}
void Program::setValue(GLint location, glm::vec4 v) {
    glUniform4fv(location, 1, &v.x);
}
void Program::setValue(GLint location, glm::ivec2 v) {
    glUniform2iv(location, 1, &v.x);
}
void Program::setValue(GLint location, const glm::mat3& v) {
    glUniformMatrix3fv(location, 1, GL_FALSE, glm::value_ptr(v));
}
void Program::setValue(GLint location, const glm::mat4& v) {
    glUniformMatrix4fv(location, 1, GL_FALSE, glm::value_ptr(v));
}
void Program::setValues(GLint location, const glm::vec2* values, int count) {
    glUniform2fv(location, count, &values->x);
}
void Program::setValues(GLint location, const glm::vec3* values, int count) {
    glUniform3fv(location, count, &values->x);
}

} // namespace pfx::gl
