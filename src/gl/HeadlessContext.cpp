// Headless OpenGL through EGL: the device platform first (a GPU driver's
// device, or Mesa's software device), then Mesa's surfaceless platform.
// The context is core profile 3.3 with no surface; rendering goes to FBOs.

#include "gl/Context.h"

#include "core/Error.h"

#include <epoxy/egl.h>

#include <cstdio>
#include <string>
#include <vector>

namespace pfx::gl {

namespace {

bool clientHas(const char* ext) {
    return epoxy_has_egl_extension(EGL_NO_DISPLAY, ext);
}

std::string eglErrorName(EGLint e) {
    switch (e) {
    case EGL_BAD_MATCH:
        return "EGL_BAD_MATCH: no OpenGL 3.3 core profile here";
    case EGL_BAD_ATTRIBUTE:
        return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
        return "EGL_BAD_CONFIG";
    case EGL_BAD_ALLOC:
        return "EGL_BAD_ALLOC: out of memory";
    case EGL_BAD_DISPLAY:
        return "EGL_BAD_DISPLAY";
    case EGL_NOT_INITIALIZED:
        return "EGL_NOT_INITIALIZED";
    default: {
        char buf[32];
        std::snprintf(buf, sizeof(buf), "EGL error 0x%04x", static_cast<unsigned>(e));
        return buf;
    }
    }
}

struct Attempt {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    std::string kind;
};

EGLContext createContext(EGLDisplay display, EGLConfig config, int major, int minor, bool debug) {
    std::vector<EGLint> attribs = {
        EGL_CONTEXT_MAJOR_VERSION,       major,
        EGL_CONTEXT_MINOR_VERSION,       minor,
        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT};
    if (debug) {
        attribs.insert(attribs.end(), {EGL_CONTEXT_OPENGL_DEBUG, EGL_TRUE});
    }
    attribs.push_back(EGL_NONE);
    EGLContext ctx = eglCreateContext(display, config, EGL_NO_CONTEXT, attribs.data());
    if (ctx == EGL_NO_CONTEXT && debug) {
        // EGL 1.4 drivers reject EGL_CONTEXT_OPENGL_DEBUG: try once without it.
        attribs.resize(attribs.size() - 3);
        attribs.push_back(EGL_NONE);
        ctx = eglCreateContext(display, config, EGL_NO_CONTEXT, attribs.data());
    }
    return ctx;
}

EGLContext makeContext(EGLDisplay display, const ContextOptions& options, std::string& why) {
    const bool debug = options.debug;
    if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
        why = "eglBindAPI(EGL_OPENGL_API) failed";
        return EGL_NO_CONTEXT;
    }
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!epoxy_has_egl_extension(display, "EGL_KHR_no_config_context")) {
        const EGLint want[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLint count = 0;
        if (eglChooseConfig(display, want, &config, 1, &count) != EGL_TRUE || count == 0) {
            why = "no EGL config with OpenGL support";
            return EGL_NO_CONTEXT;
        }
    }
    if (!epoxy_has_egl_extension(display, "EGL_KHR_surfaceless_context")) {
        why = "EGL_KHR_surfaceless_context is missing";
        return EGL_NO_CONTEXT;
    }
    // Some drivers give exactly the version asked for: the newest core first when wanted.
    EGLContext ctx =
        options.newestVersion ? createContext(display, config, 4, 6, debug) : EGL_NO_CONTEXT;
    if (ctx == EGL_NO_CONTEXT) {
        ctx = createContext(display, config, 3, 3, debug);
    }
    if (ctx == EGL_NO_CONTEXT) {
        why = "eglCreateContext for OpenGL 3.3 core failed (" + eglErrorName(eglGetError()) + ")";
        return EGL_NO_CONTEXT;
    }
    if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx) != EGL_TRUE) {
        eglDestroyContext(display, ctx);
        why = "eglMakeCurrent without a surface failed";
        return EGL_NO_CONTEXT;
    }
    return ctx;
}

bool tryDisplay(EGLDisplay display, std::string kind, const ContextOptions& options, Attempt& out,
                std::string& why) {
    if (display == EGL_NO_DISPLAY) {
        return false;
    }
    EGLint major = 0;
    EGLint minor = 0;
    if (eglInitialize(display, &major, &minor) != EGL_TRUE) {
        why = kind + ": eglInitialize failed";
        return false;
    }
    std::string reason;
    EGLContext ctx = makeContext(display, options, reason);
    if (ctx == EGL_NO_CONTEXT) {
        why = kind + ": " + reason;
        eglTerminate(display);
        return false;
    }
    out = {display, ctx, std::move(kind)};
    return true;
}

bool tryDevices(const ContextOptions& options, Attempt& out, std::string& why) {
    if (!clientHas("EGL_EXT_device_enumeration") || !clientHas("EGL_EXT_platform_device")) {
        why = "EGL has no device platform";
        return false;
    }
    EGLint count = 0;
    if (eglQueryDevicesEXT(0, nullptr, &count) != EGL_TRUE || count == 0) {
        why = "EGL lists no devices";
        return false;
    }
    std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
    eglQueryDevicesEXT(count, devices.data(), &count);
    // Hardware devices before Mesa's software device.
    for (int pass = 0; pass < 2; ++pass) {
        for (EGLDeviceEXT device : devices) {
            const char* exts = eglQueryDeviceStringEXT(device, EGL_EXTENSIONS);
            const bool software =
                exts != nullptr &&
                std::string(exts).find("EGL_MESA_device_software") != std::string::npos;
            if (software != (pass == 1)) {
                continue;
            }
            EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
            if (tryDisplay(display,
                           software ? "headless EGL (software device)" : "headless EGL (device)",
                           options, out, why)) {
                return true;
            }
        }
    }
    return false;
}

bool trySurfaceless(const ContextOptions& options, Attempt& out, std::string& why) {
    if (!clientHas("EGL_MESA_platform_surfaceless")) {
        why += (why.empty() ? "" : "; ") + std::string("EGL has no Mesa surfaceless platform");
        return false;
    }
    EGLDisplay display =
        eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    std::string reason;
    if (tryDisplay(display, "headless EGL (surfaceless)", options, out, reason)) {
        return true;
    }
    why += (why.empty() ? "" : "; ") + reason;
    return false;
}

} // namespace

std::unique_ptr<HeadlessContext> HeadlessContext::create(const ContextOptions& options) {
    if (!epoxy_has_egl()) {
        throw RuntimeError("no EGL library found: install libegl1 and libegl-mesa0 (or a GPU "
                           "driver's EGL) to render headless");
    }
    Attempt attempt;
    std::string why;
    if (!tryDevices(options, attempt, why) && !trySurfaceless(options, attempt, why)) {
        throw RuntimeError("cannot create a headless OpenGL 3.3 context (" + why +
                           "): install libegl-mesa0 and libgl1-mesa-dri, or a GPU driver with EGL");
    }
    std::unique_ptr<HeadlessContext> ctx(new HeadlessContext());
    ctx->m_display = attempt.display;
    ctx->m_context = attempt.context;
    ctx->initialiseGl(attempt.kind, options);
    return ctx;
}

HeadlessContext::~HeadlessContext() {
    m_debug.uninstall();
    auto display = static_cast<EGLDisplay>(m_display);
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display, static_cast<EGLContext>(m_context));
    eglTerminate(display);
}

} // namespace pfx::gl
