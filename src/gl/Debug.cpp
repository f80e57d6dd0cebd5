#include "gl/Debug.h"

#include "core/Error.h"

#include <algorithm>
#include <cstdio>
#include <fstream>

#if defined(__EMSCRIPTEN__)
#include <emscripten/html5.h>
#endif

namespace pfx::gl {
namespace {

void GLAPIENTRY debugCallback(GLenum source, GLenum type, GLuint id, GLenum severity,
                              GLsizei /*length*/, const GLchar* message, const void* user) {
    auto* self = static_cast<DebugOutput*>(const_cast<void*>(user));
    self->onMessage(source, type, id, severity, message);
}

std::string glString(GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return s != nullptr ? s : "";
}

/// MemAvailable of /proc/meminfo in MiB, 0 where it cannot be read.
long long freeSystemMiB() {
    std::ifstream in("/proc/meminfo");
    std::string key;
    long long kib = 0;
    std::string unit;
    while (in >> key >> kib >> unit) {
        if (key == "MemAvailable:") {
            return kib / 1024;
        }
    }
    return 0;
}

void queryMemory(GlInfo& info) {
    // Both queries are only asked where the extension is listed: no GL error otherwise.
    if (hasExtension("GL_NVX_gpu_memory_info")) {
        constexpr GLenum kDedicatedKiB = 0x9047; // GPU_MEMORY_INFO_DEDICATED_VIDMEM_NVX
        GLint kib = 0;
        glGetIntegerv(kDedicatedKiB, &kib);
        info.memoryMiB = kib / 1024;
        info.memorySource = "GL_NVX_gpu_memory_info";
    } else if (hasExtension("GL_ATI_meminfo")) {
        constexpr GLenum kTextureFreeKiB = 0x87FC; // TEXTURE_FREE_MEMORY_ATI
        GLint kib[4] = {0, 0, 0, 0};
        glGetIntegerv(kTextureFreeKiB, kib);
        info.memoryMiB = kib[0] / 1024;
        info.memorySource = "GL_ATI_meminfo";
    } else if (info.softwareRenderer()) {
        info.memoryMiB = freeSystemMiB();
        info.memorySource = "free system memory";
    }
}

} // namespace

int GlInfo::maxTargetSize() const {
    return std::min({maxTextureSize, maxRenderbufferSize, maxViewport.x, maxViewport.y});
}

std::string GlInfo::summary() const {
    return renderer + " | " + version;
}

bool GlInfo::softwareRenderer() const {
    for (const char* name : {"llvmpipe", "softpipe", "SwiftShader", "Software Rasterizer"}) {
        if (renderer.find(name) != std::string::npos) {
            return true;
        }
    }
    return false;
}

GlInfo queryGlInfo() {
    GlInfo info;
    info.vendor = glString(GL_VENDOR);
    info.renderer = glString(GL_RENDERER);
    info.version = glString(GL_VERSION);
    const int v = currentVersion();
    info.major = v / 10;
    info.minor = v % 10;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &info.maxTextureSize);
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &info.maxRenderbufferSize);
    GLint dims[2] = {0, 0};
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
    info.maxViewport = {dims[0], dims[1]};
    glGetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &info.uniformBufferOffsetAlignment);
    info.dialect = currentDialect();
    const bool es = info.dialect == ShaderDialect::GlslEs300;
    info.hasDebugOutput = (!es && v >= 43) || hasExtension("GL_KHR_debug");
    info.hasTimerQuery = es ? hasExtension("GL_EXT_disjoint_timer_query")
                            : v >= 33 || hasExtension("GL_ARB_timer_query");
    info.hasAnisotropy = (!es && v >= 46) || hasExtension("GL_EXT_texture_filter_anisotropic") ||
                         hasExtension("GL_ARB_texture_filter_anisotropic");
    info.hasPolygonMode = !es || hasExtension("GL_NV_polygon_mode");
    info.hasClipDistance = !es || hasExtension("GL_EXT_clip_cull_distance");
    info.hasFloatLinear = !es || hasExtension("GL_OES_texture_float_linear");
    info.hasTextureReadback = !es;
    info.hasBaseVertex = !es;
    info.hasBaseInstance = !es && (v >= 42 || hasExtension("GL_ARB_base_instance"));
    info.hasSampleCounts = !es;
    info.hasSrgbSwitch = !es;
    info.hasProgramBinary = programBinaryFormats() > 0;
    info.hasCompute = !es && hasComputeShaders();
#if defined(__EMSCRIPTEN__)
    info.webgl = true;
    // GL_RENDERER says only "WebKit WebGL"; the GPU (or SwiftShader, a software
    // rasteriser that wants the cheaper defaults) is behind the debug extension,
    // where the browser offers it.
    if (emscripten_webgl_enable_extension(emscripten_webgl_get_current_context(),
                                          "WEBGL_debug_renderer_info")) {
        constexpr GLenum kUnmaskedRenderer = 0x9246; // UNMASKED_RENDERER_WEBGL
        const std::string unmasked = glString(kUnmaskedRenderer);
        if (!unmasked.empty()) {
            info.renderer = unmasked;
        }
    }
    info.hasTimerQuery = hasExtension("EXT_disjoint_timer_query_webgl2");
    info.hasAnisotropy = hasExtension("EXT_texture_filter_anisotropic");
    info.hasClipDistance = hasExtension("WEBGL_clip_cull_distance");
    info.hasFloatLinear = hasExtension("OES_texture_float_linear");
#endif
    queryMemory(info);
    return info;
}

std::vector<std::string> driverNotes(const GlInfo& info) {
    std::vector<std::string> notes;
    if (!info.hasDebugOutput) {
        notes.emplace_back("no GL debug output (KHR_debug): GL errors are found by glGetError "
                           "at the end of a run instead, without their message text");
    }
    if (!info.hasTimerQuery) {
        notes.emplace_back("no timer queries: GPU times per pass are not measured (CPU times "
                           "and the image are unchanged)");
    }
    if (info.drawsNothing()) {
        notes.emplace_back("Mesa's no-op driver (GALLIUM_NOOP): nothing is drawn and GPU times "
                           "are zero; CPU times are parkfx's and the GL front end's");
    }
    if (!info.hasAnisotropy) {
        notes.emplace_back("no anisotropic filtering: textures seen at grazing angles use "
                           "trilinear filtering only");
    }
    if (!info.hasPolygonMode) {
        notes.emplace_back("no polygon mode: render.wireframe draws filled triangles");
    }
    if (!info.hasClipDistance) {
        notes.emplace_back("no clip distances: the fisheye lens cuts what lies behind the eye "
                           "in the fragment shader (a discard: no early depth test there)");
    }
    if (!info.hasFloatLinear) {
        notes.emplace_back("no linear filtering of 32-bit float textures: the variance shadow "
                           "maps' moments and the paint's height map are sampled nearest "
                           "(blockier soft shadow edges and drips)");
    }
    if (!info.hasTextureReadback) {
        notes.emplace_back("no texture read-back: targets are read through a framebuffer");
    }
    if (!info.hasBaseInstance && info.dialect == ShaderDialect::Glsl330Core) { // ES never has it
        notes.emplace_back("no base instance (OpenGL 4.2): each run of instances re-points its "
                           "attributes before its draw (more CPU a draw call)");
    }
    return notes;
}

void requireGl33(const GlInfo& info, const std::string& contextKind) {
    if (info.dialect == ShaderDialect::GlslEs300) {
        if (info.major * 10 + info.minor < 30) {
            throw RuntimeError(contextKind + " gives OpenGL ES " + std::to_string(info.major) +
                               "." + std::to_string(info.minor) +
                               "; parkfx needs OpenGL ES 3.0 (WebGL2)");
        }
        return;
    }
    if (info.major * 10 + info.minor < 33) {
        throw RuntimeError(contextKind + " gives OpenGL " + std::to_string(info.major) + "." +
                           std::to_string(info.minor) + " (" + info.renderer +
                           "); parkfx needs OpenGL 3.3 core: update the GPU driver or Mesa");
    }
}

void checkTargetSize(const GlInfo& info, glm::ivec2 size, const std::string& what) {
    const int limit = info.maxTargetSize();
    if (size.x > limit || size.y > limit) {
        throw UsageError(what + " " + std::to_string(size.x) + "x" + std::to_string(size.y) +
                         " exceeds this GPU's limit of " + std::to_string(limit) + "x" +
                         std::to_string(limit) + " (" + info.renderer + ")");
    }
    if (info.memoryMiB > 0) {
        constexpr long long kMiB = 1024 * 1024;
        const long long needMiB =
            (static_cast<long long>(size.x) * size.y * kFrameBytesPerPixel + kMiB - 1) / kMiB;
        if (needMiB > info.memoryMiB / 2) {
            throw UsageError(what + " " + std::to_string(size.x) + "x" + std::to_string(size.y) +
                             " needs about " + std::to_string(needMiB) +
                             " MiB of render targets; this GPU allows " +
                             std::to_string(info.memoryMiB / 2) + " MiB (half of " +
                             std::to_string(info.memoryMiB) + " MiB, " + info.memorySource + ", " +
                             info.renderer + ")");
        }
    }
}

void DebugOutput::uninstall() {
    if (m_installed) {
        glDebugMessageCallback(nullptr, nullptr);
        glDisable(GL_DEBUG_OUTPUT);
        m_installed = false;
    }
}

bool DebugOutput::install(const GlInfo& info) {
    if (!info.hasDebugOutput) {
        return false;
    }
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(debugCallback, this);
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
    m_installed = true;
    return true;
}

int DebugOutput::checkErrors() {
    int found = 0;
    for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) {
        char text[64];
        std::snprintf(text, sizeof(text), "glGetError: 0x%04x", e);
        m_messages.emplace_back(text);
        ++found;
    }
    m_errors += found;
    while (m_messages.size() > 64) {
        m_messages.pop_front();
    }
    return found;
}

void DebugOutput::clear() {
    m_errors = 0;
    m_messages.clear();
}

void DebugOutput::onMessage(GLenum source, GLenum type, GLuint id, GLenum severity,
                            const char* text) {
    if (source == GL_DEBUG_SOURCE_SHADER_COMPILER) {
        return; // compile logs reach the user through ShaderError, not as GL errors
    }
    if (type == GL_DEBUG_TYPE_ERROR) {
        ++m_errors;
    } else if (severity == GL_DEBUG_SEVERITY_NOTIFICATION) {
        return; // chatter (buffer placement hints and the like)
    }
    const char* kind = type == GL_DEBUG_TYPE_ERROR                 ? "error"
                       : type == GL_DEBUG_TYPE_PERFORMANCE         ? "performance"
                       : type == GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR ? "deprecated"
                       : type == GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR  ? "undefined behaviour"
                                                                   : "message";
    m_messages.emplace_back(std::string("GL ") + kind + " " + std::to_string(id) + ": " + text);
    while (m_messages.size() > 64) {
        m_messages.pop_front();
    }
}

} // namespace pfx::gl
