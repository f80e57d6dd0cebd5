#include "gl/Buffer.h"

namespace pfx::gl {
namespace {
GLuint createBuffer() {
    GLuint id = 0;
    glGenBuffers(1, &id);
    return id;
}
} // namespace

Buffer::Buffer(GLenum target, std::size_t bytes, const void* data, GLenum usage)
    : Object(createBuffer()), m_target(target), m_usage(usage), m_size(bytes) {
    glBindBuffer(m_target, id());
    glBufferData(m_target, static_cast<GLsizeiptr>(bytes), data, usage);
}

void Buffer::update(std::size_t offset, std::size_t bytes, const void* data) {
    glBindBuffer(m_target, id());
    glBufferSubData(m_target, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), data);
}

void Buffer::respecify(std::size_t bytes, const void* data) {
    glBindBuffer(m_target, id());
    glBufferData(m_target, static_cast<GLsizeiptr>(bytes), data, m_usage);
    m_size = bytes;
}

void Buffer::bind() const { glBindBuffer(m_target, id()); }

void Buffer::bindBase(GLuint index) const { glBindBufferBase(m_target, index, id()); }

void Buffer::bindRange(GLuint index, std::size_t offset, std::size_t bytes) const {
    glBindBufferRange(m_target, index, id(), static_cast<GLintptr>(offset),
                      static_cast<GLsizeiptr>(bytes));
}

} // namespace pfx::gl
