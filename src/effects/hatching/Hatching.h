#pragma once
/// Task 4, pencil hatching (Praun, Hoppe, Webb, Finkelstein 2001): the whole
/// park drawn with six tonal art maps packed into two RGB textures, the tone
/// picked per vertex from i = 5 <N,L>^4 with the light along the camera's
/// axis; improved modes pick it per fragment, from the park's lights and
/// shadows, tint the ink by the material, and draw outlines.

#include "gl/Framebuffer.h"
#include "gl/Texture.h"
#include "render/Effect.h"
#include "scene/TonalArtMaps.h"

#include <future>
#include <string>
#include <unordered_map>

namespace pfx {

class Hatching : public Effect {
public:
    enum Weights { kPerVertex, kPerFragment };
    enum Light { kCameraAxis, kSceneLights };
    enum Objects { kWholePark, kSculptures };

    struct Params {
        bool enabled = false;
        int mapSize = 1;    ///< index into {128, 256, 512}
        std::string tones;  ///< a directory with tone1.png .. tone6.png (empty: procedural)
        float scale = 1.0f; ///< texture repeats per unit of texture coordinate
        glm::vec3 ink{0.02f, 0.02f, 0.03f};
        glm::vec3 paper{1.0f, 1.0f, 1.0f};
        float exponent = 4.0f; ///< the assignment: <N,L>^4
        int weights = kPerVertex;
        int light = kCameraAxis;
        float sceneExponent = 1.0f;
        bool tint = false;
        bool breakTiles = false;
        int objects = kWholePark;
        bool outline = false;
        int outlineWidth = 1;
        float outlineDepth = 0.08f;
        float outlineAngle = 50.0f; ///< degrees

        void describe(ParamBuilder& b);
        int mapSide() const;
    };

    std::string_view name() const override { return "hatching"; }
    void describe(ParamBuilder& b) override { m_params.describe(b); }
    void init(EffectSetup& setup) override;
    void resize(glm::ivec2 size) override;
    bool enabled() const override { return m_params.enabled; }
    void startResources() override;

    const Params& params() const { return m_params; }
    /// How many times the tonal art maps were the ones startResources() made.
    int mapsFromStart() const { return m_mapsFromStart; }
    static std::vector<gl::ProgramDesc> programs();

private:
    /// The park drawn hatched: variant kCameraAxis (one program) or kSceneLights (shaded
    /// as its view, with SCENE_LIGHT).
    struct HatchingProgram {
        gl::ProgramDesc desc;
        gl::TextureUnit tonesA{desc, "uHatchA"};
        gl::TextureUnit tonesB{desc, "uHatchB"};
        gl::Uniform<float> scale{desc, "uScale"};
        gl::Uniform<glm::vec3> ink{desc, "uInk"};
        gl::Uniform<glm::vec3> paper{desc, "uPaper"};
        gl::Uniform<float> exponent{desc, "uExponent"};
        gl::Uniform<float> sceneExponent{desc, "uSceneExponent"};
        gl::Uniform<int> perFragment{desc, "uPerFragment"};
        gl::Uniform<int> tint{desc, "uTint"};
        gl::Uniform<int> breakTiles{desc, "uBreakTiles"};
        explicit HatchingProgram(int light);
    };
    /// The sky dome as plain paper.
    struct PaperProgram {
        gl::ProgramDesc desc{"hatching-paper", "scene/sky.vert", "hatching/paper.frag"};
        gl::Uniform<glm::vec3> paper{desc, "uPaper"};
    };
    struct OutlineProgram {
        gl::ProgramDesc desc{"hatching-outline", "common/fullscreen.vert", "hatching/outline.frag"};
        gl::TextureUnit source{desc, "uSource"};
        gl::TextureUnit distance{desc, "uGDistance"};
        gl::TextureUnit normal{desc, "uGNormal"};
        gl::Uniform<glm::vec3> ink{desc, "uInk"};
        gl::Uniform<float> width{desc, "uWidth"};
        gl::Uniform<float> depthThreshold{desc, "uDepthThreshold"};
        gl::Uniform<float> normalThreshold{desc, "uNormalThreshold"};
    };

    void ensureMaps();
    void ensureAnisotropy();
    /// The park's program `p` set up for this frame's parameters and maps.
    void useHatching(const gl::Program& p);
    void outlinePass(FrameContext& ctx);

    Params m_params;
    const Settings* m_settings = nullptr;
    bool m_hasAnisotropy = false;
    bool m_software = false;
    float m_anisotropy = 0.0f;
    HatchingProgram m_hatching{kCameraAxis};
    PaperProgram m_paperHandles;
    OutlineProgram m_outlineHandles;
    const gl::Program* m_outline = nullptr;
    gl::Texture2D m_tonesA; ///< tones 0, 1, 2 (lightest)
    gl::Texture2D m_tonesB; ///< tones 3, 4, 5
    int m_builtSide = 0;
    std::string m_builtTones = "-";
    TextureCache* m_textureCache = nullptr; ///< where the procedural map is read or stored
    std::future<TonalArtMap> m_startedMap;  ///< procedural, m_startedSide
    int m_startedSide = 0;
    int m_mapsFromStart = 0;
    gl::Texture2D m_output;
    gl::Framebuffer m_outputFbo;
};

} // namespace pfx
