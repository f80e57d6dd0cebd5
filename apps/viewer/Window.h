#pragma once
/// A GLFW window with a current OpenGL 3.3 core context: the same gl::Context
/// the headless runs get, so the same Renderer draws into both.

#include "gl/Context.h"

#include <glm/vec2.hpp>

#include <memory>
#include <string>

struct GLFWwindow;

namespace pfx::viewer {

class WindowContext : public gl::Context {
public:
    /// Throws RuntimeError with a one-line reason (no display, no OpenGL 3.3).
    static std::unique_ptr<WindowContext> create(glm::ivec2 size, const std::string& title,
                                                 const gl::ContextOptions& options);
    ~WindowContext() override;

    GLFWwindow* window() const { return m_window; }
    glm::ivec2 framebufferSize() const;
    bool minimised() const;

private:
    WindowContext() = default;
    GLFWwindow* m_window = nullptr;
};

} // namespace pfx::viewer
