#include "gl/Texture.h"

#include "gl/Platform.h"

#include "core/Error.h"

#include <glm/common.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <string>

namespace pfx::gl {
namespace {

constexpr std::array kFormats = {
    FormatInfo{GL_R8, GL_RED, GL_UNSIGNED_BYTE, 1, 1, false, false, "R8"},
    FormatInfo{GL_RG8, GL_RG, GL_UNSIGNED_BYTE, 2, 2, false, false, "RG8"},
    FormatInfo{GL_RGB8, GL_RGB, GL_UNSIGNED_BYTE, 3, 3, false, false, "RGB8"},
    FormatInfo{GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, 4, 4, false, false, "RGBA8"},
    FormatInfo{GL_SRGB8, GL_RGB, GL_UNSIGNED_BYTE, 3, 3, false, false, "SRGB8"},
    FormatInfo{GL_SRGB8_ALPHA8, GL_RGBA, GL_UNSIGNED_BYTE, 4, 4, false, false, "SRGB8_ALPHA8"},
    FormatInfo{GL_R16F, GL_RED, GL_FLOAT, 1, 4, false, true, "R16F"},
    FormatInfo{GL_RG16F, GL_RG, GL_FLOAT, 2, 8, false, true, "RG16F"},
    FormatInfo{GL_RGBA16F, GL_RGBA, GL_FLOAT, 4, 16, false, true, "RGBA16F"},
    FormatInfo{GL_R32F, GL_RED, GL_FLOAT, 1, 4, false, true, "R32F"},
    FormatInfo{GL_RG32F, GL_RG, GL_FLOAT, 2, 8, false, true, "RG32F"},
    FormatInfo{GL_RGBA32F, GL_RGBA, GL_FLOAT, 4, 16, false, true, "RGBA32F"},
    FormatInfo{GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_FLOAT, 1, 4, true, true, "DEPTH24"},
    FormatInfo{GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT, 1, 4, true, true, "DEPTH32F"},
    FormatInfo{GL_DEPTH24_STENCIL8, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, 1, 4, true, false,
               "DEPTH24_STENCIL8"},
};

GLuint createTexture() {
    GLuint id = 0;
    glGenTextures(1, &id);
    return id;
}

/// Tightly packed rows from client memory, whatever an earlier upload left set.
void prepareUnpack() {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
}

/// Texture edits (parameters, uploads, mipmaps) bind on a unit no pass samples
/// from, so creating or changing a texture mid-pass leaves the pass's bindings alone.
constexpr GLenum kEditUnit = GL_TEXTURE0 + 31;

} // namespace

const FormatInfo& formatInfo(GLenum internalFormat) {
    for (const FormatInfo& f : kFormats) {
        if (f.internalFormat == internalFormat) {
            return f;
        }
    }
    throw RuntimeError("internal error: texture format 0x" + std::to_string(internalFormat) +
                       " is not in parkfx's format table");
}

int fullMipLevels(glm::ivec2 size) {
    const auto largest = static_cast<unsigned>(std::max({size.x, size.y, 1}));
    return static_cast<int>(std::bit_width(largest));
}

Texture::Texture(GLenum target, glm::ivec2 size, int layers, GLenum internalFormat, int levels)
    : Object(createTexture()), m_target(target), m_format(internalFormat), m_size(size),
      m_layers(layers), m_levels(levels == kFullMipChain ? fullMipLevels(size) : levels) {
    formatInfo(internalFormat); // validates the format early
    glActiveTexture(kEditUnit);
    glBindTexture(m_target, id());
    glTexParameteri(m_target, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(m_target, GL_TEXTURE_MAX_LEVEL, m_levels - 1);
    const bool mips = m_levels > 1;
    const bool depth = info().depth;
    setFilter(mips ? GL_LINEAR_MIPMAP_LINEAR : (depth ? GL_NEAREST : GL_LINEAR),
              depth ? GL_NEAREST : GL_LINEAR);
    setWrap(GL_CLAMP_TO_EDGE);
}

glm::ivec2 Texture::levelSize(int level) const {
    return glm::max(glm::ivec2(1), glm::ivec2(m_size.x >> level, m_size.y >> level));
}

void Texture::specifyLevels(const void* const* data) {
    const FormatInfo& f = info();
    // Storage without data: a type OpenGL ES accepts for every format (ES takes DEPTH24 as
    // unsigned ints only; desktop GL takes any, as no pixels are converted).
    const GLenum allocation = f.internalFormat == GL_DEPTH_COMPONENT24 ? GL_UNSIGNED_INT : f.type;
    prepareUnpack();
    glActiveTexture(kEditUnit);
    glBindTexture(m_target, id());
    for (int level = 0; level < m_levels; ++level) {
        const glm::ivec2 s = levelSize(level);
        const void* pixels = (data != nullptr && level == 0) ? data[0] : nullptr;
        switch (m_target) {
        case GL_TEXTURE_2D:
            glTexImage2D(GL_TEXTURE_2D, level, static_cast<GLint>(f.internalFormat), s.x, s.y, 0,
                         f.format, pixels != nullptr ? f.type : allocation, pixels);
            break;
        case GL_TEXTURE_CUBE_MAP:
            for (int face = 0; face < 6; ++face) {
                glTexImage2D(static_cast<GLenum>(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face), level,
                             static_cast<GLint>(f.internalFormat), s.x, s.y, 0, f.format,
                             allocation, nullptr);
            }
            break;
        case GL_TEXTURE_2D_ARRAY:
            glTexImage3D(GL_TEXTURE_2D_ARRAY, level, static_cast<GLint>(f.internalFormat), s.x, s.y,
                         m_layers, 0, f.format, allocation, nullptr);
            break;
        default:
            throw RuntimeError("internal error: unsupported texture target");
        }
    }
}

void Texture::bind(TextureUnit unit) const {
    glActiveTexture(GL_TEXTURE0 + unit.index);
    glBindTexture(m_target, id());
}

void Texture::bindWriteImage(GLuint unit) const {
    gl::bindWriteImage(unit, id(), m_format);
}

void Texture::setFilter(GLenum minFilter, GLenum magFilter) {
    glActiveTexture(kEditUnit);
    glBindTexture(m_target, id());
    glTexParameteri(m_target, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(minFilter));
    glTexParameteri(m_target, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(magFilter));
}

void Texture::setWrap(GLenum wrap) {
    glActiveTexture(kEditUnit);
    glBindTexture(m_target, id());
    const auto w = static_cast<GLint>(wrap);
    glTexParameteri(m_target, GL_TEXTURE_WRAP_S, w);
    glTexParameteri(m_target, GL_TEXTURE_WRAP_T, w);
    glTexParameteri(m_target, GL_TEXTURE_WRAP_R, w);
}

void Texture::setDepthCompare(bool enabled) {
    glActiveTexture(kEditUnit);
    glBindTexture(m_target, id());
    glTexParameteri(m_target, GL_TEXTURE_COMPARE_MODE,
                    enabled ? GL_COMPARE_REF_TO_TEXTURE : GL_NONE);
    glTexParameteri(m_target, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
}

void Texture::setMaxAnisotropy(float amount) {
    glActiveTexture(kEditUnit);
    glBindTexture(m_target, id());
    glTexParameterf(m_target, GL_TEXTURE_MAX_ANISOTROPY_EXT, amount);
}

void Texture::generateMipmaps() {
    glActiveTexture(kEditUnit);
    glBindTexture(m_target, id());
    glGenerateMipmap(m_target);
}

std::vector<std::byte> Texture::read(int level, GLenum format, GLenum type, ReadPath path) const {
    const FormatInfo& f = info();
    const GLenum fmt = format != 0 ? format : f.format;
    const GLenum typ = type != 0 ? type : f.type;
    int components = 4;
    switch (fmt) {
    case GL_RED:
    case GL_DEPTH_COMPONENT:
        components = 1;
        break;
    case GL_RG:
        components = 2;
        break;
    case GL_RGB:
        components = 3;
        break;
    default:
        components = 4;
        break;
    }
    if (typ == GL_UNSIGNED_INT_24_8) {
        components = 1; // one packed 32-bit value per pixel
    }
    const int bytesPerComponent = (typ == GL_UNSIGNED_BYTE) ? 1 : 4;
    const glm::ivec2 s = levelSize(level);
    const int faces = m_target == GL_TEXTURE_CUBE_MAP ? 6 : 1;
    const std::size_t layerBytes =
        static_cast<std::size_t>(s.x) * s.y * components * bytesPerComponent;
    std::vector<std::byte> out(layerBytes * static_cast<std::size_t>(m_layers * faces));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    if (path == ReadPath::Framebuffer) {
        if (f.depth) {
            throw RuntimeError("internal error: a depth texture cannot be read through a "
                               "framebuffer here");
        }
        // Each layer or face as the colour attachment of a framebuffer of its own.
        GLuint fbo = 0;
        glGenFramebuffers(1, &fbo);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
        const int count = m_layers * faces;
        for (int i = 0; i < count; ++i) {
            if (m_target == GL_TEXTURE_CUBE_MAP) {
                glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                       static_cast<GLenum>(GL_TEXTURE_CUBE_MAP_POSITIVE_X + i),
                                       id(), level);
            } else if (m_target == GL_TEXTURE_2D_ARRAY) {
                glFramebufferTextureLayer(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, id(), level,
                                          i);
            } else {
                glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, m_target, id(),
                                       level);
            }
            glReadBuffer(GL_COLOR_ATTACHMENT0);
            glReadPixels(0, 0, s.x, s.y, fmt, typ,
                         out.data() + layerBytes * static_cast<std::size_t>(i));
        }
        glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
        glDeleteFramebuffers(1, &fbo);
        return out;
    }
    glActiveTexture(kEditUnit);
    glBindTexture(m_target, id());
    if (m_target == GL_TEXTURE_CUBE_MAP) {
        for (int face = 0; face < 6; ++face) {
            glGetTexImage(static_cast<GLenum>(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face), level, fmt,
                          typ, out.data() + layerBytes * static_cast<std::size_t>(face));
        }
    } else {
        glGetTexImage(m_target, level, fmt, typ, out.data());
    }
    return out;
}

Texture2D::Texture2D(glm::ivec2 size, GLenum internalFormat, int levels, const void* level0)
    : Texture(GL_TEXTURE_2D, size, 1, internalFormat, levels) {
    const void* data[1] = {level0};
    specifyLevels(data);
}

void Texture2D::upload(const void* pixels, int level, GLenum format, GLenum type) {
    const FormatInfo& f = info();
    const glm::ivec2 s = levelSize(level);
    prepareUnpack();
    glActiveTexture(kEditUnit);
    glBindTexture(GL_TEXTURE_2D, id());
    glTexSubImage2D(GL_TEXTURE_2D, level, 0, 0, s.x, s.y, format != 0 ? format : f.format,
                    type != 0 ? type : f.type, pixels);
}

TextureCube::TextureCube(int size, GLenum internalFormat, int levels)
    : Texture(GL_TEXTURE_CUBE_MAP, glm::ivec2(size), 1, internalFormat, levels) {
    specifyLevels(nullptr);
    glActiveTexture(kEditUnit);
    glBindTexture(GL_TEXTURE_CUBE_MAP, id());
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
}

void TextureCube::uploadFace(int face, const void* pixels, int level) {
    const FormatInfo& f = info();
    const glm::ivec2 s = levelSize(level);
    prepareUnpack();
    glActiveTexture(kEditUnit);
    glBindTexture(GL_TEXTURE_CUBE_MAP, id());
    glTexSubImage2D(static_cast<GLenum>(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face), level, 0, 0, s.x,
                    s.y, f.format, f.type, pixels);
}

Texture2DArray::Texture2DArray(glm::ivec2 size, int layers, GLenum internalFormat, int levels)
    : Texture(GL_TEXTURE_2D_ARRAY, size, layers, internalFormat, levels) {
    specifyLevels(nullptr);
}

void Texture2DArray::uploadLayer(int layer, const void* pixels, int level, GLenum format,
                                 GLenum type) {
    const FormatInfo& f = info();
    const glm::ivec2 s = levelSize(level);
    prepareUnpack();
    glActiveTexture(kEditUnit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, id());
    glTexSubImage3D(GL_TEXTURE_2D_ARRAY, level, 0, 0, layer, s.x, s.y, 1,
                    format != 0 ? format : f.format, type != 0 ? type : f.type, pixels);
}

Sampler Sampler::create(GLenum minFilter, GLenum magFilter, GLenum wrap) {
    GLuint id = 0;
    glGenSamplers(1, &id);
    glSamplerParameteri(id, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(minFilter));
    glSamplerParameteri(id, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(magFilter));
    const auto w = static_cast<GLint>(wrap);
    glSamplerParameteri(id, GL_TEXTURE_WRAP_S, w);
    glSamplerParameteri(id, GL_TEXTURE_WRAP_T, w);
    glSamplerParameteri(id, GL_TEXTURE_WRAP_R, w);
    return Sampler(id);
}

void Sampler::setDepthCompare(bool enabled) {
    glSamplerParameteri(id(), GL_TEXTURE_COMPARE_MODE,
                        enabled ? GL_COMPARE_REF_TO_TEXTURE : GL_NONE);
    glSamplerParameteri(id(), GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
}

void Sampler::bind(TextureUnit unit) const {
    glBindSampler(unit.index, id());
}

void Sampler::unbind(TextureUnit unit) {
    glBindSampler(unit.index, 0);
}

} // namespace pfx::gl
