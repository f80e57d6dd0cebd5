#pragma once
/// Files built into the binary (generated at build time by cmake/Embed.cmake):
/// every shader under shaders/, every preset under assets/presets/ and the
/// default paint image under assets/paint/, so
/// parkfx runs from any directory.

#include <map>
#include <string>

namespace pfx {

/// Path relative to shaders/ (e.g. "common/frame.glsl") -> file text.
const std::map<std::string, std::string>& embeddedShaders();
/// File name (e.g. "park.json") -> file text.
const std::map<std::string, std::string>& embeddedPresets();
/// Path relative to assets/ (e.g. "paint/parkfx.png") -> the file's bytes.
const std::map<std::string, std::string>& embeddedAssets();

} // namespace pfx
