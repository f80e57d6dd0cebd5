#pragma once
/// Framebuffer and renderbuffer objects. A framebuffer is checked for
/// completeness once its attachments are set; an incomplete one throws a
/// RuntimeError naming the framebuffer and the reason.

#include "gl/Object.h"
#include "gl/Texture.h"

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <string>

namespace pfx::gl {

class Renderbuffer : public Object<ObjectType::Renderbuffer> {
public:
    Renderbuffer() = default;
    Renderbuffer(glm::ivec2 size, GLenum internalFormat, int samples = 0);

    glm::ivec2 size() const { return m_size; }
    GLenum internalFormat() const { return m_format; }

private:
    glm::ivec2 m_size{0};
    GLenum m_format = GL_DEPTH_COMPONENT24;
};

class Framebuffer : public Object<ObjectType::Framebuffer> {
public:
    Framebuffer() = default;
    /// Creates a framebuffer with no attachments; `name` appears in errors.
    static Framebuffer create(std::string name);
    /// A framebuffer drawing into `texture` alone (colour 0, level 0), checked.
    static Framebuffer forColor(std::string name, const Texture2D& texture);

    void attachColor(int index, const Texture2D& texture, int level = 0);
    void detachColor(int index);
    void attachColorLayer(int index, const Texture& texture, int layer, int level = 0);
    void attachCubeFace(int index, const TextureCube& texture, int face, int level = 0);
    void attachDepth(const Texture2D& texture, int level = 0);
    void attachDepthLayer(const Texture& texture, int layer, int level = 0);
    void attachDepth(const Renderbuffer& renderbuffer);
    /// Draw buffers every GL 3.3 driver has (GL_MAX_DRAW_BUFFERS is at least 8).
    static constexpr int kMaxDrawBuffers = 8;
    /// Routes fragment outputs 0..count-1 to colour attachments 0..count-1
    /// (count 0: no colour, depth only; at most kMaxDrawBuffers).
    void setDrawBuffers(int count);

    /// Throws RuntimeError when the framebuffer is incomplete.
    void check() const;

    void bind() const;
    /// Binds the framebuffer and sets the viewport to `size`.
    void bindWithViewport(glm::ivec2 size) const;
    static void bindDefault();
    /// Copies colour attachment 0 (`size`) onto the window's framebuffer (`windowSize`).
    void blitToDefault(glm::ivec2 size, glm::ivec2 windowSize) const;
    /// Reads colour attachment 0 (`size`, RGBA8) into `rgba`, bottom row first (a
    /// read-back: waits for the GPU). Leaves the default framebuffer bound.
    void readPixels(glm::ivec2 size, void* rgba) const;

    const std::string& name() const { return m_name; }

private:
    explicit Framebuffer(GLuint id, std::string name) : Object(id), m_name(std::move(name)) {}
    std::string m_name;
};

/// Human-readable name of a glCheckFramebufferStatus result.
std::string framebufferStatusName(GLenum status);

} // namespace pfx::gl
