#include "viewer/Window.h"

#include "core/Error.h"

#include <GLFW/glfw3.h>

#include <cstdlib>

namespace pfx::viewer {
namespace {

std::string glfwError() {
    const char* text = nullptr;
    glfwGetError(&text);
    return text != nullptr ? text : "unknown GLFW error";
}

} // namespace

std::unique_ptr<WindowContext> WindowContext::create(glm::ivec2 size, const std::string& title,
                                                     bool debug) {
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((display == nullptr || *display == '\0') && (wayland == nullptr || *wayland == '\0')) {
        throw RuntimeError("cannot open the viewer: no display (DISPLAY is not set); run "
                           "'parkfx render' or 'parkfx gallery' to render headless, or use "
                           "xvfb-run");
    }
    if (glfwInit() != GLFW_TRUE) {
        throw RuntimeError("cannot open the viewer: GLFW could not start (" + glfwError() +
                           "); run 'parkfx render' or 'parkfx gallery' to render headless");
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, debug ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_FALSE);
    GLFWwindow* window = glfwCreateWindow(size.x, size.y, title.c_str(), nullptr, nullptr);
    if (window == nullptr) {
        const std::string why = glfwError();
        glfwTerminate();
        throw RuntimeError("cannot open a window with OpenGL 3.3 core (" + why +
                           "): update the GPU driver or Mesa, or render headless with "
                           "'parkfx render'");
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    std::unique_ptr<WindowContext> ctx(new WindowContext());
    ctx->m_window = window;
    ctx->initialiseGl("GLFW window", gl::ContextOptions{debug});
    return ctx;
}

WindowContext::~WindowContext() {
    m_debug.uninstall();
    if (m_window != nullptr) {
        glfwDestroyWindow(m_window);
    }
    glfwTerminate();
}

glm::ivec2 WindowContext::framebufferSize() const {
    glm::ivec2 s{0};
    glfwGetFramebufferSize(m_window, &s.x, &s.y);
    return s;
}

bool WindowContext::minimised() const {
    const glm::ivec2 s = framebufferSize();
    return s.x <= 0 || s.y <= 0 || glfwGetWindowAttrib(m_window, GLFW_ICONIFIED) == GLFW_TRUE;
}

} // namespace pfx::viewer
