#pragma once
/// The headless subcommands of parkfx. Each returns the process exit code
/// and throws UsageError (exit 2) or RuntimeError (exit 1) for main() to report.

#include "cli/CliOptions.h"
#include "gl/ShaderSource.h"

#include <memory>
#include <string>
#include <vector>

namespace pfx {
struct Preset;
class Renderer;
class Settings;
namespace gl {
class Context;
}
} // namespace pfx

namespace pfx::cli {

int runRender(const Options& o);
int runGallery(const Options& o);
int runList(const Options& o);
int runBench(const Options& o);
int runSoak(const Options& o);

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

/// The built-in shaders, or those of `dir` when it is not empty.
std::shared_ptr<const gl::ShaderFiles> shaderFiles(const std::string& dir);

} // namespace pfx::cli
