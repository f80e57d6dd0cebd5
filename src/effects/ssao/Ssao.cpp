// Screen-space ambient occlusion (assignment, task 8).
// Pass 1, the G-buffer (one pass, four targets: distance, diffuse colour,
// normal, tangent) is the renderer's. Pass 2 (ao.frag) runs on a target of
// ceil(W/dX) x ceil(H/dY) texels, one per block, computed at the block's
// representative pixel: the depth map taken as a height field (s pixels per
// metre), a hemisphere of radius R pixels round the normal with its base
// through the tangent, N rays from a Poisson-disc (or normal) kernel marched
// in screen space; AO = hits / rays. Pass 3 (blur.frag) smooths X then Y,
// Gaussian or bilateral (depth and normal aware), upsampling the blocks.
// Final (composite.frag): diffuse * (1 - AO), or the AO alone; or, with
// ssao.view = lit, the lit scene takes the AO into its ambient and diffuse light.

#include "effects/ssao/Ssao.h"

#include "gl/ShaderLibrary.h"
#include "render/FrameContext.h"

#include <array>
#include <utility>

namespace pfx {
namespace {

constexpr int kMaxRays = 128;
constexpr std::array<int, 4> kBlockSizes = {1, 2, 4, 8};

/// log2 of a block size (a power of two): the blur finds a pixel's block by a shift.
constexpr int log2Of(int size) {
    int shift = 0;
    while ((1 << shift) < size) {
        ++shift;
    }
    return shift;
}
static_assert(log2Of(1) == 0 && log2Of(2) == 1 && log2Of(8) == 3);

} // namespace

void Ssao::Params::describe(ParamBuilder& b) {
    b.flag("enabled", enabled, "screen-space ambient occlusion");
    b.choice("block_x", blockX, {"1", "2", "4", "8"},
             "dX: block width; one pixel per dX x dY block computes the AO");
    b.choice("block_y", blockY, {"1", "2", "4", "8"}, "dY: block height");
    b.integer("rays", rays, 1, kMaxRays, "N: rays per block");
    b.integer("steps", steps, 1, 64, "march steps along each ray");
    b.number("radius", radius, 1.0f, 128.0f, "R: hemisphere radius", "px");
    b.number("depth_scale", depthScale, 1.0f, 1000.0f,
             "normalisation of depth into height: pixels per metre (at 600 px of height)");
    b.number("bias", bias, 0.0f, 20.0f, "height a ray must be under the surface to hit", "px");
    b.choice("distribution", distribution, {"poisson", "normal"},
             "ray directions: Poisson disc or normal distribution in the hemisphere");
    b.choice("method", method, {"height-field", "height-field-weighted", "view-space"},
             "height-field: the depth map as a height field, AO = hits / rays (the assignment's "
             "method); height-field-weighted: nearer hits count more, far occluders not at all; "
             "view-space: a normal-oriented hemisphere in metres");
    b.number("world_radius", worldRadius, 0.05f, 10.0f, "view-space method: radius", "m");
    b.choice("blur", blur, {"none", "gaussian", "bilateral"},
             "smoothing: separable Gaussian, or bilateral (depth and normal aware)");
    b.integer("blur_radius", blurRadius, 0, 32, "smoothing radius", "px");
    b.number("sharpness", sharpness, 0.1f, 10.0f, "bilateral: how strongly edges stop the blur");
    b.number("strength", strength, 0.0f, 2.0f, "AO multiplier");
    b.choice("view", view, {"composite", "ao", "lit"},
             "composite: diffuse darkened by AO (the assignment); ao: AO only, grey; lit: the lit "
             "scene with AO in its ambient and diffuse light");
}

glm::ivec2 Ssao::Params::block() const {
    return {kBlockSizes[static_cast<std::size_t>(blockX)],
            kBlockSizes[static_cast<std::size_t>(blockY)]};
}

std::vector<gl::ProgramDesc> Ssao::programs() {
    return {AoProgram{}.desc, BlurProgram{}.desc, CompositeProgram{}.desc};
}

std::vector<ShadingOption> Ssao::shadingOptions() {
    return {{"SSAO_LIGHTING", {"uAmbientOcclusion"}, {}}, {"SSAO_THROUGH_LENS", {}, {"AoLens"}}};
}

void Ssao::init(EffectSetup& setup) {
    m_lensBlock = gl::UniformBlock<AoLensBlock>(setup.blockBinding("AoLens"));
    gl::ShaderLibrary& shaders = setup.shaders();
    m_aoProgram = &shaders.get(m_ao.desc);
    m_blurProgram = &shaders.get(m_blur.desc);
    m_compositeProgram = &shaders.get(m_composite.desc);
    const auto on = [this] { return m_params.enabled; };
    const auto always = [] { return true; };
    setup.addPass({"ssao.ao",
                   Stage::AmbientOcclusion,
                   on,
                   [this](FrameContext& ctx) { aoPass(ctx); },
                   [this](glm::ivec2 size) { return aoWork(size); },
                   {},
                   false,
                   always});
    setup.addPass({"ssao.blur",
                   Stage::AmbientOcclusion,
                   on,
                   [this](FrameContext& ctx) { blurPass(ctx); },
                   [this](glm::ivec2 size) { return blurWork(size); },
                   {},
                   false,
                   always});
    setup.addPass({"ssao.composite",
                   Stage::Main,
                   [this] { return m_params.enabled && m_params.view != kLit; },
                   [this](FrameContext& ctx) { compositePass(ctx); },
                   [](glm::ivec2 size) {
                       // AO, the diffuse colour (sRGB 8-bit) and the depth at the pixel.
                       return std::vector<FullscreenWork>{{"composite",
                                                           static_cast<double>(size.x) * size.y,
                                                           TexelFormat::Rgba16F,
                                                           {{TexelFormat::Rg16F, 1.0},
                                                            {TexelFormat::Rgba8, 1.0},
                                                            {TexelFormat::R32F, 1.0}}}};
                   },
                   {},
                   true,
                   always});
    // The AO is of the camera's image: it lights the camera's view, and the views from its
    // eye (the per-pixel fisheye's panorama), which read it where the lens shows their points.
    setup.addShading({"SSAO_LIGHTING",
                      [this](const SceneView& view) { return lightsView(view); },
                      {{[this]() -> const gl::Texture& { return *m_final; }}},
                      {}});
    setup.addShading({"SSAO_THROUGH_LENS",
                      [this](const SceneView& view) {
                          return lightsView(view) && view.kind == ViewKind::EyeCubeFace;
                      },
                      {},
                      {&m_lensBlock.buffer()}});
    setup.addTarget({"ssao.raw",
                     [this] { return &m_raw; },
                     {0.0f, 1.0f},
                     TargetChannels::R,
                     false,
                     "AO per dX x dY block (one texel a block), 0 = open, 1 = occluded"});
    setup.addTarget({"ssao.ao",
                     [this] { return m_final; },
                     {0.0f, 1.0f},
                     TargetChannels::R,
                     false,
                     "smoothed full-resolution AO times the strength"});
}

void Ssao::ensureTargets(glm::ivec2 size) {
    const glm::ivec2 block = m_params.block();
    if (size == m_size && block == m_block && m_raw.id() != 0) {
        return;
    }
    m_size = size;
    m_block = block;
    const glm::ivec2 grid = ssao::blockGridSize(size, block);
    m_raw = gl::Texture2D(grid, GL_RG16F);
    m_raw.setFilter(GL_NEAREST, GL_NEAREST);
    m_rawFbo = gl::Framebuffer::forColor("SSAO blocks", m_raw);
    m_blurX = gl::Texture2D(size, GL_RG16F);
    m_blurX.setFilter(GL_NEAREST, GL_NEAREST);
    m_blurXFbo = gl::Framebuffer::forColor("SSAO blur X", m_blurX);
    m_blurY = gl::Texture2D(size, GL_RG16F);
    m_blurY.setFilter(GL_NEAREST, GL_NEAREST);
    m_blurYFbo = gl::Framebuffer::forColor("SSAO blur Y", m_blurY);
}

std::vector<FullscreenWork> Ssao::aoWork(glm::ivec2 size) const {
    // One fragment per block. Depth: the representative's (texelFetch), then
    // one tap per ray step, bilinear (the height-field methods; an upper bound,
    // as a ray stops at its first hit), or one per ray, nearest (view space);
    // normal and tangent once.
    const glm::ivec2 grid = ssao::blockGridSize(size, m_params.block());
    const double pixels = static_cast<double>(grid.x) * grid.y;
    if (m_params.method == kViewSpace) {
        return {{"ao",
                 pixels,
                 TexelFormat::Rg16F,
                 {{TexelFormat::R32F, 1.0 + m_params.rays}, {TexelFormat::Rgba16F, 2.0}}}};
    }
    return {{"ao",
             pixels,
             TexelFormat::Rg16F,
             {{TexelFormat::R32F, 1.0},
              {TexelFormat::R32FLinear, static_cast<double>(m_params.rays) * m_params.steps},
              {TexelFormat::Rgba16F, 2.0}}}};
}

std::vector<FullscreenWork> Ssao::blurWork(glm::ivec2 size) const {
    const double pixels = static_cast<double>(size.x) * size.y;
    const bool smooth = m_params.blur != kBlurNone && m_params.blurRadius > 0;
    if (!smooth) { // the upsampling alone
        return {
            {"upsample",
             pixels,
             TexelFormat::Rg16F,
             {{TexelFormat::Rg16F, 1.0}, {TexelFormat::R32F, 1.0}, {TexelFormat::Rgba16F, 1.0}}}};
    }
    // Per direction: 2r + 1 AO taps, the centre's depth and normal, and with the
    // bilateral weights the normal of every tap.
    const double taps = 2.0 * m_params.blurRadius + 1.0;
    const double normals = 1.0 + (m_params.blur == kBlurBilateral ? taps : 0.0);
    const auto direction = [&](const char* what) {
        return FullscreenWork{what,
                              pixels,
                              TexelFormat::Rg16F,
                              {{TexelFormat::Rg16F, taps},
                               {TexelFormat::R32F, 1.0},
                               {TexelFormat::Rgba16F, normals}}};
    };
    return {direction("x"), direction("y")};
}

void Ssao::aoPass(FrameContext& ctx) {
    ensureTargets(ctx.targets.size);
    // The height-field march takes its rays by azimuth (ao.frag; the assignment's count of hits
    // does not depend on their order); the view-space method scales each ray by its index.
    const bool byAzimuth = m_params.method != kViewSpace;
    if (m_kernelRays != m_params.rays || m_kernelDistribution != m_params.distribution ||
        m_kernelByAzimuth != byAzimuth) {
        m_kernel = ssao::kernel(m_params.rays,
                                m_params.distribution == 0 ? ssao::Distribution::Poisson
                                                           : ssao::Distribution::Normal,
                                0x55a0u);
        if (byAzimuth) {
            m_kernel = ssao::byAzimuth(std::move(m_kernel));
        }
        m_kernelRays = m_params.rays;
        m_kernelDistribution = m_params.distribution;
        m_kernelByAzimuth = byAzimuth;
        m_kernelUploadedTo = 0;
    }
    if (m_params.view == kLit) {
        const FrameBlock& f = ctx.frame;
        m_lensBlock.uploadIfChanged({f.view, {f.projection.z, f.viewport.x, f.viewport.y, 0.0f}});
    }
    const GBuffer& g = ctx.targets.gbuffer;
    m_rawFbo.bindWithViewport(m_raw.size());
    glDisable(GL_DEPTH_TEST);
    const gl::Program& p = *m_aoProgram;
    const AoProgram& h = m_ao;
    p.use();
    p.set(h.block, m_block);
    p.set(h.rays, m_params.rays);
    p.set(h.steps, m_params.steps);
    p.set(h.radius, m_params.radius);
    p.set(h.worldRadius, m_params.worldRadius);
    // The normalisation is given for 600 pixels of height; scale it with the frame.
    p.set(h.depthScale, m_params.depthScale * static_cast<float>(ctx.targets.size.y) / 600.0f);
    p.set(h.bias, m_params.method == kViewSpace ? m_params.bias * 0.01f : m_params.bias);
    p.set(h.method, m_params.method);
    if (m_kernelUploadedTo != p.generation()) { // new kernel, or the program was rebuilt
        p.setArray(h.kernel, std::span<const glm::vec3>(m_kernel));
        m_kernelUploadedTo = p.generation();
    }
    g.planar.bind(h.planar);
    g.normal.bind(h.normal);
    g.tangent.bind(h.tangent);
    ctx.drawFullscreen();
}

void Ssao::blurPass(FrameContext& ctx) {
    const GBuffer& g = ctx.targets.gbuffer;
    const gl::Program& p = *m_blurProgram;
    const BlurProgram& h = m_blur;
    p.use();
    glDisable(GL_DEPTH_TEST);
    g.planar.bind(h.planar);
    g.normal.bind(h.normal);
    const bool smooth = m_params.blur != kBlurNone && m_params.blurRadius > 0;
    p.set(h.radius, m_params.blurRadius);
    p.set(h.mode, smooth ? m_params.blur : kBlurNone);
    p.set(h.sharpness, m_params.sharpness);
    // X (upsampling the blocks) into blurX; then Y into blurY. Unsmoothed:
    // one pass that only upsamples.
    m_blurXFbo.bindWithViewport(ctx.targets.size);
    p.set(h.inputShift, glm::ivec2(log2Of(m_block.x), log2Of(m_block.y)));
    p.set(h.direction, glm::ivec2(1, 0));
    p.set(h.strength, smooth ? 1.0f : m_params.strength);
    m_raw.bind(h.ao);
    ctx.drawFullscreen();
    if (!smooth) {
        m_final = &m_blurX;
        return;
    }
    m_blurYFbo.bindWithViewport(ctx.targets.size);
    p.set(h.inputShift, glm::ivec2(0));
    p.set(h.direction, glm::ivec2(0, 1));
    p.set(h.strength, m_params.strength);
    m_blurX.bind(h.ao);
    ctx.drawFullscreen();
    m_final = &m_blurY;
}

void Ssao::compositePass(FrameContext& ctx) {
    ctx.targets.sceneFbo.bindWithViewport(ctx.targets.size);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    const gl::Program& p = *m_compositeProgram;
    const CompositeProgram& h = m_composite;
    p.use();
    p.set(h.showAoOnly, m_params.view == kAoOnly ? 1 : 0);
    m_final->bind(h.ao);
    ctx.targets.gbuffer.diffuse.bind(h.diffuse);
    ctx.targets.gbuffer.planar.bind(h.planar);
    ctx.drawFullscreen();
}

bool Ssao::lightsView(const SceneView& view) const {
    return m_params.view == kLit && (view.camera() || view.kind == ViewKind::EyeCubeFace);
}

} // namespace pfx
