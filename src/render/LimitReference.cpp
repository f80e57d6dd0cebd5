// The benchmark's limit reference (render/LimitReference.h): the fetch and fill
// passes, their textures, and the timing. Each rate is measured on its own (one
// source and one target alive at a time, so a 4K reference stays small) as the
// median of repeated GpuTimer spans after a warm-up draw; the fetch pass's
// RGBA8 fill time is taken out of its time (render/LimitMath.h, fetchRate).

#include "render/LimitReference.h"

#include "core/Error.h"
#include "gl/GpuTimer.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

namespace pfx {
namespace {

constexpr int kSoftwareRepetitions = 3;
constexpr int kHardwareRepetitions = 9;

/// 0..63 per texel and channel, without a pattern a small block could average out.
std::uint32_t level(glm::ivec2 p, int channel) {
    std::uint32_t h = static_cast<std::uint32_t>(p.x) * 73856093u ^
                      static_cast<std::uint32_t>(p.y) * 19349663u ^
                      static_cast<std::uint32_t>(channel + 1) * 83492791u;
    h ^= h >> 13;
    h *= 0x5bd1e995u;
    h ^= h >> 15;
    return h & 63u;
}

/// Texel `p` of a source with `components` channels, 8-bit or not (sourceTexel).
glm::vec4 texel(const gl::FormatInfo& info, glm::ivec2 p) {
    glm::vec4 v(0.0f, 0.0f, 0.0f, 1.0f);
    for (int c = 0; c < info.components; ++c) {
        const auto n = static_cast<float>(level(p, c));
        // 8-bit: a byte (4n) exactly; float and depth: n / 64, exact in half floats.
        v[c] = info.type == GL_UNSIGNED_BYTE ? n * 4.0f / 255.0f : n / 64.0f;
    }
    return v;
}

/// The source of format `f` at `size` in its upload layout (the format's own type).
std::vector<std::byte> sourceData(TexelFormat f, glm::ivec2 size) {
    const gl::FormatInfo& info = gl::formatInfo(LimitReference::internalFormat(f));
    const bool bytes = info.type == GL_UNSIGNED_BYTE;
    const std::size_t componentBytes = bytes ? 1 : sizeof(float);
    std::vector<std::byte> out(static_cast<std::size_t>(size.x) * size.y * info.components *
                               componentBytes);
    std::byte* at = out.data();
    for (int y = 0; y < size.y; ++y) {
        for (int x = 0; x < size.x; ++x) {
            const glm::vec4 v = texel(info, {x, y});
            for (int c = 0; c < info.components; ++c) {
                if (bytes) {
                    *at = static_cast<std::byte>(std::lround(v[c] * 255.0f));
                } else {
                    std::memcpy(at, &v[c], sizeof(float));
                }
                at += componentBytes;
            }
        }
    }
    return out;
}

/// Work groups of 8 x 8 (fetch.comp, fill.comp) covering `size`.
glm::ivec2 groupsFor(glm::ivec2 size) {
    return (size + 7) / 8;
}

/// The state the reference passes assume, whatever the renderer left.
void prepareState() {
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_FRAMEBUFFER_SRGB);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
}

} // namespace

LimitReference::LimitReference(gl::ShaderLibrary& shaders, const gl::GlInfo& info)
    : m_fetchProgram(&shaders.get(m_fetch.desc)), m_fillProgram(&shaders.get(m_fill.desc)),
      m_shaders(shaders), m_hasCompute(info.hasCompute), m_emptyVao(gl::VertexArray::create()),
      m_repetitions(info.softwareRenderer() ? kSoftwareRepetitions : kHardwareRepetitions),
      m_flushAfterBegin(info.softwareRenderer()) {}

GLenum LimitReference::internalFormat(TexelFormat f) {
    switch (limits::stored(f)) {
    case TexelFormat::Rgba8:
        return GL_RGBA8;
    case TexelFormat::Rgba16F:
        return GL_RGBA16F;
    case TexelFormat::Rg16F:
        return GL_RG16F;
    case TexelFormat::Rg32F:
        return GL_RG32F;
    case TexelFormat::R32F:
        return GL_R32F;
    case TexelFormat::R8:
        return GL_R8;
    case TexelFormat::Depth:
        return GL_DEPTH_COMPONENT24;
    default: // filtered formats: stored() gave their format
        break;
    }
    throw RuntimeError("internal error: unknown texel format");
}

float LimitReference::tapShift(TexelFormat f) {
    return limits::filtered(f) ? 0.5f : 0.0f;
}

glm::vec4 LimitReference::sourceTexel(TexelFormat f, glm::ivec2 p) {
    return texel(gl::formatInfo(internalFormat(f)), p);
}

std::vector<glm::ivec2> LimitReference::tapOffsets() {
    std::vector<glm::ivec2> out;
    for (int j = 0; j < kTapSide; ++j) {
        for (int i = 0; i < kTapSide; ++i) {
            out.emplace_back(kTapFirst + i, kTapFirst + j);
        }
    }
    return out;
}

namespace {

std::vector<std::string> tapDefines() {
    return {"TAP_SIDE " + std::to_string(LimitReference::kTapSide),
            "TAP_FIRST " + std::to_string(LimitReference::kTapFirst)};
}

} // namespace

LimitReference::FetchProgram::FetchProgram(bool compute)
    : desc{compute ? gl::ProgramDesc::computeProgram("bench-fetch-compute", "bench/fetch.comp",
                                                     tapDefines())
                   : gl::ProgramDesc("bench-fetch", "common/fullscreen.vert", "bench/fetch.frag",
                                     tapDefines())} {}

LimitReference::ComputeFillProgram::ComputeFillProgram(TexelFormat f)
    : desc{gl::ProgramDesc::computeProgram("bench-fill-compute", "bench/fill.comp",
                                           {std::string("IMAGE_FORMAT ") + imageFormat(f)})} {}

const char* LimitReference::imageFormat(TexelFormat f) {
    switch (limits::stored(f)) {
    case TexelFormat::Rgba8:
        return "rgba8";
    case TexelFormat::Rgba16F:
        return "rgba16f";
    case TexelFormat::Rg16F:
        return "rg16f";
    case TexelFormat::Rg32F:
        return "rg32f";
    case TexelFormat::R32F:
        return "r32f";
    case TexelFormat::R8:
        return "r8";
    default:
        return "";
    }
}

std::vector<gl::ProgramDesc> LimitReference::programs() {
    std::vector<gl::ProgramDesc> all = {FetchProgram(false).desc, FillProgram{}.desc,
                                        FetchProgram(true).desc};
    for (const TexelFormat f : limits::kTexelFormats) {
        if (!limits::filtered(f) && f != TexelFormat::Depth) {
            all.push_back(ComputeFillProgram(f).desc);
        }
    }
    return all;
}

void LimitReference::ensureTarget(Target& t, TexelFormat f, glm::ivec2 size) {
    const GLenum format = internalFormat(f);
    if (t.texture.id() != 0 && t.texture.size() == size && t.texture.internalFormat() == format) {
        return;
    }
    t.texture = gl::Texture2D(size, format);
    t.texture.setFilter(GL_NEAREST, GL_NEAREST);
    t.fbo = gl::Framebuffer::create("limit reference " + std::string(limits::name(f)));
    if (f == TexelFormat::Depth) {
        t.fbo.attachDepth(t.texture);
        t.fbo.setDrawBuffers(0);
    } else {
        t.fbo.attachColor(0, t.texture);
        t.fbo.setDrawBuffers(1);
    }
    t.fbo.check();
}

void LimitReference::ensureSource(TexelFormat f, glm::ivec2 size) {
    if (m_source.id() != 0 && m_source.size() == size && m_sourceFormat == f) {
        return;
    }
    const std::vector<std::byte> data = sourceData(f, size);
    m_source = gl::Texture2D(size, internalFormat(f), 1, data.data());
    const GLenum filter = limits::filtered(f) ? GL_LINEAR : GL_NEAREST;
    m_source.setFilter(filter, filter);
    m_source.setWrap(GL_CLAMP_TO_EDGE);
    if (f == TexelFormat::Depth) {
        m_source.setDepthCompare(false); // values, as a pass reading depth takes them
    }
    m_sourceFormat = f;
}

void LimitReference::drawTriangle() const {
    m_emptyVao.bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

void LimitReference::fetch() {
    prepareState();
    m_fetchTarget.fbo.bindWithViewport(m_fetchTarget.texture.size());
    const gl::Program& p = *m_fetchProgram;
    p.use();
    p.set(m_fetch.texel, glm::vec2(1.0f) / glm::vec2(m_source.size()));
    p.set(m_fetch.shift, tapShift(m_sourceFormat));
    gl::Sampler::unbind(m_fetch.source); // the texture's own filtering (nearest or linear)
    m_source.bind(m_fetch.source);
    drawTriangle();
}

void LimitReference::fill(TexelFormat f) {
    prepareState();
    m_fillTarget.fbo.bindWithViewport(m_fillTarget.texture.size());
    const bool depth = f == TexelFormat::Depth;
    if (depth) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_ALWAYS);
    }
    const gl::Program& p = *m_fillProgram;
    p.use();
    p.set(m_fill.value, kFillValue);
    drawTriangle();
    if (depth) {
        glDepthFunc(GL_LESS);
        glDisable(GL_DEPTH_TEST);
    }
}

void LimitReference::fetchCompute() {
    if (m_computeFetchProgram == nullptr) {
        m_computeFetchProgram = &m_shaders.get(m_computeFetch.desc);
    }
    const gl::Program& p = *m_computeFetchProgram;
    p.use();
    p.set(m_computeFetch.texel, glm::vec2(1.0f) / glm::vec2(m_source.size()));
    p.set(m_computeFetch.shift, tapShift(m_sourceFormat));
    gl::Sampler::unbind(m_computeFetch.source);
    m_source.bind(m_computeFetch.source);
    m_fetchTarget.texture.bindWriteImage(0);
    gl::dispatchCompute(groupsFor(m_fetchTarget.texture.size()));
}

void LimitReference::fillCompute(TexelFormat f) {
    const ComputeFillProgram fill(f);
    const gl::Program& p = m_shaders.get(fill.desc);
    p.use();
    p.set(fill.value, kFillValue);
    m_fillTarget.texture.bindWriteImage(0);
    gl::dispatchCompute(groupsFor(m_fillTarget.texture.size()));
}

void LimitReference::drawFetchCompute(TexelFormat f, glm::ivec2 size) {
    ensureTarget(m_fetchTarget, TexelFormat::Rgba8, size);
    ensureSource(f, size);
    fetchCompute();
}

void LimitReference::drawFillCompute(TexelFormat f, glm::ivec2 size) {
    ensureTarget(m_fillTarget, f, size);
    fillCompute(f);
}

void LimitReference::drawFetch(TexelFormat f, glm::ivec2 size) {
    ensureTarget(m_fetchTarget, TexelFormat::Rgba8, size);
    ensureSource(f, size);
    fetch();
    gl::Framebuffer::bindDefault();
}

void LimitReference::drawFill(TexelFormat f, glm::ivec2 size) {
    ensureTarget(m_fillTarget, f, size);
    fill(f);
    gl::Framebuffer::bindDefault();
}

// A tiling software renderer (llvmpipe) bins a span's begin with its draw into
// one scene and then reports about one tile's time; a flush after begin runs the
// begin first, as a renderer pass's begin runs before its framebuffer's bind
// flushes the scene. A GPU needs no flush, and one would put a submission gap
// into the span.
double LimitReference::timeMs(const std::function<void()>& draw) {
    draw(); // warm-up: a first draw may compile code for the state or touch new memory
    gl::GpuTimer timer;
    timer.keepSamples(static_cast<std::size_t>(m_repetitions));
    for (int i = 0; i < m_repetitions; ++i) {
        timer.begin();
        if (m_flushAfterBegin) {
            glFlush();
        }
        draw();
        timer.end();
        if ((i + 1) % gl::GpuTimer::kRing == 0) {
            timer.finish(); // the ring is full: wait rather than lose spans
        }
    }
    timer.finish();
    return limits::median(timer.takeSamples());
}

limits::Rates LimitReference::measure(glm::ivec2 size) {
    return measureRates(size, false);
}

limits::Rates LimitReference::measureCompute(glm::ivec2 size) {
    return m_hasCompute ? measureRates(size, true) : limits::Rates{};
}

limits::Rates LimitReference::measureRates(glm::ivec2 size, bool compute) {
    limits::Rates rates;
    const double pixels = static_cast<double>(size.x) * size.y;
    double rgba8FillMs = limits::kUnknown;
    for (const TexelFormat f : limits::kTexelFormats) {
        // A filtered format's target would be its stored format's (Rates::fill); a compute
        // pass stores no depth.
        if (limits::filtered(f) || (compute && f == TexelFormat::Depth)) {
            continue;
        }
        ensureTarget(m_fillTarget, f, size);
        const double ms = timeMs([&] { compute ? fillCompute(f) : fill(f); });
        rates.fillPxPerNs[limits::index(f)] = limits::perNs(pixels, ms);
        if (f == TexelFormat::Rgba8) {
            rgba8FillMs = ms;
        }
    }
    ensureTarget(m_fetchTarget, TexelFormat::Rgba8, size);
    for (const TexelFormat f : limits::kTexelFormats) {
        ensureSource(f, size);
        const double ms = timeMs([&] { compute ? fetchCompute() : fetch(); });
        rates.fetchTapsPerNs[limits::index(f)] = limits::fetchRate(kTaps * pixels, ms, rgba8FillMs);
    }
    gl::Framebuffer::bindDefault();
    // The frames measured next need the memory more than a later call needs these.
    m_source = {};
    m_fetchTarget = {};
    m_fillTarget = {};
    return rates;
}

} // namespace pfx
