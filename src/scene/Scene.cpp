#include "scene/Scene.h"

namespace pfx {

int Scene::addMesh(std::string name, MeshData mesh) {
    meshes.push_back(std::move(mesh));
    meshNames.push_back(std::move(name));
    return static_cast<int>(meshes.size()) - 1;
}

int Scene::addMaterial(Material material) {
    materials.push_back(std::move(material));
    return static_cast<int>(materials.size()) - 1;
}

int Scene::findMaterial(const std::string& name) const {
    for (std::size_t i = 0; i < materials.size(); ++i) {
        if (materials[i].name == name) {
            return static_cast<int>(i);
        }
    }
    return -1;
}

void Scene::add(int mesh, int material, const glm::mat4& model, std::uint32_t tags, int index) {
    Instance inst;
    inst.mesh = mesh;
    inst.material = material;
    inst.model = model;
    inst.tags = tags;
    inst.index = index;
    instances.push_back(inst);
}

void Scene::addLod(int mesh, int coarser, float maxRadiusPixels) {
    if (lods.size() <= static_cast<std::size_t>(mesh)) {
        lods.resize(static_cast<std::size_t>(mesh) + 1);
    }
    lods[static_cast<std::size_t>(mesh)].push_back({coarser, maxRadiusPixels});
}

std::span<const LodLevel> Scene::lodsOf(int mesh) const {
    const auto i = static_cast<std::size_t>(mesh);
    return i < lods.size() ? std::span<const LodLevel>(lods[i]) : std::span<const LodLevel>();
}

void Scene::computeBounds() {
    std::vector<Bounds> meshBounds;
    meshBounds.reserve(meshes.size());
    for (const MeshData& m : meshes) {
        meshBounds.push_back(m.bounds());
    }
    bounds = Bounds{};
    for (const Instance& inst : instances) {
        bounds.add(meshBounds[static_cast<std::size_t>(inst.mesh)].transformed(inst.model));
    }
}

std::size_t Scene::triangleCount() const {
    std::size_t n = 0;
    for (const Instance& inst : instances) {
        n += meshes[static_cast<std::size_t>(inst.mesh)].triangleCount();
    }
    return n;
}

} // namespace pfx
