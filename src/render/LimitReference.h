#pragma once
/// The benchmark's limit reference: synthetic full-screen passes that measure,
/// at a size, this GPU's texture-fetch rate for every read format and its fill
/// rate for every target format (render/LimitMath.h turns them into each
/// full-screen pass's least time).
///
/// Fetch (shaders/bench/fetch.frag): a source texture of the format at the size,
/// of known content (sourceTexel), nearest filtering; each pixel makes kTaps
/// taps with texture() on the kTapSide x kTapSide block round it (the
/// neighbourhood a blur reads, so the texture cache behaves as it does there)
/// and writes their mean into an RGBA8 target (so no tap can be dropped). The
/// depth source is DEPTH_COMPONENT24 read as a plain sampler2D (no compare mode).
/// A filtered format's source filters linearly and its taps sit on texel
/// corners (tapShift), so that each really blends four texels.
/// rate = kTaps * pixels / (time - the RGBA8 fill time).
/// Fill (shaders/bench/fill.frag): a constant into a target of each format; the
/// depth target is depth-only, written with the depth test always passing.
///
/// Every rate is the median of several GpuTimer spans; measure() waits for the
/// GPU, so it belongs outside a frame loop (the bench runs it once per size).

#include "gl/Debug.h"
#include "gl/Framebuffer.h"
#include "gl/Program.h"
#include "gl/ShaderLibrary.h"
#include "gl/Texture.h"
#include "gl/VertexArray.h"
#include "render/LimitMath.h"

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <functional>
#include <vector>

namespace pfx {

class LimitReference {
public:
    static constexpr int kTapSide = 4;
    static constexpr int kTaps = kTapSide * kTapSide;
    /// The first tap offset in x and y: the block runs kTapFirst .. kTapFirst + kTapSide - 1.
    static constexpr int kTapFirst = -(kTapSide - 1) / 2;
    /// What the fill pass writes (colour targets); the depth target gets the
    /// full-screen triangle's depth, 0.5.
    static constexpr glm::vec4 kFillValue{0.25f, 0.5f, 0.75f, 1.0f};

    LimitReference(gl::ShaderLibrary& shaders, const gl::GlInfo& info);

    /// Timed spans per rate (fewer on a software renderer, where each is slow).
    int repetitions() const { return m_repetitions; }

    /// Measures every rate at `size` (waits for the GPU).
    limits::Rates measure(glm::ivec2 size);
    /// Whether the context runs compute shaders (measureCompute() measures something).
    bool hasCompute() const { return m_hasCompute; }
    /// The same taps and fills as compute passes (shaders/bench/fetch.comp, fill.comp: 8 x 8
    /// work groups, one invocation a pixel, image stores): how far the raster path is from
    /// what the chip does without it. No depth fill (a compute pass stores no depth). Zero
    /// rates where the context has no compute shaders.
    limits::Rates measureCompute(glm::ivec2 size);
    /// One untimed compute fetch pass over format `f`'s source at `size` into fetchTarget().
    void drawFetchCompute(TexelFormat f, glm::ivec2 size);
    /// One untimed compute fill into a target of format `f` (not Depth) at `size`.
    void drawFillCompute(TexelFormat f, glm::ivec2 size);

    /// One untimed fetch pass over format `f`'s source at `size` into fetchTarget().
    void drawFetch(TexelFormat f, glm::ivec2 size);
    /// One untimed fill pass into a target of format `f` at `size` (fillTarget()).
    void drawFill(TexelFormat f, glm::ivec2 size);
    /// The fetch pass's output (RGBA8).
    const gl::Texture2D& fetchTarget() const { return m_fetchTarget.texture; }
    /// The last fill pass's target.
    const gl::Texture2D& fillTarget() const { return m_fillTarget.texture; }

    /// Texel `p` of format `f`'s source as the fetch pass samples it (the
    /// channels the format lacks read 0, 0, 1).
    static glm::vec4 sourceTexel(TexelFormat f, glm::ivec2 p);
    /// The fetch pass's tap offsets in pixels, as shaders/bench/fetch.frag makes them.
    static std::vector<glm::ivec2> tapOffsets();
    /// What the fetch pass adds to every tap for format `f`, in texels (x and y):
    /// 0.5 for a filtered format (a texel corner), else 0 (a texel centre).
    static float tapShift(TexelFormat f);
    /// Every program it uses (for the shader lint).
    static std::vector<gl::ProgramDesc> programs();
    /// The internal format it uses for `f`.
    static GLenum internalFormat(TexelFormat f);

private:
    /// bench/fetch.frag, or bench/fetch.comp (`compute`): the same uniforms.
    struct FetchProgram {
        gl::ProgramDesc desc;
        gl::TextureUnit source{desc, "uSource"};
        gl::Uniform<glm::vec2> texel{desc, "uTexel"};
        gl::Uniform<float> shift{desc, "uShift"};
        explicit FetchProgram(bool compute);
    };
    struct FillProgram {
        gl::ProgramDesc desc{"bench-fill", "common/fullscreen.vert", "bench/fill.frag"};
        gl::Uniform<glm::vec4> value{desc, "uValue"};
    };
    struct ComputeFillProgram {
        gl::ProgramDesc desc;
        gl::Uniform<glm::vec4> value{desc, "uValue"};
        explicit ComputeFillProgram(TexelFormat f);
    };
    /// The image layout qualifier of stored format `f` ("rgba16f"); empty for Depth.
    static const char* imageFormat(TexelFormat f);
    struct Target {
        gl::Texture2D texture;
        gl::Framebuffer fbo;
    };

    static void ensureTarget(Target& t, TexelFormat f, glm::ivec2 size);
    void ensureSource(TexelFormat f, glm::ivec2 size);
    /// Median GPU time of `draw`, ms, after one untimed warm-up draw.
    double timeMs(const std::function<void()>& draw);
    void fetch();
    void fill(TexelFormat f);
    void fetchCompute();
    void fillCompute(TexelFormat f);
    /// measure() (raster) or measureCompute().
    limits::Rates measureRates(glm::ivec2 size, bool compute);
    void drawTriangle() const;

    FetchProgram m_fetch{false};
    FillProgram m_fill;
    const gl::Program* m_fetchProgram = nullptr;
    const gl::Program* m_fillProgram = nullptr;
    gl::ShaderLibrary& m_shaders;
    bool m_hasCompute = false;
    FetchProgram m_computeFetch{true};
    const gl::Program* m_computeFetchProgram = nullptr; ///< made on first use
    gl::VertexArray m_emptyVao;
    int m_repetitions = 0;
    bool m_flushAfterBegin = false;

    gl::Texture2D m_source;
    TexelFormat m_sourceFormat = TexelFormat::Rgba8;
    Target m_fetchTarget;
    Target m_fillTarget;
};

} // namespace pfx
