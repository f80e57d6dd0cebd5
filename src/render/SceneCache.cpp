// The park and its GPU copies, made again only when their settings change
// (render/SceneCache.h).

#include "render/SceneCache.h"

#include "scene/Park.h"

namespace pfx {

void SceneCache::update(const SceneSettings& s, bool vertexCache) {
    if (s.textureSide() != m_surfaceSide) {
        m_surfaces = makeSurfaceTextures(s.textureSide(), m_info, m_textureCache);
        m_surfaceSide = s.textureSide();
        m_surfaceAnisotropy = 0.0f;
    }
    const float anisotropy = s.maxAnisotropy(m_info.softwareRenderer());
    if (m_info.hasAnisotropy && anisotropy != m_surfaceAnisotropy) {
        m_surfaces.setMaxAnisotropy(anisotropy);
        m_surfaceAnisotropy = anisotropy;
    }
    if (m_custom || (m_scene && s.seed == m_built.seed && s.trees == m_built.trees &&
                     s.bushes == m_built.bushes)) {
        if (m_gpuScene && m_gpuScene->vertexCache() != vertexCache) { // the same scene re-uploaded
            m_gpuScene.reset();
            m_gpuScene =
                std::make_unique<GpuScene>(*m_scene, m_info, m_materialBinding, vertexCache);
        }
        return;
    }
    ParkOptions options;
    options.seed = static_cast<std::uint32_t>(s.seed);
    options.trees = s.trees;
    options.bushes = s.bushes;
    m_gpuScene.reset();
    m_scene = std::make_unique<Scene>(buildPark(options));
    m_gpuScene = std::make_unique<GpuScene>(*m_scene, m_info, m_materialBinding, vertexCache);
    m_built = s;
    ++m_parksBuilt;
}

void SceneCache::setCustom(std::unique_ptr<Scene> scene, bool vertexCache) {
    m_gpuScene.reset();
    m_scene = std::move(scene);
    m_scene->computeBounds();
    m_gpuScene = std::make_unique<GpuScene>(*m_scene, m_info, m_materialBinding, vertexCache);
    m_custom = true;
}

} // namespace pfx
