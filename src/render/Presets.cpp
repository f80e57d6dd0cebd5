#include "render/Presets.h"

#include "core/Error.h"
#include "core/Paths.h"
#include "render/Embedded.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace pfx {
namespace {

constexpr std::size_t kMaxPresetBytes = 1 << 20;

/// Built-in presets in the order the gallery shows them: the showcase, then the
/// assignment's task order.
constexpr const char* kOrder[] = {"showcase",    "park",     "dusk",  "fisheye",     "glass",
                                  "dof",         "hatching", "paint", "shadows-vsm", "shadows-pcf",
                                  "shadows-csm", "relief",   "ssao",  "all"};

float number(const nlohmann::json& j, const char* key, const std::string& where,
             const std::string& what) {
    if (!j.contains(key) || !j[key].is_number()) {
        throw UsageError(where + ": " + what + "." + key + " must be a number");
    }
    const double v = j[key].get<double>();
    if (!std::isfinite(static_cast<float>(v))) {
        throw UsageError(where + ": " + what + "." + key + " is " + j[key].dump() +
                         ", beyond a float's range; give a finite number");
    }
    return static_cast<float>(v);
}

/// The text of a JSON file of at most 1 MiB; UsageError naming `where` if it cannot be had.
std::string readJsonFile(const std::filesystem::path& path, const std::string& where) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        throw UsageError(where + " does not exist or is not a file");
    }
    const auto bytes = std::filesystem::file_size(path, ec);
    if (!ec && bytes > kMaxPresetBytes) {
        throw UsageError(where + " is larger than 1 MiB");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw UsageError(where + " cannot be read");
    }
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

/// {"position": [x, y, z], "yaw": deg, "pitch": deg} (and, for a key, "time": s).
CameraPose pose(const nlohmann::json& c, const std::string& where, const std::string& what) {
    if (!c.is_object() || !c.contains("position") || !c["position"].is_array() ||
        c["position"].size() != 3 ||
        !std::all_of(c["position"].begin(), c["position"].end(),
                     [](const auto& v) { return v.is_number(); })) {
        throw UsageError(where + ": " + what +
                         " must be {\"position\": [x, y, z], \"yaw\": deg, \"pitch\": deg}");
    }
    CameraPose pose;
    for (int i = 0; i < 3; ++i) {
        const double v = c["position"][static_cast<std::size_t>(i)].get<double>();
        if (!std::isfinite(static_cast<float>(v))) {
            throw UsageError(where + ": " + what + ".position[" + std::to_string(i) + "] is " +
                             c["position"][static_cast<std::size_t>(i)].dump() +
                             ", beyond a float's range; give a finite number");
        }
        pose.position[i] = static_cast<float>(v);
    }
    pose.yaw = number(c, "yaw", where, what);
    pose.pitch = number(c, "pitch", where, what);
    if (pose.pitch < -89.0f || pose.pitch > 89.0f) {
        throw UsageError(where + ": " + what + ".pitch must be in [-89, 89] degrees");
    }
    return pose;
}

} // namespace

std::vector<CameraKey> parseCameraKeys(const nlohmann::json& keys, const std::string& where) {
    if (!keys.is_array()) {
        throw UsageError(where + " must be an array of keys {\"time\": s, \"position\": [x, y, "
                                 "z], \"yaw\": deg, \"pitch\": deg}");
    }
    std::vector<CameraKey> out;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const std::string what = "key " + std::to_string(i + 1);
        CameraKey k;
        k.pose = pose(keys[i], where, what);
        k.time = number(keys[i], "time", where, what);
        for (const auto& [name, value] : keys[i].items()) {
            if (name != "time" && name != "position" && name != "yaw" && name != "pitch") {
                throw UsageError(where + ": " + what + " has an unknown key '" + name +
                                 "' (allowed: time, position, yaw, pitch)");
            }
        }
        out.push_back(k);
    }
    (void)CameraPath::keys(out, where); // the same checks as the path's
    return out;
}

CameraPath loadCameraPathFile(const std::filesystem::path& path) {
    const std::string where = "camera path file '" + utf8(path) + "'";
    const std::string text = readJsonFile(path, where);
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw UsageError(where + ": not valid JSON with finite numbers (" + std::string(e.what()) +
                         ")");
    }
    return CameraPath::keys(parseCameraKeys(j, where), where);
}

CameraPose presetCamera(const Preset& preset) {
    return preset.camera.value_or(CameraPose{{26.0f, 14.0f, 34.0f}, -38.0f, -20.0f});
}

Preset parsePreset(const std::string& text, const std::string& where) {
    if (text.size() > kMaxPresetBytes) {
        throw UsageError(where + ": preset is larger than 1 MiB");
    }
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        throw UsageError(where + ": not valid JSON (" + std::string(e.what()) + ")");
    } catch (const nlohmann::json::out_of_range& e) {
        // A number beyond a double's range (1e999): the parser names it.
        throw UsageError(where + ": a number is out of range, numbers must be finite (" +
                         std::string(e.what()) + ")");
    }
    if (!j.is_object()) {
        throw UsageError(where + ": a preset must be a JSON object");
    }
    static const char* kKnown[] = {"name", "description", "camera", "frames", "params", "tour"};
    for (const auto& [key, value] : j.items()) {
        if (std::find(std::begin(kKnown), std::end(kKnown), key) == std::end(kKnown)) {
            throw UsageError(where + ": unknown key '" + key +
                             "' (allowed: name, description, camera, frames, params, tour)");
        }
    }
    Preset p;
    p.source = where;
    if (!j.contains("name") || !j["name"].is_string() || j["name"].get<std::string>().empty()) {
        throw UsageError(where + ": \"name\" must be a non-empty string");
    }
    p.name = j["name"].get<std::string>();
    if (j.contains("description")) {
        if (!j["description"].is_string()) {
            throw UsageError(where + ": \"description\" must be a string");
        }
        p.description = j["description"].get<std::string>();
    }
    if (j.contains("frames")) {
        if (!j["frames"].is_number_integer() || j["frames"].get<long long>() < 1 ||
            j["frames"].get<long long>() > 100000) {
            throw UsageError(where + ": \"frames\" must be an integer in [1, 100000]");
        }
        p.frames = j["frames"].get<int>();
    }
    if (j.contains("camera")) {
        p.camera = pose(j["camera"], where, "camera");
    }
    if (j.contains("tour")) {
        p.tour = parseCameraKeys(j["tour"], where + ": \"tour\"");
        if (!p.camera) {
            p.camera = p.tour.front().pose;
        }
    }
    if (j.contains("params")) {
        if (!j["params"].is_object()) {
            throw UsageError(where + ": \"params\" must be an object of \"key\": value");
        }
        p.params = j["params"];
    }
    return p;
}

Preset loadPresetFile(const std::filesystem::path& path) {
    const std::string where = "preset file '" + utf8(path) + "'";
    return parsePreset(readJsonFile(path, where), where);
}

const std::vector<Preset>& builtinPresets() {
    static const std::vector<Preset> presets = [] {
        std::vector<Preset> out;
        const auto& files = embeddedPresets();
        for (const char* name : kOrder) {
            const auto it = files.find(std::string(name) + ".json");
            if (it != files.end()) {
                out.push_back(parsePreset(it->second, "built-in preset " + it->first));
            }
        }
        // Any preset file not in kOrder comes last, alphabetically.
        for (const auto& [file, text] : files) {
            const std::string stem = file.substr(0, file.size() - 5);
            if (std::find(std::begin(kOrder), std::end(kOrder), stem) == std::end(kOrder)) {
                out.push_back(parsePreset(text, "built-in preset " + file));
            }
        }
        return out;
    }();
    return presets;
}

Preset findPreset(const std::string& nameOrPath) {
    if (nameOrPath.size() > 5 && nameOrPath.ends_with(".json")) {
        return loadPresetFile(pathFromUtf8(nameOrPath));
    }
    std::string names;
    for (const Preset& p : builtinPresets()) {
        if (p.name == nameOrPath) {
            return p;
        }
        names += (names.empty() ? "" : ", ") + p.name;
    }
    throw UsageError("unknown preset '" + nameOrPath + "'; presets: " + names +
                     " (or a path to a .json preset file)");
}

} // namespace pfx
