// The viewer on the desktop (viewer/Platform.h): OpenGL 3.3 core, screenshots
// as files under app::screenshotDir().

#include "viewer/Platform.h"

#include "common/System.h"
#include "core/Error.h"
#include "core/Paths.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdlib>
#include <ctime>
#include <iostream>

namespace pfx::viewer {

GLFWwindow* openWindow(glm::ivec2 size, const std::string& title, bool debug) {
    if (const std::string why = app::missingDisplay(); !why.empty()) {
        throw RuntimeError("cannot open the viewer: " + why +
                           "; run 'parkfx render' or 'parkfx gallery' to render headless, or "
                           "use xvfb-run");
    }
    if (glfwInit() != GLFW_TRUE) {
        const char* why = nullptr;
        glfwGetError(&why);
        throw RuntimeError(std::string("cannot open the viewer: GLFW could not start (") +
                           (why != nullptr ? why : "unknown GLFW error") +
                           "); run 'parkfx render' or 'parkfx gallery' to render headless");
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, debug ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_FALSE);
    return glfwCreateWindow(size.x, size.y, title.c_str(), nullptr, nullptr);
}

const char* contextName() {
    return "OpenGL 3.3 core";
}

std::string windowError() {
    const char* text = nullptr;
    glfwGetError(&text);
    return text != nullptr ? text : "unknown GLFW error";
}

float windowContentScale(GLFWwindow* window) {
    float x = 1.0f;
    float y = 1.0f;
    glfwGetWindowContentScale(window, &x, &y);
    return std::max(x, y);
}

std::string uiFontPath() {
    return app::uiFontFile();
}

const char* windowAdvice() {
    return "update the GPU driver or Mesa, or render headless with 'parkfx render'";
}

bool escapeQuits() {
    return true;
}

const char* imguiShaderVersion() {
    return "#version 330 core";
}

std::string saveScreenshot(const Image& image) {
    const std::time_t t = std::time(nullptr);
    char name[64];
    std::strftime(name, sizeof(name), "parkfx-%Y%m%d-%H%M%S.png", std::localtime(&t));
    const std::filesystem::path path = app::screenshotDir() / name;
    savePng(path, image);
    std::cout << "screenshot: " << utf8(path) << "\n";
    return utf8(path);
}

} // namespace pfx::viewer
