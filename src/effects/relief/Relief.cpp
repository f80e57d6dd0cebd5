// Relief mapping (assignment, task 7). Per pixel: the view direction from the eye
// to the surface point taken into tangent space (T, B, N); A, where it meets
// depth 0 (the pixel's own texture coordinate), and B, where it meets depth 1
// (A + V'.xy / -V'.z times the relief's depth); a linear search along AB in
// equal steps for the first point at or below the height field, then a binary
// search within that step; the colour, the normal map and Phong lighting
// (specular included) at the coordinates found. The extras: three walls with
// different texture sets, lit by a directional, a point and a spot light
// (one each), semi-transparent walls drawn after everything opaque and the
// sky, back to front; plain bump mapping and a split view; self-shadowing and
// depth correction.

#include "effects/relief/Relief.h"
#include "core/Paths.h"
#include "core/Tasks.h"

#include "core/Error.h"
#include "gl/ShaderLibrary.h"
#include "render/FrameContext.h"
#include "scene/CachedMaps.h"

#include <glm/trigonometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace pfx {
namespace {

constexpr std::array<int, 4> kMapSides = {128, 256, 512, 1024};
constexpr std::uint32_t kMapSeed = 7u;

glm::vec3 column(const glm::mat4& m, int c) {
    return glm::vec3(m[c]);
}

} // namespace

void Relief::Params::describe(ParamBuilder& b) {
    b.flag("enabled", enabled, "relief mapping on the three stone-wall pieces");
    b.choice(
        "mode", mode, {"relief", "bump", "flat"},
        "relief: the assignment's search; bump: the same normal map without it; flat: neither");
    b.flag("split", split, "split view: relief on the left half of the image, bump on the right");
    b.number("depth", depth, 0.0f, 0.3f, "depth of the relief", "m");
    b.integer("linear_steps", linearSteps, 1, 256, "steps of the linear search");
    b.integer("binary_steps", binarySteps, 0, 32, "halvings of the binary search");
    b.choice("lighting", lighting, {"own", "scene"},
             "own: each wall its own light (directional, point, spot); scene: the park's "
             "lights, shadows and AO");
    b.flag("directional", directional, "the first wall's directional light is on");
    b.flag("point", point, "the second wall's point light is on");
    b.flag("spot", spot, "the third wall's spot light is on");
    b.number("intensity", intensity, 0.0f, 10.0f, "intensity of the walls' own lights");
    b.vec3("sun_direction", sunDirection, -1.0f, 1.0f,
           "the first wall's directional light: direction towards it");
    b.vec3("opacity", opacity, 0.0f, 1.0f,
           "opacity of each wall (below 1: semi-transparent, blended back to front)");
    b.flag("self_shadow", selfShadow,
           "improved: the relief shadows itself (a search to the light)");
    b.flag("depth_correction", depthCorrection,
           "improved: write the hit point's depth (relief surfaces intersect correctly)");
    b.size("map_size", mapSize, {"128", "256", "512", "1024"}, "size of the procedural maps");
    b.file("maps", maps,
           "a directory with color.png and relief.png (normal in rgb, depth in alpha) for every "
           "wall (empty: the procedural bricks, cobblestones and tiles)",
           [](const std::string& dir) { loadReliefMaps(pathFromUtf8(dir)); });
}

int Relief::Params::mapSide() const {
    return kMapSides[static_cast<std::size_t>(mapSize)];
}

Relief::ReliefProgram::ReliefProgram(bool gbuffer)
    : desc(LitScene::objectProgramDesc("relief", "relief/relief.vert", "relief/relief.frag",
                                       gbuffer)) {}

std::vector<gl::ProgramDesc> Relief::programs() {
    return {ReliefProgram(false).desc, ReliefProgram(true).desc};
}

void Relief::init(EffectSetup& setup) {
    m_timer = &setup.addPartTimer("relief");
    m_textureCache = setup.textureCache();
    if (setup.glInfo().hasSampleCounts) { // OpenGL ES counts no samples
        m_samples = std::make_unique<gl::QueryRing>(GL_SAMPLES_PASSED);
        setup.addStat("relief.covered_pixels", [this] {
            const auto last = m_samples->last();
            return last ? static_cast<double>(*last) : 0.0;
        });
    }
    // The three walls, drawn with the search in the lit scene (the semi-transparent ones
    // after the sky) and into the G-buffer.
    setup.addObject({kTagRelief,
                     {[](int) { return ReliefProgram(false).desc; }},
                     [this](const ObjectDraw& d) { drawOpaque(d); },
                     [this](const ObjectDraw& d) { drawTransparent(d); },
                     {[](int) { return ReliefProgram(true).desc; }},
                     [this](const ObjectDraw& d) { drawGBuffer(d); }});
    setup.addTarget({"relief.relief_map",
                     [this] { return &m_relief; },
                     {0.0f, 1.0f},
                     TargetChannels::A,
                     false,
                     "relief maps, a layer a wall: depth (alpha) shown; rgb holds the normal"});
    setup.addTarget({"relief.color_map",
                     [this] { return &m_color; },
                     {0.0f, 1.0f},
                     TargetChannels::Rgb,
                     true,
                     "colour maps, a layer a wall"});
}

void Relief::startResources() {
    if (!m_params.maps.empty() || m_params.mapSide() == m_builtSide) {
        return;
    }
    // The three walls' patterns at once (pure functions of their seed; made in turn
    // where no thread can be started).
    m_startedSide = m_params.mapSide();
    for (int i = 0; i < 3; ++i) {
        m_startedMaps[static_cast<std::size_t>(i)] =
            startTask(cachedReliefMaps, m_textureCache, static_cast<ReliefPattern>(i),
                      m_startedSide, kMapSeed);
    }
}

void Relief::ensureMaps() {
    if (m_params.mapSide() == m_builtSide && m_params.maps == m_builtMaps) {
        return;
    }
    std::array<ReliefMaps, 3> sets;
    if (m_params.maps.empty()) {
        const bool started = m_startedSide == m_params.mapSide();
        for (int i = 0; i < 3; ++i) {
            const auto k = static_cast<std::size_t>(i);
            sets[k] = started ? m_startedMaps[k].get()
                              : cachedReliefMaps(m_textureCache, static_cast<ReliefPattern>(i),
                                                 m_params.mapSide(), kMapSeed);
        }
        m_mapsFromStart += started ? 1 : 0;
        m_startedMaps = {}; // of another side: waited for and dropped
        m_startedSide = 0;
    } else {
        try {
            sets[0] = loadReliefMaps(pathFromUtf8(m_params.maps));
        } catch (const UsageError& e) {
            m_params.maps = m_builtMaps == "-" ? std::string() : m_builtMaps; // the last good
            throw UsageError(std::string("relief.maps: ") + e.what());
        }
        sets[1] = sets[0];
        sets[2] = sets[0];
    }
    const glm::ivec2 size{sets[0].color.width, sets[0].color.height};
    m_color = gl::Texture2DArray(size, 3, GL_SRGB8_ALPHA8, gl::kFullMipChain);
    m_relief = gl::Texture2DArray(size, 3, GL_RGBA8, gl::kFullMipChain);
    for (int i = 0; i < 3; ++i) {
        m_color.uploadLayer(i, sets[static_cast<std::size_t>(i)].color.pixels.data());
        m_relief.uploadLayer(i, sets[static_cast<std::size_t>(i)].relief.pixels.data());
    }
    for (gl::Texture2DArray* t : {&m_color, &m_relief}) {
        t->generateMipmaps();
        t->setFilter(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
        t->setWrap(GL_REPEAT);
    }
    m_builtSide = m_params.mapSide();
    m_builtMaps = m_params.maps;
}

void Relief::setWallUniforms(FrameContext& ctx, const gl::Program& p, int wall) const {
    const ParkLayout& layout = ctx.scene.layout;
    const glm::mat4& model = layout.reliefWalls[static_cast<std::size_t>(wall)];
    const glm::vec3 center = column(model, 3);
    const glm::vec3 front = glm::normalize(column(model, 2));
    const glm::vec3 right = glm::normalize(column(model, 0));
    const glm::vec3 up{0.0f, 1.0f, 0.0f};
    p.set(m_handles.layer, static_cast<float>(wall));
    p.set(m_handles.opacity, m_params.opacity[wall]);
    p.set(m_handles.ownType, wall);
    const bool on = wall == 0 ? m_params.directional : wall == 1 ? m_params.point : m_params.spot;
    p.set(m_handles.ownOn, on ? 1 : 0);
    const glm::vec3 color = glm::vec3(1.0f, 0.95f, 0.88f) * m_params.intensity;
    p.set(m_handles.ownColor, color);
    if (wall == 0) {
        const glm::vec3 d = m_params.sunDirection;
        p.set(m_handles.ownDirection, glm::length(d) > 1e-6f ? glm::normalize(d) : front);
        p.set(m_handles.ownPosition, center);
    } else if (wall == 1) {
        // A point light a little in front of the wall, off to one side, at head height.
        p.set(m_handles.ownPosition, center + front * 1.6f + right * -1.2f + up * 0.7f);
        p.set(m_handles.ownDirection, front);
    } else {
        // A spot light aimed at the wall from the front right, above.
        const glm::vec3 pos = center + front * 2.6f + right * 1.6f + up * 1.6f;
        p.set(m_handles.ownPosition, pos);
        p.set(m_handles.ownDirection, glm::normalize(center - pos));
        p.set(m_handles.ownCone,
              glm::vec2(std::cos(glm::radians(34.0f)), std::cos(glm::radians(24.0f))));
    }
    (void)ctx;
}

void Relief::drawWall(FrameContext& ctx, const gl::Program& p, int wall) {
    setWallUniforms(ctx, p, wall);
    DrawFilter only;
    only.only = kTagRelief;
    only.index = wall;
    only.materials = false;
    ctx.drawScene(only);
}

void Relief::prepareProgram(FrameContext& ctx, const gl::Program& p) {
    ensureMaps();
    p.set(m_handles.depthScale, m_params.depth);
    p.set(m_handles.linearSteps, m_params.linearSteps);
    p.set(m_handles.binarySteps, m_params.binarySteps);
    p.set(m_handles.mode, m_params.mode);
    p.set(m_handles.split, m_params.split ? 1 : 0);
    p.set(m_handles.lighting, m_params.lighting);
    p.set(m_handles.ownAmbient, glm::vec3(ctx.lights.ambient) * 0.6f);
    p.set(m_handles.selfShadow, m_params.selfShadow ? 1 : 0);
    p.set(m_handles.depthCorrection, m_params.depthCorrection ? 1 : 0);
    m_color.bind(m_handles.color);
    m_relief.bind(m_handles.relief);
}

void Relief::drawGBuffer(const ObjectDraw& d) {
    // The opaque walls as the search finds them; the semi-transparent ones stay
    // out of the G-buffer (screen-space effects see what is behind them).
    prepareProgram(d.ctx, d.program);
    for (int wall = 0; wall < 3; ++wall) {
        if (m_params.opacity[wall] >= 0.999f) {
            drawWall(d.ctx, d.program, wall);
        }
    }
}

void Relief::drawOpaque(const ObjectDraw& d) {
    FrameContext& ctx = d.ctx;
    const gl::Program& p = d.program;
    prepareProgram(ctx, p);
    // The cost per covered pixel is measured on the opaque walls in the camera
    // view; semi-transparent ones are drawn later, after the sky.
    const bool measure = d.view.camera();
    if (measure) {
        if (m_samples) {
            m_samples->poll();
            m_samples->begin();
        }
        m_timer->begin();
    }
    for (int wall = 0; wall < 3; ++wall) {
        if (m_params.opacity[wall] >= 0.999f) {
            drawWall(ctx, p, wall);
        }
    }
    if (measure) {
        m_timer->end();
        if (m_samples) {
            m_samples->end();
        }
    }
}

void Relief::drawTransparent(const ObjectDraw& d) {
    FrameContext& ctx = d.ctx;
    const SceneView& view = d.view;
    std::array<int, 3> order{};
    int count = 0;
    for (int wall = 0; wall < 3; ++wall) {
        if (m_params.opacity[wall] < 0.999f) {
            order[static_cast<std::size_t>(count++)] = wall;
        }
    }
    if (count > 0) {
        // Back to front from this view's eye.
        const ParkLayout& layout = ctx.scene.layout;
        const auto distance = [&](int wall) {
            return glm::distance(view.eye,
                                 column(layout.reliefWalls[static_cast<std::size_t>(wall)], 3));
        };
        std::sort(order.begin(), order.begin() + count,
                  [&](int a, int b) { return distance(a) > distance(b); });
        const gl::Program& p = d.program;
        prepareProgram(ctx, p);
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glDepthMask(GL_FALSE);
        for (int k = 0; k < count; ++k) {
            // Each box: its far faces, then its near ones.
            glCullFace(GL_FRONT);
            drawWall(ctx, p, order[static_cast<std::size_t>(k)]);
            glCullFace(GL_BACK);
            drawWall(ctx, p, order[static_cast<std::size_t>(k)]);
        }
        glDepthMask(GL_TRUE);
        glDisable(GL_BLEND);
    }
}

} // namespace pfx
