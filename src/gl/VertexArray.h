#pragma once
/// Vertex array objects: attribute layout bound to buffers.

#include "gl/Buffer.h"
#include "gl/Object.h"

namespace pfx::gl {

struct Attribute {
    GLuint location = 0;
    GLint components = 4;
    GLenum type = GL_FLOAT;
    GLsizei stride = 0;
    std::size_t offset = 0;
    GLuint divisor = 0; ///< 0 per vertex, 1 per instance
    bool normalized = false;
};

class VertexArray : public Object<ObjectType::VertexArray> {
public:
    VertexArray() = default;
    /// Creates an empty vertex array (used as is by the full-screen triangle).
    static VertexArray create();

    /// Sources attribute `a` from `buffer` (which must stay alive as long as this VAO).
    void attribute(const Buffer& buffer, const Attribute& a);
    /// Sets the element (index) buffer; it must stay alive as long as this VAO.
    void indices(const Buffer& buffer);
    void bind() const;
    /// Re-points an enabled attribute of the bound vertex array at a new offset of
    /// the buffer bound to GL_ARRAY_BUFFER (per-batch instance data); nothing else.
    static void repoint(const Attribute& a);

private:
    explicit VertexArray(GLuint id) : Object(id) {}
};

} // namespace pfx::gl
