#pragma once
/// Task 6: shadows on the park. The spot lamp casts them with plain shadow
/// mapping, PCF (hardware depth comparison, k x k kernel) or variance shadow
/// maps (the assignment's moments and Chebyshev bound, with optional blur,
/// filtering, least variance and light-bleeding reduction); the sun casts
/// them with cascaded shadow maps (practical splits, texel snapping) filtered
/// by PCF or VSM. Every lit shader reads them through shaders/common/shadow.glsl.

#include "effects/shadows/ShadowMath.h"
#include "gl/Buffer.h"
#include "gl/Framebuffer.h"
#include "render/Effect.h"
#include "render/UpdateCadence.h"

#include <array>
#include <vector>

namespace pfx {

/// shaders/common/shadow.glsl, block "Shadow".
struct ShadowBlock {
    glm::mat4 spotMatrix{1.0f};
    glm::vec4 spotParams{0.0f};   ///< mode, normal offset (texels), far (m), texel angle
    glm::vec4 spotFilter{0.0f};   ///< PCF kernel, PCF radius, VSM least variance, VSM bleed
    glm::vec4 spotPosition{0.0f}; ///< xyz, w = VSM bias
    glm::mat4 sunMatrix[4]{};
    glm::vec4 sunSplits{0.0f};
    glm::vec4 sunParams{0.0f}; ///< mode, cascades, normal offset (texels), debug colours
    glm::vec4 sunFilter{0.0f}; ///< PCF kernel, PCF radius, -, VSM bleed
    glm::vec4 sunTexel[4]{};   ///< texel world size, VSM bias, VSM least variance
};
static_assert(sizeof(ShadowBlock) == 64 + 3 * 16 + 4 * 64 + 3 * 16 + 4 * 16);

class Shadows : public Effect {
public:
    enum SpotMode { kSpotOff, kSpotHard, kSpotPcf, kSpotVsm };
    enum SunMode { kSunOff, kSunPcf, kSunVsm };
    enum VsmFilter { kVsmNearest, kVsmLinear, kVsmMipmap };

    struct Params {
        bool enabled = false;
        int spotMode = kSpotVsm;
        int spotSize = 1; ///< index into {512, 1024, 2048, 4096}
        int sunMode = kSunPcf;
        int cascades = 4;
        float lambda = 0.75f;
        float sunDistance = 120.0f;
        int cascadeSize = 1;
        bool cascadeDebug = false;
        bool snap = true;
        int pcfKernel = 3;
        float pcfRadius = 1.0f;
        int vsmBlur = 0;
        int vsmFilter = kVsmNearest;
        float vsmMinSigma = 0.002f; ///< metres
        float vsmBias = 0.0f;       ///< metres
        float vsmBleed = 0.0f;
        float biasConstant = 1.5f;
        float biasSlope = 2.0f;
        float normalOffset = 1.0f; ///< texels
        int spotUpdateEvery = 1;   ///< frames between spot shadow-map updates

        void describe(ParamBuilder& b);
        int spotSide() const;
        int cascadeSide() const;
    };

    std::string_view name() const override { return "shadows"; }
    void describe(ParamBuilder& b) override { m_params.describe(b); }
    void init(EffectSetup& setup) override;
    bool enabled() const override { return m_params.enabled; }

    const Params& params() const { return m_params; }
    const ShadowBlock& block() const { return m_block; }
    const std::vector<shadow::Cascade>& cascades() const { return m_cascades; }
    const std::vector<float>& splits() const { return m_splits; }
    static std::vector<gl::ProgramDesc> programs();
    /// SHADOWS: the lit programs read the spot lamp's map and the sun's cascades.
    static std::vector<ShadingOption> shadingOptions();

private:
    /// The casters' programs (depth, or moments of the radial or orthographic depth).
    struct CasterProgram {
        gl::ProgramDesc desc;
        gl::Uniform<glm::mat4> lightViewProj{desc, "uLightViewProj"};
        gl::Uniform<glm::vec4> light{desc, "uLight"};
        CasterProgram(const char* name, const char* fragment, std::vector<std::string> defines);
    };
    /// The moments' separable blur, of a map or of one layer of the cascades.
    struct BlurProgram {
        gl::ProgramDesc desc;
        gl::TextureUnit moments{desc, "uMoments"};
        gl::Uniform<glm::ivec2> direction{desc, "uDirection"};
        gl::Uniform<int> radius{desc, "uRadius"};
        gl::Uniform<int> layer{desc, "uLayer"};
        explicit BlurProgram(bool array);
    };

    bool spotActive() const;
    bool sunActive() const;
    void spotPass(FrameContext& ctx);
    void sunPass(FrameContext& ctx);
    void blurMoments(FrameContext& ctx, const gl::Texture& moments, int layer, int size);
    void applyMomentFilter(gl::Texture& moments);
    /// True when it made new targets (they hold nothing yet).
    bool ensureSpot(bool moments);
    /// Both moment maps' sampling as vsm_filter asks (when it changed).
    void syncMomentFilter();
    void drawSpotMap(FrameContext& ctx, const glm::mat4& viewProj, bool moments, int side);
    void ensureSun(bool moments);

    Params m_params;
    /// Uploads the block, with the modes of lights that are off as "no shadow".
    void uploadBlock();

    const Settings* m_settings = nullptr;
    CasterProgram m_caster{"shadow-depth", "shadows/depth.frag", {}}; ///< handles of every caster
    BlurProgram m_blur{false};                                        ///< handles of both blurs
    const gl::Program* m_depthProgram = nullptr;
    const gl::Program* m_momentsRadialProgram = nullptr;
    const gl::Program* m_momentsProgram = nullptr;
    const gl::Program* m_blurProgram = nullptr;
    const gl::Program* m_blurArrayProgram = nullptr;

    // The spot lamp's map.
    gl::Texture2D m_spotDepth;   ///< depth: the map (hard, PCF) or the moments pass's depth
    gl::Texture2D m_spotMoments; ///< RG32F
    gl::Framebuffer m_spotFbo;
    /// What the spot map's texels depend on (spotPass): a change makes it again.
    using SpotMapKey = std::array<float, 8>;
    SpotMapKey m_spotKey{};
    UpdateCadence m_spotCadence;
    int m_spotAllocated = 0;
    bool m_spotHasMoments = false;
    // The sun's cascades.
    gl::Texture2DArray m_sunDepth;
    gl::Texture2DArray m_sunMoments;
    std::array<gl::Framebuffer, 4> m_sunFbo;
    int m_sunAllocated = 0;
    bool m_sunHasMoments = false;
    // Blur scratch (one layer).
    gl::Texture2D m_blurTemp;
    gl::Framebuffer m_blurTempFbo;
    gl::Framebuffer m_blurBackFbo;
    // Stand-ins bound while a map is not in use (every declared sampler reads a valid texture).
    gl::Texture2D m_dummyDepth;
    gl::Texture2D m_dummyMoments;
    gl::Texture2DArray m_dummyDepthArray;
    gl::Texture2DArray m_dummyMomentsArray;
    gl::Sampler m_compareSampler;
    gl::Sampler m_valueSampler;

    ShadowBlock m_block;
    gl::UniformBlock<ShadowBlock> m_ubo;
    std::vector<shadow::Cascade> m_cascades;
    std::vector<float> m_splits;
    int m_filterApplied = -1;
    bool m_floatLinear = true; ///< the moments (RG32F) can be filtered and mipmapped
};

} // namespace pfx
