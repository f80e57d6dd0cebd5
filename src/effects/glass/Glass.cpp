// Glass object (assignment, task 2). Each frame a camera at the object's centre
// renders the scene without the object onto the six faces of a cube map (90
// degree faces oriented by OpenGL's cube-map table, CubeMapRenderer). In the
// vertex shader, with unit n (normal) and v (to the eye) in world space and
// d = <n, v>: reflected ray 2n<n,v> - v; refracted rays
// (r d - sqrt(1 - r^2 (1 - d^2))) n - r v for r = 1.15, 1.14, 1.13 (red,
// green, blue), the reflected ray where the root's argument is negative
// (total internal reflection). The fragment shader takes R, G and B of the
// refraction from the three rays' samples and mixes in the reflection by
// (1 - d)^2. Improved mode: rays per pixel, Schlick's Fresnel with F0 from
// the IOR, physical indices 1/IOR with a dispersion spread.

#include "effects/glass/Glass.h"

#include "core/Error.h"
#include "core/Paths.h"
#include "gl/ShaderLibrary.h"
#include "render/FrameContext.h"
#include "scene/MeshGen.h"
#include "scene/ObjLoader.h"

#include <glm/gtc/matrix_transform.hpp>

#include <array>

namespace pfx {
void Glass::Params::describe(ParamBuilder& b) {
    b.flag("enabled", enabled, "draw the glass object with its dynamic environment map");
    b.choice("mode", mode, {"per-vertex", "per-pixel"},
             "per-vertex: rays per vertex, (1-d)^2 Fresnel (the assignment's method); per-pixel: "
             "rays per pixel, Schlick's Fresnel, physical IOR with dispersion");
    b.vec3("eta", eta, 0.5f, 2.0f,
           "per-vertex mode: refraction coefficients r for red, green, blue (the assignment: "
           "1.15, 1.14, 1.13)");
    b.number("ior", ior, 1.0f, 3.0f, "per-pixel mode: index of refraction (green)");
    b.number("dispersion", dispersion, 0.0f, 0.3f,
             "per-pixel mode: IOR of blue minus IOR of red (chromatic dispersion)");
    b.size("cube_size", cubeSize, {"64", "128", "256", "512", "1024"},
           "face size of the environment cube map");
    b.flag("mipmaps", mipmaps, "build the environment map's mip chain after each update");
    b.integer("update_every", updateEvery, 1, 60,
              "render the environment map every N frames (1: every frame, the assignment); a new "
              "size renders it at once",
              "frames");
    b.file("model", model, "OBJ file shown as glass instead of the torus knot (empty: the knot)",
           [](const std::string& path) { loadObj(pathFromUtf8(path)); });
    b.flag("check_cube", checkCube,
           "the assignment's check: a cube textured with the environment map (looked up from its "
           "centre) instead of the glass; seamless when the faces are right");
}

int Glass::Params::cubeSide() const {
    constexpr std::array<int, 5> kSides = {64, 128, 256, 512, 1024};
    return kSides[static_cast<std::size_t>(cubeSize)];
}

Glass::GlassProgram::GlassProgram(int variant)
    : desc(LitScene::programDesc(variant == kCheckCubeProgram ? "glass-check-cube"
                                 : variant == kPerPixelRays   ? "glass-per-pixel"
                                                              : "glass-per-vertex",
                                 "glass/glass.vert",
                                 variant == kCheckCubeProgram ? "glass/checkcube.frag"
                                                              : "glass/glass.frag")) {
    if (variant == kPerPixelRays) {
        desc.defines.push_back("GLASS_PER_PIXEL");
    }
}

std::vector<gl::ProgramDesc> Glass::programs() {
    return {GlassProgram(kPerVertexRays).desc, GlassProgram(kPerPixelRays).desc,
            GlassProgram(kCheckCubeProgram).desc};
}

void Glass::init(EffectSetup& setup) {
    m_checkCube = GpuMesh(meshgen::box(glm::vec3(1.0f), 0.05f));
    setup.addPass({"glass.cubemap",
                   Stage::Environment,
                   [this] { return m_params.enabled; },
                   [this](FrameContext& ctx) { renderEnvironment(ctx); },
                   {},
                   {ViewKind::CubeFace}});
    // The knot (or what replaces it), drawn by its own programs in every lit view but its
    // own cube map's.
    setup.addObject({kTagGlass,
                     {[](int variant) { return GlassProgram(variant).desc; },
                      [this] { return m_params.checkCube ? kCheckCubeProgram : m_params.mode; }},
                     [this](const ObjectDraw& d) { draw(d); },
                     {},
                     {},
                     {},
                     [this](MeshReplacement& out) { return replacement(out); }});
    setup.addTarget({"glass.cubemap",
                     [this] { return &m_cube.texture(); },
                     {0.0f, 1.0f},
                     TargetChannels::Rgb,
                     true,
                     "the glass's environment: the scene from its centre, one face per layer"});
}

void Glass::loadModelIfChanged(const ParkLayout& layout) {
    if (m_params.model == m_loadedModel) {
        return;
    }
    if (m_params.model.empty()) {
        m_model.reset();
        m_loadedModel.clear();
        return;
    }
    try {
        MeshData mesh = loadObj(pathFromUtf8(m_params.model));
        normalizeToSize(mesh, 2.0f * layout.glassRadius);
        m_model = std::make_unique<GpuMesh>(mesh);
        m_loadedModel = m_params.model;
    } catch (const UsageError& e) {
        m_params.model = m_loadedModel; // keep the last good model
        throw UsageError(std::string("glass.model: ") + e.what());
    }
}

void Glass::beginFrame(const Scene& scene) {
    m_center = scene.layout.glassCenter;
    m_radius = scene.layout.glassRadius;
    loadModelIfChanged(scene.layout);
}

bool Glass::replacement(MeshReplacement& out) const {
    const glm::mat4 at = glm::translate(glm::mat4(1.0f), m_center);
    if (m_params.checkCube) {
        out = {kTagGlass, &m_checkCube, glm::scale(at, glm::vec3(1.4f * m_radius))};
        return true;
    }
    if (m_model) {
        out = {kTagGlass, m_model.get(), at};
        return true;
    }
    return false; // the park's knot
}

void Glass::renderEnvironment(FrameContext& ctx) {
    const bool fresh = m_cube.ensure(m_params.cubeSide(), m_params.mipmaps, "glass environment");
    if (!m_cubeCadence.due(m_params.updateEvery, fresh)) {
        return; // the map of a recent frame: the park moves little (the paint)
    }
    m_cube.render(ctx, ctx.scene.layout.glassCenter, 0.05f, ctx.camera.projection.y, kTagGlass,
                  ViewKind::CubeFace);
}

void Glass::draw(const ObjectDraw& d) const {
    const gl::Program& p = d.program;
    const GlassProgram& h = m_handles;
    if (m_params.mode == kPerPixelRays) {
        const float dispersion = m_params.dispersion * 0.5f;
        p.set(h.eta, glm::vec3(1.0f / (m_params.ior - dispersion), 1.0f / m_params.ior,
                               1.0f / (m_params.ior + dispersion)));
    } else {
        p.set(h.eta, m_params.eta);
    }
    p.set(h.ior, m_params.ior);
    p.set(h.center, d.ctx.scene.layout.glassCenter);
    m_cube.texture().bind(h.environment);
    // The knot, or what replaces it (drawn in its place in every pass).
    DrawFilter only;
    only.only = kTagGlass;
    only.materials = false;
    d.ctx.drawScene(only);
}

} // namespace pfx
