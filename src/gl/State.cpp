// The baseline state of a pass and the optional features' switches (gl/State.h).

#include "gl/State.h"

#include "gl/Texture.h"

namespace pfx::gl {
namespace {

constexpr GLuint kSamplerUnitsReset = 16; // units a pass may have bound a Sampler object to

bool is32BitFloat(GLenum format) {
    return format == GL_R32F || format == GL_RG32F || format == GL_RGB32F || format == GL_RGBA32F ||
           format == GL_DEPTH_COMPONENT32F;
}

} // namespace

void resetPassState(const GlInfo& info, glm::ivec2 size) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glDisable(GL_BLEND);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST);
    setClipDistance(info, false);
    setSrgbWrites(info, false);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    setWireframe(info, false);
    for (GLuint unit = 0; unit < kSamplerUnitsReset; ++unit) {
        Sampler::unbind(TextureUnit(unit));
    }
    glViewport(0, 0, size.x, size.y);
}

void setWireframe(const GlInfo& info, bool on) {
    if (info.hasPolygonMode) {
        glPolygonMode(GL_FRONT_AND_BACK, on ? GL_LINE : GL_FILL);
    }
}

void setClipDistance(const GlInfo& info, bool on) {
    if (info.hasClipDistance) {
        (on ? glEnable : glDisable)(GL_CLIP_DISTANCE0);
    }
}

void setSrgbWrites(const GlInfo& info, bool on) {
    if (info.hasSrgbSwitch) {
        (on ? glEnable : glDisable)(GL_FRAMEBUFFER_SRGB);
    }
}

void enableSeamlessCubeMaps(const GlInfo& info) {
    if (info.dialect == ShaderDialect::Glsl330Core) {
        glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    }
}

GLenum filterFor(const GlInfo& info, GLenum internalFormat, GLenum filter) {
    if (info.hasFloatLinear || !is32BitFloat(internalFormat)) {
        return filter;
    }
    return GL_NEAREST; // with no mipmaps made, a mipmap filter would read empty levels
}

bool canMakeMipmaps(const GlInfo& info, GLenum internalFormat) {
    return info.hasFloatLinear || !is32BitFloat(internalFormat);
}

} // namespace pfx::gl
