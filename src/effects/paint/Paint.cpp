// Dripping paint (assignment, task 5). A black-and-white image loaded from a file
// (white = paint) is the initial state; two ping-pong textures of its size
// hold the previous and the current frame, and a texture of several octaves
// of Perlin noise drives the flow. Each frame one full-screen quad (corners
// (-1,-1) and (1,1), viewport = texture size, nearest filtering, texels
// mapped exactly onto pixels) computes, from the assignment's HLSL,
//   d = noise(t + (8 time, time)) * 2 - 1, e = noise(t), a = 100 dt, w = 0.4,
//   r = a e ((1 - |d|) h.w + |d| (d < 0 ? h.y : h.z)) + h.x - w a e,
// h.x this texel, h.y up-left, h.z up-right, h.w above, clamped to [0, 1].
// The wall mixes two fixed colours by the state, sampled trilinearly (the
// mipmaps are rebuilt after each step). R resets to the image.

#include "effects/paint/Paint.h"

#include "core/Error.h"
#include "core/Image.h"
#include "core/Paths.h"
#include "gl/Debug.h"
#include "gl/ShaderLibrary.h"
#include "gl/State.h"
#include "render/Embedded.h"
#include "render/FrameContext.h"
#include "scene/ProceduralTextures.h"

#include <algorithm>
#include <array>

namespace pfx {
namespace {

constexpr std::array<int, 4> kNoiseSides = {64, 128, 256, 512};
constexpr std::uint32_t kNoiseSeed = 5u;
constexpr const char* kDefaultImage = "paint/parkfx.png";

/// The image as the simulation's start: grey 0..1, bottom row first (row 0 = the
/// bottom of the wall, GL's texture row 0).
std::vector<float> toState(const Image& grey) {
    std::vector<float> out(static_cast<std::size_t>(grey.width) * grey.height);
    for (int y = 0; y < grey.height; ++y) {
        for (int x = 0; x < grey.width; ++x) {
            out[static_cast<std::size_t>(grey.height - 1 - y) * grey.width + x] =
                static_cast<float>(grey.at(x, y)[0]) / 255.0f;
        }
    }
    return out;
}

} // namespace

void Paint::Params::describe(ParamBuilder& b) {
    b.flag("enabled", enabled, "dripping paint on the pavilion's back wall");
    b.file("image", image,
           "black-and-white PNG or JPEG, white = paint, any size (empty: the built-in "
           "assets/paint/parkfx.png)",
           [](const std::string& path) { loadImage(pathFromUtf8(path), 1, "paint image"); });
    b.number("speed", speed, 0.0f, 10.0f,
             "simulation time per frame time (0: every step is an exact copy)");
    b.flag("paused", paused, "no steps: the paint stands still");
    b.integer("reset_every", resetEvery, 0, 100000,
              "start again from the image every N steps (0: never)", "steps");
    b.size("noise_size", noiseSize, {"64", "128", "256", "512"}, "size of the noise texture");
    b.choice("noise_cells", noiseCells, {"2", "4", "8", "16", "32", "64"},
             "noise cells across the image at the lowest octave (more: thinner drips)");
    b.rebuilds();
    b.choice("noise_cells_y", noiseCellsY, {"1", "2", "4", "8", "16", "32", "64"},
             "noise cells up the image at the lowest octave (fewer than across: cells taller "
             "than wide, so each column keeps its rate down the wall and the paint runs in "
             "drips)");
    b.rebuilds();
    b.integer("noise_octaves", noiseOctaves, 1, 8,
              "octaves of Perlin noise summed (those finer than 256 cells across are left out)");
    b.rebuilds();
    b.color("paint_color", paintColor, "colour of the paint (state 1)");
    b.color("wall_color", wallColor, "colour of the bare wall (state 0)");
    b.flag("lit", lit,
           "improved: the painted face lit by the park's lights (the assignment: the colours as "
           "they are)");
}

int Paint::Params::noiseSide() const {
    return kNoiseSides[static_cast<std::size_t>(noiseSize)];
}

glm::ivec2 Paint::Params::cells() const {
    return {2 << noiseCells, 1 << noiseCellsY};
}

int Paint::Params::octaves() const {
    const int most = std::max(cells().x, cells().y);
    int n = 1;
    while (n < noiseOctaves && most * (2 << (n - 1)) <= 256) {
        ++n;
    }
    return n;
}

Paint::WallProgram::WallProgram(bool gbuffer)
    : desc(LitScene::objectProgramDesc("paint-wall", "scene/scene.vert", "paint/wall.frag",
                                       gbuffer)) {}

std::vector<gl::ProgramDesc> Paint::programs() {
    return {StepProgram{}.desc, WallProgram(false).desc, WallProgram(true).desc};
}

void Paint::init(EffectSetup& setup) {
    m_maxTextureSize = setup.glInfo().maxTextureSize;
    m_mipmaps = gl::canMakeMipmaps(setup.glInfo(), GL_R32F);
    m_step = &setup.shaders().get(m_stepHandles.desc);
    // Nearest, and no paint outside: the step's shader reads 0 beyond the edges itself.
    m_nearest = gl::Sampler::create(GL_NEAREST, GL_NEAREST, GL_CLAMP_TO_EDGE);
    m_trilinear =
        gl::Sampler::create(gl::filterFor(setup.glInfo(), GL_R32F, GL_LINEAR_MIPMAP_LINEAR),
                            gl::filterFor(setup.glInfo(), GL_R32F, GL_LINEAR), GL_CLAMP_TO_EDGE);
    m_stepTimer = &setup.addPartTimer("paint.step");
    setup.addStat("paint.step.texels", [this] { return static_cast<double>(m_size.x) * m_size.y; });
    setup.addStat("paint.steps", [this] { return static_cast<double>(m_steps); });
    setup.addAction({"reset paint", 'R', [this] { requestReset(); }});
    setup.addPass({"paint.simulate", Stage::Simulation, [this] { return m_params.enabled; },
                   [this](FrameContext& ctx) { simulate(ctx); }});
    // The pavilion's back wall, drawn with the paint in the lit scene and the G-buffer.
    setup.addObject({kTagPaintWall,
                     {[](int) { return WallProgram(false).desc; }},
                     [this](const ObjectDraw& d) { drawWall(d); },
                     {},
                     {[](int) { return WallProgram(true).desc; }},
                     [this](const ObjectDraw& d) { drawWall(d); }});
    setup.addTarget({"paint.state",
                     [this] { return &state(); },
                     {0.0f, 1.0f},
                     TargetChannels::R,
                     false,
                     "the simulation's current state (1 = paint)"});
    setup.addTarget({"paint.noise",
                     [this] { return &m_noise; },
                     {0.0f, 1.0f},
                     TargetChannels::R,
                     false,
                     "the Perlin noise texture"});
}

void Paint::ensureResources() {
    if (m_params.image != m_builtImage) {
        Image grey;
        try {
            grey = m_params.image.empty()
                       ? decodeImage(embeddedAssets().at(kDefaultImage), 1, "paint image")
                       : loadImage(pathFromUtf8(m_params.image), 1, "paint image");
            if (grey.width > m_maxTextureSize || grey.height > m_maxTextureSize) {
                throw UsageError("paint image '" + m_params.image + "' is " +
                                 std::to_string(grey.width) + "x" + std::to_string(grey.height) +
                                 "; this GPU takes textures up to " +
                                 std::to_string(m_maxTextureSize) + " a side");
            }
        } catch (const UsageError& e) {
            m_params.image = m_builtImage == "-" ? std::string() : m_builtImage; // the last good
            throw UsageError(std::string("paint.image: ") + e.what());
        }
        m_original = toState(grey);
        m_size = {grey.width, grey.height};
        for (std::size_t i = 0; i < 2; ++i) {
            m_state[i] = gl::Texture2D(m_size, GL_R32F, gl::kFullMipChain);
            m_stateFbo[i] =
                gl::Framebuffer::forColor("paint state " + std::to_string(i), m_state[i]);
        }
        m_builtImage = m_params.image;
        m_resetRequested = true;
    }
    const glm::ivec4 noiseKey{m_params.noiseSide(), m_params.cells(), m_params.octaves()};
    if (noiseKey != m_builtNoise) {
        const Image noise =
            makeNoiseTexture(noiseKey.x, noiseKey.y, noiseKey.z, noiseKey.w, kNoiseSeed);
        m_noise = gl::Texture2D({noise.width, noise.height}, GL_R8, 1, noise.pixels.data());
        m_noise.setFilter(GL_LINEAR, GL_LINEAR);
        m_noise.setWrap(GL_REPEAT);
        m_builtNoise = noiseKey;
    }
}

void Paint::reset() {
    // The original image copied into the input texture.
    gl::Texture2D& input = m_state[static_cast<std::size_t>(m_current)];
    input.upload(m_original.data(), 0, GL_RED, GL_FLOAT);
    if (m_mipmaps) {
        input.generateMipmaps();
    }
    m_steps = 0;
    m_time = 0.0;
    m_resetRequested = false;
}

void Paint::prepare() {
    ensureResources();
    if (m_resetRequested) {
        reset();
    }
}

void Paint::simulate(FrameContext& ctx) {
    prepare();
    if (m_params.resetEvery > 0 && m_steps >= m_params.resetEvery) {
        reset();
    }
    if (m_params.paused) {
        return;
    }
    const float dt = ctx.input.dt * m_params.speed;
    const int next = 1 - m_current;
    m_stateFbo[static_cast<std::size_t>(next)].bindWithViewport(m_size);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    const StepProgram& h = m_stepHandles;
    m_step->use();
    m_step->set(h.texel, 1.0f / glm::vec2(m_size));
    m_step->set(h.time, static_cast<float>(m_time));
    m_step->set(h.dt, dt);
    m_state[static_cast<std::size_t>(m_current)].bind(h.previous);
    m_nearest.bind(h.previous);
    m_noise.bind(h.noise);
    m_stepTimer->begin();
    ctx.drawQuad();
    m_stepTimer->end();
    gl::Sampler::unbind(h.previous);
    if (m_mipmaps) {
        m_state[static_cast<std::size_t>(next)].generateMipmaps(); // the wall's trilinear view
    }
    m_current = next;
    m_time += dt;
    ++m_steps;
}

void Paint::drawWall(const ObjectDraw& d) {
    prepare(); // a cube-map view may come before this frame's step
    const gl::Program& p = d.program;
    const WallProgram& h = m_wall;
    p.set(h.paintColor, m_params.paintColor);
    p.set(h.wallColor, m_params.wallColor);
    p.set(h.paintNormal, glm::normalize(glm::vec3(d.ctx.scene.layout.paintWall[2])));
    p.set(h.lit, m_params.lit ? 1 : 0);
    state().bind(h.paint);
    m_trilinear.bind(h.paint);
    DrawFilter only;
    only.only = kTagPaintWall;
    d.ctx.drawScene(only);
    gl::Sampler::unbind(h.paint);
}

} // namespace pfx
