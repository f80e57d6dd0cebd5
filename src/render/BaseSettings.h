#pragma once
/// The settings of the base renderer (groups scene, camera, light, render),
/// declared once like every effect's.

#include "core/Params.h"

#include <glm/vec3.hpp>

namespace pfx {

struct SceneSettings {
    int seed = 1;
    int trees = 44;
    int bushes = 30;
    int textureSize = 2; ///< index into {128, 256, 512, 1024}
    int anisotropy = 0;  ///< index into {auto, 1, 2, 4, 8, 16}

    void describe(ParamBuilder& b);
    int textureSide() const;
    /// The anisotropy to use; auto: 8 on a GPU, 1 on a software rasteriser.
    float maxAnisotropy(bool softwareRenderer) const;
};

struct CameraSettings {
    float fov = 60.0f; ///< vertical, degrees
    float nearPlane = 0.1f;
    float farPlane = 400.0f;

    void describe(ParamBuilder& b);
};

struct LightSettings {
    glm::vec3 position{24.0f, 38.0f, 30.0f};
    glm::vec3 color{1.0f, 0.97f, 0.92f};
    float intensity = 1.0f;
    glm::vec3 ambient{0.22f, 0.24f, 0.28f};
    bool sun = false;
    glm::vec3 sunDirection{0.75f, 0.55f, 0.3f};
    glm::vec3 sunColor{1.0f, 0.95f, 0.85f};
    bool spot = false;
    glm::vec3 spotColor{1.0f, 0.9f, 0.7f};
    float spotIntensity = 3.0f;
    float spotAngle = 38.0f;   ///< outer half-angle, degrees
    float spotSoftness = 8.0f; ///< degrees between full light and none
    float spotRange = 25.0f;
    bool lamps = false;
    glm::vec3 lampColor{1.0f, 0.78f, 0.45f};
    float lampIntensity = 1.5f;
    float lampRange = 11.0f;
    int sky = 0; ///< 0 day, 1 dusk

    void describe(ParamBuilder& b);
};

struct RenderSettings {
    float exposure = 1.0f;
    bool wireframe = false;
    bool culling = true;
    bool vertexCache = true;
    bool lod = true;

    void describe(ParamBuilder& b);
};

} // namespace pfx
