#pragma once
/// Task 8, screen-space ambient occlusion: the G-buffer (filled by the
/// renderer), AO on a grid of dX x dY blocks, separable Gaussian or
/// bilateral smoothing, then the diffuse colour darkened by the AO (or the AO
/// alone, or the AO in the lit scene's ambient and diffuse light).

#include "effects/ssao/SsaoMath.h"
#include "gl/Buffer.h"
#include "gl/Framebuffer.h"
#include "render/Effect.h"

#include <vector>

namespace pfx {

class Ssao : public Effect {
public:
    enum Method { kHeightField, kHeightFieldWeighted, kViewSpace };
    enum Blur { kBlurNone, kBlurGaussian, kBlurBilateral };
    enum View { kComposite, kAoOnly, kLit };

    struct Params {
        bool enabled = false;
        int blockX = 0; ///< index into {1, 2, 4, 8}
        int blockY = 0;
        int rays = 16;
        int steps = 8;
        float radius = 16.0f;     ///< pixels
        float depthScale = 40.0f; ///< pixels per metre of depth, at 600 pixels of height
        float bias = 0.5f;        ///< pixels of height
        int distribution = 0;     ///< poisson, normal
        int method = kHeightField;
        float worldRadius = 1.0f; ///< metres (view-space method)
        int blur = kBlurBilateral;
        int blurRadius = 4;
        float sharpness = 1.0f;
        float strength = 1.0f;
        int view = kComposite;

        void describe(ParamBuilder& b);
        glm::ivec2 block() const;
    };

    std::string_view name() const override { return "ssao"; }
    void describe(ParamBuilder& b) override { m_params.describe(b); }
    void init(EffectSetup& setup) override;
    bool enabled() const override { return m_params.enabled; }

    const Params& params() const { return m_params; }
    /// The raw AO on the block grid (r: AO, g: depth of the block's pixel).
    const gl::Texture2D& rawAo() const { return m_raw; }
    /// The smoothed, full-resolution AO times the strength.
    const gl::Texture2D& ao() const { return *m_final; }
    static std::vector<gl::ProgramDesc> programs();
    /// SSAO_LIGHTING: the lit programs darken the ambient and diffuse light by the AO
    /// (ssao.view = lit); SSAO_THROUGH_LENS: a view from the camera's eye that is not its
    /// image reads the AO where the lens shows its points (the AoLens block).
    static std::vector<ShadingOption> shadingOptions();

private:
    struct AoProgram {
        gl::ProgramDesc desc{"ssao-ao", "common/fullscreen.vert", "ssao/ao.frag"};
        gl::TextureUnit planar{desc, "uGPlanar"};
        gl::TextureUnit normal{desc, "uGNormal"};
        gl::TextureUnit tangent{desc, "uGTangent"};
        gl::Uniform<glm::ivec2> block{desc, "uBlock"};
        gl::Uniform<int> rays{desc, "uRays"};
        gl::Uniform<int> steps{desc, "uSteps"};
        gl::Uniform<float> radius{desc, "uRadius"};
        gl::Uniform<float> worldRadius{desc, "uWorldRadius"};
        gl::Uniform<float> depthScale{desc, "uDepthScale"};
        gl::Uniform<float> bias{desc, "uBias"};
        gl::Uniform<int> method{desc, "uMethod"};
        gl::Uniform<glm::vec3> kernel{desc, "uKernel"};
    };
    struct BlurProgram {
        gl::ProgramDesc desc{"ssao-blur", "common/fullscreen.vert", "ssao/blur.frag"};
        gl::TextureUnit ao{desc, "uAo"};
        gl::TextureUnit planar{desc, "uGPlanar"};
        gl::TextureUnit normal{desc, "uGNormal"};
        gl::Uniform<glm::ivec2> inputShift{desc, "uInputShift"};
        gl::Uniform<glm::ivec2> direction{desc, "uDirection"};
        gl::Uniform<int> radius{desc, "uRadius"};
        gl::Uniform<int> mode{desc, "uMode"};
        gl::Uniform<float> sharpness{desc, "uSharpness"};
        gl::Uniform<float> strength{desc, "uStrength"};
    };
    struct CompositeProgram {
        gl::ProgramDesc desc{"ssao-composite", "common/fullscreen.vert", "ssao/composite.frag"};
        gl::TextureUnit ao{desc, "uAo"};
        gl::TextureUnit diffuse{desc, "uGDiffuse"};
        gl::TextureUnit planar{desc, "uGPlanar"};
        gl::Uniform<int> showAoOnly{desc, "uShowAoOnly"};
    };

    void ensureTargets(glm::ivec2 size);
    std::vector<FullscreenWork> aoWork(glm::ivec2 size) const;
    std::vector<FullscreenWork> blurWork(glm::ivec2 size) const;
    void aoPass(FrameContext& ctx);
    void blurPass(FrameContext& ctx);
    void compositePass(FrameContext& ctx);

    /// The AO lights `view` (ssao.view = lit): the camera's, or one from its eye.
    bool lightsView(const SceneView& view) const;

    Params m_params;
    AoProgram m_ao;
    BlurProgram m_blur;
    CompositeProgram m_composite;
    const gl::Program* m_aoProgram = nullptr;
    const gl::Program* m_blurProgram = nullptr;
    const gl::Program* m_compositeProgram = nullptr;
    gl::Texture2D m_raw;
    gl::Texture2D m_blurX;
    gl::Texture2D m_blurY;
    gl::Framebuffer m_rawFbo;
    gl::Framebuffer m_blurXFbo;
    gl::Framebuffer m_blurYFbo;
    const gl::Texture2D* m_final = &m_blurY;
    /// shaders/common/visibility.glsl, block "AoLens": where the camera's lens shows a
    /// world point, for views from its eye that are not its image (the fisheye panorama).
    struct AoLensBlock {
        glm::mat4 cameraView{1.0f};
        glm::vec4 lens{0.0f}; ///< fisheye a, image width, height (px), unused
    };
    gl::UniformBlock<AoLensBlock> m_lensBlock;
    glm::ivec2 m_size{0};
    glm::ivec2 m_block{0};
    std::vector<glm::vec3> m_kernel;
    int m_kernelRays = -1;
    int m_kernelDistribution = -1;
    bool m_kernelByAzimuth = false;
    std::uint64_t m_kernelUploadedTo = 0; ///< the build of the program holding the kernel
};

} // namespace pfx
