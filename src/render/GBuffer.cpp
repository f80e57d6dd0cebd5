// The G-buffer's targets (render/GBuffer.h); Renderer::gbufferPass fills them.

#include "render/GBuffer.h"

#include "render/LitScene.h"

namespace pfx {

void GBuffer::allocate(glm::ivec2 size) {
    distance = gl::Texture2D(size, GL_R32F);
    distance.setFilter(GL_NEAREST, GL_NEAREST);
    planar = gl::Texture2D(size, GL_R32F); // linear: SSAO reads heights between pixels
    diffuse = gl::Texture2D(size, GL_SRGB8_ALPHA8);
    normal = gl::Texture2D(size, GL_RGBA16F);
    normal.setFilter(GL_NEAREST, GL_NEAREST);
    tangent = gl::Texture2D(size, GL_RGBA16F);
    tangent.setFilter(GL_NEAREST, GL_NEAREST);
    zbuffer = gl::Texture2D(size, GL_DEPTH_COMPONENT24);
    fbo = gl::Framebuffer::create("G-buffer");
    fbo.attachColor(0, distance);
    fbo.attachColor(1, diffuse);
    fbo.attachColor(2, normal);
    fbo.attachColor(3, tangent);
    fbo.attachColor(4, planar);
    fbo.attachDepth(zbuffer);
    fbo.setDrawBuffers(5);
    fbo.check();
}

void GBuffer::bindCleared(glm::ivec2 size, float far) {
    if (distance.size() != size || !allocated()) {
        allocate(size);
    }
    fbo.bindWithViewport(size);
    const float farDepth[4] = {far, 0.0f, 0.0f, 0.0f};
    const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    glClearBufferfv(GL_COLOR, 0, farDepth);
    glClearBufferfv(GL_COLOR, 1, zero);
    glClearBufferfv(GL_COLOR, 2, zero);
    glClearBufferfv(GL_COLOR, 3, zero);
    glClearBufferfv(GL_COLOR, 4, farDepth);
    glClear(GL_DEPTH_BUFFER_BIT);
}

std::vector<TargetDesc> GBuffer::targets() const {
    return {{"gbuffer.distance",
             [this] { return &distance; },
             {0.0f, 100.0f},
             TargetChannels::R,
             false,
             "distance from the camera, 0..100 m shown (R32F)"},
            {"gbuffer.planar",
             [this] { return &planar; },
             {0.0f, 100.0f},
             TargetChannels::R,
             false,
             "planar depth -z, 0..100 m shown (R32F, filtered linearly)"},
            {"gbuffer.diffuse",
             [this] { return &diffuse; },
             {0.0f, 1.0f},
             TargetChannels::Rgb,
             false,
             "diffuse colour"},
            {"gbuffer.normal",
             [this] { return &normal; },
             {-1.0f, 1.0f},
             TargetChannels::Rgb,
             false,
             "view-space normal, -1..1 shown"},
            {"gbuffer.tangent",
             [this] { return &tangent; },
             {-1.0f, 1.0f},
             TargetChannels::Rgb,
             false,
             "view-space tangent, -1..1 shown"}};
}

gl::ProgramDesc GBuffer::programDesc() {
    return LitScene::objectProgramDesc("gbuffer", "scene/scene.vert", "scene/gbuffer.frag", true);
}

} // namespace pfx
