#pragma once
/// What both front ends do around the Renderer: settings from a preset and --set values
/// (checked before a context opens), the shader sources, and what the context reports
/// (its driver's notes, its GL errors).

#include "gl/Context.h"
#include "gl/ShaderSource.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace pfx {
struct Preset;
class Renderer;
class Settings;
namespace app {
struct Options;
}
} // namespace pfx

namespace pfx::app {

/// Checks a preset and the --set values against a GL-free copy of the settings,
/// so bad input is reported (UsageError) before a context is opened.
void validateSettings(const Preset& preset, const std::vector<std::string>& sets);

/// Resets every parameter to its default, applies the preset, then each key=value of
/// `sets` in order.
void configure(Settings& settings, const Preset& preset, const std::vector<std::string>& sets);
void configure(Renderer& r, const Preset& preset, const std::vector<std::string>& sets);

/// Throws RuntimeError listing the GL errors the context has seen (polls glGetError first).
void reportGlErrors(gl::Context& ctx);

/// What this driver lacks (gl::driverNotes), on stderr.
void printDriverNotes(const gl::Context& ctx);

/// The context's options for a front end: a debug context or not, parkfx's program cache
/// in cacheDir("programs") unless --no-program-cache was given, its texture cache in
/// cacheDir("textures") unless --no-texture-cache was.
gl::ContextOptions contextOptions(const Options& o, bool debug);
/// Where parkfx caches `what` ("programs", "textures"): $PARKFX_CACHE_DIR/what,
/// $XDG_CACHE_HOME/parkfx/what or ~/.cache/parkfx/what (%LOCALAPPDATA%\parkfx\what on
/// Windows), the first whose variable is set; empty when none is.
std::filesystem::path cacheDir(const char* what);
/// "12 loaded, 3 compiled (3 new)", or why there is no cache.
std::string programCacheSummary(const gl::Context& ctx, const Options& o);
/// "13 loaded, 0 made", or why there is no cache.
std::string textureCacheSummary(const gl::Context& ctx, const Options& o);
/// A note for each cache that could not be written (what it holds is made at each start).
void printCacheProblems(const gl::Context& ctx);

/// The built-in shaders, or those of `dir` when it is not empty.
std::shared_ptr<const gl::ShaderFiles> shaderFiles(const std::string& dir);

} // namespace pfx::app
