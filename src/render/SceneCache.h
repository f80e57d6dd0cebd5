#pragma once
/// The scene being drawn and its GPU copies: the park of the scene.* settings
/// (made again when they change) or a test's custom scene, its GpuScene, and
/// the park's surface textures at the size and anisotropy the settings ask.

#include "gl/Debug.h"
#include "gl/Texture.h"
#include "render/BaseSettings.h"
#include "render/GpuScene.h"
#include "scene/Scene.h"

#include <memory>

namespace pfx {

class SceneCache {
public:
    /// `materialBinding`: the Material block's binding point.
    /// `textureCache`: where the surfaces are read from or stored (none when null).
    SceneCache(const gl::GlInfo& info, GLuint materialBinding, TextureCache* textureCache)
        : m_info(info), m_materialBinding(materialBinding), m_textureCache(textureCache) {}

    /// Makes the park, its GpuScene or the surfaces again where `scene` or `vertexCache`
    /// changed since the last call; cheap otherwise.
    void update(const SceneSettings& scene, bool vertexCache);
    /// Replaces the park with `scene`; scene.* settings stop applying but the textures'.
    void setCustom(std::unique_ptr<Scene> scene, bool vertexCache);

    bool ready() const { return m_scene != nullptr; }
    const Scene& scene() const { return *m_scene; }
    const GpuScene& gpuScene() const { return *m_gpuScene; }
    const gl::Texture2DArray& surfaces() const { return m_surfaces; }
    /// How many times the park has been generated.
    int parksBuilt() const { return m_parksBuilt; }

private:
    const gl::GlInfo& m_info;
    GLuint m_materialBinding;
    TextureCache* m_textureCache;
    std::unique_ptr<Scene> m_scene;
    std::unique_ptr<GpuScene> m_gpuScene;
    bool m_custom = false;
    SceneSettings m_built{-1, -1, -1, -1};
    int m_parksBuilt = 0;
    gl::Texture2DArray m_surfaces;
    int m_surfaceSide = 0;
    float m_surfaceAnisotropy = 0.0f;
};

} // namespace pfx
