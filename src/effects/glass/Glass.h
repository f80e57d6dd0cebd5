#pragma once
/// Task 2, the glass object: a dynamic environment cube map rendered from the
/// object's centre every frame (the scene without the object), reflected and
/// chromatically refracted rays looked up in it, mixed by a Fresnel weight.

#include "render/CubeMapRenderer.h"
#include "render/Effect.h"
#include "render/GpuMesh.h"
#include "render/UpdateCadence.h"

#include <memory>
#include <string>

namespace pfx {

class Glass : public Effect {
public:
    enum Mode { kPerVertexRays, kPerPixelRays };

    struct Params {
        bool enabled = false;
        int mode = kPerVertexRays;
        glm::vec3 eta{1.15f, 1.14f, 1.13f}; ///< the assignment's coefficients: red, green, blue
        float ior = 1.5f;                   ///< improved mode: index of refraction (green)
        float dispersion = 0.03f;           ///< improved mode: IOR spread from red to blue
        int cubeSize = 2;                   ///< index into {64, 128, 256, 512, 1024}
        bool mipmaps = true;
        std::string model;      ///< an OBJ file replacing the torus knot
        bool checkCube = false; ///< the assignment's check: an environment-textured cube
        int updateEvery = 1;    ///< frames between cube-map updates (1: every frame)

        void describe(ParamBuilder& b);
        int cubeSide() const;
    };

    std::string_view name() const override { return "glass"; }
    void describe(ParamBuilder& b) override { m_params.describe(b); }
    void init(EffectSetup& setup) override;
    bool enabled() const override { return m_params.enabled; }
    void beginFrame(const Scene& scene) override;

    const Params& params() const { return m_params; }
    const CubeMapRenderer& cubeMap() const { return m_cube; }
    static std::vector<gl::ProgramDesc> programs();

private:
    /// The glass's programs: kPerVertexRays, kPerPixelRays (its mode), or the check cube (2).
    struct GlassProgram {
        gl::ProgramDesc desc;
        gl::TextureUnit environment{desc, "uEnvironment"};
        gl::Uniform<glm::vec3> eta{desc, "uEta"};
        gl::Uniform<float> ior{desc, "uIor"};
        gl::Uniform<glm::vec3> center{desc, "uCenter"};
        explicit GlassProgram(int variant);
    };
    static constexpr int kCheckCubeProgram = 2;

    void renderEnvironment(FrameContext& ctx);
    /// Its model or the check cube in place of the park's knot, in every pass.
    bool replacement(MeshReplacement& out) const;
    void draw(const ObjectDraw& d) const;
    /// Loads glass.model when it changed; a file that fails keeps the last good model.
    void loadModelIfChanged(const ParkLayout& layout);

    Params m_params;
    CubeMapRenderer m_cube;
    UpdateCadence m_cubeCadence;
    GlassProgram m_handles{kPerVertexRays};
    std::unique_ptr<GpuMesh> m_model;
    std::string m_loadedModel;
    GpuMesh m_checkCube;
    glm::vec3 m_center{0.0f}; ///< the park's glass centre and radius (beginFrame)
    float m_radius = 1.0f;
};

} // namespace pfx
