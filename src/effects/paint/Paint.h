#pragma once
/// Task 5, dripping paint: a black-and-white image loaded from a file (white =
/// paint) runs down a wall of the park's pavilion, simulated on the GPU with
/// two ping-pong textures and a Perlin noise texture, one step a frame.

#include "gl/Framebuffer.h"
#include "gl/GpuTimer.h"
#include "gl/Texture.h"
#include "render/Effect.h"
#include "render/ShadingVariants.h"

#include <array>
#include <memory>
#include <string>
#include <unordered_map>

namespace pfx {

class Paint : public Effect {
public:
    struct Params {
        bool enabled = false;
        std::string image;         ///< PNG/JPEG file (empty: the built-in assets/paint/parkfx.png)
        float speed = 1.0f;        ///< simulation time per frame time
        bool paused = false;
        int resetEvery = 0;        ///< steps; 0 = never
        int noiseSize = 2;         ///< index into {64, 128, 256, 512}
        int noiseCells = 3;        ///< index into {2, 4, 8, 16, 32, 64}
        int noiseOctaves = 4;
        glm::vec3 paintColor{0.60f, 0.04f, 0.03f};
        glm::vec3 wallColor{0.72f, 0.70f, 0.64f};
        bool lit = false;

        void describe(ParamBuilder& b);
        int noiseSide() const;
        int cells() const;
        /// noiseOctaves less those finer than 256 cells across.
        int octaves() const;
    };

    std::string_view name() const override { return "paint"; }
    void describe(ParamBuilder& b) override { m_params.describe(b); }
    void init(EffectSetup& setup) override;
    bool enabled() const override { return m_params.enabled; }
    std::vector<EffectAction> actions() override;
    std::uint32_t ownedTags() const override;
    void drawInScene(FrameContext& ctx, const SceneView& view) override;
    bool drawInGBuffer(FrameContext& ctx) override;
    bool startScenePrograms(const SceneShading& shading) override;
    void startGBufferPrograms() override { gbufferWallProgram(); }
    std::vector<std::pair<std::string, double>> stats() const override;
    std::span<const PartTimer> partTimers() const override;

    const Params& params() const { return m_params; }
    /// Steps run since the last reset.
    int steps() const { return m_steps; }
    /// The simulation's current state (the last step's output) and the noise.
    const gl::Texture2D& state() const { return m_state[static_cast<std::size_t>(m_current)]; }
    const gl::Texture2D& noise() const { return m_noise; }
    /// Asks for a reset before the next step (the R key, the UI button).
    void requestReset() { m_resetRequested = true; }
    static std::vector<gl::ProgramDesc> programVariants();

private:
    void ensureResources();
    /// The textures made and a requested reset done (before a step or a draw).
    void prepare();
    void reset();
    void simulate(FrameContext& ctx);
    const gl::Program& wallProgram(const SceneShading* shading);
    const gl::Program& gbufferWallProgram();
    void useWall(FrameContext& ctx, const gl::Program& p) const;

    Params m_params;
    gl::ShaderLibrary* m_shaders = nullptr;
    int m_maxTextureSize = 0;
    const gl::Program* m_step = nullptr;
    const gl::Program* m_gbufferWall = nullptr;
    ShadingVariants m_wallPrograms;

    std::vector<float> m_original; ///< the image, bottom row first, 0..1
    glm::ivec2 m_size{0};
    std::array<gl::Texture2D, 2> m_state;
    std::array<gl::Framebuffer, 2> m_stateFbo;
    int m_current = 0;             ///< index of the latest state
    gl::Texture2D m_noise;
    gl::Sampler m_nearest;         ///< the step's input: nearest, no paint outside
    gl::Sampler m_trilinear;       ///< the wall's view of the state
    std::string m_builtImage = "-";
    glm::ivec3 m_builtNoise{0}; ///< size, cells, octaves
    bool m_resetRequested = true;
    int m_steps = 0;
    double m_time = 0.0;           ///< simulation time (s)
    std::unique_ptr<gl::GpuTimer> m_stepTimer;
    std::array<PartTimer, 1> m_partTimers{};
};

} // namespace pfx
