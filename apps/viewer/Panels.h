#pragma once
/// The viewer's ImGui panels. They read and write the renderer's state and
/// the viewer's UI state; drawing the frame is not their business.

#include "core/Camera.h"
#include "gl/Texture.h"
#include "render/Presets.h"
#include "render/Renderer.h"

#include <array>
#include <map>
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
    float scale = 1.0f;                ///< the panel's scale (pixels per point)
    /// With recordItems: where each widget was drawn this frame (min x, min y, max x, max y
    /// in window pixels, top left first), by parameter key, "group:NAME" for a group's
    /// header, or the button's label: what the page's tests click.
    bool recordItems = false;
    std::map<std::string, std::array<float, 4>> items;

    // Requests from the panels, handled by the viewer loop.
    int requestPreset = -1;
    bool requestReload = false;
    bool requestScreenshot = false;
    bool requestBookmark = false;
    bool requestTour = false; ///< (re)start the preset's tour from its beginning
    bool tourAvailable = false;
    bool touring = false; ///< the camera follows the preset's tour

    /// Where the last widget was drawn, under `name` (when recordItems is on).
    void recordItem(const std::string& name);
};

/// Draws every panel for this frame.
void drawPanels(Renderer& renderer, Camera& camera, UiState& ui);

} // namespace pfx::viewer
