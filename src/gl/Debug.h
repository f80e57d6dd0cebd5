#pragma once
/// GL debug output (KHR_debug / OpenGL 4.3) and the GL facts parkfx checks.
///
/// When the extension is present, every message of type ERROR is counted;
/// tests assert the count stays 0, so a GL error anywhere fails them. Without
/// the extension, checkErrors() falls back to glGetError.

#include "gl/Gl.h"
#include "gl/Platform.h"

#include <glm/vec2.hpp>

#include <deque>
#include <string>
#include <vector>

namespace pfx::gl {

struct GlInfo {
    std::string vendor;
    std::string renderer;
    std::string version;
    int major = 0;
    int minor = 0;
    int maxTextureSize = 0;
    int maxRenderbufferSize = 0;
    glm::ivec2 maxViewport{0};
    int uniformBufferOffsetAlignment = 256;
    /// The shading language and the optional features of gl/Platform.h's table.
    ShaderDialect dialect = ShaderDialect::Glsl330Core;
    bool hasDebugOutput = false;
    bool hasTimerQuery = false;
    bool hasAnisotropy = false;
    bool hasPolygonMode = true;     ///< glPolygonMode (the wireframe view)
    bool hasClipDistance = true;    ///< gl_ClipDistance (the fisheye's cut behind the eye)
    bool hasFloatLinear = true;     ///< linear filtering of 32-bit float textures
    bool hasTextureReadback = true; ///< glGetTexImage (else reads go through a framebuffer)
    bool hasBaseVertex = true;      ///< glDrawElementsInstancedBaseVertex (not in ES 3.0)
    /// glDrawElementsInstancedBaseVertexBaseInstance (desktop 4.2 or ARB_base_instance):
    /// a run of instances is drawn without re-pointing the instance attributes.
    bool hasBaseInstance = false;
    bool hasSampleCounts = true; ///< GL_SAMPLES_PASSED queries (ES: any-samples only)
    bool hasSrgbSwitch = true;   ///< GL_FRAMEBUFFER_SRGB (ES: sRGB targets always encode)
    /// glGetProgramBinary with at least one format (not in WebGL2): the program cache.
    bool hasProgramBinary = false;
    /// Compute shaders (desktop OpenGL 4.3): the limit reference's compute rates.
    bool hasCompute = false;
    bool webgl = false; ///< the context is a browser's WebGL2
    /// Memory the render targets may use, in MiB; 0 where the driver does not say.
    /// NVIDIA (NVX_gpu_memory_info): dedicated memory; AMD (ATI_meminfo): free texture
    /// memory; software renderers: the free system memory.
    long long memoryMiB = 0;
    std::string memorySource; ///< where memoryMiB came from, for messages

    /// Largest width/height a render target may have here.
    int maxTargetSize() const;
    /// llvmpipe, softpipe, SwiftShader and the like.
    bool softwareRenderer() const;
    /// Mesa's no-op driver (GALLIUM_NOOP=1): takes every call, draws nothing. Good for the
    /// CPU cost of a frame (parkfx's and the GL front end's), not for images.
    bool drawsNothing() const { return renderer == "NOOP"; }
    /// What its shaders are compiled for (gl/Platform.h).
    ShaderTarget shaderTarget() const { return {dialect, hasClipDistance, webgl}; }
    /// "renderer | version", as the bench reports it.
    std::string summary() const;
};

/// One line per optional feature this driver lacks and what parkfx does without it
/// (render and bench print them, the viewer shows them); empty when all are there.
std::vector<std::string> driverNotes(const GlInfo& info);

/// Reads GlInfo from the current context.
GlInfo queryGlInfo();
/// Throws RuntimeError naming what is missing when the context is below 3.3 core.
void requireGl33(const GlInfo& info, const std::string& contextKind);

/// An upper bound of the bytes per pixel of every full-size target of the frame with every
/// technique on (the G-buffer, HDR colour, depth, SSAO, DoF and post-processing chains).
inline constexpr long long kFrameBytesPerPixel = 96;

/// Checks a requested target size against the GL limits and, where the driver tells its
/// memory, against half of it (the scene's textures, shadow and cube maps and the driver
/// take the rest); throws UsageError naming the size, the limit and where it came from.
void checkTargetSize(const GlInfo& info, glm::ivec2 size, const std::string& what);

class DebugOutput {
public:
    DebugOutput() = default;
    DebugOutput(const DebugOutput&) = delete;
    DebugOutput& operator=(const DebugOutput&) = delete;

    /// Installs the message callback if the context supports it; false if not.
    bool install(const GlInfo& info);
    bool installed() const { return m_installed; }
    /// Removes the callback; the owning context calls it while still current.
    void uninstall();

    /// Errors seen so far (debug messages of type ERROR, or glGetError results).
    int errorCount() const { return m_errors; }
    /// Polls glGetError (a stall: call outside the frame loop or at its end in tests).
    int checkErrors();
    const std::deque<std::string>& messages() const { return m_messages; }
    void clear();

    void onMessage(GLenum source, GLenum type, GLuint id, GLenum severity, const char* text);

private:
    bool m_installed = false;
    int m_errors = 0;
    std::deque<std::string> m_messages;
};

} // namespace pfx::gl
