#include "gl/Buffer.h"

namespace pfx::gl {
namespace {
GLuint createBuffer() {
    GLuint id = 0;
    glGenBuffers(1, &id);
    return id;
}
} // namespace

// Uploads go through GL_COPY_WRITE_BUFFER, which no vertex array records:
// binding an index buffer to GL_ELEMENT_ARRAY_BUFFER would attach it to
// whichever vertex array happens to be bound.

Buffer::Buffer(GLenum target, std::size_t bytes, const void* data, GLenum usage)
    : Object(createBuffer()), m_target(target), m_usage(usage), m_size(bytes) {
    if (kBufferKindAtFirstBind && target == GL_ELEMENT_ARRAY_BUFFER) {
        // Its first binding says it holds indices; no vertex array may record it.
        GLint vertexArray = 0;
        glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertexArray);
        glBindVertexArray(0);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, id());
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, usage);
        glBindVertexArray(static_cast<GLuint>(vertexArray));
        return;
    }
    glBindBuffer(GL_COPY_WRITE_BUFFER, id());
    glBufferData(GL_COPY_WRITE_BUFFER, static_cast<GLsizeiptr>(bytes), data, usage);
}

void Buffer::update(std::size_t offset, std::size_t bytes, const void* data) {
    glBindBuffer(GL_COPY_WRITE_BUFFER, id());
    glBufferSubData(GL_COPY_WRITE_BUFFER, static_cast<GLintptr>(offset),
                    static_cast<GLsizeiptr>(bytes), data);
}

void Buffer::respecify(std::size_t bytes, const void* data) {
    glBindBuffer(GL_COPY_WRITE_BUFFER, id());
    glBufferData(GL_COPY_WRITE_BUFFER, static_cast<GLsizeiptr>(bytes), data, m_usage);
    m_size = bytes;
}

void Buffer::bind() const {
    glBindBuffer(m_target, id());
}

std::vector<std::byte> Buffer::read() const {
    std::vector<std::byte> out(m_size);
    if (m_size == 0) {
        return out;
    }
    glBindBuffer(GL_COPY_READ_BUFFER, id());
    glGetBufferSubData(GL_COPY_READ_BUFFER, 0, static_cast<GLsizeiptr>(m_size), out.data());
    glBindBuffer(GL_COPY_READ_BUFFER, 0);
    return out;
}

void Buffer::bindAs(GLenum target) const {
    glBindBuffer(target, id());
}

void Buffer::bindBase(GLuint index) const {
    glBindBufferBase(m_target, index, id());
}

void Buffer::bindRange(GLuint index, std::size_t offset, std::size_t bytes) const {
    glBindBufferRange(m_target, index, id(), static_cast<GLintptr>(offset),
                      static_cast<GLsizeiptr>(bytes));
}

} // namespace pfx::gl
