#pragma once
/// What the viewer does differently on each platform, chosen when it is linked:
/// viewer/Desktop.cpp on the desktop, web/Browser.cpp in the browser (with
/// viewer/Window.cpp's and web/WebWindow.cpp's WindowContext::create).

#include "core/Image.h"

#include <glm/vec2.hpp>

#include <string>

struct GLFWwindow;

namespace pfx::viewer {

/// The platform's window and context for WindowContext::create, GLFW initialised first:
/// OpenGL 3.3 core on the desktop, WebGL2 in the browser. Null when GLFW cannot make the
/// window (GLFW's error says why); throws RuntimeError for what the platform can name (no
/// display, GLFW not starting).
GLFWwindow* openWindow(glm::ivec2 size, const std::string& title, bool debug);
/// "OpenGL 3.3 core", "WebGL2", for messages.
const char* contextName();
/// Why the last window could not be made, for the message.
std::string windowError();
/// What the user can do when no window can be made.
const char* windowAdvice();

/// The window's content scale (pixels per point: 2 on a 2x screen); 0 where the platform
/// does not say (the page sets it, Session::setUiScale).
float windowContentScale(GLFWwindow* window);
/// The TrueType font the panel is drawn with (empty or missing: ImGui's own).
std::string uiFontPath();
/// The #version line ImGui's OpenGL backend compiles its shaders with.
const char* imguiShaderVersion();
/// Whether Esc closes the viewer (a page has no window to close: Esc stays the browser's).
bool escapeQuits();
/// Saves `image` as the user's screenshot; returns where it went, for the panel.
std::string saveScreenshot(const Image& image);

} // namespace pfx::viewer
