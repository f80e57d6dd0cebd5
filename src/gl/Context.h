#pragma once
/// A current OpenGL 3.3 core context: the headless EGL one here, the GLFW
/// window one in the viewer. Both hand the same Renderer the same GL.
/// The context is created before and destroyed after every GL object.

#include "core/TextureCache.h"
#include "gl/Debug.h"
#include "gl/ProgramCache.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace pfx::gl {

/// Makes a context look like a smaller or older driver, so the fallbacks can be
/// tested on any machine: PARKFX_GL_EMULATE="no-debug,no-timer,max-size=512,memory=256"
/// in the environment (docs/robustness.md). Nothing here can raise a real limit.
struct DriverEmulation {
    bool noDebugOutput = false; ///< "no-debug": as if KHR_debug (GL 4.3) were missing
    bool noTimerQuery = false;  ///< "no-timer": as if timer queries were missing
    bool noAnisotropy = false;  ///< "no-anisotropy": as if anisotropic filtering were missing
    /// "no-polygon-mode", "no-clip-distance", "no-float-linear", "no-readback": as if the
    /// feature of gl/Platform.h's table were missing (as on OpenGL ES 3.0 / WebGL2).
    bool noPolygonMode = false;
    bool noClipDistance = false;
    bool noFloatLinear = false;
    bool noTextureReadback = false;
    bool noProgramBinary = false; ///< "no-program-binary": as if no program binary format
    bool noBaseInstance = false;  ///< "no-base-instance": as if OpenGL 3.3 without base instance
    int maxTargetSize = 0;        ///< "max-size=N": GL_MAX_TEXTURE_SIZE at most N
    long long memoryMiB = 0;      ///< "memory=N": N MiB of GPU memory
};
/// Parses the comma-separated list; throws UsageError naming the bad item and what is allowed.
DriverEmulation parseDriverEmulation(std::string_view text);
/// Applies `e` to facts read from the driver (only ever removing features or lowering limits).
void applyEmulation(GlInfo& info, const DriverEmulation& e);

struct ContextOptions {
    bool debug = true; ///< ask for a debug context and install the message callback
    /// Read PARKFX_GL_EMULATE from the environment (a bad value is a UsageError).
    bool readEnvironment = true;
    /// parkfx's program binary cache (gl/ProgramCache.h) in this folder; none when empty or
    /// where the driver offers no program binary format.
    std::filesystem::path programCache;
    /// parkfx's cache of the textures it makes on the CPU (core/TextureCache.h) in this
    /// folder, for the program whose build is `build` (programBuild()); none when either is
    /// empty or 0.
    std::filesystem::path textureCache;
    std::uint64_t build = 0;
    /// Headless: ask for OpenGL 4.6 core first, then 3.3 (a driver may give exactly what is
    /// asked for; the bench wants compute shaders for its limit reference).
    bool newestVersion = false;
};

class Context {
public:
    virtual ~Context() = default;
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    const GlInfo& info() const { return m_info; }
    DebugOutput& debug() { return m_debug; }
    /// "headless EGL (device)", "headless EGL (surfaceless)", "GLFW window".
    const std::string& kind() const { return m_kind; }
    /// The program cache every ShaderLibrary on this context uses; null when there is none.
    const std::shared_ptr<ProgramCache>& programCache() const { return m_programCache; }
    /// Replaces it (tests: a cache of their own); renderers made after use the new one.
    void setProgramCache(std::shared_ptr<ProgramCache> cache) { m_programCache = std::move(cache); }
    /// The texture cache renderers on this context make their textures through; null when
    /// there is none.
    const std::shared_ptr<TextureCache>& textureCache() const { return m_textureCache; }
    void setTextureCache(std::shared_ptr<TextureCache> cache) { m_textureCache = std::move(cache); }

protected:
    Context() = default;
    /// Called by subclasses once their context is current: reads GlInfo, checks 3.3, installs
    /// debug.
    void initialiseGl(std::string kind, const ContextOptions& options);

    GlInfo m_info;
    DebugOutput m_debug;
    std::string m_kind;
    std::shared_ptr<ProgramCache> m_programCache;
    std::shared_ptr<TextureCache> m_textureCache;
};

class HeadlessContext : public Context {
public:
    /// Throws RuntimeError with a one-line message saying what is missing and what to do.
    static std::unique_ptr<HeadlessContext> create(const ContextOptions& options = {});
    ~HeadlessContext() override;

private:
    HeadlessContext() = default;
    void* m_display = nullptr;
    void* m_context = nullptr;
};

} // namespace pfx::gl
