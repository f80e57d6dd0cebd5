#include "viewer/Window.h"

#include "core/Error.h"
#include "viewer/Platform.h"

#include <GLFW/glfw3.h>

namespace pfx::viewer {

std::unique_ptr<WindowContext> WindowContext::create(glm::ivec2 size, const std::string& title,
                                                     const gl::ContextOptions& options) {
    GLFWwindow* window = openWindow(size, title, options.debug);
    if (window == nullptr) {
        const std::string why = windowError();
        glfwTerminate();
        throw RuntimeError(std::string("cannot open a window with ") + contextName() + " (" + why +
                           "): " + windowAdvice());
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    std::unique_ptr<WindowContext> ctx(new WindowContext());
    ctx->m_window = window;
    ctx->initialiseGl("GLFW window", options);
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
