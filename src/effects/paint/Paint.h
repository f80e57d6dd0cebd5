#pragma once
/// Task 5, dripping paint: a black-and-white image loaded from a file (white =
/// paint) runs down a wall of the park's pavilion, simulated on the GPU with
/// two ping-pong textures and a Perlin noise texture, one step a frame.

#include "gl/Framebuffer.h"
#include "gl/GpuTimer.h"
#include "gl/Texture.h"
#include "render/Effect.h"

#include <array>
#include <memory>
#include <string>
#include <unordered_map>

namespace pfx {

class Paint : public Effect {
public:
    struct Params {
        bool enabled = false;
        std::string image;  ///< PNG/JPEG file (empty: the built-in assets/paint/parkfx.png)
        float speed = 1.0f; ///< simulation time per frame time
        bool paused = false;
        int resetEvery = 0;  ///< steps; 0 = never
        int noiseSize = 2;   ///< index into {64, 128, 256, 512}
        int noiseCells = 5;  ///< index into {2, 4, 8, 16, 32, 64}: across
        int noiseCellsY = 0; ///< index into {1, 2, 4, ..., 64}: up
        int noiseOctaves = 3;
        glm::vec3 paintColor{0.60f, 0.04f, 0.03f};
        glm::vec3 wallColor{0.72f, 0.70f, 0.64f};
        bool lit = false;

        void describe(ParamBuilder& b);
        int noiseSide() const;
        glm::ivec2 cells() const; ///< across, up
        /// noiseOctaves less those finer than 256 cells (across or up).
        int octaves() const;
    };

    std::string_view name() const override { return "paint"; }
    void describe(ParamBuilder& b) override { m_params.describe(b); }
    void init(EffectSetup& setup) override;
    bool enabled() const override { return m_params.enabled; }

    const Params& params() const { return m_params; }
    /// Steps run since the last reset.
    int steps() const { return m_steps; }
    /// The simulation's current state (the last step's output) and the noise.
    const gl::Texture2D& state() const { return m_state[static_cast<std::size_t>(m_current)]; }
    const gl::Texture2D& noise() const { return m_noise; }
    /// Asks for a reset before the next step (the R key, the UI button).
    void requestReset() { m_resetRequested = true; }
    static std::vector<gl::ProgramDesc> programs();

private:
    struct StepProgram {
        gl::ProgramDesc desc{"paint-step", "paint/quad.vert", "paint/step.frag"};
        gl::TextureUnit previous{desc, "uPrevious"};
        gl::TextureUnit noise{desc, "uNoise"};
        gl::Uniform<glm::vec2> texel{desc, "uTexel"};
        gl::Uniform<float> time{desc, "uTime"};
        gl::Uniform<float> dt{desc, "uDt"};
    };
    /// The wall in the lit scene (shaded as its view) or into the G-buffer.
    struct WallProgram {
        gl::ProgramDesc desc;
        gl::TextureUnit paint{desc, "uPaint"};
        gl::Uniform<glm::vec3> paintColor{desc, "uPaintColor"};
        gl::Uniform<glm::vec3> wallColor{desc, "uWallColor"};
        gl::Uniform<glm::vec3> paintNormal{desc, "uPaintNormal"};
        gl::Uniform<int> lit{desc, "uLit"};
        explicit WallProgram(bool gbuffer);
    };

    void ensureResources();
    /// The textures made and a requested reset done (before a step or a draw).
    void prepare();
    void reset();
    void simulate(FrameContext& ctx);
    /// Draws the wall with `d.program` (the lit scene's or the G-buffer's).
    void drawWall(const ObjectDraw& d);

    Params m_params;
    int m_maxTextureSize = 0;
    StepProgram m_stepHandles;
    WallProgram m_wall{false};
    const gl::Program* m_step = nullptr;

    std::vector<float> m_original; ///< the image, bottom row first, 0..1
    glm::ivec2 m_size{0};
    std::array<gl::Texture2D, 2> m_state;
    std::array<gl::Framebuffer, 2> m_stateFbo;
    int m_current = 0; ///< index of the latest state
    gl::Texture2D m_noise;
    gl::Sampler m_nearest;   ///< the step's input: nearest, no paint outside
    gl::Sampler m_trilinear; ///< the wall's view of the state
    bool m_mipmaps = true;   ///< the state's mipmaps can be made (R32F: where it filters)
    std::string m_builtImage = "-";
    glm::ivec4 m_builtNoise{0}; ///< size, cells across, cells up, octaves
    bool m_resetRequested = true;
    int m_steps = 0;
    double m_time = 0.0;                 ///< simulation time (s)
    gl::GpuTimer* m_stepTimer = nullptr; ///< the renderer's
};

} // namespace pfx
