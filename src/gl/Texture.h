#pragma once
/// Textures: 2D, cube map and 2D array, with the storage described once by an
/// internal format. Storage is allocated level by level with glTexImage*
/// (OpenGL 3.3 has no immutable storage); GL_TEXTURE_MAX_LEVEL is set so a
/// texture with fewer levels than a full chain is still complete.

#include "gl/Object.h"
#include "gl/TextureUnit.h"

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <string_view>
#include <vector>

namespace pfx::gl {

/// What an internal format holds and how it is uploaded / read back.
struct FormatInfo {
    GLenum internalFormat;
    GLenum format;
    GLenum type;
    int components;
    int bytesPerPixel;
    bool depth;
    bool floating;
    std::string_view name;
};

/// Throws RuntimeError for formats parkfx does not use.
const FormatInfo& formatInfo(GLenum internalFormat);

/// Pass as `levels` for the full mip chain down to 1x1.
inline constexpr int kFullMipChain = 0;
int fullMipLevels(glm::ivec2 size);

class Texture : public Object<ObjectType::Texture> {
public:
    Texture() = default;

    GLenum target() const { return m_target; }
    GLenum internalFormat() const { return m_format; }
    const FormatInfo& info() const { return formatInfo(m_format); }
    glm::ivec2 size() const { return m_size; }
    glm::ivec2 levelSize(int level) const;
    int layers() const { return m_layers; }
    int levels() const { return m_levels; }

    void bind(TextureUnit unit) const;
    /// Binds level 0 to image unit `unit` for a compute shader's writes (GlInfo::hasCompute).
    void bindWriteImage(GLuint unit) const;
    void setFilter(GLenum minFilter, GLenum magFilter);
    void setWrap(GLenum wrap);
    /// Depth textures: enables GL_COMPARE_REF_TO_TEXTURE (sampler2DShadow) or disables it.
    void setDepthCompare(bool enabled);
    /// Anisotropic filtering (where the driver has it; `info.hasAnisotropy`).
    void setMaxAnisotropy(float amount);
    void generateMipmaps();

    /// How read() gets the texels: glGetTexImage, or a framebuffer and glReadPixels where
    /// the context has no glGetTexImage (OpenGL ES; colour formats only).
    enum class ReadPath { GetTexImage, Framebuffer };
    /// Reads one level, every layer (arrays) or face (cube maps, +X first), as
    /// tightly packed pixels of `format` / `type` (0 = the format's own). A
    /// read-back: for tests and dumps, never in the frame loop.
    std::vector<std::byte> read(int level = 0, GLenum format = 0, GLenum type = 0,
                                ReadPath path = ReadPath::GetTexImage) const;

protected:
    Texture(GLenum target, glm::ivec2 size, int layers, GLenum internalFormat, int levels);

    void specifyLevels(const void* const* data);

private:
    GLenum m_target = GL_TEXTURE_2D;
    GLenum m_format = GL_RGBA8;
    glm::ivec2 m_size{0};
    int m_layers = 1;
    int m_levels = 1;
};

class Texture2D : public Texture {
public:
    Texture2D() = default;
    Texture2D(glm::ivec2 size, GLenum internalFormat, int levels = 1, const void* level0 = nullptr);

    /// Uploads a whole level; `format`/`type` 0 means the internal format's own.
    void upload(const void* pixels, int level = 0, GLenum format = 0, GLenum type = 0);
};

class TextureCube : public Texture {
public:
    TextureCube() = default;
    TextureCube(int size, GLenum internalFormat, int levels = 1);

    void uploadFace(int face, const void* pixels, int level = 0);
};

class Texture2DArray : public Texture {
public:
    Texture2DArray() = default;
    Texture2DArray(glm::ivec2 size, int layers, GLenum internalFormat, int levels = 1);

    void uploadLayer(int layer, const void* pixels, int level = 0, GLenum format = 0,
                     GLenum type = 0);
};

/// A sampler object: sampling state that overrides a texture's own while bound.
class Sampler : public Object<ObjectType::Sampler> {
public:
    Sampler() = default;
    static Sampler create(GLenum minFilter, GLenum magFilter, GLenum wrap);

    void setDepthCompare(bool enabled);
    /// Anisotropic filtering (where the driver has it; `info.hasAnisotropy`).
    void setMaxAnisotropy(float amount);
    void bind(TextureUnit unit) const;
    static void unbind(TextureUnit unit);

private:
    explicit Sampler(GLuint id) : Object(id) {}
};

} // namespace pfx::gl
