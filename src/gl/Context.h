#pragma once
/// A current OpenGL 3.3 core context: the headless EGL one here, the GLFW
/// window one in the viewer. Both hand the same Renderer the same GL.
/// The context is created before and destroyed after every GL object.

#include "gl/Debug.h"

#include <memory>
#include <string>

namespace pfx::gl {

struct ContextOptions {
    bool debug = true; ///< ask for a debug context and install the message callback
};

class Context {
public:
    virtual ~Context() = default;
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    const GlInfo& info() const { return m_info; }
    DebugOutput& debug() { return m_debug; }
    /// "headless EGL (device)", "headless EGL (surfaceless)", "GLFW window".
    const std::string& kind() const { return m_kind; }

protected:
    Context() = default;
    /// Called by subclasses once their context is current: reads GlInfo, checks 3.3, installs debug.
    void initialiseGl(std::string kind, const ContextOptions& options);

    GlInfo m_info;
    DebugOutput m_debug;
    std::string m_kind;
};

class HeadlessContext : public Context {
public:
    /// Throws RuntimeError with a one-line message saying what is missing and what to do.
    static std::unique_ptr<HeadlessContext> create(const ContextOptions& options = {});
    ~HeadlessContext() override;

private:
    HeadlessContext() = default;
    void* m_display = nullptr;
    void* m_context = nullptr;
};

} // namespace pfx::gl
