#pragma once
/// The viewer's ImGui panels. They read and write the renderer's state and
/// the viewer's UI state; drawing the frame is not their business.

#include "core/Camera.h"
#include "gl/Texture.h"
#include "render/Presets.h"
#include "render/Renderer.h"

#include <string>
#include <vector>

namespace pfx::viewer {

struct UiState {
    bool visible = true;
    int presetIndex = 0;
    std::string presetName;
    bool paused = false;
    double time = 0.0;
    float timeScale = 1.0f;
    bool autoReload = false;
    bool reloadAvailable = false;
    std::string shaderSource;
    std::string reloadStatus;
    std::vector<std::string> reloadErrors;
    std::string lastError; ///< a rejected parameter value, a failed action
    std::string lastScreenshot;
    int targetIndex = 0;
    int targetLayer = 0;
    gl::Texture2D targetView; ///< what the buffers panel shows
    float targetScale = 1.0f;
    std::vector<EffectAction> actions; ///< every effect's buttons and keys, gathered once

    // Requests from the panels, handled by the viewer loop.
    int requestPreset = -1;
    bool requestReload = false;
    bool requestScreenshot = false;
    bool requestBookmark = false;
};

/// Draws every panel for this frame.
void drawPanels(Renderer& renderer, Camera& camera, UiState& ui);

} // namespace pfx::viewer
