#pragma once
/// The scene as the renderer sees it: meshes, Phong materials, and instances
/// (a mesh, a material and a model matrix each), plus the places the
/// techniques need (glass object, paint wall, relief walls, lights, viewpoints).

#include "core/Camera.h"
#include "scene/Mesh.h"
#include "scene/ProceduralTextures.h"

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace pfx {

struct Material {
    std::string name;
    glm::vec3 ambient{1.0f}; ///< reflectance of ambient light (times the texture)
    glm::vec3 diffuse{1.0f}; ///< times the texture
    glm::vec3 specular{0.0f};
    float shininess = 16.0f;
    glm::vec3 emissive{0.0f};
    float opacity = 1.0f;
    int surface = -1;      ///< Surface texture layer, -1 for none
    float uvScale = 1.0f;  ///< texture repeats per UV unit (mesh UVs are in metres mostly)
    bool lampGlow = false; ///< emissive only at full strength while the lamp lights are on
};

/// What an instance is, for passes that draw some objects differently or not at all.
enum Tag : std::uint32_t {
    kTagNone = 0,
    kTagGround = 1u << 0, ///< the lawn
    kTagPath = 1u << 1,
    kTagGlass = 1u << 2, ///< the glass object (left out of its own cube map)
    kTagPaintWall = 1u << 3,
    kTagRelief = 1u << 4, ///< the three stone-wall pieces (Instance::index 0..2)
    kTagWater = 1u << 5,
    kTagLamp = 1u << 6,      ///< glowing lamp heads
    kTagSculpture = 1u << 7, ///< the south avenue's three sculptures and their plinths
    kTagAll = 0xffffffffu,
};

struct Instance {
    int mesh = 0;
    int material = 0;
    glm::mat4 model{1.0f};
    std::uint32_t tags = kTagNone;
    int index = 0; ///< e.g. which relief wall
    bool castsShadow = true;
    /// A coarser tessellation of the same surface (-1: none) for views without the
    /// fisheye lens; the fine one is there for the lens's per-vertex projection.
    int coarseMesh = -1;
};

/// The reserved places of the park, fixed for every seed.
struct ParkLayout {
    glm::vec3 glassCenter{0.0f};
    float glassRadius = 0.0f;
    glm::mat4 paintWall{1.0f}; ///< model of the paint-wall box; its +Z face is the painted one
    glm::vec3 paintWallSize{0.0f};
    std::array<glm::mat4, 3> reliefWalls{}; ///< models of the relief boxes; +Z faces the path
    glm::vec3 reliefWallSize{0.0f};
    glm::vec3 spotPosition{0.0f}; ///< the spot lamp's head
    glm::vec3 spotDirection{0.0f};
    std::vector<glm::vec3> lampLights; ///< point lights at lamp-post heads
    glm::vec3 fountainCenter{0.0f};
    std::array<glm::vec3, 3> sculptures{}; ///< near, middle, far from the DoF viewpoint
    CameraPose dofViewpoint;               ///< objects near, middle and far in one view
    /// The park proper (without the meadow and woods beyond the hedge): the box
    /// depth of field takes its dmin / dmax from. Empty: use Scene::bounds.
    Bounds bounds;
};

/// A coarser tessellation of a mesh, drawn for instances whose bounding spheres look
/// no larger than `maxRadiusPixels` (render.lod; scene/Lod.h).
struct LodLevel {
    int mesh = 0;
    float maxRadiusPixels = 0.0f;
};

struct Scene {
    std::vector<MeshData> meshes;
    std::vector<std::string> meshNames;
    std::vector<Material> materials;
    std::vector<Instance> instances;
    ParkLayout layout;
    Bounds bounds; ///< of every instance
    /// By mesh: its coarser tessellations, finest first (smaller and smaller radii);
    /// meshes past the end, or with none, have no level of detail.
    std::vector<std::vector<LodLevel>> lods;

    int addMesh(std::string name, MeshData mesh);
    int addMaterial(Material material);
    int findMaterial(const std::string& name) const; ///< -1 if none
    void add(int mesh, int material, const glm::mat4& model, std::uint32_t tags = kTagNone,
             int index = 0);
    /// Adds `coarser` as `mesh`'s next level of detail (coarser than those it has).
    void addLod(int mesh, int coarser, float maxRadiusPixels);
    /// `mesh`'s levels of detail (empty: none).
    std::span<const LodLevel> lodsOf(int mesh) const;
    void computeBounds();
    std::size_t triangleCount() const;
};

} // namespace pfx
