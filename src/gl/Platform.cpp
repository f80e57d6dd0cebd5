// The platform seam's queries (gl/Platform.h): every call into the loader
// outside the contexts is here.

#include "gl/Platform.h"

#include "core/Error.h"
#include "gl/ProgramCache.h"

#include <algorithm>
#include <cstring>

namespace pfx::gl {

std::string shaderHeader(const ShaderTarget& target) {
    std::string header;
    if (target.dialect == ShaderDialect::GlslEs300) {
        header = "#version 300 es\n";
        if (target.clipDistance) {
            header += target.webgl ? "#extension GL_ANGLE_clip_cull_distance : require\n"
                                   : "#extension GL_EXT_clip_cull_distance : require\n";
        }
        header += "precision highp float;\n"
                  "precision highp int;\n"
                  "precision highp sampler2D;\n"
                  "precision highp sampler2DArray;\n"
                  "precision highp samplerCube;\n"
                  "precision highp sampler2DShadow;\n"
                  "precision highp sampler2DArrayShadow;\n";
    } else {
        header = target.compute ? "#version 430 core\n" : "#version 330 core\n";
    }
    if (target.clipDistance) {
        header += "#define PLATFORM_CLIP_DISTANCE 1\n";
    }
    return header;
}

ShaderDialect currentDialect() {
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return version != nullptr && std::strncmp(version, "OpenGL ES", 9) == 0
               ? ShaderDialect::GlslEs300
               : ShaderDialect::Glsl330Core;
}

#if defined(__EMSCRIPTEN__)

int currentVersion() {
    return 30;
} // WebGL2 is OpenGL ES 3.0

bool hasExtension(const char* name) {
    // The browser's names are WebGL's ("EXT_color_buffer_float"); emscripten lists each
    // with and without the "GL_" of OpenGL's, so either form is found.
    GLint count = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i) {
        const auto* ext =
            reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
        if (ext != nullptr && std::strcmp(ext, name) == 0) {
            return true;
        }
    }
    return false;
}

#else

int currentVersion() {
    return epoxy_gl_version();
}

bool hasExtension(const char* name) {
    return epoxy_has_gl_extension(name);
}

#endif

bool allowParallelCompile() {
    if (hasExtension("GL_KHR_parallel_shader_compile")) {
        glMaxShaderCompilerThreadsKHR(0xFFFFFFFFu);
        return true;
    }
    if (hasExtension("GL_ARB_parallel_shader_compile")) {
        glMaxShaderCompilerThreadsARB(0xFFFFFFFFu);
        return true;
    }
    return false;
}

#if defined(__EMSCRIPTEN__)

// WebGL2 has no program binaries and no compute shaders.
int programBinaryFormats() {
    return 0;
}
void keepProgramBinary(GLuint) {}
void loadProgramBinary(GLuint, const ProgramBinary&) {}
ProgramBinary readProgramBinary(GLuint) {
    return {};
}
void drawInstancesFrom(GLsizei, GLsizei, GLsizei, GLint, GLuint) {
    throw RuntimeError("internal error: WebGL2 draws no instances from a base instance");
}
bool hasComputeShaders() {
    return false;
}
void bindWriteImage(GLuint, GLuint, GLenum) {}
void dispatchCompute(glm::ivec2) {}

#else

int programBinaryFormats() {
    if (currentVersion() < 41 && !hasExtension("GL_ARB_get_program_binary")) {
        return 0;
    }
    GLint formats = 0;
    glGetIntegerv(GL_NUM_PROGRAM_BINARY_FORMATS, &formats);
    return formats;
}

void keepProgramBinary(GLuint id) {
    glProgramParameteri(id, GL_PROGRAM_BINARY_RETRIEVABLE_HINT, GL_TRUE);
}

void loadProgramBinary(GLuint id, const ProgramBinary& binary) {
    glProgramBinary(id, binary.format, binary.bytes.data(),
                    static_cast<GLsizei>(binary.bytes.size()));
}

ProgramBinary readProgramBinary(GLuint id) {
    GLint length = 0;
    glGetProgramiv(id, GL_PROGRAM_BINARY_LENGTH, &length);
    ProgramBinary binary;
    if (length <= 0) {
        return binary;
    }
    binary.bytes.resize(static_cast<std::size_t>(length));
    GLsizei written = 0;
    glGetProgramBinary(id, length, &written, &binary.format, binary.bytes.data());
    binary.bytes.resize(static_cast<std::size_t>(std::max(written, 0)));
    return binary;
}

void drawInstancesFrom(GLsizei indexCount, GLsizei firstIndex, GLsizei instances, GLint baseVertex,
                       GLuint baseInstance) {
    glDrawElementsInstancedBaseVertexBaseInstance(
        GL_TRIANGLES, indexCount, GL_UNSIGNED_INT,
        reinterpret_cast<const void*>(static_cast<std::size_t>(firstIndex) * 4u), instances,
        baseVertex, baseInstance);
}

bool hasComputeShaders() {
    return currentVersion() >= 43 || hasExtension("GL_ARB_compute_shader");
}

void bindWriteImage(GLuint unit, GLuint id, GLenum internalFormat) {
    glBindImageTexture(unit, id, 0, GL_FALSE, 0, GL_WRITE_ONLY, internalFormat);
}

void dispatchCompute(glm::ivec2 groups) {
    glDispatchCompute(static_cast<GLuint>(groups.x), static_cast<GLuint>(groups.y), 1);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                    GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
}

#endif

} // namespace pfx::gl
