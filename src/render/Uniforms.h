#pragma once
/// C++ mirrors of the std140 uniform blocks in shaders/common/*.glsl.
/// Only vec4 / mat4 / ivec4 members, so the std140 offsets are the C++
/// offsets; every struct's size is asserted, and a GL test compares each
/// member's offset with GL_UNIFORM_OFFSET reported by the driver.

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

namespace pfx {

/// shaders/common/frame.glsl, block "Frame" (binding 0).
struct FrameBlock {
    glm::mat4 view{1.0f};
    glm::mat4 proj{1.0f};
    glm::mat4 viewProj{1.0f};
    glm::mat4 invView{1.0f};
    glm::mat4 invProj{1.0f};
    glm::vec4 cameraPos{0.0f};  ///< xyz world position, w = time in seconds
    glm::vec4 viewport{0.0f};   ///< width, height, 1/width, 1/height
    glm::vec4 projection{0.0f}; ///< near, far, fisheye a, mode (0 perspective, 1 fisheye)
    glm::vec4 misc{0.0f}; ///< x = dt (s), y = frame index, z = exposure, w = 0 camera, 1 other view
};
static_assert(sizeof(FrameBlock) == 5 * 64 + 4 * 16);

inline constexpr int kMaxPointLights = 16;

/// shaders/common/lighting.glsl, block "Lights" (binding 1).
struct LightsBlock {
    glm::vec4 ambient{0.0f};       ///< rgb ambient light, w unused
    glm::vec4 sunDirection{0.0f};  ///< xyz unit vector towards the sun, w = 1 when on
    glm::vec4 sunColor{0.0f};      ///< rgb, w unused
    glm::vec4 spotPosition{0.0f};  ///< xyz, w = 1 when on
    glm::vec4 spotDirection{0.0f}; ///< xyz unit direction of the cone axis, w = cos(outer angle)
    glm::vec4 spotColor{0.0f};     ///< rgb, w = cos(inner angle)
    glm::vec4 spotRange{0.0f};     ///< x = range (m), yzw unused
    glm::vec4 pointPosition[kMaxPointLights]{}; ///< xyz, w = range in metres (0 = unlimited)
    glm::vec4 pointColor[kMaxPointLights]{};    ///< rgb, w unused
    glm::ivec4 counts{0};                       ///< x = point lights in use
    glm::vec4 skyZenith{0.0f};                  ///< rgb sky colour straight up
    glm::vec4 skyHorizon{0.0f};                 ///< rgb at the horizon
    glm::vec4 skyGround{0.0f};                  ///< rgb below the horizon
    glm::vec4 skySun{0.0f};                     ///< rgb of the sun's disc and glow in the sky
    glm::vec4 emission{
        1.0f}; ///< x = scale of lamp-glow materials' emission (the globes glow when lit)
};
static_assert(sizeof(LightsBlock) == 7 * 16 + 2 * kMaxPointLights * 16 + 16 + 5 * 16);

/// shaders/common/material.glsl, block "Material" (binding 3).
struct MaterialBlock {
    glm::vec4 ambient{0.0f};  ///< rgb reflectance of ambient light, w unused
    glm::vec4 diffuse{0.0f};  ///< rgb, w = opacity
    glm::vec4 specular{0.0f}; ///< rgb, w = shininess (Phong exponent)
    glm::vec4 emissive{0.0f}; ///< rgb, w unused
    glm::vec4 texture{0.0f};  ///< x = surface layer (-1 = none), y = UV scale, z = 1: lamp glow
};
static_assert(sizeof(MaterialBlock) == 5 * 16);

} // namespace pfx
