#pragma once
/// The interactive viewer: a GLFW window, the Renderer, ImGui panels
/// (presets, parameters, timings, buffers, shaders), fly and orbit camera,
/// F12 screenshots, shader hot reload.

#include "common/CommandLine.h"

namespace pfx::viewer {

/// Runs until the window closes (or `o.viewFrames` frames); returns the exit code.
int run(const app::Options& o);

} // namespace pfx::viewer
