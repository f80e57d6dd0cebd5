// Pencil hatching (assignment, task 4; Praun, Hoppe, Webb, Finkelstein, "Real-Time
// Hatching", 2001). Six tonal art maps, every darker tone holding all the
// strokes of the lighter ones and every mip level drawn with strokes of the
// same pixel width, are packed into two RGB textures, a tone a channel. The
// vertex shader computes i = 5 <N,L>^4 with one directional light along the
// camera's axis; the integer part of i picks a pair of neighbouring tones,
// the fractional part the blend, in two vec3 of weights (all but two are 0).
// The fragment shader sums dot(weights, rgb) of both textures and mixes the
// dark material colour with white by it. The whole park is drawn this way.
// Improved: weights per fragment, the park's lights and shadows as the light,
// ink tinted by the material, outlines from the G-buffer, and the map's tiles
// broken up.

#include "effects/hatching/Hatching.h"
#include "core/Paths.h"
#include "core/Tasks.h"

#include "core/Error.h"
#include "gl/ShaderLibrary.h"
#include "render/FrameContext.h"
#include "render/Settings.h"
#include "scene/CachedMaps.h"

#include <glm/trigonometric.hpp>

#include <array>
#include <cmath>

namespace pfx {
namespace {

constexpr std::array<int, 3> kMapSides = {128, 256, 512};
constexpr std::uint32_t kMapSeed = 11u;

} // namespace

void Hatching::Params::describe(ParamBuilder& b) {
    b.flag("enabled", enabled, "pencil hatching of the whole park");
    b.size("map_size", mapSize, {"128", "256", "512"}, "size of the procedural tonal art maps");
    b.file("tones", tones,
           "a directory with tone1.png (lightest) .. tone6.png (darkest), all one size (empty: "
           "the procedural tonal art maps)",
           [](const std::string& dir) { loadTonalArtMap(pathFromUtf8(dir)); });
    b.number("scale", scale, 0.05f, 16.0f,
             "tonal art map repeats per unit of the meshes' texture coordinates");
    b.color("ink", ink, "the assignment's fixed material colour: the unlit colour (keep it dark)");
    b.color("paper", paper, "the colour the strokes are drawn on (the assignment: white)");
    b.number("exponent", exponent, 0.25f, 16.0f, "k in i = 5 <N,L>^k (the assignment: 4)");
    b.choice("weights", weights, {"vertex", "fragment"},
             "where the tone weights are computed: per vertex (the assignment) or, improved, per "
             "fragment");
    b.choice("light", light, {"camera", "scene"},
             "camera: one directional light along the camera's axis (the assignment); scene: "
             "improved, the park's lights with their shadows and the AO (per fragment)");
    b.number("scene_exponent", sceneExponent, 0.25f, 8.0f,
             "light = scene: i = 5 * light^k with this k");
    b.flag("tint", tint, "improved: the ink takes each material's colour instead of one colour");
    b.flag("break_tiles", breakTiles,
           "improved: the map shifted by a random offset per patch of about a tile, the "
           "patches blended, so its repeat does not show as regular dashes (two lookups)");
    b.choice("objects", objects, {"park", "sculptures"},
             "what is hatched: the whole park and the sky (the assignment) or only the south "
             "avenue's three sculptures, the rest shaded as usual (to show it beside the other "
             "techniques)");
    b.flag("outline", outline,
           "improved: ink outlines at silhouettes and creases (from the G-buffer)");
    b.integer("outline_width", outlineWidth, 1, 4, "outline width", "px");
    b.number("outline_depth", outlineDepth, 0.005f, 1.0f,
             "an outline where the distance jumps by more than this fraction");
    b.number("outline_angle", outlineAngle, 5.0f, 90.0f,
             "an outline where the normal turns by more than this", "deg");
}

int Hatching::Params::mapSide() const {
    return kMapSides[static_cast<std::size_t>(mapSize)];
}

Hatching::HatchingProgram::HatchingProgram(int light)
    : desc(LitScene::programDesc("hatching", "hatching/hatching.vert", "hatching/hatching.frag")) {
    // The camera light (the assignment's) needs none of the scene's shading: one program.
    if (light == kSceneLights) {
        desc.defines.push_back("SCENE_LIGHT");
        desc.shaded = true;
    }
}

std::vector<gl::ProgramDesc> Hatching::programs() {
    return {HatchingProgram(kCameraAxis).desc, HatchingProgram(kSceneLights).desc,
            PaperProgram{}.desc, OutlineProgram{}.desc};
}

void Hatching::init(EffectSetup& setup) {
    m_settings = &setup.settings();
    m_textureCache = setup.textureCache();
    m_hasAnisotropy = setup.glInfo().hasAnisotropy;
    m_software = setup.glInfo().softwareRenderer();
    m_outline = &setup.shaders().get(m_outlineHandles.desc);
    setup.addPass({"hatching.outline",
                   Stage::Post,
                   [this] { return m_params.enabled && m_params.outline; },
                   [this](FrameContext& ctx) { outlinePass(ctx); },
                   [](glm::ivec2 size) {
                       // Distance and normal at the pixel and its four neighbours; the image.
                       return std::vector<FullscreenWork>{
                           {"outline",
                            static_cast<double>(size.x) * size.y,
                            TexelFormat::Rgba16F,
                            {{TexelFormat::R32F, 5.0}, {TexelFormat::Rgba16F, 6.0}}}};
                   },
                   {},
                   false,
                   [] { return true; }});
    // The whole park, and the sky as paper (or only the sculptures), in every lit view.
    setup.replaceParkShading(
        {{[](int light) { return HatchingProgram(light).desc; }, [this] { return m_params.light; }},
         [this](const gl::Program& p) { useHatching(p); },
         {[](int) { return PaperProgram{}.desc; }},
         [this](const gl::Program& p) { p.set(m_paperHandles.paper, m_params.paper); },
         [this] { return m_params.objects == kSculptures ? std::uint32_t{kTagSculpture} : 0u; }});
    setup.addTarget({"hatching.tones_light",
                     [this] { return &m_tonesA; },
                     {0.0f, 1.0f},
                     TargetChannels::Rgb,
                     true,
                     "tones 1, 2, 3 (lightest) in r, g, b"});
    setup.addTarget({"hatching.tones_dark",
                     [this] { return &m_tonesB; },
                     {0.0f, 1.0f},
                     TargetChannels::Rgb,
                     true,
                     "tones 4, 5, 6 (darkest) in r, g, b"});
}

void Hatching::resize(glm::ivec2 /*size*/) {
    m_output = gl::Texture2D(); // re-made at the new size when the outline is next drawn
}

void Hatching::startResources() {
    if (!m_params.tones.empty() || m_params.mapSide() == m_builtSide) {
        return;
    }
    m_startedSide = m_params.mapSide();
    m_startedMap = startTask(cachedTonalArtMap, m_textureCache, m_startedSide, kMapSeed);
}

void Hatching::ensureMaps() {
    if (m_params.mapSide() == m_builtSide && m_params.tones == m_builtTones) {
        return;
    }
    TonalArtMap map;
    if (m_params.tones.empty()) {
        const bool started = m_startedSide == m_params.mapSide();
        map = started ? m_startedMap.get()
                      : cachedTonalArtMap(m_textureCache, m_params.mapSide(), kMapSeed);
        m_mapsFromStart += started ? 1 : 0;
        m_startedMap = {}; // of another side: waited for and dropped
        m_startedSide = 0;
    } else {
        try {
            map = loadTonalArtMap(pathFromUtf8(m_params.tones));
        } catch (const UsageError& e) {
            m_params.tones = m_builtTones == "-" ? std::string() : m_builtTones; // the last good
            throw UsageError(std::string("hatching.tones: ") + e.what());
        }
    }
    const glm::ivec2 size{map.size, map.size};
    const bool drawnMips = map.levels.size() > 1;
    // sRGB: the maps hold tones as seen, the scene colour is linear.
    m_tonesA = gl::Texture2D(size, GL_SRGB8, gl::kFullMipChain);
    m_tonesB = gl::Texture2D(size, GL_SRGB8, gl::kFullMipChain);
    const int levels = drawnMips ? static_cast<int>(map.levels.size()) : 1;
    for (int level = 0; level < levels && level < m_tonesA.levels(); ++level) {
        m_tonesA.upload(packTones(map, level, 0).pixels.data(), level, GL_RGB, GL_UNSIGNED_BYTE);
        m_tonesB.upload(packTones(map, level, 3).pixels.data(), level, GL_RGB, GL_UNSIGNED_BYTE);
    }
    for (gl::Texture2D* t : {&m_tonesA, &m_tonesB}) {
        if (!drawnMips) {
            t->generateMipmaps(); // tones from files: one level given
        }
        t->setFilter(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
        t->setWrap(GL_REPEAT);
    }
    m_builtSide = m_params.mapSide();
    m_builtTones = m_params.tones;
    m_anisotropy = 0.0f;
}

void Hatching::ensureAnisotropy() {
    // Ground seen at a grazing angle: without anisotropic filtering the mip level
    // follows the compressed direction and the strokes blur along the other.
    const float a = m_settings->scene.maxAnisotropy(m_software);
    if (m_hasAnisotropy && a != m_anisotropy) {
        m_tonesA.setMaxAnisotropy(a);
        m_tonesB.setMaxAnisotropy(a);
        m_anisotropy = a;
    }
}

void Hatching::useHatching(const gl::Program& p) {
    ensureMaps();
    ensureAnisotropy();
    const HatchingProgram& h = m_hatching;
    p.set(h.scale, m_params.scale);
    p.set(h.ink, m_params.ink);
    p.set(h.paper, m_params.paper);
    p.set(h.exponent, m_params.exponent);
    p.set(h.sceneExponent, m_params.sceneExponent);
    p.set(h.perFragment, m_params.weights == kPerFragment ? 1 : 0);
    p.set(h.tint, m_params.tint ? 1 : 0);
    p.set(h.breakTiles, m_params.breakTiles ? 1 : 0);
    m_tonesA.bind(h.tonesA);
    m_tonesB.bind(h.tonesB);
}

void Hatching::outlinePass(FrameContext& ctx) {
    if (m_output.size() != ctx.targets.size || m_output.id() == 0) {
        m_output = gl::Texture2D(ctx.targets.size, GL_RGBA16F);
        m_outputFbo = gl::Framebuffer::forColor("hatching outline", m_output);
    }
    m_outputFbo.bindWithViewport(ctx.targets.size);
    glDisable(GL_DEPTH_TEST);
    const OutlineProgram& h = m_outlineHandles;
    m_outline->use();
    m_outline->set(h.ink, m_params.ink);
    m_outline->set(h.width, static_cast<float>(m_params.outlineWidth));
    m_outline->set(h.depthThreshold, m_params.outlineDepth);
    m_outline->set(h.normalThreshold, std::cos(glm::radians(m_params.outlineAngle)));
    ctx.targets.presentSource->bind(h.source);
    ctx.targets.gbuffer.distance.bind(h.distance);
    ctx.targets.gbuffer.normal.bind(h.normal);
    ctx.drawFullscreen();
    ctx.targets.presentSource = &m_output;
}

} // namespace pfx
