// What a pass may draw (render/FrameContext.h): the scene's batches through
// a view's culling volume and levels of detail, the lit scene, full-screen
// triangles; and the shared targets' allocation.

#include "render/FrameContext.h"

#include "render/BaseSettings.h"
#include "render/Renderer.h"

#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace pfx {

void SharedTargets::resize(glm::ivec2 newSize) {
    size = glm::ivec2(0); // until every target is complete
    color = gl::Texture2D(newSize, GL_RGBA16F);
    depth = gl::Texture2D(newSize, GL_DEPTH_COMPONENT24);
    sceneFbo = gl::Framebuffer::create("scene");
    sceneFbo.attachColor(0, color);
    sceneFbo.attachDepth(depth);
    sceneFbo.setDrawBuffers(1);
    sceneFbo.check();
    output = gl::Texture2D(newSize, GL_RGBA8);
    outputFbo = gl::Framebuffer::create("output");
    outputFbo.attachColor(0, output);
    outputFbo.setDrawBuffers(1);
    outputFbo.check();
    if (gbuffer.allocated()) {
        gbuffer.allocate(newSize); // re-made at the new size once it is in use
    }
    size = newSize;
}

std::vector<TargetDesc> SharedTargets::targets() const {
    std::vector<TargetDesc> out = {{"scene.color",
                                    [this] { return &color; },
                                    {0.0f, 1.0f},
                                    TargetChannels::Rgb,
                                    true,
                                    "linear HDR scene colour (RGBA16F)"},
                                   {"scene.depth",
                                    [this] { return &depth; },
                                    {0.9f, 1.0f},
                                    TargetChannels::R,
                                    false,
                                    "window-space depth of the main pass, 0.9..1 shown"},
                                   {"output",
                                    [this] { return &output; },
                                    {0.0f, 1.0f},
                                    TargetChannels::Rgb,
                                    false,
                                    "final image (sRGB, RGBA8)"}};
    for (TargetDesc& t : gbuffer.targets()) {
        out.push_back(std::move(t));
    }
    return out;
}

void FrameContext::drawScene(const DrawFilter& filter) {
    draws += gpuScene.draw(filter, replacements);
}

ViewSelection FrameContext::viewSelection(const SceneView& view) const {
    ViewSelection v;
    if (!view.lens()) {
        const glm::mat4 viewProj = view.proj * view.view;
        if (settings.culling) {
            v.frustum = Frustum::fromViewProj(viewProj);
        }
        if (settings.lod) {
            v.lod = LodView::fromViewProj(viewProj, view.size);
        }
        return v;
    }
    // A lens, not a frustum (common/projection.glsl): image radius a sin(theta / 2) in
    // half shorter sides, so a / 2 of those a radian at the centre (a shorter / 4 pixels).
    const float a = std::max(view.projection.z, 1e-6f);
    const glm::vec2 size = glm::max(glm::vec2(view.size), glm::vec2(1.0f));
    const glm::vec3 axis =
        glm::normalize(-glm::vec3(view.view[0][2], view.view[1][2], view.view[2][2]));
    if (settings.culling) {
        // The cone of the largest angle the viewport shows, as the lens's clip distance
        // cuts it.
        const float corner = glm::length(size) / std::min(size.x, size.y);
        const float thetaMax =
            std::min(2.0f * std::asin(std::min(1.0f, corner / a)), glm::radians(175.0f));
        v.frustum = Frustum::cone(view.eye, axis, thetaMax, view.projection.y);
    }
    if (settings.lod) {
        v.lod = LodView::lens(view.eye, axis, a * std::min(size.x, size.y) / 4.0f);
    }
    return v;
}

ViewSelection FrameContext::viewSelection(const glm::mat4& viewProj, glm::ivec2 size) const {
    ViewSelection v;
    if (settings.culling) {
        v.frustum = Frustum::fromViewProj(viewProj);
    }
    if (settings.lod) {
        v.lod = LodView::fromViewProj(viewProj, size);
    }
    return v;
}

void FrameContext::drawLitScene(const SceneView& view) {
    renderer.drawLitScene(*this, view);
}

void FrameContext::drawFullscreen() {
    renderer.m_emptyVao.bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    ++draws.calls;
}

void FrameContext::drawQuad() {
    renderer.m_emptyVao.bind();
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    ++draws.calls;
}

} // namespace pfx
