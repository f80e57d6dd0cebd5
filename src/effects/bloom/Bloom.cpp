// Bloom: the chain of Jimenez 2014 ("Next Generation Post Processing in Call of
// Duty: Advanced Warfare", SIGGRAPH 2014, Advances in Real-Time Rendering in
// Games), on the frame's linear HDR colour after the depth of field and before
// the present pass's exposure and sRGB encoding.
//
// 1. Bright pass (bright.frag), at half the frame's size: the 13-tap downsample
//    below, each of its five boxes B_i through the soft-knee threshold of Unity's
//    post-processing stack (from Keijiro Takahashi's Kino Bloom), with b = max(r, g, b),
//    t the threshold and k = t * knee:
//        q = clamp(b - t + k, 0, 2k),  f(c) = c * max(q^2 / 4k, b - t) / b
//    (0 under t - k, b - t over t + k, the quadratic meets both with their slope),
//    then, against fireflies, Karis's average (Karis 2013, "Tone mapping"; used so
//    by Jimenez on the first downsample): w_i = 1 / (1 + luma(f(B_i))),
//        bright = sum(a_i w_i f(B_i)) / sum(a_i w_i),  a = 0.5 (inner), 0.125 (corners).
// 2. Downsample (downsample.frag), levels 1 .. n-1, each half the previous (at
//    least 1 x 1): 13 bilinear taps over 6 x 6 texels as five 2 x 2-tap boxes,
//        down_k = 0.5 B_inner + 0.125 (B_tl + B_tr + B_bl + B_br).
// 3. Upsample (combine.frag), from the smallest level up, a 3 x 3 tent
//    (1 2 1 / 2 4 2 / 1 2 1, over 16) one texel of the smaller level apart:
//        up_(n-1) = down_(n-1),  up_k = mix(down_k, tent(up_(k+1)), scatter).
//    Jimenez adds the levels; mixing them (as Unity's HDRP does) gives level k the
//    share (1 - s) s^k of the bloom and the last s^(n-1), which sum to 1: scatter
//    says how wide the light spreads, never how much there is.
// 4. Composite (combine.frag again), full size: out = scene + intensity * tent(up_0).
//    Intensity 0, or a threshold over every pixel, gives the scene unchanged.

#include "effects/bloom/Bloom.h"

#include "gl/ShaderLibrary.h"
#include "render/FrameContext.h"

#include <string>
#include <utility>
#include <vector>

namespace pfx {
namespace {

/// One texel of a texture of `size`, in uv units.
glm::vec2 texelOf(glm::ivec2 size) {
    return 1.0f / glm::vec2(size);
}

double pixelsOf(glm::ivec2 size) {
    return static_cast<double>(size.x) * size.y;
}

/// A downsample's (and the bright pass's) reads: 13 filtered taps of 16-bit float texels.
std::vector<std::pair<TexelFormat, double>> downsampleTaps() {
    return {{TexelFormat::Rgba16FLinear, 13.0}};
}

/// An upsample's (and the composite's) reads: the tent's 9 filtered taps of the smaller
/// level and one nearest read of the larger.
std::vector<std::pair<TexelFormat, double>> upsampleTaps() {
    return {{TexelFormat::Rgba16F, 1.0}, {TexelFormat::Rgba16FLinear, 9.0}};
}

} // namespace

void Bloom::Params::describe(ParamBuilder& b) {
    b.flag("enabled", enabled, "bloom: light over the threshold spreads round its source");
    b.number("threshold", threshold, 0.0f, 50.0f,
             "what blooms: the part of a pixel's largest channel over this, in linear HDR "
             "units before the exposure (1: what shows as white at exposure 1)");
    b.number("knee", knee, 0.0f, 1.0f,
             "soft knee: half-width of the quadratic ramp round the threshold, as a "
             "fraction of it (0 = a hard cut)");
    b.number("intensity", intensity, 0.0f, 10.0f,
             "how much of the light over the threshold is added back, spread over the "
             "chain (0 = none, 1 = as much again)");
    b.integer("levels", levels, 1, bloom::kMaxLevels,
              "levels of the downsampled chain, the first at half the frame's size, each "
              "next half the previous: more levels spread the light wider");
    b.number("scatter", scatter, 0.0f, 1.0f,
             "how much of each level's light comes from the wider levels below it "
             "(0 = only the first level's narrow halo, 1 = only the widest level)");
    b.flag("karis", karis,
           "Karis average on the bright pass: weights 1 / (1 + luma) keep a lone very "
           "bright pixel from blooming as a flickering blob (fireflies)");
}

std::vector<gl::ProgramDesc> Bloom::programs() {
    return {BrightProgram{}.desc, DownsampleProgram{}.desc, CombineProgram{}.desc};
}

void Bloom::Target::make(glm::ivec2 size, const std::string& name) {
    texture = gl::Texture2D(size, GL_RGBA16F); // linear filtering, clamped to the edge
    fbo = gl::Framebuffer::forColor(name, texture);
}

void Bloom::Target::bind() const {
    fbo.bindWithViewport(texture.size());
}

void Bloom::init(EffectSetup& setup) {
    gl::ShaderLibrary& shaders = setup.shaders();
    m_brightProgram = &shaders.get(m_brightHandles.desc);
    m_downProgram = &shaders.get(m_downHandles.desc);
    m_combineProgram = &shaders.get(m_combineHandles.desc);

    const auto on = [this] { return m_params.enabled; };
    const auto chain = [this] { return m_params.enabled && m_params.levels > 1; };
    setup.addPass({"bloom.bright", Stage::Post, on, [this](FrameContext& ctx) { brightPass(ctx); },
                   [](glm::ivec2 size) {
                       return std::vector<FullscreenWork>{{"bright",
                                                           pixelsOf(bloom::levelSize(size, 0)),
                                                           TexelFormat::Rgba16F, downsampleTaps()}};
                   }});
    setup.addPass({"bloom.downsample", Stage::Post, chain,
                   [this](FrameContext& ctx) { downsamplePass(ctx); },
                   [this](glm::ivec2 size) { return chainWork(size, false); }});
    setup.addPass({"bloom.upsample", Stage::Post, chain,
                   [this](FrameContext& ctx) { upsamplePass(ctx); },
                   [this](glm::ivec2 size) { return chainWork(size, true); }});
    setup.addPass({"bloom.composite", Stage::Post, on,
                   [this](FrameContext& ctx) { compositePass(ctx); },
                   [](glm::ivec2 size) {
                       return std::vector<FullscreenWork>{
                           {"composite", pixelsOf(size), TexelFormat::Rgba16F, upsampleTaps()}};
                   }});

    // A level the chain does not use has no texture to show.
    const auto down = [this](int k) {
        return [this, k]() -> const gl::Texture* {
            return k < m_params.levels ? &m_down[static_cast<std::size_t>(k)].texture : nullptr;
        };
    };
    setup.addTarget({"bloom.bright",
                     down(0),
                     {0.0f, 1.0f},
                     TargetChannels::Rgb,
                     true,
                     "the bright pass at half size: the light over the threshold, soft knee "
                     "and Karis average applied (linear, sRGB-encoded for display)"});
    for (int k = 1; k < bloom::kMaxLevels; ++k) {
        setup.addTarget({"bloom.down" + std::to_string(k),
                         down(k),
                         {0.0f, 1.0f},
                         TargetChannels::Rgb,
                         true,
                         "level " + std::to_string(k) + " of the downsampled chain, 1/" +
                             std::to_string(2 << k) + " of the frame's size"});
    }
    for (int k = 0; k + 1 < bloom::kMaxLevels; ++k) {
        setup.addTarget({"bloom.up" + std::to_string(k),
                         [this, k]() -> const gl::Texture* {
                             return k + 1 < m_params.levels
                                        ? &m_up[static_cast<std::size_t>(k)].texture
                                        : nullptr;
                         },
                         {0.0f, 1.0f},
                         TargetChannels::Rgb,
                         true,
                         "level " + std::to_string(k) +
                             " after the upsample: mix(down, tent(the level below), scatter)"});
    }
    setup.addTarget({"bloom.output",
                     [this] { return &m_output.texture; },
                     {0.0f, 1.0f},
                     TargetChannels::Rgb,
                     true,
                     "the frame with the bloom added"});
}

void Bloom::ensureTargets(glm::ivec2 size) {
    if (size == m_size && m_output.texture.id() != 0) {
        return;
    }
    // Every level is made, whatever bloom.levels is now, so that changing it rebuilds
    // nothing: each chain's levels together hold a third of the frame's texels.
    m_size = size;
    for (int k = 0; k < bloom::kMaxLevels; ++k) {
        const glm::ivec2 s = bloom::levelSize(size, k);
        m_down[static_cast<std::size_t>(k)].make(s, "bloom down " + std::to_string(k));
        if (k + 1 < bloom::kMaxLevels) {
            m_up[static_cast<std::size_t>(k)].make(s, "bloom up " + std::to_string(k));
        }
    }
    m_output.make(size, "bloom output");
}

const gl::Texture2D& Bloom::top() const {
    return m_params.levels > 1 ? m_up[0].texture : m_down[0].texture;
}

std::vector<FullscreenWork> Bloom::chainWork(glm::ivec2 size, bool up) const {
    std::vector<FullscreenWork> work;
    for (int k = 1; k < m_params.levels; ++k) {
        // Upsampling writes levels levels-2 .. 0; downsampling levels 1 .. levels-1.
        const int level = up ? m_params.levels - 1 - k : k;
        const std::string what = "level " + std::to_string(level);
        const double pixels = pixelsOf(bloom::levelSize(size, level));
        work.push_back(
            {what, pixels, TexelFormat::Rgba16F, up ? upsampleTaps() : downsampleTaps()});
    }
    return work;
}

void Bloom::brightPass(FrameContext& ctx) {
    ensureTargets(ctx.targets.size);
    const Target& dst = m_down[0];
    dst.bind();
    glDisable(GL_DEPTH_TEST);
    const gl::Program& p = *m_brightProgram;
    const BrightProgram& h = m_brightHandles;
    p.use();
    p.set(h.texel, texelOf(ctx.targets.presentSource->size()));
    p.set(h.threshold, m_params.threshold);
    p.set(h.knee, m_params.threshold * m_params.knee);
    p.set(h.karis, m_params.karis ? 1 : 0);
    ctx.targets.presentSource->bind(h.scene);
    ctx.drawFullscreen();
}

void Bloom::downsamplePass(FrameContext& ctx) {
    glDisable(GL_DEPTH_TEST);
    const gl::Program& p = *m_downProgram;
    const DownsampleProgram& h = m_downHandles;
    p.use();
    for (int k = 1; k < m_params.levels; ++k) {
        const gl::Texture2D& src = m_down[static_cast<std::size_t>(k - 1)].texture;
        m_down[static_cast<std::size_t>(k)].bind();
        p.set(h.texel, texelOf(src.size()));
        src.bind(h.source);
        ctx.drawFullscreen();
    }
}

void Bloom::combine(FrameContext& ctx, const Target& dst, const gl::Texture2D& detail,
                    const gl::Texture2D& wide, glm::vec2 weights) {
    const gl::Program& p = *m_combineProgram;
    const CombineProgram& h = m_combineHandles;
    dst.bind();
    p.set(h.texel, texelOf(wide.size()));
    p.set(h.weights, weights);
    detail.bind(h.detail);
    wide.bind(h.wide);
    ctx.drawFullscreen();
}

void Bloom::upsamplePass(FrameContext& ctx) {
    glDisable(GL_DEPTH_TEST);
    m_combineProgram->use();
    const glm::vec2 weights{1.0f - m_params.scatter, m_params.scatter};
    const int last = m_params.levels - 1;
    for (int k = last - 1; k >= 0; --k) {
        const auto i = static_cast<std::size_t>(k);
        // The smallest level has nothing below it: it is its own upsampled level.
        const gl::Texture2D& wide = k + 1 == last ? m_down[i + 1].texture : m_up[i + 1].texture;
        combine(ctx, m_up[i], m_down[i].texture, wide, weights);
    }
}

void Bloom::compositePass(FrameContext& ctx) {
    glDisable(GL_DEPTH_TEST);
    m_combineProgram->use();
    combine(ctx, m_output, *ctx.targets.presentSource, top(), {1.0f, m_params.intensity});
    ctx.targets.presentSource = &m_output.texture;
}

} // namespace pfx
