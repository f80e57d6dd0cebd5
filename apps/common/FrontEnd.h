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

/// The context's options for a front end: a debug context or not, and parkfx's program
/// cache in programCacheDir() unless --no-program-cache was given.
gl::ContextOptions contextOptions(const Options& o, bool debug);
/// Where programs are cached: $PARKFX_CACHE_DIR/programs, $XDG_CACHE_HOME/parkfx/programs or
/// ~/.cache/parkfx/programs, the first whose variable is set; empty when none is.
std::filesystem::path programCacheDir();
/// "12 loaded, 3 compiled (3 new)", or why there is no cache.
std::string programCacheSummary(const gl::Context& ctx, const Options& o);
/// A note when the program cache could not be written (the programs are compiled each start).
void printProgramCacheProblem(const gl::Context& ctx);

/// The built-in shaders, or those of `dir` when it is not empty.
std::shared_ptr<const gl::ShaderFiles> shaderFiles(const std::string& dir);

} // namespace pfx::app
