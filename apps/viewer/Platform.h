#pragma once
/// What the viewer does differently on each platform, chosen when it is linked:
/// viewer/Desktop.cpp on the desktop, web/Browser.cpp in the browser (with
/// viewer/Window.cpp's and web/WebWindow.cpp's WindowContext::create).

#include "core/Image.h"

#include <string>

namespace pfx::viewer {

/// The #version line ImGui's OpenGL backend compiles its shaders with.
const char* imguiShaderVersion();
/// Saves `image` as the user's screenshot; returns where it went, for the panel.
std::string saveScreenshot(const Image& image);

} // namespace pfx::viewer
