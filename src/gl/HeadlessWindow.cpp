// Headless OpenGL where there is no EGL (Windows): a GLFW window that is never shown,
// with the same 3.3 core context (4.6 first when asked) the EGL path makes. Rendering
// goes to FBOs; the window's own framebuffer is never drawn to.

#include "gl/Context.h"

#include "core/Error.h"

#include <GLFW/glfw3.h>

#include <string>

namespace pfx::gl {

namespace {

std::string lastGlfwError() {
    const char* text = nullptr;
    glfwGetError(&text);
    return text != nullptr ? text : "no reason given";
}

GLFWwindow* openHidden(int major, int minor, bool debug) {
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, major);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, minor);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, debug ? GLFW_TRUE : GLFW_FALSE);
    return glfwCreateWindow(16, 16, "parkfx (headless)", nullptr, nullptr);
}

} // namespace

std::unique_ptr<HeadlessContext> HeadlessContext::create(const ContextOptions& options) {
    if (glfwInit() != GLFW_TRUE) {
        throw RuntimeError("cannot start GLFW for a headless OpenGL context (" + lastGlfwError() +
                           ")");
    }
    GLFWwindow* window = options.newestVersion ? openHidden(4, 6, options.debug) : nullptr;
    if (window == nullptr) {
        window = openHidden(3, 3, options.debug);
    }
    if (window == nullptr) {
        const std::string why = lastGlfwError();
        glfwTerminate();
        throw RuntimeError("cannot create a hidden window with an OpenGL 3.3 core context (" + why +
                           "): update the graphics driver");
    }
    glfwMakeContextCurrent(window);
    std::unique_ptr<HeadlessContext> ctx(new HeadlessContext());
    ctx->m_context = window;
    ctx->initialiseGl("headless (hidden window)", options);
    return ctx;
}

HeadlessContext::~HeadlessContext() {
    m_debug.uninstall();
    glfwMakeContextCurrent(nullptr);
    glfwDestroyWindow(static_cast<GLFWwindow*>(m_context));
    glfwTerminate();
}

} // namespace pfx::gl
