#pragma once
/// Task 7, relief mapping (Policarpo, Oliveira, Comba 2005) on the park's
/// three stone-wall pieces: each with its own texture set (bricks,
/// cobblestones, tiles) and its own light (directional, point, spot), any of
/// them semi-transparent, with plain bump mapping and a split view to compare,
/// and the improved self-shadowing and depth correction.

#include "gl/GpuTimer.h"
#include "gl/Texture.h"
#include "render/Effect.h"
#include "scene/ReliefMaps.h"
#include "scene/Scene.h"

#include <array>
#include <future>
#include <memory>
#include <string>
#include <unordered_map>

namespace pfx {

class Relief : public Effect {
public:
    enum Mode { kRelief, kBump, kFlat };
    enum Lighting { kOwnLights, kSceneLights };

    struct Params {
        bool enabled = false;
        int mode = kRelief;
        bool split = false;
        float depth = 0.06f; ///< m (the walls' texture coordinates are in metres)
        int linearSteps = 16;
        int binarySteps = 6;
        int lighting = kOwnLights;
        bool directional = true; ///< wall 1's light
        bool point = true;       ///< wall 2's light
        bool spot = true;        ///< wall 3's light
        float intensity = 1.3f;
        glm::vec3 sunDirection{-0.45f, 0.55f, 0.7f};
        glm::vec3 opacity{1.0f};
        bool selfShadow = false;
        bool depthCorrection = false;
        int mapSize = 2;  ///< index into {128, 256, 512, 1024}
        std::string maps; ///< a directory with color.png and relief.png (empty: procedural)

        void describe(ParamBuilder& b);
        int mapSide() const;
    };

    std::string_view name() const override { return "relief"; }
    void describe(ParamBuilder& b) override { m_params.describe(b); }
    void init(EffectSetup& setup) override;
    bool enabled() const override { return m_params.enabled; }
    void startResources() override;

    const Params& params() const { return m_params; }
    /// How many times the walls' maps were the ones startResources() made.
    int mapsFromStart() const { return m_mapsFromStart; }
    static std::vector<gl::ProgramDesc> programs();

private:
    /// The walls in the lit scene (shaded as its view) or into the G-buffer.
    struct ReliefProgram {
        gl::ProgramDesc desc;
        gl::TextureUnit color{desc, "uReliefColor"};
        gl::TextureUnit relief{desc, "uReliefMap"};
        gl::Uniform<float> layer{desc, "uLayer"};
        gl::Uniform<float> depthScale{desc, "uDepthScale"};
        gl::Uniform<int> linearSteps{desc, "uLinearSteps"};
        gl::Uniform<int> binarySteps{desc, "uBinarySteps"};
        gl::Uniform<int> mode{desc, "uMode"};
        gl::Uniform<int> split{desc, "uSplit"};
        gl::Uniform<int> lighting{desc, "uLighting"};
        gl::Uniform<int> ownType{desc, "uOwnType"};
        gl::Uniform<int> ownOn{desc, "uOwnOn"};
        gl::Uniform<glm::vec3> ownPosition{desc, "uOwnPosition"};
        gl::Uniform<glm::vec3> ownDirection{desc, "uOwnDirection"};
        gl::Uniform<glm::vec3> ownColor{desc, "uOwnColor"};
        gl::Uniform<glm::vec2> ownCone{desc, "uOwnCone"};
        gl::Uniform<glm::vec3> ownAmbient{desc, "uOwnAmbient"};
        gl::Uniform<float> opacity{desc, "uOpacity"};
        gl::Uniform<int> selfShadow{desc, "uSelfShadow"};
        gl::Uniform<int> depthCorrection{desc, "uDepthCorrection"};
        explicit ReliefProgram(bool gbuffer);
    };

    void ensureMaps();
    /// Sets the uniforms and maps every wall shares on `p` (in use).
    void prepareProgram(FrameContext& ctx, const gl::Program& p);
    void drawWall(FrameContext& ctx, const gl::Program& p, int wall);
    void setWallUniforms(FrameContext& ctx, const gl::Program& p, int wall) const;
    void drawOpaque(const ObjectDraw& d);
    void drawTransparent(const ObjectDraw& d);
    void drawGBuffer(const ObjectDraw& d);

    Params m_params;
    ReliefProgram m_handles{false};
    gl::Texture2DArray m_color;
    gl::Texture2DArray m_relief;
    int m_builtSide = 0;
    std::string m_builtMaps = "-";
    TextureCache* m_textureCache = nullptr; ///< where the procedural maps are read or stored
    std::array<std::future<ReliefMaps>, 3> m_startedMaps; ///< procedural, m_startedSide
    int m_startedSide = 0;
    int m_mapsFromStart = 0;
    /// Pixels the opaque walls cover in the camera view, and their GPU time.
    std::unique_ptr<gl::QueryRing> m_samples;
    gl::GpuTimer* m_timer = nullptr; ///< the renderer's
};

} // namespace pfx
