#include "render/GpuMesh.h"

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <cstddef>

namespace pfx {

void setVertexLayout(gl::VertexArray& vao, const gl::Buffer& vertices) {
    constexpr auto stride = static_cast<GLsizei>(sizeof(Vertex));
    vao.attribute(vertices, {0, 3, GL_FLOAT, stride, offsetof(Vertex, position)});
    vao.attribute(vertices, {1, 3, GL_FLOAT, stride, offsetof(Vertex, normal)});
    vao.attribute(vertices, {2, 4, GL_FLOAT, stride, offsetof(Vertex, tangent)});
    vao.attribute(vertices, {3, 2, GL_FLOAT, stride, offsetof(Vertex, uv)});
}

GpuMesh::GpuMesh(const MeshData& mesh)
    : m_vertices(gl::Buffer::fromSpan<Vertex>(GL_ARRAY_BUFFER, mesh.vertices)),
      m_indices(gl::Buffer::fromSpan<std::uint32_t>(GL_ELEMENT_ARRAY_BUFFER, mesh.indices)),
      m_vao(gl::VertexArray::create()), m_count(static_cast<int>(mesh.indices.size())) {
    setVertexLayout(m_vao, m_vertices);
    m_vao.indices(m_indices);
}

void GpuMesh::draw(const glm::mat4& model) const {
    // The scene shader's per-instance attributes (4-10) are not arrays here:
    // their current values give this one draw its model and normal matrix.
    const glm::mat3 normal = glm::transpose(glm::inverse(glm::mat3(model)));
    for (GLuint c = 0; c < 4; ++c) {
        glVertexAttrib4fv(4 + c, &model[static_cast<int>(c)].x);
    }
    for (GLuint c = 0; c < 3; ++c) {
        glVertexAttrib3fv(8 + c, &normal[static_cast<int>(c)].x);
    }
    m_vao.bind();
    glDrawElements(GL_TRIANGLES, m_count, GL_UNSIGNED_INT, nullptr);
}

} // namespace pfx
