#include "render/GpuScene.h"

#include "core/Error.h"
#include "core/Tasks.h"
#include "gl/Platform.h"
#include "gl/Program.h"
#include "render/GpuMesh.h"
#include "render/Uniforms.h"
#include "scene/CachedMaps.h"
#include "scene/VertexCache.h"

#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <future>
#include <limits>
#include <numeric>
#include <string>
#include <tuple>

namespace pfx {
namespace {

/// Per-instance data: the model matrix and its inverse-transpose 3x3 (padded to vec4 columns).
struct InstanceData {
    glm::mat4 model;
    glm::vec4 normal[3];
};
static_assert(sizeof(InstanceData) == 112);

constexpr std::uint32_t kSurfaceSeed = 20160127u;

} // namespace

gl::Texture2DArray makeSurfaceTextures(int size, const gl::GlInfo& info, TextureCache* cache) {
    // The surfaces are pure functions of their seeds and most of the start-up's time: made
    // on threads of their own, one a surface (made here in turn where no thread can be
    // started), and uploaded here on the GL thread in order.
    std::vector<std::future<Image>> made;
    for (int i = 0; i < kSurfaceCount; ++i) {
        made.push_back(startTask(cachedSurfaceTexture, cache, static_cast<Surface>(i), size,
                                 kSurfaceSeed + static_cast<std::uint32_t>(i)));
    }
    gl::Texture2DArray tex({size, size}, kSurfaceCount, GL_SRGB8_ALPHA8, gl::kFullMipChain);
    for (int i = 0; i < kSurfaceCount; ++i) {
        const Image img = made[static_cast<std::size_t>(i)].get();
        tex.uploadLayer(i, img.pixels.data());
    }
    tex.generateMipmaps();
    tex.setFilter(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
    tex.setWrap(GL_REPEAT);
    (void)info;
    return tex;
}

GpuScene::GpuScene(const Scene& scene, const gl::GlInfo& info, GLuint materialBinding,
                   bool vertexCache)
    : m_scene(scene), m_vertexCache(vertexCache), m_baseInstance(info.hasBaseInstance),
      m_materialBinding(materialBinding) {
    // One vertex and one index buffer for every mesh.
    // Where the context has no base vertex (OpenGL ES 3.0), each mesh's indices are stored
    // counted from the buffer's first vertex instead, and drawn from 0.
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;
    for (const MeshData& mesh : scene.meshes) {
        const auto base = static_cast<std::uint32_t>(vertices.size());
        m_meshes.push_back({static_cast<int>(indices.size()), static_cast<int>(mesh.indices.size()),
                            info.hasBaseVertex ? static_cast<int>(base) : 0});
        vertices.insert(vertices.end(), mesh.vertices.begin(), mesh.vertices.end());
        const std::size_t first = indices.size();
        if (vertexCache) {
            const std::vector<std::uint32_t> ordered = vertexCacheOrder(mesh);
            indices.insert(indices.end(), ordered.begin(), ordered.end());
        } else {
            indices.insert(indices.end(), mesh.indices.begin(), mesh.indices.end());
        }
        if (!info.hasBaseVertex) {
            for (std::size_t i = first; i < indices.size(); ++i) {
                indices[i] += base;
            }
        }
    }
    m_vertices = gl::Buffer::fromSpan<Vertex>(GL_ARRAY_BUFFER, vertices);
    m_indices = gl::Buffer::fromSpan<std::uint32_t>(GL_ELEMENT_ARRAY_BUFFER, indices);

    // Instances sorted by material, then mesh: one batch per run of equal keys.
    // Within a batch, by cell of the ground (rows of 8 m cells), so the instances
    // one view sees lie in few runs (drawn by one call each when culling).
    std::vector<int> order(scene.instances.size());
    std::iota(order.begin(), order.end(), 0);
    const auto key = [&](int i) {
        const Instance& in = scene.instances[static_cast<std::size_t>(i)];
        return std::make_tuple(in.tags, in.index, in.material, in.mesh, !in.castsShadow,
                               in.coarseMesh);
    };
    const auto cell = [&](int i) {
        const glm::vec3 p = scene.instances[static_cast<std::size_t>(i)].model[3];
        constexpr float kCell = 8.0f;
        return std::make_pair(std::floor(p.z / kCell), std::floor(p.x / kCell));
    };
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return key(a) != key(b) ? key(a) < key(b) : cell(a) < cell(b);
    });
    // Each mesh's bounding sphere in its own space (centre of its box).
    std::vector<Sphere> meshBounds;
    meshBounds.reserve(scene.meshes.size());
    for (const MeshData& mesh : scene.meshes) {
        glm::vec3 lo(std::numeric_limits<float>::max());
        glm::vec3 hi(-std::numeric_limits<float>::max());
        for (const Vertex& v : mesh.vertices) {
            lo = glm::min(lo, v.position);
            hi = glm::max(hi, v.position);
        }
        Sphere s;
        if (!mesh.vertices.empty()) {
            s.centre = 0.5f * (lo + hi);
            for (const Vertex& v : mesh.vertices) {
                s.radius = std::max(s.radius, glm::length(v.position - s.centre));
            }
        }
        meshBounds.push_back(s);
    }
    std::vector<InstanceData> data;
    data.reserve(order.size());
    m_bounds.reserve(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
        const Instance& in = scene.instances[static_cast<std::size_t>(order[k])];
        const glm::mat3 n = glm::transpose(glm::inverse(glm::mat3(in.model)));
        data.push_back({in.model, {glm::vec4(n[0], 0), glm::vec4(n[1], 0), glm::vec4(n[2], 0)}});
        const Sphere& local = meshBounds[static_cast<std::size_t>(in.mesh)];
        const float scale =
            std::max({glm::length(glm::vec3(in.model[0])), glm::length(glm::vec3(in.model[1])),
                      glm::length(glm::vec3(in.model[2]))});
        m_bounds.push_back(
            {glm::vec3(in.model * glm::vec4(local.centre, 1.0f)), local.radius * scale});
        if (k == 0 || key(order[k]) != key(order[k - 1])) {
            m_batches.push_back({in.mesh, in.material, static_cast<int>(k), 0, in.tags, in.index,
                                 in.castsShadow, in.coarseMesh});
        }
        ++m_batches.back().instanceCount;
    }
    m_instances = gl::Buffer::fromSpan<InstanceData>(GL_ARRAY_BUFFER, data);

    // Materials at the uniform-buffer offset alignment.
    const auto align = static_cast<std::size_t>(std::max(info.uniformBufferOffsetAlignment, 16));
    m_materialStride = (sizeof(MaterialBlock) + align - 1) / align * align;
    std::vector<std::byte> blocks(m_materialStride *
                                  std::max<std::size_t>(scene.materials.size(), 1));
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        const Material& mat = scene.materials[i];
        MaterialBlock b;
        b.ambient = glm::vec4(mat.ambient, 0.0f);
        b.diffuse = glm::vec4(mat.diffuse, mat.opacity);
        b.specular = glm::vec4(mat.specular, mat.shininess);
        b.emissive = glm::vec4(mat.emissive, 0.0f);
        b.texture = glm::vec4(static_cast<float>(mat.surface), mat.uvScale,
                              mat.lampGlow ? 1.0f : 0.0f, 0.0f);
        std::memcpy(blocks.data() + i * m_materialStride, &b, sizeof(b));
    }
    m_materials = gl::Buffer(GL_UNIFORM_BUFFER, blocks.size(), blocks.data());

    m_vao = gl::VertexArray::create();
    setVertexLayout(m_vao, m_vertices);
    m_vao.indices(m_indices);
    setInstanceAttributes();
}

void GpuScene::setInstanceAttributes() const {
    constexpr auto stride = static_cast<GLsizei>(sizeof(InstanceData));
    for (GLuint c = 0; c < 4; ++c) {
        m_vao.attribute(m_instances, {4 + c, 4, GL_FLOAT, stride, c * sizeof(glm::vec4), 1});
    }
    for (GLuint c = 0; c < 3; ++c) {
        m_vao.attribute(m_instances,
                        {8 + c, 3, GL_FLOAT, stride, sizeof(glm::mat4) + c * sizeof(glm::vec4), 1});
    }
}

void GpuScene::pointInstances(int firstInstance) const {
    // Only the offsets change from run to run (where there is no base instance):
    // the vertex array and the instance buffer are bound by draw().
    constexpr auto stride = static_cast<GLsizei>(sizeof(InstanceData));
    const std::size_t base = static_cast<std::size_t>(firstInstance) * sizeof(InstanceData);
    for (GLuint c = 0; c < 4; ++c) {
        gl::VertexArray::repoint({4 + c, 4, GL_FLOAT, stride, base + c * sizeof(glm::vec4), 1});
    }
    for (GLuint c = 0; c < 3; ++c) {
        gl::VertexArray::repoint(
            {8 + c, 3, GL_FLOAT, stride, base + sizeof(glm::mat4) + c * sizeof(glm::vec4), 1});
    }
}

void GpuScene::bindMaterial(int index) const {
    m_materials.bindRange(m_materialBinding, static_cast<std::size_t>(index) * m_materialStride,
                          sizeof(MaterialBlock));
}

DrawFilter& DrawFilter::within(const ViewSelection& v) {
    frustum = v.frustum ? &*v.frustum : nullptr;
    lod = v.lod ? &*v.lod : nullptr;
    return *this;
}

DrawCount GpuScene::draw(const DrawFilter& filter,
                         std::span<const MeshReplacement> replacements) const {
    if (replacements.size() > 32) {
        throw RuntimeError("internal error: " + std::to_string(replacements.size()) +
                           " mesh replacements, at most 32");
    }
    DrawCount count;
    int boundMaterial = -1;
    m_vao.bind();
    m_instances.bindAs(GL_ARRAY_BUFFER);
    std::uint32_t replaced = 0; // bit i: replacements[i] drawn
    for (const Batch& b : m_batches) {
        if (!filter.accepts(b.tags, b.castsShadow, b.index)) {
            continue;
        }
        if (filter.materials && b.material != boundMaterial) {
            bindMaterial(b.material);
            boundMaterial = b.material;
        }
        const auto replacement =
            std::find_if(replacements.begin(), replacements.end(),
                         [&](const MeshReplacement& m) { return (m.tags & b.tags) != 0; });
        if (replacement != replacements.end()) {
            const auto bit = 1u << (replacement - replacements.begin());
            if ((replaced & bit) == 0) {
                replaced |= bit;
                replacement->mesh->draw(replacement->model);
                m_vao.bind(); // the mesh bound its own
                ++count.calls;
                ++count.instances;
                count.triangles += replacement->mesh->indexCount() / 3;
            }
            continue;
        }
        const int mesh = b.coarseMesh >= 0 && !filter.fineMeshes ? b.coarseMesh : b.mesh;
        const std::span<const LodLevel> lods =
            filter.lod != nullptr ? m_scene.lodsOf(mesh) : std::span<const LodLevel>();
        // Level 0: the batch's own mesh; level k: its k-th coarser one.
        const auto rangeAt = [&](int level) -> const MeshRange& {
            const int drawn = level == 0 ? mesh : lods[static_cast<std::size_t>(level - 1)].mesh;
            return m_meshes[static_cast<std::size_t>(drawn)];
        };
        const auto drawRun = [&](int first, int instances, int level) {
            const MeshRange& r = rangeAt(level);
            if (m_baseInstance) { // the attributes stay where the constructor pointed them
                gl::drawInstancesFrom(r.indexCount, r.firstIndex, instances, r.baseVertex,
                                      static_cast<GLuint>(first));
            } else {
                pointInstances(first);
                glDrawElementsInstancedBaseVertex(
                    GL_TRIANGLES, r.indexCount, GL_UNSIGNED_INT,
                    reinterpret_cast<const void*>(static_cast<std::size_t>(r.firstIndex) * 4u),
                    instances, r.baseVertex);
            }
            ++count.calls;
            count.instances += instances;
            count.triangles += static_cast<long long>(r.indexCount / 3) * instances;
        };
        if (filter.frustum == nullptr && lods.empty()) {
            drawRun(b.firstInstance, b.instanceCount, 0);
            continue;
        }
        const auto levelOf = [&](const Sphere& bounds) {
            if (lods.empty()) {
                return 0;
            }
            const float radius = filter.lod->radiusPixels(bounds);
            int level = 0;
            while (static_cast<std::size_t>(level) < lods.size() &&
                   radius <= lods[static_cast<std::size_t>(level)].maxRadiusPixels) {
                ++level;
            }
            return level;
        };
        // Runs of visible instances, each drawn at one level (the finest of its
        // instances). A gap of a few culled ones is drawn rather than split (a draw call
        // costs more than a few small instances); two runs of different levels are
        // drawn as one at the finer level when that adds fewer triangles than a draw
        // call is worth.
        constexpr int kMaxGap = 4;
        constexpr long long kDrawCallTriangles = 4000;
        const auto trianglesAt = [&](int level) {
            return static_cast<long long>(rangeAt(level).indexCount / 3);
        };
        struct Run {
            int first = -1; ///< -1: none
            int last = -1;
            int level = 0;
            long long triangles = 0; ///< at its level, its culled gaps included
        };
        Run run;     // to be drawn, perhaps with more
        Run segment; // the instances since the last change of level
        const auto settle = [&] {
            // Adds `segment` to `run`, or draws `run` and starts it anew with `segment`.
            if (segment.first < 0) {
                return;
            }
            if (run.first >= 0) {
                const int level = std::min(run.level, segment.level);
                const long long merged = (segment.last + 1 - run.first) * trianglesAt(level);
                if (merged - run.triangles - segment.triangles < kDrawCallTriangles) {
                    run = {run.first, segment.last, level, merged};
                    segment = {};
                    return;
                }
                drawRun(run.first, run.last + 1 - run.first, run.level);
            }
            run = segment;
            segment = {};
        };
        const int drawnBefore = count.instances;
        const int end = b.firstInstance + b.instanceCount;
        for (int i = b.firstInstance; i < end; ++i) {
            const Sphere& bounds = m_bounds[static_cast<std::size_t>(i)];
            if (filter.frustum != nullptr && !filter.frustum->intersects(bounds)) {
                continue;
            }
            const int level = levelOf(bounds);
            const int previous = segment.first >= 0 ? segment.last : run.last;
            if (previous >= 0 && i - previous - 1 > kMaxGap) {
                settle();
                drawRun(run.first, run.last + 1 - run.first, run.level);
                run = {};
            } else if (segment.first >= 0 && level == segment.level) {
                segment.triangles += (i - segment.last) * trianglesAt(level);
                segment.last = i;
                continue;
            } else {
                settle();
            }
            // A new segment; a gap before it, if any, is drawn with it.
            const int first = run.first >= 0 ? run.last + 1 : i;
            segment = {first, i, level, (i + 1 - first) * trianglesAt(level)};
        }
        settle();
        if (run.first >= 0) {
            drawRun(run.first, run.last + 1 - run.first, run.level);
        }
        count.culled += b.instanceCount - (count.instances - drawnBefore);
    }
    return count;
}

} // namespace pfx
