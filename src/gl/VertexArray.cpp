#include "gl/VertexArray.h"

namespace pfx::gl {

VertexArray VertexArray::create() {
    GLuint id = 0;
    glGenVertexArrays(1, &id);
    glBindVertexArray(id);
    return VertexArray(id);
}

void VertexArray::attribute(const Buffer& buffer, const Attribute& a) {
    glBindVertexArray(id());
    glBindBuffer(GL_ARRAY_BUFFER, buffer.id());
    glEnableVertexAttribArray(a.location);
    const auto* offset = reinterpret_cast<const void*>(a.offset);
    if (a.type == GL_INT || a.type == GL_UNSIGNED_INT) {
        glVertexAttribIPointer(a.location, a.components, a.type, a.stride, offset);
    } else {
        glVertexAttribPointer(a.location, a.components, a.type, a.normalized ? GL_TRUE : GL_FALSE,
                              a.stride, offset);
    }
    glVertexAttribDivisor(a.location, a.divisor);
}

void VertexArray::indices(const Buffer& buffer) {
    glBindVertexArray(id());
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffer.id());
}

void VertexArray::bind() const {
    glBindVertexArray(id());
}

void VertexArray::repoint(const Attribute& a) {
    glVertexAttribPointer(a.location, a.components, a.type, a.normalized ? GL_TRUE : GL_FALSE,
                          a.stride, reinterpret_cast<const void*>(a.offset));
}

} // namespace pfx::gl
