#pragma once
/// What a pass sees while it runs: the frame's input and camera, the scene,
/// the shared targets, and the draws every pass may make (the scene's batches
/// through a view's selection, the lit scene, a full-screen triangle).

#include "core/Camera.h"
#include "render/GBuffer.h"
#include "render/GpuScene.h"
#include "render/SceneView.h"
#include "render/Uniforms.h"

#include <glm/vec2.hpp>

#include <optional>
#include <vector>

namespace pfx {

class Renderer;
struct RenderSettings;

namespace gl {
class ShaderLibrary;
struct GlInfo;
} // namespace gl

/// What the caller supplies for one frame.
struct FrameInput {
    glm::ivec2 size{0}; ///< 0 in either side (a minimised window): nothing is drawn
    CameraPose camera;
    double time = 0.0;                ///< animation time, s
    float dt = 1.0f / 60.0f;          ///< frame time, s (fixed in headless runs)
    std::optional<glm::ivec2> cursor; ///< pixel under the mouse, origin bottom-left
};

/// The shared targets every pass can use.
struct SharedTargets {
    glm::ivec2 size{0};
    gl::Texture2D color; ///< linear HDR scene colour, RGBA16F
    gl::Texture2D depth; ///< depth of the main pass, DEPTH24
    gl::Framebuffer sceneFbo;
    gl::Texture2D output; ///< the final image, RGBA8 sRGB-encoded
    gl::Framebuffer outputFbo;
    GBuffer gbuffer;
    /// What the present pass encodes: the scene colour, or a post pass's result
    /// (reset to &color every frame; post passes point it at their output).
    const gl::Texture2D* presentSource = nullptr;

    /// (Re)makes the colour, depth and output targets at `size`.
    void resize(glm::ivec2 size);
    /// The buffers panel's and --dump-targets' views of them, the G-buffer's included.
    std::vector<TargetDesc> targets() const;
};

struct FrameContext {
    Renderer& renderer;
    const FrameInput& input;
    const FrameBlock& frame;   ///< the camera's
    const LightsBlock& lights; ///< the frame's lights
    const SceneView& camera;
    const Scene& scene;
    const GpuScene& gpuScene;
    SharedTargets& targets;
    const RenderSettings& settings;
    const gl::GlInfo& info;
    std::span<const MeshReplacement> replacements; ///< the enabled objects' meshes this frame
    DrawCount draws;

    /// Draws the scene's batches accepted by `filter` with the program in use.
    void drawScene(const DrawFilter& filter);
    /// How `view` selects what it draws: the volume to cull with (its frustum, or for
    /// the fisheye lens, no frustum, the cone of its widest angle cut by the far plane;
    /// none when render.culling is off) and the view to pick levels of detail for
    /// (none when render.lod is off).
    ViewSelection viewSelection(const SceneView& view) const;
    /// The same for a light's view-projection onto a shadow map of `size` texels.
    ViewSelection viewSelection(const glm::mat4& viewProj, glm::ivec2 size) const;
    /// The lit scene (park, techniques' objects, sky) for `view` into the bound
    /// framebuffer; `view.kind` must be one of the running pass's PassDesc::litViews.
    void drawLitScene(const SceneView& view);
    /// One triangle over the viewport (common/fullscreen.vert).
    void drawFullscreen();
    /// A 4-vertex triangle strip for a shader that makes the quad's corners from
    /// gl_VertexID (paint/quad.vert), no vertex buffer.
    void drawQuad();
};

} // namespace pfx
