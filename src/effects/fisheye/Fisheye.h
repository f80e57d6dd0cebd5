#pragma once
/// Task 1, the fisheye lens. The assignment's mode: the per-vertex projection of
/// projectToClip() (shaders/common/projection.glsl) for the whole scene.
/// Improved mode: per pixel, from a cube map rendered round the camera and
/// remapped with the same equisolid formula (straight edges bend too).

#include "render/CubeMapRenderer.h"
#include "render/Effect.h"

namespace pfx {

class Fisheye : public Effect {
public:
    enum Mode { kVertex, kPixel };
    enum Fit { kFitFov, kFitA };

    struct Params {
        bool enabled = false;
        int mode = kVertex;
        int fit = kFitFov;
        float a = 4.0f;
        float fov = 180.0f;
        int cubeSize = 2; ///< index into {256, 512, 1024, 2048}

        void describe(ParamBuilder& b);
        /// The lens constant in use (a, or the one fitting fov).
        float lensA() const;
        int cubeSide() const;
    };

    std::string_view name() const override { return "fisheye"; }
    void describe(ParamBuilder& b) override { m_params.describe(b); }
    void init(EffectSetup& setup) override;
    bool enabled() const override { return m_params.enabled; }

    const Params& params() const { return m_params; }
    static std::vector<gl::ProgramDesc> programs();

private:
    struct RemapProgram {
        gl::ProgramDesc desc{"fisheye-remap", "common/fullscreen.vert", "fisheye/remap.frag"};
        gl::TextureUnit panorama{desc, "uPanorama"};
        gl::Uniform<float> lensA{desc, "uLensA"};
    };
    void remap(FrameContext& ctx);

    Params m_params;
    CubeMapRenderer m_cube;
    RemapProgram m_handles;
    const gl::Program* m_remap = nullptr;
};

} // namespace pfx
