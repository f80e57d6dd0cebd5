#pragma once
/// Bloom: light brighter than a threshold spreads round its source. A soft-knee
/// bright pass at half the frame's size, a chain of 13-tap downsamples each half the
/// previous, 3 x 3 tent upsamples back up, and the result added to the frame's
/// colour before the present pass's exposure (Jimenez 2014, the Call of Duty:
/// Advanced Warfare chain).

#include "effects/bloom/BloomMath.h"
#include "gl/Framebuffer.h"
#include "render/Effect.h"

#include <array>

namespace pfx {

class Bloom : public Effect {
public:
    struct Params {
        bool enabled = false;
        float threshold = 1.0f; ///< linear HDR units, before the exposure
        float knee = 0.5f;      ///< half-width of the soft knee, as a fraction of the threshold
        float intensity = 2.0f;
        int levels = 6;
        float scatter = 0.7f;
        bool karis = true;

        void describe(ParamBuilder& b);
    };

    std::string_view name() const override { return "bloom"; }
    void describe(ParamBuilder& b) override { m_params.describe(b); }
    void init(EffectSetup& setup) override;
    bool enabled() const override { return m_params.enabled; }

    const Params& params() const { return m_params; }
    static std::vector<gl::ProgramDesc> programs();

private:
    struct BrightProgram {
        gl::ProgramDesc desc{"bloom-bright", "common/fullscreen.vert", "bloom/bright.frag"};
        gl::TextureUnit scene{desc, "uScene"};
        gl::Uniform<glm::vec2> texel{desc, "uTexel"};
        gl::Uniform<float> threshold{desc, "uThreshold"};
        gl::Uniform<float> knee{desc, "uKnee"};
        gl::Uniform<int> karis{desc, "uKaris"};
    };
    struct DownsampleProgram {
        gl::ProgramDesc desc{"bloom-downsample", "common/fullscreen.vert", "bloom/downsample.frag"};
        gl::TextureUnit source{desc, "uSource"};
        gl::Uniform<glm::vec2> texel{desc, "uTexel"};
    };
    /// The upsample and the composite: weights.x * detail + weights.y * tent(wide).
    struct CombineProgram {
        gl::ProgramDesc desc{"bloom-combine", "common/fullscreen.vert", "bloom/combine.frag"};
        gl::TextureUnit detail{desc, "uDetail"};
        gl::TextureUnit wide{desc, "uWide"};
        gl::Uniform<glm::vec2> texel{desc, "uTexel"};
        gl::Uniform<glm::vec2> weights{desc, "uWeights"};
    };

    /// A texture of the chain and the framebuffer that draws into it.
    struct Target {
        gl::Texture2D texture;
        gl::Framebuffer fbo;
        void make(glm::ivec2 size, const std::string& name);
        /// Binds the framebuffer with the texture's size as the viewport.
        void bind() const;
    };

    void ensureTargets(glm::ivec2 size);
    /// The texture the composite reads: the top of the upsampled chain (the bright pass
    /// itself with one level).
    const gl::Texture2D& top() const;
    std::vector<FullscreenWork> chainWork(glm::ivec2 size, bool up) const;
    void brightPass(FrameContext& ctx);
    void downsamplePass(FrameContext& ctx);
    void upsamplePass(FrameContext& ctx);
    void compositePass(FrameContext& ctx);
    /// Draws weights.x * detail + weights.y * tent(wide) into `dst` (detail's size).
    void combine(FrameContext& ctx, const Target& dst, const gl::Texture2D& detail,
                 const gl::Texture2D& wide, glm::vec2 weights);

    Params m_params;
    BrightProgram m_brightHandles;
    DownsampleProgram m_downHandles;
    CombineProgram m_combineHandles;
    const gl::Program* m_brightProgram = nullptr;
    const gl::Program* m_downProgram = nullptr;
    const gl::Program* m_combineProgram = nullptr;
    /// m_down[0] is the bright pass; m_down[k] level k of the downsampled chain.
    std::array<Target, bloom::kMaxLevels> m_down;
    /// m_up[k]: level k after the upsample from level k + 1 (none for the last level).
    std::array<Target, bloom::kMaxLevels - 1> m_up;
    Target m_output;
    glm::ivec2 m_size{0}; ///< the frame size the targets were made for
};

} // namespace pfx
