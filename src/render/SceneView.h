#pragma once
/// A view the lit scene is drawn for: the camera, or one face of a cube map.

#include "render/Pass.h"
#include "scene/Scene.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>

namespace pfx {

struct SceneView {
    ViewKind kind = ViewKind::Camera;
    glm::mat4 view{1.0f};
    glm::mat4 proj{1.0f};
    glm::vec3 eye{0.0f};
    glm::ivec2 size{0};
    glm::vec4 projection{0.0f};       ///< near, far, fisheye a, mode: as FrameBlock::projection
    std::uint32_t exclude = kTagNone; ///< tags left out (the glass object in its own cube map)

    bool camera() const { return kind == ViewKind::Camera; }
    /// Seen through the fisheye lens (no frustum; fine meshes needed).
    bool lens() const { return projection.w != 0.0f; }
};

} // namespace pfx
