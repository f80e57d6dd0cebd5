// The platform seam's queries (gl/Platform.h): every call into the loader
// outside the contexts is here.

#include "gl/Platform.h"

#include <cstring>

namespace pfx::gl {

std::string shaderHeader(const ShaderTarget& target) {
    std::string header;
    if (target.dialect == ShaderDialect::GlslEs300) {
        header = "#version 300 es\n";
        if (target.clipDistance) {
            header += "#extension GL_EXT_clip_cull_distance : require\n";
        }
        header += "precision highp float;\n"
                  "precision highp int;\n"
                  "precision highp sampler2D;\n"
                  "precision highp sampler2DArray;\n"
                  "precision highp samplerCube;\n"
                  "precision highp sampler2DShadow;\n"
                  "precision highp sampler2DArrayShadow;\n";
    } else {
        header = "#version 330 core\n";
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

int currentVersion() {
    return epoxy_gl_version();
}

bool hasExtension(const char* name) {
    return epoxy_has_gl_extension(name);
}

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

} // namespace pfx::gl
