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
}

namespace pfx::cli {

int runRender(const Options& o);
int runGallery(const Options& o);
int runList(const Options& o);
int runBench(const Options& o);

/// Checks a preset and the --set values against a GL-free copy of the settings,
/// so bad input is reported (UsageError) before a context is opened.
void validateSettings(const Preset& preset, const std::vector<std::string>& sets);

/// The built-in shaders, or those of `dir` when it is not empty.
std::shared_ptr<const gl::ShaderFiles> shaderFiles(const std::string& dir);

} // namespace pfx::cli
