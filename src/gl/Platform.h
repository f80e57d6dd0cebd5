#pragma once
/// The platform seam: what differs between desktop OpenGL 3.3 core and OpenGL
/// ES 3.0 / WebGL2, in one place. The GL header and loader are gl/Gl.h, the
/// contexts derive from gl::Context (headless EGL here, the GLFW window in the
/// viewer); this file has the shader header of each dialect, the extension
/// query, and the optional features GlInfo records (gl/Debug.h). Code above
/// src/gl asks GlInfo or calls the wrappers of gl/State.h, never the loader.
///
/// | feature            | desktop 3.3 core | ES 3.0 / WebGL2                      | without it |
/// |--------------------|------------------|--------------------------------------|----------------------|
/// | timer queries      | core             | EXT_disjoint_timer_query(_webgl2)    | no GPU times |
/// | polygon mode       | core             | WEBGL_polygon_mode / NV_polygon_mode | no wireframe
/// view    | | CLAMP_TO_BORDER    | core             | ES 3.2, EXT_texture_border_clamp     | not
/// used: shaders test their bounds | | gl_ClipDistance    | core             |
/// EXT_clip_cull_distance               | the fisheye's cut behind the eye is skipped | | R32F
/// linear filter | core             | OES_texture_float_linear             | nearest reads of R32F
/// targets | | texture read-back  | glGetTexImage    | none: read through a framebuffer     | the
/// framebuffer path |
/// Base instance (desktop 4.2 or ARB_base_instance; not in ES 3.0 or WebGL2): without it,
/// each run of scene instances re-points the instance attributes before its draw.

#include "gl/Gl.h"

#include <glm/vec2.hpp>

#include <string>

namespace pfx::gl {

enum class ShaderDialect {
    Glsl330Core, ///< desktop OpenGL 3.3 core
    GlslEs300,   ///< OpenGL ES 3.0 and WebGL2
};

/// What the shaders are compiled for: the language, and whether gl_ClipDistance exists
/// (desktop core; ES only with EXT_clip_cull_distance).
struct ShaderTarget {
    ShaderDialect dialect = ShaderDialect::Glsl330Core;
    bool clipDistance = true;
    bool webgl = false;   ///< WebGL2 (its clip distances come with WEBGL_clip_cull_distance)
    bool compute = false; ///< a compute shader: desktop GLSL 4.30 (OpenGL 4.3)
};

/// The first lines of every shader for `target`: the #version line; for GLSL ES the
/// default precisions (high everywhere: the techniques' maths is written for 32-bit
/// floats) and the clip-distance extension where there is one; and PLATFORM_CLIP_DISTANCE
/// defined where shaders may write gl_ClipDistance.
std::string shaderHeader(const ShaderTarget& target);

/// The dialect of the current context (from GL_VERSION: "OpenGL ES ..." is ES).
ShaderDialect currentDialect();
/// The current context's version as major * 10 + minor.
int currentVersion();
/// Whether the current context lists extension `name` (e.g. "GL_KHR_debug").
bool hasExtension(const char* name);
/// Lets the driver compile shaders on as many threads as it likes (KHR_ or
/// ARB_parallel_shader_compile); false where it has neither.
bool allowParallelCompile();

struct ProgramBinary;
/// How many program binary formats the driver offers (0 in WebGL2, or before GL 4.1
/// without ARB_get_program_binary).
int programBinaryFormats();
/// Asks the driver to keep program `id`'s binary (before its link).
void keepProgramBinary(GLuint id);
/// Loads `binary` into program `id` (glProgramBinary); its link status says if it took.
void loadProgramBinary(GLuint id, const ProgramBinary& binary);
/// Program `id`'s binary; empty bytes where the driver gives none.
ProgramBinary readProgramBinary(GLuint id);

/// Draws `instances` instances of `indexCount` indices from index `firstIndex` (32-bit),
/// counted from vertex `baseVertex`, the instance attributes from instance `baseInstance`
/// on (glDrawElementsInstancedBaseVertexBaseInstance: GlInfo::hasBaseInstance only).
void drawInstancesFrom(GLsizei indexCount, GLsizei firstIndex, GLsizei instances, GLint baseVertex,
                       GLuint baseInstance);

/// Whether the context runs compute shaders (desktop OpenGL 4.3 or ARB_compute_shader).
bool hasComputeShaders();
/// Binds level 0 of 2D texture `id` (`internalFormat`) to image unit `unit` for writing.
void bindWriteImage(GLuint unit, GLuint id, GLenum internalFormat);
/// Runs the current compute program on `groups` work groups, then makes its image
/// writes visible to what reads the images next.
void dispatchCompute(glm::ivec2 groups);

} // namespace pfx::gl
