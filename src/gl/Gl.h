#pragma once
/// The one include for OpenGL in parkfx: libepoxy resolves entry points for
/// both GLX (the GLFW window) and EGL (headless) contexts.

#include <epoxy/gl.h>
