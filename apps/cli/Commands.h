#pragma once
/// The headless subcommands of parkfx. Each returns the process exit code
/// and throws UsageError (exit 2) or RuntimeError (exit 1) for main() to report.

#include "cli/CliOptions.h"
#include "gl/ShaderSource.h"

#include <memory>

namespace pfx::cli {

int runRender(const Options& o);
int runGallery(const Options& o);
int runList(const Options& o);
int runBench(const Options& o);

/// The built-in shaders, or those of `dir` when it is not empty.
std::shared_ptr<const gl::ShaderFiles> shaderFiles(const std::string& dir);

} // namespace pfx::cli
