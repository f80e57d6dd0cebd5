#pragma once
/// The G-buffer of the camera view, filled when a pass that runs reads it
/// (PassDesc::readsGBuffer): what SSAO, the hatching's outlines and the depth
/// of field's G-buffer precision read instead of drawing the scene again.

#include "gl/Framebuffer.h"
#include "gl/Program.h"
#include "gl/Texture.h"
#include "render/Pass.h"

#include <glm/vec2.hpp>

#include <vector>

namespace pfx {

struct FrameContext;

struct GBuffer {
    gl::Texture2D distance; ///< R32F: distance |v| from the camera (m), read per pixel
    /// R32F: planar depth -z (m), filtered linearly: SSAO reads heights between pixels.
    /// Apart from the distance so that its many filtered reads fetch 4 bytes, not 8.
    gl::Texture2D planar;
    gl::Texture2D diffuse; ///< SRGB8_ALPHA8: diffuse colour (material times texture)
    gl::Texture2D normal;  ///< RGBA16F: view-space unit normal
    gl::Texture2D tangent; ///< RGBA16F: view-space unit tangent, w = handedness
    gl::Texture2D zbuffer; ///< DEPTH24 of the pass
    gl::Framebuffer fbo;

    bool allocated() const { return distance.id() != 0; }
    /// (Re)makes every target at `size`.
    void allocate(glm::ivec2 size);
    /// Binds it, cleared: distances to `far` (the sky is as far as the far plane), the
    /// rest to zero.
    void bindCleared(glm::ivec2 size, float far);
    /// The buffers panel's and --dump-targets' views of it.
    std::vector<TargetDesc> targets() const;
    /// The program of the park's batches (scene/gbuffer.frag).
    static gl::ProgramDesc programDesc();
};

} // namespace pfx
