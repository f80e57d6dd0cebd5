#pragma once
/// The park on the GPU: every mesh in one vertex and one index buffer, the
/// instances sorted into batches of (mesh, material, tags) drawn instanced,
/// every material in one uniform buffer (one aligned range each), and the
/// surface textures in one sRGB, mipmapped 2D array.

#include "core/TextureCache.h"
#include "gl/Buffer.h"
#include "gl/Debug.h"
#include "gl/Texture.h"
#include "gl/VertexArray.h"
#include "scene/Frustum.h"
#include "scene/Lod.h"
#include "scene/Scene.h"

#include <glm/mat4x4.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace pfx {

class GpuMesh;

/// How a view selects what it draws of the scene: the volume it culls with and the
/// view its levels of detail are chosen for; either is left empty when its setting
/// (render.culling, render.lod) is off.
struct ViewSelection {
    std::optional<Frustum> frustum;
    std::optional<LodView> lod;
};

/// Which batches a pass draws: those with none of `exclude`'s tags and, when
/// `only` is non-zero, at least one of its tags.
struct DrawFilter {
    std::uint32_t exclude = kTagNone;
    std::uint32_t only = kTagNone;
    bool shadowCastersOnly = false;
    bool materials = true; ///< bind each batch's material range (off for depth-only passes)
    int index = -1;        ///< only instances with this Instance::index (-1: any)
    /// The fine tessellation the fisheye lens needs (else an instance's coarse mesh).
    bool fineMeshes = false;
    /// Instances whose bounding spheres lie wholly outside it are not drawn (null: all).
    const Frustum* frustum = nullptr;
    /// Instances that look small in it are drawn with their mesh's coarser levels of
    /// detail (Scene::lods; null: every instance with its own mesh).
    const LodView* lod = nullptr;

    /// Culls with `v`'s frustum and picks levels of detail with its LodView, each
    /// when it holds one (`v` kept alive by the caller).
    DrawFilter& within(const ViewSelection& v);

    bool accepts(std::uint32_t tags, bool castsShadow, int instanceIndex) const {
        return (tags & exclude) == 0 && (only == 0 || (tags & only) != 0) &&
               (!shadowCastersOnly || castsShadow) && (index < 0 || index == instanceIndex);
    }
};

/// A mesh an effect shows in place of the instances it owns (the glass's OBJ model or
/// its check cube instead of the knot), so that every pass drawing the scene (the
/// G-buffer, the shadow maps, the distance pass) sees what the camera sees.
struct MeshReplacement {
    std::uint32_t tags = kTagNone; ///< the batches it stands for
    const GpuMesh* mesh = nullptr;
    glm::mat4 model{1.0f};
};

/// What one GpuScene::draw did.
struct DrawCount {
    int calls = 0;
    int instances = 0; ///< instances drawn
    int culled = 0;    ///< instances the filter accepted but the frustum left out
    long long triangles = 0;

    DrawCount& operator+=(const DrawCount& o) {
        calls += o.calls;
        instances += o.instances;
        culled += o.culled;
        triangles += o.triangles;
        return *this;
    }
};

/// The surface textures of the park (Surface order), sRGB with full mip chains, read from
/// `cache` where it holds them (made where it is null).
gl::Texture2DArray makeSurfaceTextures(int size, const gl::GlInfo& info, TextureCache* cache);

class GpuScene {
public:
    struct Batch {
        int mesh = 0;
        int material = 0;
        int firstInstance = 0;
        int instanceCount = 0;
        std::uint32_t tags = 0;
        int index = 0;
        bool castsShadow = true;
        int coarseMesh = -1;
    };

    /// `materialBinding`: the Material block's binding point; `vertexCache`: each mesh's
    /// triangles in vertex-cache order (VertexCache.h).
    GpuScene(const Scene& scene, const gl::GlInfo& info, GLuint materialBinding,
             bool vertexCache = true);

    /// Draws the accepted batches with the program in use. With a frustum, each
    /// batch's instances (spatially sorted) are drawn as runs of visible ones. An
    /// accepted batch with a replacement's tags is drawn as that replacement instead,
    /// once per call whatever the number of such batches, with the batch's material
    /// and not culled (one small object; counted as one instance drawn). A scene with
    /// no batch of those tags shows no replacement. At most 32 replacements.
    DrawCount draw(const DrawFilter& filter,
                   std::span<const MeshReplacement> replacements = {}) const;
    /// Binds material `index`'s range to the Material block.
    void bindMaterial(int index) const;

    const Scene& scene() const { return m_scene; }
    const std::vector<Batch>& batches() const { return m_batches; }
    /// Whether the index buffer holds each mesh in vertex-cache order.
    bool vertexCache() const { return m_vertexCache; }
    /// Every mesh's indices, one after another (32-bit, relative to each mesh's vertices).
    const gl::Buffer& indexBuffer() const { return m_indices; }

private:
    struct MeshRange {
        int firstIndex = 0;
        int indexCount = 0;
        int baseVertex = 0;
    };

    void setInstanceAttributes() const;
    void pointInstances(int firstInstance) const;

    const Scene& m_scene;
    bool m_vertexCache = true;
    bool m_baseInstance = false; ///< runs drawn from a base instance (GlInfo::hasBaseInstance)
    std::vector<MeshRange> m_meshes;
    std::vector<Batch> m_batches;
    std::vector<Sphere> m_bounds; ///< world bounding sphere per instance, in batch order
    gl::Buffer m_vertices;
    gl::Buffer m_indices;
    gl::Buffer m_instances;
    gl::Buffer m_materials;
    std::size_t m_materialStride = 256;
    GLuint m_materialBinding = 0;
    mutable gl::VertexArray m_vao;
};

} // namespace pfx
