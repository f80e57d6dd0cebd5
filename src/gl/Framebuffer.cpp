#include "gl/Framebuffer.h"

#include "core/Error.h"

#include <array>
#include <string>
#include <vector>

namespace pfx::gl {

Renderbuffer::Renderbuffer(glm::ivec2 size, GLenum internalFormat, int samples)
    : Object([] {
          GLuint id = 0;
          glGenRenderbuffers(1, &id);
          return id;
      }()),
      m_size(size), m_format(internalFormat) {
    glBindRenderbuffer(GL_RENDERBUFFER, id());
    if (samples > 0) {
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, internalFormat, size.x, size.y);
    } else {
        glRenderbufferStorage(GL_RENDERBUFFER, internalFormat, size.x, size.y);
    }
}

Framebuffer Framebuffer::create(std::string name) {
    GLuint id = 0;
    glGenFramebuffers(1, &id);
    glBindFramebuffer(GL_FRAMEBUFFER, id);
    return Framebuffer(id, std::move(name));
}

Framebuffer Framebuffer::forColor(std::string name, const Texture2D& texture) {
    Framebuffer fb = create(std::move(name));
    fb.attachColor(0, texture);
    fb.setDrawBuffers(1);
    fb.check();
    return fb;
}

void Framebuffer::attachColor(int index, const Texture2D& texture, int level) {
    bind();
    glFramebufferTexture2D(GL_FRAMEBUFFER, static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + index),
                           GL_TEXTURE_2D, texture.id(), level);
}

void Framebuffer::detachColor(int index) {
    bind();
    glFramebufferTexture2D(GL_FRAMEBUFFER, static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + index),
                           GL_TEXTURE_2D, 0, 0);
}

void Framebuffer::attachColorLayer(int index, const Texture& texture, int layer, int level) {
    bind();
    glFramebufferTextureLayer(GL_FRAMEBUFFER, static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + index),
                              texture.id(), level, layer);
}

void Framebuffer::attachCubeFace(int index, const TextureCube& texture, int face, int level) {
    bind();
    glFramebufferTexture2D(GL_FRAMEBUFFER, static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + index),
                           static_cast<GLenum>(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face), texture.id(),
                           level);
}

void Framebuffer::attachDepth(const Texture2D& texture, int level) {
    bind();
    const GLenum point = texture.internalFormat() == GL_DEPTH24_STENCIL8
                             ? GL_DEPTH_STENCIL_ATTACHMENT
                             : GL_DEPTH_ATTACHMENT;
    glFramebufferTexture2D(GL_FRAMEBUFFER, point, GL_TEXTURE_2D, texture.id(), level);
}

void Framebuffer::attachDepthLayer(const Texture& texture, int layer, int level) {
    bind();
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, texture.id(), level, layer);
}

void Framebuffer::attachDepth(const Renderbuffer& renderbuffer) {
    bind();
    const GLenum point = renderbuffer.internalFormat() == GL_DEPTH24_STENCIL8
                             ? GL_DEPTH_STENCIL_ATTACHMENT
                             : GL_DEPTH_ATTACHMENT;
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, point, GL_RENDERBUFFER, renderbuffer.id());
}

void Framebuffer::setDrawBuffers(int count) {
    bind();
    if (count == 0) {
        const GLenum none = GL_NONE;
        glDrawBuffers(1, &none);
        glReadBuffer(GL_NONE);
        return;
    }
    std::array<GLenum, kMaxDrawBuffers> buffers{};
    if (count < 0 || count > kMaxDrawBuffers) {
        throw RuntimeError("internal error: " + std::to_string(count) + " draw buffers (at most " +
                           std::to_string(kMaxDrawBuffers) + ")");
    }
    for (int i = 0; i < count; ++i) {
        buffers[static_cast<std::size_t>(i)] = static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + i);
    }
    glDrawBuffers(count, buffers.data());
    glReadBuffer(GL_COLOR_ATTACHMENT0);
}

void Framebuffer::check() const {
    bind();
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        throw RuntimeError("framebuffer '" + m_name +
                           "' is incomplete: " + framebufferStatusName(status));
    }
}

void Framebuffer::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, id());
}

void Framebuffer::bindWithViewport(glm::ivec2 size) const {
    bind();
    glViewport(0, 0, size.x, size.y);
}

void Framebuffer::bindDefault() {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

std::string framebufferStatusName(GLenum status) {
    switch (status) {
    case GL_FRAMEBUFFER_COMPLETE:
        return "complete";
    case GL_FRAMEBUFFER_UNDEFINED:
        return "GL_FRAMEBUFFER_UNDEFINED (no default framebuffer)";
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT:
        return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT (an attachment is not renderable or has size "
               "0)";
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT:
        return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT (nothing attached)";
    case GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER:
        return "GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER (a draw buffer has no attachment)";
    case GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER:
        return "GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER (the read buffer has no attachment)";
    case GL_FRAMEBUFFER_UNSUPPORTED:
        return "GL_FRAMEBUFFER_UNSUPPORTED (this combination of formats is not supported)";
    case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE:
        return "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE (attachments differ in sample count)";
    case GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS:
        return "GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS (layered and non-layered attachments "
               "mixed)";
    default:
        return "status 0x" + std::to_string(status);
    }
}

void Framebuffer::blitToDefault(glm::ivec2 size, glm::ivec2 windowSize) const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, size.x, size.y, 0, 0, windowSize.x, windowSize.y, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    bindDefault();
}

void Framebuffer::readPixels(glm::ivec2 size, void* rgba) const {
    bind();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    glReadPixels(0, 0, size.x, size.y, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    bindDefault();
}

} // namespace pfx::gl
