#pragma once
/// GL state that passes set, through the platform seam (gl/Platform.h): the
/// baseline every pass starts from, and the optional features' switches,
/// which do nothing where the context lacks the feature.

#include "gl/Debug.h"

#include <glm/vec2.hpp>

namespace pfx::gl {

/// The state every pass starts from: depth test (less, writes on), back faces culled,
/// counter-clockwise fronts; no blending, polygon offset, scissor, stencil, clip
/// distance or sRGB writes; every colour channel; filled polygons; no sampler objects on
/// the units a pass may use; the viewport of `size`.
void resetPassState(const GlInfo& info, glm::ivec2 size);
/// Lines instead of filled triangles (render.wireframe); nothing where polygon mode is missing.
void setWireframe(const GlInfo& info, bool on);
/// gl_ClipDistance[0] (the fisheye's cut behind the eye); nothing where it is missing.
void setClipDistance(const GlInfo& info, bool on);
/// sRGB encoding of writes to sRGB targets (the G-buffer's diffuse colour); where there is
/// no switch (ES: always on) nothing changes.
void setSrgbWrites(const GlInfo& info, bool on);
/// Cube maps filtered across their faces' edges (desktop GL clamps at each face unless
/// asked; ES 3.0 always filters across).
void enableSeamlessCubeMaps(const GlInfo& info);
/// `filter` as a texture of `internalFormat` may use it here: 32-bit float formats get
/// GL_NEAREST where the context cannot filter them (nor make their mipmaps).
GLenum filterFor(const GlInfo& info, GLenum internalFormat, GLenum filter);
/// Whether glGenerateMipmap takes a texture of `internalFormat` here (ES 3.0: only
/// formats it can filter).
bool canMakeMipmaps(const GlInfo& info, GLenum internalFormat);

} // namespace pfx::gl
