#pragma once
/// The interactive viewer: a GLFW window, the Renderer, ImGui panels
/// (presets, parameters, timings, buffers, shaders), fly and orbit camera,
/// F12 screenshots, shader hot reload.

#include "common/CommandLine.h"
#include "core/Camera.h"
#include "render/Presets.h"

#include <glm/vec2.hpp>

#include <memory>

namespace pfx {
class Renderer;
}

namespace pfx::viewer {

struct UiState;

/// One viewer. step() runs one frame: the native loop (run()) calls it until the window
/// closes, the browser's main loop once an animation frame.
class Session {
public:
    /// Opens the window and starts the renderer with `o`'s preset and --set values;
    /// throws UsageError for bad ones (before a window opens), RuntimeError without a display.
    explicit Session(const app::Options& o);
    ~Session();
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    /// One frame: input, the renderer, the panels, the swap; false once it should end.
    bool step();
    /// The --screenshot and the GL error check of the end; returns the exit code.
    int finish();

    Renderer& renderer();
    UiState& ui();
    Camera& camera();
    const Preset& preset() const;
    /// Applies `p` with the command line's --set values after it, and its camera bookmark.
    void applyPreset(const Preset& p);
    glm::ivec2 framebufferSize() const;
    /// Frames stepped so far.
    int frames() const;
    /// The panel's scale where the platform does not tell it (the browser's page does).
    void setUiScale(float scale);
    /// A wheel turned by (dx, dy) notches (up and right positive): what GLFW's scroll
    /// callback reports, for a platform whose GLFW reports it otherwise (the page turns
    /// the browser's wheel events into notches).
    void scroll(double dx, double dy);

private:
    struct State;
    std::unique_ptr<State> m;
};

/// Runs until the window closes (or `o.viewFrames` frames); returns the exit code.
int run(const app::Options& o);

} // namespace pfx::viewer
