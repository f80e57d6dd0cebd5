#pragma once
/// What a technique declares to the renderer besides its parameters: its
/// passes (name, stage, when it runs, what it draws) and its named render
/// targets. All of it is data the renderer reads; nothing here is a hook.

#include <glm/vec2.hpp>

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace pfx {

struct FrameContext;

namespace gl {
class Texture;
}

/// Stages of the ordered pass list, in the order they run.
enum class Stage {
    ShadowMaps = 10,
    Environment = 20,
    Simulation = 30,
    GBuffer = 40,
    AmbientOcclusion = 50,
    Main = 60,
    Post = 70,
    Present = 80,
};

/// The kinds of view the lit scene is drawn for.
enum class ViewKind {
    Camera,      ///< the camera's image
    CubeFace,    ///< a face of a cube map round a point (the glass's environment)
    EyeCubeFace, ///< a face of a cube map round the camera's eye (the per-pixel fisheye): what
                 ///< it shows, the camera's image shows too, so screen-space results apply
};

/// Texel formats a full-screen pass reads or writes, as the benchmark's limit
/// reference measures them (fetch rate per read format, fill rate per target format).
/// The ...Linear ones are reads of that format through bilinear filtering (a
/// linear-filtered texture read with texture()), which on many GPUs take twice
/// a nearest read's time for 64-bit texels; as targets they are their format.
enum class TexelFormat { Rgba8, Rgba16F, Rg16F, Rg32F, R32F, R8, Rgba16FLinear, R32FLinear, Depth };

/// One full-screen draw of a pass, as the benchmark's limit reference counts it:
/// the fragments it shades, the format it writes, and the texture taps each fragment
/// makes per format it reads (the shader's fetches for the current parameters).
struct FullscreenWork {
    std::string what;  ///< "x blur", "ao"
    double pixels = 0; ///< fragments shaded
    TexelFormat target = TexelFormat::Rgba8;
    std::vector<std::pair<TexelFormat, double>> taps; ///< per fragment
};

/// One pass of the frame: run when enabled(), timed by its own GPU timer.
struct PassDesc {
    std::string name;
    Stage stage = Stage::Main;
    std::function<bool()> enabled;
    std::function<void(FrameContext&)> run;
    /// Full-screen passes: what their last run did, for the limit reference
    /// (empty function: not a full-screen pass). `size` is the frame's size.
    std::function<std::vector<FullscreenWork>(glm::ivec2 size)> work = {};
    /// The kinds of view its run() draws the lit scene for (FrameContext::drawLitScene
    /// refuses others): the renderer's start builds the programs of these views.
    std::vector<ViewKind> litViews = {};
    /// It makes the camera's image itself: the main pass is skipped while it runs.
    bool makesCameraImage = false;
    /// Whether it reads the G-buffer this frame (the renderer then fills it); empty: never.
    std::function<bool()> readsGBuffer = {};
};

/// How a named render target is shown (buffers panel, --dump-targets).
enum class TargetChannels { Rgb, R, G, B, A, RG };

struct TargetDesc {
    std::string name; ///< "scene.color", "shadows.moments"
    std::function<const gl::Texture*()>
        texture;                 ///< current texture (targets are re-created on resize)
    glm::vec2 range{0.0f, 1.0f}; ///< values mapped to black..white in the PNG view
    TargetChannels channels = TargetChannels::Rgb;
    bool linearColor = false; ///< scene colour: sRGB-encode for display
    std::string note;         ///< what the values mean
};

} // namespace pfx
