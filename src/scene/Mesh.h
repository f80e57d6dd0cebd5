#pragma once
/// CPU-side triangle meshes. Every mesh of the park carries positions,
/// normals, tangents and 2D texture coordinates (hatching needs UVs
/// everywhere; relief mapping and SSAO need tangents).

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <limits>
#include <vector>

namespace pfx {

struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 1.0f, 0.0f};
    /// xyz: unit tangent along +u, orthogonal to the normal;
    /// w: +1 or -1, bitangent = w * cross(normal, tangent) points along +v.
    glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};
    glm::vec2 uv{0.0f};
};
static_assert(sizeof(Vertex) == 48, "Vertex is uploaded as is: keep it tightly packed");

/// Axis-aligned bounding box.
struct Bounds {
    glm::vec3 min{std::numeric_limits<float>::max()};
    glm::vec3 max{std::numeric_limits<float>::lowest()};

    bool empty() const { return min.x > max.x; }
    void add(glm::vec3 p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    void add(const Bounds& b) {
        if (!b.empty()) {
            add(b.min);
            add(b.max);
        }
    }
    glm::vec3 center() const { return (min + max) * 0.5f; }
    glm::vec3 extent() const { return max - min; }
    /// The box containing this box transformed by `m`.
    Bounds transformed(const glm::mat4& m) const;
};

struct MeshData {
    std::vector<Vertex> vertices;
    /// Triangle list; counter-clockwise seen from the side the normals point to.
    std::vector<std::uint32_t> indices;

    Bounds bounds() const;
    std::size_t triangleCount() const { return indices.size() / 3; }
};

} // namespace pfx
