// Dripping paint (brief, task 5). A black-and-white image loaded from a file
// (white = paint) is the initial state; two ping-pong textures of its size
// hold the previous and the current frame, and a texture of several octaves
// of Perlin noise drives the flow. Each frame one full-screen quad (corners
// (-1,-1) and (1,1), viewport = texture size, nearest filtering, texels
// mapped exactly onto pixels) computes, from the brief's HLSL,
//   d = noise(t + (8 time, time)) * 2 - 1, e = noise(t), a = 100 dt, w = 0.4,
//   r = a e ((1 - |d|) h.w + |d| (d < 0 ? h.y : h.z)) + h.x - w a e,
// h.x this texel, h.y up-left, h.z up-right, h.w above, clamped to [0, 1].
// The wall mixes two fixed colours by the state, sampled trilinearly (the
// mipmaps are rebuilt after each step). R resets to the image.

#include "effects/paint/Paint.h"

#include "core/Error.h"
#include "gl/Debug.h"
#include "gl/ShaderLibrary.h"
#include "render/Embedded.h"
#include "render/Renderer.h"
#include "render/TextureUnits.h"
#include "scene/ProceduralTextures.h"

#include <array>

namespace pfx {
namespace {

enum StepSlot { kTexel, kTime, kDt };
enum WallSlot { kPaintColor, kWallColor, kPaintNormal, kLit };

constexpr std::array<int, 4> kNoiseSides = {64, 128, 256, 512};
constexpr std::uint32_t kNoiseSeed = 5u;
constexpr const char* kDefaultImage = "paint/parkfx.png";

gl::ProgramDesc stepProgram() {
    return {"paint-step",
            "paint/quad.vert",
            "paint/step.frag",
            {},
            {{"uPrevious", kUnitEffect0}, {"uNoise", kUnitEffect1}},
            {"uTexel", "uTime", "uDt"}};
}

gl::ProgramDesc wallProgramDesc(std::vector<std::string> defines) {
    std::vector<std::pair<std::string, int>> samplers = Renderer::sceneSamplers();
    samplers.emplace_back("uPaint", kUnitPaint);
    return {"paint-wall", "scene/scene.vert", "paint/wall.frag", std::move(defines), samplers,
            {"uPaintColor", "uWallColor", "uPaintNormal", "uLit"}};
}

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
    b.text("image", image,
           "black-and-white PNG or JPEG, white = paint, any size (empty: the built-in "
           "assets/paint/parkfx.png)");
    b.number("speed", speed, 0.0f, 10.0f,
             "simulation time per frame time (0: every step is an exact copy)");
    b.flag("paused", paused, "no steps: the paint stands still");
    b.integer("reset_every", resetEvery, 0, 100000,
              "start again from the image every N steps (0: never)", "steps");
    b.size("noise_size", noiseSize, {"64", "128", "256", "512"}, "size of the noise texture");
    b.choice("noise_cells", noiseCells, {"2", "4", "8", "16", "32", "64"},
             "noise cells across the image at the lowest octave (more: thinner drips)");
    b.integer("noise_octaves", noiseOctaves, 1, 8,
              "octaves of Perlin noise summed (those finer than 256 cells across are left out)");
    b.color("paint_color", paintColor, "colour of the paint (state 1)");
    b.color("wall_color", wallColor, "colour of the bare wall (state 0)");
    b.flag("lit", lit,
           "improved: the painted face lit by the park's lights (the brief: the colours as they are)");
}

int Paint::Params::noiseSide() const { return kNoiseSides[static_cast<std::size_t>(noiseSize)]; }

int Paint::Params::cells() const { return 2 << noiseCells; }

int Paint::Params::octaves() const {
    int n = 1;
    while (n < noiseOctaves && cells() * (2 << (n - 1)) <= 256) {
        ++n;
    }
    return n;
}

std::vector<gl::ProgramDesc> Paint::programVariants() {
    return {stepProgram(),
            wallProgramDesc({}),
            wallProgramDesc({"SHADOWS"}),
            wallProgramDesc({"SSAO_LIGHTING"}),
            wallProgramDesc({"SHADOWS", "SSAO_LIGHTING"}),
            wallProgramDesc({"GBUFFER"})};
}

void Paint::init(EffectSetup& setup) {
    m_shaders = &setup.shaders;
    m_maxTextureSize = setup.glInfo.maxTextureSize;
    m_step = &setup.shaders.get(stepProgram());
    m_wallPrograms.get(setup.shaders, nullptr, wallProgramDesc); // the plain one, built now
    m_nearest = gl::Sampler::create(GL_NEAREST, GL_NEAREST, GL_CLAMP_TO_BORDER);
    m_nearest.setBorderColor(glm::vec4(0.0f));
    m_trilinear = gl::Sampler::create(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE);
    m_stepTimer = std::make_unique<gl::GpuTimer>(gl::GpuTimer::Kind::Part, setup.glInfo.hasTimerQuery);
    m_partTimers = {PartTimer{"paint.step", m_stepTimer.get()}};
    setup.addPass({"paint.simulate", Stage::Simulation, [this] { return m_params.enabled; },
                   [this](FrameContext& ctx) { simulate(ctx); }});
    setup.addTarget({"paint.state", [this] { return &state(); }, {0.0f, 1.0f}, TargetChannels::R,
                     false, "the simulation's current state (1 = paint)"});
    setup.addTarget({"paint.noise", [this] { return &m_noise; }, {0.0f, 1.0f}, TargetChannels::R,
                     false, "the Perlin noise texture"});
}

std::vector<EffectAction> Paint::actions() {
    return {{"reset paint", 'R', [this] { requestReset(); }}};
}

std::uint32_t Paint::ownedTags() const { return kTagPaintWall; }

void Paint::ensureResources() {
    if (m_params.image != m_builtImage) {
        Image grey;
        try {
            grey = m_params.image.empty()
                       ? decodeImage(embeddedAssets().at(kDefaultImage), 1, "paint image")
                       : loadImage(m_params.image, 1, "paint image");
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
            m_stateFbo[i] = gl::Framebuffer::forColor("paint state " + std::to_string(i), m_state[i]);
        }
        m_builtImage = m_params.image;
        m_resetRequested = true;
    }
    const glm::ivec3 noiseKey{m_params.noiseSide(), m_params.cells(), m_params.octaves()};
    if (noiseKey != m_builtNoise) {
        const Image noise = makeNoiseTexture(noiseKey.x, noiseKey.y, noiseKey.z, kNoiseSeed);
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
    input.generateMipmaps();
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
    m_step->use();
    m_step->set(kTexel, 1.0f / glm::vec2(m_size));
    m_step->set(kTime, static_cast<float>(m_time));
    m_step->set(kDt, dt);
    m_state[static_cast<std::size_t>(m_current)].bind(kUnitEffect0);
    m_nearest.bind(kUnitEffect0);
    m_noise.bind(kUnitEffect1);
    m_stepTimer->begin();
    ctx.drawQuad();
    m_stepTimer->end();
    gl::Sampler::unbind(kUnitEffect0);
    m_state[static_cast<std::size_t>(next)].generateMipmaps(); // for the wall's trilinear view
    m_current = next;
    m_time += dt;
    ++m_steps;
}

const gl::Program& Paint::wallProgram(const SceneShading* shading) {
    return m_wallPrograms.get(*m_shaders, shading, wallProgramDesc);
}

bool Paint::startScenePrograms(const SceneShading& shading) {
    wallProgram(&shading);
    return false;
}

const gl::Program& Paint::gbufferWallProgram() {
    if (m_gbufferWall == nullptr) {
        m_gbufferWall = &m_shaders->get(wallProgramDesc({"GBUFFER"}));
    }
    return *m_gbufferWall;
}

void Paint::useWall(FrameContext& ctx, const gl::Program& p) const {
    p.use();
    p.set(kPaintColor, m_params.paintColor);
    p.set(kWallColor, m_params.wallColor);
    p.set(kPaintNormal, glm::normalize(glm::vec3(ctx.scene.layout.paintWall[2])));
    p.set(kLit, m_params.lit ? 1 : 0);
    state().bind(kUnitPaint);
    m_trilinear.bind(kUnitPaint);
}

void Paint::drawInScene(FrameContext& ctx, const SceneView& /*view*/) {
    prepare(); // a cube-map view may come before this frame's step
    useWall(ctx, wallProgram(ctx.shading));
    DrawFilter only;
    only.only = kTagPaintWall;
    ctx.drawScene(only);
    gl::Sampler::unbind(kUnitPaint);
}

bool Paint::drawInGBuffer(FrameContext& ctx) {
    prepare();
    useWall(ctx, gbufferWallProgram());
    DrawFilter only;
    only.only = kTagPaintWall;
    ctx.drawScene(only);
    gl::Sampler::unbind(kUnitPaint);
    return true;
}

std::vector<std::pair<std::string, double>> Paint::stats() const {
    return {{"paint.step.texels", static_cast<double>(m_size.x) * m_size.y},
            {"paint.steps", static_cast<double>(m_steps)}};
}

std::span<const PartTimer> Paint::partTimers() const {
    if (!m_stepTimer) {
        return {}; // before init(): no GL context yet
    }
    return m_partTimers;
}

} // namespace pfx
