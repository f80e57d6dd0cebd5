#include "scene/ObjLoader.h"

#include "core/Error.h"
#include "core/Paths.h"
#include "scene/MeshGen.h"

#include <tiny_obj_loader.h>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>
#include <unordered_map>
#include <vector>

namespace pfx {
namespace {

constexpr float kPi = 3.14159265358979323846f;
/// A triangle whose |cross(e1, e2)| is below this fraction of its longest squared edge (its
/// sine of angle, roughly) counts as degenerate.
constexpr float kDegenerateSine = 1e-7f;

/// Where the message names the file.
std::string quoted(const std::filesystem::path& path) {
    return "OBJ file '" + utf8(path) + "'";
}

/// Counts the triangles the `f` lines of the file make (n - 2 per polygon of n corners),
/// streaming, and refuses the file as soon as the count passes kMaxObjTriangles, before
/// anything is parsed or built.
void checkTriangleBudget(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw UsageError(quoted(path) + " cannot be opened");
    }
    const auto space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
    std::size_t triangles = 0;
    std::string line;
    while (std::getline(in, line)) {
        std::size_t k = 0;
        while (k < line.size() && space(line[k])) {
            ++k;
        }
        if (k + 1 >= line.size() || line[k] != 'f' || !space(line[k + 1])) {
            continue;
        }
        std::size_t corners = 0;
        for (++k; k < line.size();) {
            while (k < line.size() && space(line[k])) {
                ++k;
            }
            if (k < line.size()) {
                ++corners;
            }
            while (k < line.size() && !space(line[k])) {
                ++k;
            }
        }
        triangles += corners >= 3 ? corners - 2 : 0;
        if (triangles > kMaxObjTriangles) {
            throw UsageError(quoted(path) + " has more than " + std::to_string(kMaxObjTriangles) +
                             " triangles; simplify the mesh first");
        }
    }
}

std::string trimmed(std::string s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())) != 0) {
        s.pop_back();
    }
    return s;
}

bool finite(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// Spherical texture coordinates of p around c, like meshgen::sphere: u around +Y from +X
/// (towards -Z) in [0, 1), v from the south pole (0) to the north pole (1).
glm::vec2 sphericalUv(glm::vec3 p, glm::vec3 c) {
    const glm::vec3 d = p - c;
    const float len = glm::length(d);
    if (!(len > 0.0f)) {
        return {0.0f, 0.5f};
    }
    float u = std::atan2(-d.z, d.x) / (2.0f * kPi);
    if (u < 0.0f) {
        u += 1.0f;
    }
    const float v = std::asin(std::clamp(d.y / len, -1.0f, 1.0f)) / kPi + 0.5f;
    return {u, v};
}

/// One corner of a triangle as the file gives it.
using Corner = tinyobj::index_t;

/// Identifies a built vertex: the file's position / normal / texcoord indices, and whether a
/// generated u was wrapped past 1 (triangles across the spherical seam).
struct VertexKey {
    int position;
    int normal;
    int texcoord;
    bool wrapped;
    bool operator==(const VertexKey&) const = default;
};

struct VertexKeyHash {
    std::size_t operator()(const VertexKey& k) const {
        std::uint64_t h = static_cast<std::uint32_t>(k.position);
        h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(k.normal);
        h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(k.texcoord);
        h = h * 0x9E3779B97F4A7C15ull ^ (k.wrapped ? 1u : 0u);
        return static_cast<std::size_t>(h ^ (h >> 29));
    }
};

} // namespace

MeshData loadObj(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
        throw UsageError(quoted(path) + " does not exist");
    }
    if (std::filesystem::is_directory(path, ec)) {
        throw UsageError(quoted(path) + " is a directory, not a mesh file");
    }
    const auto bytes = std::filesystem::file_size(path, ec);
    if (ec) {
        throw UsageError(quoted(path) + " cannot be read: " + ec.message());
    }
    if (bytes == 0) {
        throw UsageError(quoted(path) + " is empty");
    }
    checkTriangleBudget(path);

    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromFile(utf8(path), config)) {
        throw UsageError(quoted(path) + " cannot be parsed: " + trimmed(reader.Error()));
    }
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    const int positionCount = static_cast<int>(attrib.vertices.size() / 3);
    for (std::size_t i = 0; i < attrib.vertices.size(); ++i) {
        if (!std::isfinite(attrib.vertices[i])) {
            throw UsageError(quoted(path) + ": vertex " + std::to_string(i / 3 + 1) +
                             " (as faces number them) has a coordinate that is not a finite "
                             "number; every coordinate must be a finite number");
        }
    }
    const int normalCount = static_cast<int>(attrib.normals.size() / 3);
    const int texcoordCount = static_cast<int>(attrib.texcoords.size() / 2);

    // Count first: refuse before building anything.
    std::size_t triangleCount = 0;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        for (const unsigned char corners : shape.mesh.num_face_vertices) {
            triangleCount += corners >= 3 ? corners - 2u : 0u;
        }
    }
    if (triangleCount == 0) {
        throw UsageError(quoted(path) + " contains no triangles");
    }
    if (triangleCount > kMaxObjTriangles) {
        throw UsageError(quoted(path) + " has " + std::to_string(triangleCount) +
                         " triangles, more than the limit of " + std::to_string(kMaxObjTriangles));
    }

    const auto position = [&](int i) {
        const auto k = static_cast<std::size_t>(i) * 3;
        return glm::vec3(attrib.vertices[k], attrib.vertices[k + 1], attrib.vertices[k + 2]);
    };
    const auto checkIndex = [&](int index, int count, bool optional, const char* one,
                                const char* many) {
        if ((optional && index == -1) || (index >= 0 && index < count)) {
            return;
        }
        throw UsageError(quoted(path) + ": a face refers to " + one + " " +
                         std::to_string(index + 1) + " but the file has only " +
                         std::to_string(count) + " " + many);
    };

    // Triangles (fans of the already triangulated faces), minus the degenerate ones.
    std::vector<std::array<Corner, 3>> triangles;
    triangles.reserve(triangleCount);
    std::vector<glm::vec3> faceNormals;
    faceNormals.reserve(triangleCount);
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        std::size_t offset = 0;
        for (const unsigned char corners : shape.mesh.num_face_vertices) {
            const Corner* face = shape.mesh.indices.data() + offset;
            offset += corners;
            for (int c = 0; c < corners; ++c) {
                checkIndex(face[c].vertex_index, positionCount, false, "vertex", "vertices");
                checkIndex(face[c].normal_index, normalCount, true, "normal", "normals");
                checkIndex(face[c].texcoord_index, texcoordCount, true, "texture coordinate",
                           "texture coordinates");
            }
            for (int c = 2; c < corners; ++c) {
                const std::array<Corner, 3> tri{face[0], face[c - 1], face[c]};
                const glm::vec3 p0 = position(tri[0].vertex_index);
                const glm::vec3 e1 = position(tri[1].vertex_index) - p0;
                const glm::vec3 e2 = position(tri[2].vertex_index) - p0;
                const glm::vec3 cross = glm::cross(e1, e2);
                const float longest =
                    std::max({glm::dot(e1, e1), glm::dot(e2, e2), glm::dot(e2 - e1, e2 - e1)});
                const float crossLength = glm::length(cross);
                if (!finite(p0) || !std::isfinite(crossLength) ||
                    !(crossLength > kDegenerateSine * longest)) {
                    continue; // zero area (or unusable coordinates): dropped
                }
                triangles.push_back(tri);
                faceNormals.push_back(cross / crossLength);
            }
        }
    }
    if (triangles.empty()) {
        throw UsageError(quoted(path) + " contains only degenerate (zero-area) triangles");
    }

    // Area-weighted normals per position and the box the spherical UVs centre on.
    std::vector<glm::vec3> smoothNormals(static_cast<std::size_t>(positionCount), glm::vec3(0.0f));
    Bounds bounds;
    for (const auto& tri : triangles) {
        const glm::vec3 p0 = position(tri[0].vertex_index);
        const glm::vec3 areaNormal =
            glm::cross(position(tri[1].vertex_index) - p0, position(tri[2].vertex_index) - p0);
        for (const Corner& corner : tri) {
            smoothNormals[static_cast<std::size_t>(corner.vertex_index)] += areaNormal;
            bounds.add(position(corner.vertex_index));
        }
    }
    const glm::vec3 centre = bounds.center();

    MeshData mesh;
    mesh.indices.reserve(triangles.size() * 3);
    std::unordered_map<VertexKey, std::uint32_t, VertexKeyHash> built;
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        const auto& tri = triangles[t];
        // Generated u of this triangle; across the seam the small ones wrap past 1.
        std::array<glm::vec2, 3> generated{};
        float uMin = 1.0f;
        float uMax = 0.0f;
        for (std::size_t c = 0; c < 3; ++c) {
            if (tri[c].texcoord_index < 0) {
                generated[c] = sphericalUv(position(tri[c].vertex_index), centre);
                uMin = std::min(uMin, generated[c].x);
                uMax = std::max(uMax, generated[c].x);
            }
        }
        const bool acrossSeam = uMax - uMin > 0.5f;
        for (std::size_t c = 0; c < 3; ++c) {
            const Corner& corner = tri[c];
            Vertex v;
            v.position = position(corner.vertex_index);
            bool ownVertex = false;
            if (corner.normal_index >= 0) {
                const auto k = static_cast<std::size_t>(corner.normal_index) * 3;
                v.normal =
                    glm::vec3(attrib.normals[k], attrib.normals[k + 1], attrib.normals[k + 2]);
            } else {
                v.normal = smoothNormals[static_cast<std::size_t>(corner.vertex_index)];
            }
            const float length = glm::length(v.normal);
            if (length > 0.0f && std::isfinite(length)) {
                v.normal /= length;
            } else {
                v.normal = faceNormals[t]; // unusable or cancelled out: this face's own
                ownVertex = true;
            }
            bool wrapped = false;
            if (corner.texcoord_index >= 0) {
                const auto k = static_cast<std::size_t>(corner.texcoord_index) * 2;
                v.uv = glm::vec2(attrib.texcoords[k], attrib.texcoords[k + 1]);
                if (!std::isfinite(v.uv.x) || !std::isfinite(v.uv.y)) {
                    v.uv = glm::vec2(0.0f);
                }
            } else {
                v.uv = generated[c];
                wrapped = acrossSeam && v.uv.x < 0.5f;
                v.uv.x += wrapped ? 1.0f : 0.0f;
            }
            const VertexKey key{corner.vertex_index, corner.normal_index, corner.texcoord_index,
                                wrapped};
            const auto next = static_cast<std::uint32_t>(mesh.vertices.size());
            if (ownVertex) {
                mesh.vertices.push_back(v);
                mesh.indices.push_back(next);
                continue;
            }
            const auto [it, inserted] = built.try_emplace(key, next);
            if (inserted) {
                mesh.vertices.push_back(v);
            }
            mesh.indices.push_back(it->second);
        }
    }
    meshgen::computeTangents(mesh);
    return mesh;
}

void normalizeToSize(MeshData& mesh, float size) {
    if (!(size > 0.0f) || !std::isfinite(size)) {
        throw UsageError("normalizeToSize: size must be positive, got " + std::to_string(size));
    }
    const Bounds bounds = mesh.bounds();
    if (bounds.empty()) {
        return;
    }
    const glm::vec3 extent = bounds.extent();
    const float largest = std::max({extent.x, extent.y, extent.z});
    const float scale = largest > 0.0f ? size / largest : 1.0f;
    const glm::vec3 centre = bounds.center();
    // A uniform scale and a translation: normals and tangents stay as they are.
    for (Vertex& v : mesh.vertices) {
        v.position = (v.position - centre) * scale;
    }
}

} // namespace pfx
