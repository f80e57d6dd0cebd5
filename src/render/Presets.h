#pragma once
/// Presets: one JSON file per task of the assignment (assets/presets/*.json, built into
/// the binary) naming the parameters to set and the camera bookmark.
///
///   { "name": "park", "description": "...",
///     "camera": {"position": [x, y, z], "yaw": deg, "pitch": deg},
///     "frames": 1,
///     "params": {"light.sun": true, "dof.s": 0.02},
///     "tour": [{"time": 0, "position": [x, y, z], "yaw": deg, "pitch": deg}, ...] }
///
/// "tour" (optional): camera keys the viewer flies through when the preset opens and
/// `parkfx record --camera-path tour` records.

#include "core/Camera.h"
#include "core/CameraPath.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace pfx {

struct Preset {
    std::string name;
    std::string description;
    std::optional<CameraPose> camera;
    int frames = 1; ///< frames rendered by `parkfx render`/`gallery` by default
    nlohmann::json params = nlohmann::json::object();
    std::vector<CameraKey> tour; ///< empty: none
    std::string source;          ///< where it was read from, for messages ("preset file 'x.json'")
};

/// The preset's camera bookmark, or the park overview for preset files without one.
CameraPose presetCamera(const Preset& preset);

/// Camera keys from a JSON array of {"time": s, "position": [x, y, z], "yaw": deg,
/// "pitch": deg}, checked as CameraPath::keys() checks them; throws UsageError naming
/// `where` and the key.
std::vector<CameraKey> parseCameraKeys(const nlohmann::json& keys, const std::string& where);
/// A camera path file: such an array (at most 1 MiB); throws UsageError naming the file.
CameraPath loadCameraPathFile(const std::filesystem::path& path);

/// Parses a preset; throws UsageError naming `where` and the problem.
Preset parsePreset(const std::string& text, const std::string& where);
Preset loadPresetFile(const std::filesystem::path& path);

/// The built-in presets, in gallery order.
const std::vector<Preset>& builtinPresets();
/// A built-in preset by name, or a preset file when `nameOrPath` ends in .json;
/// throws UsageError listing the known names.
Preset findPreset(const std::string& nameOrPath);

} // namespace pfx
