#pragma once
/// One mesh on the GPU with the standard vertex layout (locations 0-3:
/// position, normal, tangent, uv), drawn on its own (the sky dome, test
/// objects). The park's many instanced meshes live in GpuScene instead.

#include "gl/Buffer.h"
#include "gl/VertexArray.h"
#include "scene/Mesh.h"

#include <glm/mat4x4.hpp>

namespace pfx {

/// Sets attributes 0-3 of `vao` from a buffer of pfx::Vertex.
void setVertexLayout(gl::VertexArray& vao, const gl::Buffer& vertices);

class GpuMesh {
public:
    GpuMesh() = default;
    explicit GpuMesh(const MeshData& mesh);

    /// Draws with `model` as the scene shader's instance transform.
    void draw(const glm::mat4& model = glm::mat4(1.0f)) const;
    int indexCount() const { return m_count; }

private:
    gl::Buffer m_vertices;
    gl::Buffer m_indices;
    gl::VertexArray m_vao;
    int m_count = 0;
};

} // namespace pfx
