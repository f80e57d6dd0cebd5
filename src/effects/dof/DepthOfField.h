#pragma once
/// Task 3, depth of field: the scene image, the distance of every pixel from
/// the camera (8-bit as the assignment, or float), the focus distance at the pixel
/// under the mouse (read on the GPU), and the assignment's 32-sample blur scaled
/// by the circle of confusion.

#include "effects/dof/DofMath.h"
#include "gl/Framebuffer.h"
#include "render/Effect.h"

#include <array>

namespace pfx {

class DepthOfField : public Effect {
public:
    enum Precision { kEncoded8Bit, kFloat, kGBuffer };
    enum Focus { kFocusMouse, kFocusPixel, kFocusDistance };

    struct Params {
        bool enabled = false;
        float s = 0.01f;
        int precision = kEncoded8Bit;
        int focus = kFocusMouse;
        glm::vec2 focusPixel{-1.0f, -1.0f}; ///< x, y from the bottom-left; -1: the centre
        float focusDistance = 10.0f;
        bool reject = true;
        float smoothing = 0.0f; ///< seconds to move most of the way to a new focus (0: at once)
        bool aspect = false;
        float maxCoc = 0.0f;
        bool focusPlane = false;

        void describe(ParamBuilder& b);
    };

    std::string_view name() const override { return "dof"; }
    void describe(ParamBuilder& b) override { m_params.describe(b); }
    void init(EffectSetup& setup) override;
    bool enabled() const override { return m_params.enabled; }

    const Params& params() const { return m_params; }
    /// dmin / dmax of the last frame.
    dof::Range range() const { return m_range; }
    static std::vector<gl::ProgramDesc> programs();

private:
    /// Each program has a variant per precision (the distance texture it reads).
    struct DistanceProgram {
        gl::ProgramDesc desc;
        gl::Uniform<glm::vec2> range{desc, "uRange"};
        explicit DistanceProgram(Precision precision);
    };
    struct FocusProgram {
        gl::ProgramDesc desc;
        gl::TextureUnit distance{desc, "uDistance"};
        gl::TextureUnit previous{desc, "uPrevious"};
        gl::Uniform<glm::vec2> range{desc, "uRange"};
        gl::Uniform<glm::ivec2> pixel{desc, "uFocusPixel"};
        gl::Uniform<int> mode{desc, "uMode"};
        gl::Uniform<float> fixedDistance{desc, "uFixedDistance"};
        gl::Uniform<float> blend{desc, "uBlend"};
        gl::Uniform<int> first{desc, "uFirst"};
        explicit FocusProgram(Precision precision);
    };
    struct BlurProgram {
        gl::ProgramDesc desc;
        gl::TextureUnit scene{desc, "uScene"};
        gl::TextureUnit distance{desc, "uDistance"};
        gl::TextureUnit focus{desc, "uFocus"};
        gl::Uniform<glm::vec2> range{desc, "uRange"};
        gl::Uniform<glm::vec2> offsets{desc, "uOffsets"};
        gl::Uniform<float> scale{desc, "uScale"};
        gl::Uniform<int> reject{desc, "uReject"};
        gl::Uniform<int> aspect{desc, "uAspect"};
        gl::Uniform<float> maxCoc{desc, "uMaxCoc"};
        gl::Uniform<int> focusPlane{desc, "uFocusPlaneView"};
        explicit BlurProgram(Precision precision);
    };

    void ensureTargets(glm::ivec2 size);
    void updateRange(const FrameContext& ctx);
    void distancePass(FrameContext& ctx);
    void focusPass(FrameContext& ctx);
    void blurPass(FrameContext& ctx);

    Params m_params;
    DistanceProgram m_distanceHandles{kEncoded8Bit};
    FocusProgram m_focusHandles{kEncoded8Bit};
    BlurProgram m_blurHandles{kEncoded8Bit};
    std::array<const gl::Program*, 3> m_distanceProgram{}; ///< none for kGBuffer
    std::array<const gl::Program*, 3> m_focusProgram{};
    std::array<const gl::Program*, 3> m_blurProgram{};
    /// The builds of the blur programs that hold the offsets (Program::generation).
    std::array<std::uint64_t, 3> m_offsetsUploadedTo{};
    gl::Texture2D m_distance;
    const gl::Texture2D* m_distanceRead = &m_distance; ///< m_distance or the G-buffer's
    gl::Renderbuffer m_depth;
    gl::Framebuffer m_distanceFbo;
    int m_distancePrecision = -1;
    std::array<gl::Texture2D, 2> m_focus; ///< 1x1 d0, ping-pong for smoothing
    std::array<gl::Framebuffer, 2> m_focusFbo;
    int m_focusCurrent = 0;
    bool m_focusValid = false;
    gl::Texture2D m_output;
    gl::Framebuffer m_outputFbo;
    glm::ivec2 m_size{0};
    dof::Range m_range;
};

} // namespace pfx
