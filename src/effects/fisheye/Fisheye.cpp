// Fisheye lens (assignment, task 1). The vertex shader projects v (view space,
// viewing direction -Z) to p.w = 1, p.z = |v|/far (OpenGL NDC: 2|v|/far - 1),
// p.xy = v.xy * a * sin(theta/2) / r, theta = angle(v, -Z), r = |v.xy|
// (projection.glsl, shared by every shader, so the whole scene is seen
// through the lens). Per vertex, edges between vertices stay straight: the
// park is tessellated finely (render.wireframe shows it). The per-pixel mode
// renders a cube map round the camera and looks up, for each pixel at lens
// radius r, the direction theta = 2 asin(r / a): the same lens, exact per pixel.

#include "effects/fisheye/Fisheye.h"

#include "effects/fisheye/FisheyeMath.h"
#include "gl/ShaderLibrary.h"
#include "render/Uniforms.h"

#include <array>

namespace pfx {

void Fisheye::Params::describe(ParamBuilder& b) {
    b.flag("enabled", enabled, "see the scene through the fisheye lens");
    b.choice("mode", mode, {"vertex", "pixel"},
             "vertex: the assignment's per-vertex projection; pixel: cube map + per-pixel remap");
    b.choice("fit", fit, {"fov", "a"},
             "fov: choose a so the image circle spans fisheye.fov; a: use fisheye.a as given");
    b.number("a", a, 0.1f, 10.0f, "the assignment's lens constant a (image radius a sin(theta/2))");
    b.number("fov", fov, 10.0f, 360.0f,
             "field of view across the viewport's shorter side (with fit = fov)", "deg");
    b.size("cube_size", cubeSize, {"256", "512", "1024", "2048"},
           "face size of the pixel mode's cube map");
}

float Fisheye::Params::lensA() const {
    return fit == kFitFov ? fisheye::aForFieldOfView(fov) : a;
}

int Fisheye::Params::cubeSide() const {
    constexpr std::array<int, 4> kSides = {256, 512, 1024, 2048};
    return kSides[static_cast<std::size_t>(cubeSize)];
}

std::vector<gl::ProgramDesc> Fisheye::programs() {
    return {RemapProgram{}.desc};
}

void Fisheye::init(EffectSetup& setup) {
    m_remap = &setup.shaders().get(m_handles.desc);
    const auto pixelMode = [this] { return m_params.enabled && m_params.mode == kPixel; };
    // In the main stage, just before the remap: after the G-buffer and SSAO, whose AO the
    // panorama's faces read (ssao.view = lit) where the lens shows their points.
    setup.addPass({"fisheye.cubemap",
                   Stage::Main,
                   pixelMode,
                   [this](FrameContext& ctx) {
                       m_cube.ensure(m_params.cubeSide(), false, "fisheye panorama");
                       m_cube.render(ctx, ctx.camera.eye, ctx.camera.projection.x,
                                     ctx.camera.projection.y, kTagNone, ViewKind::EyeCubeFace);
                   },
                   {},
                   {ViewKind::EyeCubeFace}});
    setup.addPass({"fisheye.remap",
                   Stage::Main,
                   pixelMode,
                   [this](FrameContext& ctx) { remap(ctx); },
                   [](glm::ivec2 size) {
                       // One filtered tap of the panorama (an RGBA16F cube map) per pixel.
                       return std::vector<FullscreenWork>{{"remap",
                                                           static_cast<double>(size.x) * size.y,
                                                           TexelFormat::Rgba16F,
                                                           {{TexelFormat::Rgba16FLinear, 1.0}}}};
                   },
                   {},
                   true});
    // In both modes: the vertex mode draws the picture through the lens; in the pixel mode
    // the picture comes from the cube map, and the camera's other passes (the G-buffer, the
    // depth of field's distances) are drawn through the lens per vertex so that the
    // screen-space techniques' inputs lie where the remapped picture shows the scene.
    setup.adjustCamera([this](FrameBlock& frame) {
        frame.projection.z = m_params.lensA();
        frame.projection.w = 1.0f; // kProjectionFisheye
    });
    setup.addTarget({"fisheye.panorama",
                     [this] { return &m_cube.texture(); },
                     {0.0f, 1.0f},
                     TargetChannels::Rgb,
                     true,
                     "the pixel mode's cube map round the camera (linear colour)"});
}

void Fisheye::remap(FrameContext& ctx) {
    ctx.targets.sceneFbo.bindWithViewport(ctx.targets.size);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    const gl::Program& p = *m_remap;
    p.use();
    p.set(m_handles.lensA, m_params.lensA());
    m_cube.texture().bind(m_handles.panorama);
    ctx.drawFullscreen();
}

} // namespace pfx
