// The renderer's frame: the ordered pass list, the Frame and Lights blocks,
// the lit scene of a view, and the base passes (G-buffer, main: the lit scene
// of the camera; present: exposure and sRGB encoding).

#include "render/Renderer.h"

#include "core/Error.h"
#include "gl/State.h"
#include "render/Lights.h"
#include "render/Presets.h"
#include "scene/MeshGen.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace pfx {
namespace {

constexpr int kViewSlots = 32; // Frame blocks of non-camera views per frame (cube faces)

gl::ProgramDesc phongProgramDesc() {
    gl::ProgramDesc d = LitScene::programDesc("phong", "scene/scene.vert", "scene/phong.frag");
    d.shaded = true;
    return d;
}

gl::ProgramDesc skyProgramDesc() {
    return {"sky", "scene/sky.vert", "scene/sky.frag"};
}

struct PresentProgram {
    gl::ProgramDesc desc{"present", "common/fullscreen.vert", "post/present.frag"};
    gl::TextureUnit scene{desc, "uScene"};
};

/// The uniform blocks every lit program reads, filled by the renderer.
constexpr const char* kRendererBlocks[] = {"Frame", "Lights", "Material"};

double msSince(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

/// The blocks of the library: the renderer's, then every technique's shading options'.
gl::BlockBindings& claimBlocks(gl::BlockBindings& blocks) {
    for (const char* block : kRendererBlocks) {
        blocks.claim(block, "the renderer");
    }
    for (const EffectInfo& info : effectRegistry()) {
        for (const ShadingOption& option : info.shading) {
            for (const std::string& block : option.blocks) {
                blocks.claim(block, info.name);
            }
        }
    }
    return blocks;
}

} // namespace

Renderer::Renderer(gl::Context& context, std::shared_ptr<const gl::ShaderFiles> shaders,
                   StartUp startUp, const ConfigureSettings& configure)
    : m_context(context),
      m_shaders(std::move(shaders), context.info().shaderTarget(), context.programCache()),
      m_settings(std::make_unique<Settings>()),
      // Every uniform block is claimed before the first program is asked for.
      m_scene(context.info(), claimBlocks(m_shaders.blocks()).at("Material"),
              context.textureCache().get()),
      m_lit(m_shaders, {[](int) { return phongProgramDesc(); }},
            {[](int) { return skyProgramDesc(); }}),
      m_profiler(context.info().hasTimerQuery) {
    const auto started = std::chrono::steady_clock::now();
    const gl::BlockBindings& blocks = m_shaders.blocks();
    m_frameBlock = gl::UniformBlock<FrameBlock>(blocks.at("Frame"));
    m_lightsBlock = gl::UniformBlock<LightsBlock>(blocks.at("Lights"));
    const auto align =
        static_cast<std::size_t>(std::max(m_context.info().uniformBufferOffsetAlignment, 16));
    m_viewStride = (sizeof(FrameBlock) + align - 1) / align * align;
    m_viewBlocks =
        gl::Buffer(GL_UNIFORM_BUFFER, m_viewStride * kViewSlots, nullptr, GL_STREAM_DRAW);
    // Fine enough that the per-vertex fisheye bends the horizon smoothly.
    m_skyDome = GpuMesh(meshgen::sphere(1.0f, 96, 48));
    m_emptyVao = gl::VertexArray::create();

    addPass({"main",
             Stage::Main,
             [this] { return !cameraImageMade(); },
             [this](FrameContext& c) { mainPass(c); },
             {},
             {ViewKind::Camera}});
    addPass({"gbuffer", Stage::GBuffer, [this] { return gbufferRead(); },
             [this](FrameContext& c) { gbufferPass(c); }});
    addPass({"present", Stage::Present, [] { return true; },
             [this](FrameContext& c) { presentPass(c); },
             [](glm::ivec2 size) {
                 // One tap of the linear colour (texture(), filtered), sRGB-encoded
                 // into the 8-bit output.
                 return std::vector<FullscreenWork>{{"encode",
                                                     static_cast<double>(size.x) * size.y,
                                                     TexelFormat::Rgba8,
                                                     {{TexelFormat::Rgba16FLinear, 1.0}}}};
             }});
    for (TargetDesc& t : m_targets.targets()) {
        m_inspector.add(std::move(t));
    }

    // Every program the techniques and the base passes hold is started first and finished
    // after (the driver may compile them side by side); a broken shader is reported here.
    m_shaders.beginBatch();
    const auto& registry = effectRegistry();
    for (std::size_t i = 0; i < m_settings->effects.size(); ++i) {
        EffectSetup setup(*this, static_cast<int>(i), registry[i]);
        m_settings->effects[i]->init(setup);
    }
    m_gbufferProgram = &m_shaders.get(GBuffer::programDesc());
    const PresentProgram present;
    m_presentProgram = &m_shaders.get(present.desc);
    m_presentSource = present.scene;
    m_inspector.start(m_shaders, m_context.info());
    if (configure) {
        configure(*m_settings);
    }
    startFramePrograms();
    // The CPU-made maps of the first frame, on threads while the park is built.
    for (auto& e : m_settings->effects) {
        if (e->enabled()) {
            e->startResources();
        }
    }
    if (startUp == StartUp::ProgramsAndPark) {
        // CPU work (and uploads) while the driver's threads compile the batch.
        const auto park = std::chrono::steady_clock::now();
        prepare();
        m_startUpTimes.parkMs = msSince(park);
    }
    m_shaders.endBatch();
    gl::enableSeamlessCubeMaps(m_context.info());
    m_startUpTimes.programsMs = msSince(started);
}

Renderer::~Renderer() = default;

std::vector<gl::ProgramDesc> Renderer::programs() {
    return {phongProgramDesc(), skyProgramDesc(), GBuffer::programDesc(), PresentProgram{}.desc,
            TargetInspector::programDesc()};
}

void Renderer::applyPreset(const Preset& preset) {
    m_settings->applyPreset(preset);
}

void Renderer::addPass(PassDesc desc) {
    const Stage stage = desc.stage;
    const auto pos = std::upper_bound(m_passes.begin(), m_passes.end(), stage,
                                      [](Stage s, const Pass& p) { return s < p.desc.stage; });
    const auto index = static_cast<std::size_t>(pos - m_passes.begin());
    m_profiler.insertPass(index, desc.name, stage);
    m_passes.insert(pos, Pass{std::move(desc)});
}

bool Renderer::cameraImageMade() const {
    return std::any_of(m_passes.begin(), m_passes.end(),
                       [](const Pass& p) { return p.desc.makesCameraImage && p.desc.enabled(); });
}

bool Renderer::gbufferRead() const {
    return std::any_of(m_passes.begin(), m_passes.end(), [](const Pass& p) {
        return p.desc.readsGBuffer && p.desc.enabled() && p.desc.readsGBuffer();
    });
}

void Renderer::updateEnabled() {
    m_enabled = 0;
    for (std::size_t i = 0; i < m_settings->effects.size(); ++i) {
        if (m_settings->effects[i]->enabled()) {
            m_enabled |= 1u << i;
        }
    }
}

void Renderer::startFramePrograms() {
    updateEnabled();
    for (const Pass& pass : m_passes) {
        if (!pass.desc.enabled()) {
            continue;
        }
        for (const ViewKind kind : pass.desc.litViews) {
            SceneView view;
            view.kind = kind;
            m_lit.plan(view, m_enabled);
        }
    }
    if (gbufferRead()) {
        m_lit.planGBuffer(m_enabled);
    }
}

void Renderer::prepare() {
    m_scene.update(m_settings->scene, m_settings->render.vertexCache);
}

void Renderer::setCustomScene(std::unique_ptr<Scene> scene) {
    m_scene.setCustom(std::move(scene), m_settings->render.vertexCache);
}

const Scene& Renderer::scene() {
    prepare();
    return m_scene.scene();
}

const GpuScene& Renderer::gpuScene() {
    prepare();
    return m_scene.gpuScene();
}

glm::mat4 Renderer::projection(glm::ivec2 size) const {
    const float aspect = static_cast<float>(size.x) / static_cast<float>(std::max(size.y, 1));
    return glm::perspective(glm::radians(m_settings->camera.fov), aspect,
                            m_settings->camera.nearPlane, m_settings->camera.farPlane);
}

SceneView Renderer::cameraView(const FrameInput& input) const {
    const Camera camera(input.camera);
    SceneView v;
    v.view = camera.view();
    v.proj = projection(input.size);
    v.eye = camera.position();
    v.size = input.size;
    v.projection = {m_settings->camera.nearPlane, m_settings->camera.farPlane, 0.0f, 0.0f};
    return v;
}

FrameBlock Renderer::frameBlockFor(const SceneView& v) const {
    FrameBlock f;
    f.view = v.view;
    f.proj = v.proj;
    f.viewProj = v.proj * v.view;
    f.invView = glm::inverse(v.view);
    f.invProj = glm::inverse(v.proj);
    f.cameraPos = glm::vec4(v.eye, m_frameData.cameraPos.w);
    f.viewport = {v.size.x, v.size.y, 1.0f / static_cast<float>(std::max(v.size.x, 1)),
                  1.0f / static_cast<float>(std::max(v.size.y, 1))};
    f.projection = v.projection;
    f.misc = m_frameData.misc;
    f.misc.w = v.camera() ? 0.0f : 1.0f;
    return f;
}

void Renderer::updateUniforms(const FrameInput& input, const SceneView& camera) {
    m_frameData.cameraPos.w = static_cast<float>(input.time);
    m_frameData.misc = {input.dt, static_cast<float>(m_profiler.frameIndex()),
                        m_settings->render.exposure, 0.0f}; // w: 0 for the camera view
    m_frameData = frameBlockFor(camera);
    for (const auto& [owner, adjust] : m_cameraAdjusts) {
        if ((m_enabled >> owner & 1u) != 0) {
            adjust(m_frameData);
        }
    }
    m_frameBlock.upload(m_frameData);
    m_lightsData = packLights(m_settings->light, m_scene.scene().layout);
    m_lightsBlock.uploadIfChanged(m_lightsData);
}

void Renderer::render(const FrameInput& input) {
    if (input.size.x <= 0 || input.size.y <= 0) {
        return; // minimised: nothing to draw, nothing to resize
    }
    const gl::GlInfo& info = m_context.info();
    gl::checkTargetSize(info, input.size, "frame size");
    const auto start = std::chrono::steady_clock::now();
    prepare();
    if (input.size != m_targets.size) {
        m_targets.resize(input.size);
        for (auto& e : m_settings->effects) {
            e->resize(input.size);
        }
    }
    updateEnabled();
    for (std::size_t i = 0; i < m_settings->effects.size(); ++i) {
        if ((m_enabled >> i & 1u) != 0) {
            m_settings->effects[i]->beginFrame(m_scene.scene());
        }
    }
    m_replacementCount = m_lit.replacements(m_enabled, m_replacements);
    SceneView camera = cameraView(input);
    updateUniforms(input, camera);
    camera.proj = m_frameData.proj; // as the techniques adjusted it
    camera.projection = m_frameData.projection;
    m_targets.presentSource = &m_targets.color;
    m_viewSlot = 0;
    // A fresh store for this frame's view blocks: the last frame's may still be read.
    m_viewBlocks.respecify(m_viewBlocks.size(), nullptr);
    m_frameBlock.bind();
    m_lightsBlock.bind();

    FrameContext ctx{*this,
                     input,
                     m_frameData,
                     m_lightsData,
                     camera,
                     m_scene.scene(),
                     m_scene.gpuScene(),
                     m_targets,
                     m_settings->render,
                     info,
                     {m_replacements.data(), m_replacementCount},
                     {}};
    for (std::size_t i = 0; i < m_passes.size(); ++i) {
        const PassDesc& pass = m_passes[i].desc;
        const bool runs = pass.enabled();
        if (runs) {
            gl::resetPassState(info, input.size);
        }
        m_profiler.beginPass(i, runs);
        if (!runs) {
            continue;
        }
        m_running = &pass;
        try {
            pass.run(ctx);
        } catch (...) {
            // A pass that refuses bad input (a missing model file) must leave
            // the renderer usable: close its timer, drop its framebuffer.
            m_profiler.endPass(i);
            m_running = nullptr;
            gl::Framebuffer::bindDefault();
            throw;
        }
        m_running = nullptr;
        m_profiler.endPass(i);
    }
    gl::Framebuffer::bindDefault();
    if (!m_storedAgain) { // the programs' binaries after their first draws
        m_shaders.storeAgainIfChanged();
        m_storedAgain = true;
    }
    m_profiler.endFrame(m_enabled, ctx.draws, msSince(start));
}

void Renderer::drawLitScene(FrameContext& ctx, const SceneView& view) {
    if (m_running == nullptr || std::find(m_running->litViews.begin(), m_running->litViews.end(),
                                          view.kind) == m_running->litViews.end()) {
        throw RuntimeError("internal error: pass '" +
                           (m_running != nullptr ? m_running->name : std::string("none")) +
                           "' draws a lit scene view its PassDesc::litViews does not list");
    }
    const gl::GlInfo& info = m_context.info();
    if (!view.camera()) {
        if (m_viewSlot >= kViewSlots) {
            throw RuntimeError("internal error: more than 32 scene views in one frame");
        }
        const FrameBlock block = frameBlockFor(view);
        const std::size_t offset = static_cast<std::size_t>(m_viewSlot++) * m_viewStride;
        m_viewBlocks.update(offset, sizeof(FrameBlock), &block);
        m_viewBlocks.bindRange(m_frameBlock.binding(), offset, sizeof(FrameBlock));
    }
    gl::setWireframe(info, m_settings->render.wireframe);
    gl::setClipDistance(info, true); // the fisheye's cut behind the camera (projection.glsl)
    m_scene.surfaces().bind(LitScene::surfacesUnit());
    m_lit.draw(ctx, view, m_lit.plan(view, m_enabled), m_skyDome);
    gl::setClipDistance(info, false);
    if (!view.camera()) {
        m_frameBlock.bind();
    }
}

void Renderer::gbufferPass(FrameContext& ctx) {
    const gl::GlInfo& info = m_context.info();
    m_targets.gbuffer.bindCleared(ctx.targets.size, ctx.camera.projection.y);
    gl::setClipDistance(info, true);
    gl::setSrgbWrites(info, true); // the diffuse target is sRGB: encode what is written to it
    m_scene.surfaces().bind(LitScene::surfacesUnit());
    m_lit.drawGBuffer(ctx, m_lit.planGBuffer(m_enabled), *m_gbufferProgram);
    gl::setSrgbWrites(info, false);
    gl::setClipDistance(info, false);
}

void Renderer::mainPass(FrameContext& ctx) {
    ctx.targets.sceneFbo.bindWithViewport(ctx.targets.size);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    drawLitScene(ctx, ctx.camera);
}

void Renderer::presentPass(FrameContext& ctx) {
    ctx.targets.outputFbo.bindWithViewport(ctx.targets.size);
    glDisable(GL_DEPTH_TEST);
    m_presentProgram->use();
    ctx.targets.presentSource->bind(m_presentSource);
    ctx.drawFullscreen();
}

void Renderer::blitOutputToDefault(glm::ivec2 windowSize) const {
    if (m_targets.size.x <= 0) {
        return;
    }
    m_targets.outputFbo.blitToDefault(m_targets.size, windowSize);
}

Image Renderer::readOutput() const {
    if (m_targets.size.x <= 0) {
        throw RuntimeError("internal error: readOutput() before the first frame");
    }
    Image img(m_targets.size.x, m_targets.size.y, 4);
    m_targets.outputFbo.readPixels(m_targets.size, img.pixels.data());
    flipRows(img);
    return img;
}

std::vector<std::pair<std::string, std::vector<FullscreenWork>>> Renderer::fullscreenWork() const {
    std::vector<std::pair<std::string, std::vector<FullscreenWork>>> out;
    const std::vector<PassStats>& stats = m_profiler.passStats();
    for (std::size_t i = 0; i < m_passes.size(); ++i) {
        const PassDesc& d = m_passes[i].desc;
        if (d.work && stats[i].ranLastFrame) {
            out.emplace_back(d.name, d.work(m_targets.size));
        }
    }
    return out;
}

std::vector<std::pair<std::string, double>> Renderer::stats() const {
    std::vector<std::pair<std::string, double>> out;
    for (const Stat& s : m_stats) {
        if ((m_enabled >> s.owner & 1u) != 0) {
            out.emplace_back(s.name, s.value());
        }
    }
    return out;
}

} // namespace pfx
