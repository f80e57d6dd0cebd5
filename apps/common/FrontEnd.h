#pragma once
/// What both front ends do around the Renderer: settings from a preset and --set values
/// (checked before a context opens), the shader sources, and what the context reports
/// (its driver's notes, its GL errors).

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

/// The built-in shaders, or those of `dir` when it is not empty.
std::shared_ptr<const gl::ShaderFiles> shaderFiles(const std::string& dir);

} // namespace pfx::app
