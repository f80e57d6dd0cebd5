// The viewer in the browser (viewer/Platform.h): a WebGL2 context on the page's
// canvas, the panel's font from the page's preloaded files, screenshots handed
// to the browser as a PNG download.

#include "viewer/Platform.h"

#include "core/Error.h"

#include <GLFW/glfw3.h>
#include <emscripten.h>

#include <ctime>

namespace pfx::viewer {

GLFWwindow* openWindow(glm::ivec2 size, const std::string& title, bool /*debug*/) {
    if (glfwInit() != GLFW_TRUE) {
        throw RuntimeError("cannot start the page's GLFW (the browser's canvas is missing)");
    }
    glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
    return glfwCreateWindow(size.x, size.y, title.c_str(), nullptr, nullptr);
}

const char* contextName() {
    return "WebGL2";
}

std::string windowError() {
    return "the browser gave the canvas no WebGL2 context";
}

float windowContentScale(GLFWwindow* /*window*/) {
    return 0.0f;
} // the page sets it

std::string uiFontPath() {
    return "/fonts/DejaVuSans.ttf";
}

const char* windowAdvice() {
    return "turn on the browser's hardware acceleration, or try a current Firefox, Chrome, "
           "Edge or Safari";
}

bool escapeQuits() {
    return false;
}

const char* imguiShaderVersion() {
    return "#version 300 es";
}

std::string saveScreenshot(const Image& image) {
    const std::time_t t = std::time(nullptr);
    char name[64];
    std::strftime(name, sizeof(name), "parkfx-%Y%m%d-%H%M%S.png", std::localtime(&t));
    const std::string path = std::string("/tmp/") + name;
    savePng(path, image);
    // clang-format off
    EM_ASM({
        const path = UTF8ToString($0);
        const blob = new Blob([FS.readFile(path)], {type: "image/png"});
        FS.unlink(path);
        const link = document.createElement("a");
        link.href = URL.createObjectURL(blob);
        link.download = UTF8ToString($1);
        document.body.appendChild(link);
        link.click();
        link.remove();
        setTimeout(() => URL.revokeObjectURL(link.href), 1000);
    }, path.c_str(), name);
    // clang-format on
    return std::string("downloaded ") + name;
}

} // namespace pfx::viewer
