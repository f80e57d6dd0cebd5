#pragma once
/// Buffer objects (vertex, index, uniform, pixel-pack), and a typed uniform
/// block that uploads one std140 struct in one call.

#include "gl/Object.h"

#include <cstddef>
#include <cstring>
#include <span>
#include <vector>

namespace pfx::gl {

class Buffer : public Object<ObjectType::Buffer> {
public:
    Buffer() = default;
    /// Allocates `bytes` bytes (initialised from `data` when not null).
    Buffer(GLenum target, std::size_t bytes, const void* data, GLenum usage = GL_STATIC_DRAW);

    template <class T>
    static Buffer fromSpan(GLenum target, std::span<const T> items, GLenum usage = GL_STATIC_DRAW) {
        return Buffer(target, items.size_bytes(), items.data(), usage);
    }

    /// Replaces bytes [offset, offset + bytes).
    void update(std::size_t offset, std::size_t bytes, const void* data);
    /// Re-allocates the whole store (orphaning the old one), then uploads.
    void respecify(std::size_t bytes, const void* data);

    void bind() const;
    /// Binds to another target than its own (e.g. GL_ARRAY_BUFFER for instance data).
    void bindAs(GLenum target) const;
    /// Binds the whole buffer (or a range) to an indexed target (uniform blocks).
    void bindBase(GLuint index) const;
    void bindRange(GLuint index, std::size_t offset, std::size_t bytes) const;
    /// The whole store, read back (waits for the GPU: for tests, never in a frame).
    /// Read through GL_COPY_READ_BUFFER, so no vertex array's state changes.
    std::vector<std::byte> read() const;

    GLenum target() const { return m_target; }
    std::size_t size() const { return m_size; }

private:
    GLenum m_target = GL_ARRAY_BUFFER;
    GLenum m_usage = GL_STATIC_DRAW;
    std::size_t m_size = 0;
};

/// One std140 struct in a uniform buffer, bound to a fixed binding point.
template <class Block> class UniformBlock {
public:
    UniformBlock() = default;
    explicit UniformBlock(GLuint binding)
        : m_buffer(GL_UNIFORM_BUFFER, sizeof(Block), nullptr, GL_DYNAMIC_DRAW), m_binding(binding) {
    }

    void upload(const Block& block) {
        m_buffer.update(0, sizeof(Block), &block);
        m_last = block;
        m_uploaded = true;
    }
    /// Uploads `block` unless the buffer holds it already (what did not change since the
    /// last frame is not sent again); returns whether it uploaded.
    bool uploadIfChanged(const Block& block) {
        if (m_uploaded && std::memcmp(&m_last, &block, sizeof(Block)) == 0) {
            return false;
        }
        upload(block);
        return true;
    }
    void bind() const { m_buffer.bindBase(m_binding); }
    GLuint binding() const { return m_binding; }
    const Buffer& buffer() const { return m_buffer; }

private:
    Buffer m_buffer;
    GLuint m_binding = 0;
    Block m_last{};
    bool m_uploaded = false;
};

} // namespace pfx::gl
