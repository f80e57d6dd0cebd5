#pragma once
/// The one include for OpenGL in parkfx, the platform seam's GL half
/// (gl/Platform.h has the rest).
///
/// Desktop: libepoxy resolves entry points for both GLX (the GLFW window) and
/// EGL (headless) contexts. The browser (emscripten, WebGL2): OpenGL ES 3.0's
/// header, and for the few desktop calls and names parkfx uses, stand-ins with
/// the desktop names. Each stand-in is only reached where GlInfo says the
/// feature exists (timer queries map to EXT_disjoint_timer_query_webgl2), or
/// does nothing where GlInfo says it is missing, so no other file needs to know
/// which of the two it is built for.

#if defined(__EMSCRIPTEN__)

#include <GLES3/gl3.h>
// (after gl3.h, whose types it uses; with the extensions' functions declared)
#define GL_GLEXT_PROTOTYPES 1
#include <GLES3/gl2ext.h>

// WebGL2's getBufferSubData, which emscripten offers under OpenGL's name.
extern "C" void glGetBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, void* data);

// Names of desktop OpenGL that OpenGL ES 3.0 lacks (their desktop values); the calls that
// take them are behind GlInfo's feature flags.
#define GL_CLIP_DISTANCE0 0x3000
#define GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER 0x8CDB
#define GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER 0x8CDC
#define GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS 0x8DA8
#define GL_FRAMEBUFFER_SRGB 0x8DB9
#define GL_TEXTURE_CUBE_MAP_SEAMLESS 0x884F
#define GL_SAMPLES_PASSED 0x8914
#define GL_TIME_ELAPSED 0x88BF
#define GL_COMPUTE_SHADER 0x91B9
#define GL_TIMESTAMP 0x8E28
#define GL_LINE 0x1B01
#define GL_FILL 0x1B02
#define GL_DEBUG_OUTPUT 0x92E0
#define GL_DEBUG_OUTPUT_SYNCHRONOUS 0x8242
#define GL_DEBUG_SEVERITY_NOTIFICATION 0x826B
#define GL_DEBUG_SOURCE_SHADER_COMPILER 0x8248
#define GL_DEBUG_TYPE_ERROR 0x824C
#define GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR 0x824D
#define GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR 0x824E
#define GL_DEBUG_TYPE_PERFORMANCE 0x8250
#define GL_TEXTURE_BORDER_COLOR 0x1004
#define GL_TEXTURE_MAX_ANISOTROPY_EXT 0x84FE
#define GL_SAMPLER_1D 0x8B5D
#define GL_SAMPLER_1D_SHADOW 0x8B61
#define GL_SAMPLER_1D_ARRAY 0x8DC0
#define GL_SAMPLER_1D_ARRAY_SHADOW 0x8DC3
#define GL_SAMPLER_2D_MULTISAMPLE 0x9108
#define GL_SAMPLER_2D_MULTISAMPLE_ARRAY 0x910B
#define GL_SAMPLER_BUFFER 0x8DC2
#define GL_SAMPLER_2D_RECT 0x8B63
#define GL_SAMPLER_2D_RECT_SHADOW 0x8B64
#define GL_INT_SAMPLER_1D 0x8DC9
#define GL_INT_SAMPLER_1D_ARRAY 0x8DCE
#define GL_INT_SAMPLER_2D_MULTISAMPLE 0x9109
#define GL_INT_SAMPLER_2D_MULTISAMPLE_ARRAY 0x910C
#define GL_INT_SAMPLER_BUFFER 0x8DD0
#define GL_INT_SAMPLER_2D_RECT 0x8DCD
#define GL_UNSIGNED_INT_SAMPLER_1D 0x8DD1
#define GL_UNSIGNED_INT_SAMPLER_1D_ARRAY 0x8DD6
#define GL_UNSIGNED_INT_SAMPLER_2D_MULTISAMPLE 0x910A
#define GL_UNSIGNED_INT_SAMPLER_2D_MULTISAMPLE_ARRAY 0x910D
#define GL_UNSIGNED_INT_SAMPLER_BUFFER 0x8DD8
#define GL_UNSIGNED_INT_SAMPLER_2D_RECT 0x8DD5
#ifndef GLAPIENTRY
#define GLAPIENTRY
#endif

using GLDEBUGPROC = void (*)(GLenum, GLenum, GLuint, GLenum, GLsizei, const GLchar*, const void*);

inline void glPolygonMode(GLenum, GLenum) {}
inline void glGetTexImage(GLenum, GLint, GLenum, GLenum, void*) {}
inline void glDebugMessageCallback(GLDEBUGPROC, const void*) {}
inline void glDebugMessageControl(GLenum, GLenum, GLenum, GLsizei, const GLuint*, GLboolean) {}
inline void glMaxShaderCompilerThreadsKHR(GLuint) {}
inline void glMaxShaderCompilerThreadsARB(GLuint) {}
inline void glQueryCounter(GLuint id, GLenum target) {
    glQueryCounterEXT(id, target);
}
inline void glGetQueryObjectui64v(GLuint id, GLenum pname, GLuint64* params) {
    glGetQueryObjectui64vEXT(id, pname, params);
}
/// ES 3.0 has no base vertex: GpuScene stores absolute indices there (GlInfo::hasBaseVertex)
/// and passes 0.
inline void glDrawElementsInstancedBaseVertex(GLenum mode, GLsizei count, GLenum type,
                                              const void* indices, GLsizei instances,
                                              GLint /*baseVertex*/) {
    glDrawElementsInstanced(mode, count, type, indices, instances);
}

namespace pfx::gl {
/// WebGL fixes a buffer's kind at its first binding: an index buffer must first be bound
/// as one (gl/Buffer.cpp).
inline constexpr bool kBufferKindAtFirstBind = true;
} // namespace pfx::gl

#else

#include <epoxy/gl.h>

namespace pfx::gl {
inline constexpr bool kBufferKindAtFirstBind = false;
} // namespace pfx::gl

#endif
