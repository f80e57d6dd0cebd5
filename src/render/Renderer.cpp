// The renderer's frame: uniforms, the ordered pass list, the shared targets,
// the base passes (main: Phong park + sky dome; present: sRGB encode), and
// the views of named targets for the buffers panel and --dump-targets.

#include "render/Renderer.h"

#include "core/Error.h"
#include "gl/ShaderError.h"
#include "render/Presets.h"
#include "render/TextureUnits.h"
#include "scene/MeshGen.h"
#include "scene/Park.h"

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>

namespace pfx {
namespace {

gl::ProgramDesc gbufferProgramDesc() {
    return {"gbuffer", "scene/scene.vert", "scene/gbuffer.frag", {"GBUFFER"},
            {{"uSurfaces", kUnitSurfaces}}, {}};
}
gl::ProgramDesc skyProgramDesc() {
    return {"sky", "scene/sky.vert", "scene/sky.frag", {}, {}, {}};
}
gl::ProgramDesc presentProgramDesc() {
    return {"present", "common/fullscreen.vert", "post/present.frag", {}, {{"uScene", kUnitSource}},
            {}};
}

enum ViewSlot { kViewKind, kViewLayer, kViewChannels, kViewRange, kViewSrgb };
gl::ProgramDesc targetViewProgramDesc() {
    return {"target-view",
            "common/fullscreen.vert",
            "post/targetview.frag",
            {},
            {{"uSource2D", kUnitSource},
             {"uSourceArray", kUnitViewArray},
             {"uSourceCube", kUnitViewCube}},
            {"uKind", "uLayer", "uChannels", "uRange", "uSrgb"}};
}

constexpr GLuint kSamplerUnitsReset = 16; // units a pass may have bound a Sampler object to

/// Baseline GL state every pass starts from.
void resetState(glm::ivec2 size) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glDisable(GL_BLEND);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_CLIP_DISTANCE0);
    glDisable(GL_FRAMEBUFFER_SRGB);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    for (GLuint unit = 0; unit < kSamplerUnitsReset; ++unit) {
        gl::Sampler::unbind(unit);
    }
    glViewport(0, 0, size.x, size.y);
}

int layerCount(const gl::Texture& t) {
    if (t.target() == GL_TEXTURE_CUBE_MAP) {
        return 6;
    }
    return t.target() == GL_TEXTURE_2D_ARRAY ? t.layers() : 1;
}

} // namespace

constexpr int kViewSlots = 32; // Frame blocks of non-camera views per frame (cube faces)

std::vector<std::pair<std::string, int>> Renderer::sceneSamplers() {
    return {{"uSurfaces", kUnitSurfaces},
            {"uAmbientOcclusion", kUnitAmbientOcclusion},
            {"uSpotDepth", kUnitShadowSpotDepth},
            {"uSpotCompare", kUnitShadowSpotCompare},
            {"uSpotMoments", kUnitShadowSpotMoments},
            {"uSunCompare", kUnitShadowSunCompare},
            {"uSunMoments", kUnitShadowSunMoments}};
}

gl::ProgramDesc Renderer::sceneProgramDesc(const std::vector<std::string>& defines) {
    return {"phong", "scene/scene.vert", "scene/phong.frag", defines, sceneSamplers(), {}};
}

void FrameContext::drawScene(const DrawFilter& filter) {
    draws += gpuScene.draw(filter, renderer.meshReplacements());
}

ViewSelection FrameContext::viewSelection(const SceneView& view) const {
    const RenderSettings& settings = renderer.settings().render;
    ViewSelection v;
    if (!view.lens()) {
        const glm::mat4 viewProj = view.proj * view.view;
        if (settings.culling) {
            v.frustum = Frustum::fromViewProj(viewProj);
        }
        if (settings.lod) {
            v.lod = LodView::fromViewProj(viewProj, view.size);
        }
        return v;
    }
    // A lens, not a frustum (common/projection.glsl): image radius a sin(theta / 2) in
    // half shorter sides, so a / 2 of those a radian at the centre (a shorter / 4 pixels).
    const float a = std::max(view.projection.z, 1e-6f);
    const glm::vec2 size = glm::max(glm::vec2(view.size), glm::vec2(1.0f));
    const glm::vec3 axis =
        glm::normalize(-glm::vec3(view.view[0][2], view.view[1][2], view.view[2][2]));
    if (settings.culling) {
        // The cone of the largest angle the viewport shows, as the lens's clip distance
        // cuts it.
        const float corner = glm::length(size) / std::min(size.x, size.y);
        const float thetaMax =
            std::min(2.0f * std::asin(std::min(1.0f, corner / a)), glm::radians(175.0f));
        v.frustum = Frustum::cone(view.eye, axis, thetaMax, view.projection.y);
    }
    if (settings.lod) {
        v.lod = LodView::lens(view.eye, axis, a * std::min(size.x, size.y) / 4.0f);
    }
    return v;
}

ViewSelection FrameContext::viewSelection(const glm::mat4& viewProj, glm::ivec2 size) const {
    const RenderSettings& settings = renderer.settings().render;
    ViewSelection v;
    if (settings.culling) {
        v.frustum = Frustum::fromViewProj(viewProj);
    }
    if (settings.lod) {
        v.lod = LodView::fromViewProj(viewProj, size);
    }
    return v;
}

void FrameContext::drawLitScene(const SceneView& view) { renderer.drawLitScene(*this, view); }

void FrameContext::drawSky() {
    renderer.activeSkyProgram().use();
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    glDisable(GL_CULL_FACE); // seen from inside
    renderer.skyDome().draw();
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    ++draws.calls;
}

void FrameContext::drawFullscreen() {
    renderer.emptyVao().bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    ++draws.calls;
}

void FrameContext::drawQuad() {
    renderer.emptyVao().bind();
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    ++draws.calls;
}

Renderer::Renderer(gl::Context& context, std::shared_ptr<const gl::ShaderFiles> shaders,
                   StartUp startUp, const ConfigureSettings& configure)
    : m_context(context), m_shaders(std::move(shaders)),
      m_settings(std::make_unique<Settings>()), m_frameBlock(gl::kFrameBlock),
      m_lightsBlock(gl::kLightsBlock) {
    const auto started = std::chrono::steady_clock::now();
    const auto msSince = [](std::chrono::steady_clock::time_point t) {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t)
            .count();
    };
    const auto align =
        static_cast<std::size_t>(std::max(m_context.info().uniformBufferOffsetAlignment, 16));
    m_viewStride = (sizeof(FrameBlock) + align - 1) / align * align;
    m_viewBlocks = gl::Buffer(GL_UNIFORM_BUFFER, m_viewStride * kViewSlots, nullptr, GL_STREAM_DRAW);
    // Fine enough that the per-vertex fisheye bends the horizon smoothly.
    m_skyDome = GpuMesh(meshgen::sphere(1.0f, 96, 48));
    m_emptyVao = gl::VertexArray::create();
    m_viewFbo = gl::Framebuffer::create("target view");

    addPass({"main", Stage::Main,
             [this] {
                 return std::none_of(m_enabled.begin(), m_enabled.end(),
                                     [](const Effect* e) { return e->replacesMainPass(); });
             },
             [this](FrameContext& c) { mainPass(c); }});
    addPass({"gbuffer", Stage::GBuffer,
             [this] {
                 return std::any_of(m_enabled.begin(), m_enabled.end(),
                                    [](const Effect* e) { return e->needsGBuffer(); });
             },
             [this](FrameContext& c) { gbufferPass(c); }});
    addPass({"present", Stage::Present, [] { return true; },
             [this](FrameContext& c) { presentPass(c); },
             [](glm::ivec2 size) {
                 // One tap of the linear colour (texture(), filtered), sRGB-encoded
                 // into the 8-bit output.
                 return std::vector<FullscreenWork>{{"encode", static_cast<double>(size.x) * size.y,
                                                     TexelFormat::Rgba8,
                                                     {{TexelFormat::Rgba16FLinear, 1.0}}}};
             }});
    m_targetDescs.push_back({"scene.color", [this] { return &m_targets.color; }, {0.0f, 1.0f},
                             TargetChannels::Rgb, true, "linear HDR scene colour (RGBA16F)"});
    m_targetDescs.push_back({"scene.depth", [this] { return &m_targets.depth; }, {0.9f, 1.0f},
                             TargetChannels::R, false,
                             "window-space depth of the main pass, 0.9..1 shown"});
    m_targetDescs.push_back({"output", [this] { return &m_targets.output; }, {0.0f, 1.0f},
                             TargetChannels::Rgb, false, "final image (sRGB, RGBA8)"});
    const GBuffer& g = m_targets.gbuffer;
    m_targetDescs.push_back({"gbuffer.distance", [&g] { return &g.distance; }, {0.0f, 100.0f},
                             TargetChannels::R, false,
                             "distance from the camera, 0..100 m shown (R32F)"});
    m_targetDescs.push_back({"gbuffer.planar", [&g] { return &g.planar; }, {0.0f, 100.0f},
                             TargetChannels::R, false,
                             "planar depth -z, 0..100 m shown (R32F, filtered linearly)"});
    m_targetDescs.push_back({"gbuffer.diffuse", [&g] { return &g.diffuse; }, {0.0f, 1.0f},
                             TargetChannels::Rgb, false, "diffuse colour"});
    m_targetDescs.push_back({"gbuffer.normal", [&g] { return &g.normal; }, {-1.0f, 1.0f},
                             TargetChannels::Rgb, false, "view-space normal, -1..1 shown"});
    m_targetDescs.push_back({"gbuffer.tangent", [&g] { return &g.tangent; }, {-1.0f, 1.0f},
                             TargetChannels::Rgb, false, "view-space tangent, -1..1 shown"});

    EffectSetup setup{m_shaders, m_context.info(), *m_settings,
                      [this](PassDesc d) { addPass(std::move(d)); },
                      [this](TargetDesc d) { m_targetDescs.push_back(std::move(d)); }};
    // Every program the effects and the base passes hold is started first and finished
    // after (the driver may compile them side by side); a broken shader is reported here.
    m_shaders.beginBatch();
    for (auto& e : m_settings->effects) {
        e->init(setup);
    }
    m_sceneProgram = &m_sceneVariants.get(m_shaders, nullptr, sceneProgramDesc);
    m_gbufferProgram = &m_shaders.get(gbufferProgramDesc());
    m_skyProgram = &m_shaders.get(skyProgramDesc());
    m_presentProgram = &m_shaders.get(presentProgramDesc());
    m_viewProgram = &m_shaders.get(targetViewProgramDesc());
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
        rebuildSceneIfNeeded();
        m_startUpTimes.parkMs = msSince(park);
    }
    m_shaders.endBatch();
    // Cube maps filter across face edges (OpenGL 3.3 clamps at each face otherwise).
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    m_viewSampler = gl::Sampler::create(GL_NEAREST, GL_NEAREST, GL_CLAMP_TO_EDGE);
    m_viewSampler.setDepthCompare(false);
    m_startUpTimes.programsMs = msSince(started);
}

Renderer::~Renderer() = default;

std::vector<gl::ProgramDesc> Renderer::programVariants() {
    return {sceneProgramDesc(), gbufferProgramDesc(), skyProgramDesc(), presentProgramDesc(),
            targetViewProgramDesc()};
}

void Renderer::addPass(PassDesc desc) {
    const Stage stage = desc.stage;
    const auto pos = std::upper_bound(m_passes.begin(), m_passes.end(), stage,
                                      [](Stage s, const Pass& p) { return s < p.desc.stage; });
    const auto index = pos - m_passes.begin();
    PassStats stats{desc.name, stage, false, std::nullopt};
    auto timer = std::make_unique<gl::GpuTimer>(gl::GpuTimer::Kind::Pass,
                                                m_context.info().hasTimerQuery);
    timer->keepSamples(m_keptSamples);
    m_passes.insert(pos, Pass{std::move(desc), std::move(timer)});
    m_passStats.insert(m_passStats.begin() + index, std::move(stats));
}

void Renderer::rebuildSceneIfNeeded() {
    const SceneSettings& s = m_settings->scene;
    if (s.textureSide() != m_surfaceSide) {
        m_surfaces = makeSurfaceTextures(s.textureSide(), m_context.info());
        m_surfaceSide = s.textureSide();
        m_surfaceAnisotropy = 0.0f;
    }
    const float anisotropy = s.maxAnisotropy(m_context.info().softwareRenderer());
    if (m_context.info().hasAnisotropy && anisotropy != m_surfaceAnisotropy) {
        m_surfaces.setMaxAnisotropy(anisotropy);
        m_surfaceAnisotropy = anisotropy;
    }
    const bool vertexCache = m_settings->render.vertexCache;
    if (m_customScene || (m_scene && s.seed == m_builtScene.seed &&
                          s.trees == m_builtScene.trees && s.bushes == m_builtScene.bushes)) {
        if (m_gpuScene && m_gpuScene->vertexCache() != vertexCache) { // the same scene re-uploaded
            m_gpuScene.reset();
            m_gpuScene = std::make_unique<GpuScene>(*m_scene, m_context.info(), vertexCache);
        }
        return;
    }
    ParkOptions options;
    options.seed = static_cast<std::uint32_t>(s.seed);
    options.trees = s.trees;
    options.bushes = s.bushes;
    m_gpuScene.reset();
    m_scene = std::make_unique<Scene>(buildPark(options));
    m_gpuScene = std::make_unique<GpuScene>(*m_scene, m_context.info(), vertexCache);
    m_builtScene = s;
    ++m_parksBuilt;
}

void Renderer::prepare() { rebuildSceneIfNeeded(); }

void Renderer::setCustomScene(std::unique_ptr<Scene> scene) {
    m_gpuScene.reset();
    m_scene = std::move(scene);
    m_scene->computeBounds();
    m_gpuScene = std::make_unique<GpuScene>(*m_scene, m_context.info(),
                                            m_settings->render.vertexCache);
    m_customScene = true;
}

const Scene& Renderer::scene() {
    rebuildSceneIfNeeded();
    return *m_scene;
}

const GpuScene& Renderer::gpuScene() {
    rebuildSceneIfNeeded();
    return *m_gpuScene;
}

void Renderer::resizeTargets(glm::ivec2 size) {
    SharedTargets& t = m_targets;
    t.size = glm::ivec2(0); // until every target is complete
    t.color = gl::Texture2D(size, GL_RGBA16F);
    t.depth = gl::Texture2D(size, GL_DEPTH_COMPONENT24);
    t.sceneFbo = gl::Framebuffer::create("scene");
    t.sceneFbo.attachColor(0, t.color);
    t.sceneFbo.attachDepth(t.depth);
    t.sceneFbo.setDrawBuffers(1);
    t.sceneFbo.check();
    t.output = gl::Texture2D(size, GL_RGBA8);
    t.outputFbo = gl::Framebuffer::create("output");
    t.outputFbo.attachColor(0, t.output);
    t.outputFbo.setDrawBuffers(1);
    t.outputFbo.check();
    if (t.gbuffer.distance.id() != 0) {
        allocateGBuffer(size); // re-made at the new size once it is in use
    }
    t.size = size;
    for (auto& e : m_settings->effects) {
        e->resize(size);
    }
}

glm::mat4 Renderer::projection(glm::ivec2 size) const {
    const float aspect = static_cast<float>(size.x) / static_cast<float>(std::max(size.y, 1));
    return glm::perspective(glm::radians(m_settings->camera.fov), aspect,
                            m_settings->camera.nearPlane, m_settings->camera.farPlane);
}

SceneView Renderer::cameraView(const FrameInput& input) const {
    const Camera camera(input.camera);
    SceneView v;
    v.kind = SceneView::Kind::Camera;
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
    f.misc.w = v.kind == SceneView::Kind::Camera ? 0.0f : 1.0f;
    return f;
}

void Renderer::updateUniforms(const FrameInput& input, const SceneView& camera) {
    m_frameData.cameraPos.w = static_cast<float>(input.time);
    m_frameData.misc = {input.dt, static_cast<float>(m_frameStats.frameIndex),
                        m_settings->render.exposure, 0.0f}; // w: 0 for the camera view
    m_frameData = frameBlockFor(camera);
    for (const Effect* e : m_enabled) {
        e->adjustCamera(m_frameData, input.size);
    }
    m_frameBlock.upload(m_frameData);

    const LightSettings& ls = m_settings->light;
    const ParkLayout& layout = m_scene->layout;
    LightsBlock& l = m_lightsData;
    l = LightsBlock{};
    l.ambient = glm::vec4(ls.ambient, 0.0f);
    const glm::vec3 sunDir = glm::length(ls.sunDirection) > 1e-6f ? glm::normalize(ls.sunDirection)
                                                                   : glm::vec3(0, 1, 0);
    l.sunDirection = glm::vec4(sunDir, ls.sun ? 1.0f : 0.0f);
    l.sunColor = glm::vec4(ls.sunColor, 0.0f);
    l.spotPosition = glm::vec4(layout.spotPosition, ls.spot ? 1.0f : 0.0f);
    const float outer = glm::radians(ls.spotAngle);
    const float inner = glm::radians(std::max(ls.spotAngle - ls.spotSoftness, 0.0f));
    l.spotDirection = glm::vec4(layout.spotDirection, std::cos(outer));
    l.spotColor = glm::vec4(ls.spotColor * ls.spotIntensity, std::cos(inner));
    l.spotRange = {ls.spotRange, 0, 0, 0};
    int n = 0;
    if (ls.intensity > 0.0f) {
        l.pointPosition[n] = glm::vec4(ls.position, 0.0f);
        l.pointColor[n] = glm::vec4(ls.color * ls.intensity, 0.0f);
        ++n;
    }
    if (ls.lamps) {
        for (const glm::vec3& p : layout.lampLights) {
            if (n == kMaxPointLights) {
                break;
            }
            l.pointPosition[n] = glm::vec4(p, ls.lampRange);
            l.pointColor[n] = glm::vec4(ls.lampColor * ls.lampIntensity, 0.0f);
            ++n;
        }
    }
    l.counts = {n, 0, 0, 0};
    if (ls.sky == 0) {
        l.skyZenith = {0.16f, 0.34f, 0.75f, 0};
        l.skyHorizon = {0.62f, 0.75f, 0.9f, 0};
        l.skyGround = {0.28f, 0.3f, 0.28f, 0};
        l.skySun = {1.0f, 0.9f, 0.7f, 0};
    } else {
        l.skyZenith = {0.05f, 0.07f, 0.2f, 0};
        l.skyHorizon = {0.8f, 0.42f, 0.22f, 0};
        l.skyGround = {0.07f, 0.06f, 0.06f, 0};
        l.skySun = {1.0f, 0.45f, 0.15f, 0};
    }
    l.emission = {ls.lamps ? 1.0f : 0.15f, 0.0f, 0.0f, 0.0f};
    m_lightsBlock.upload(l);
}

void Renderer::render(const FrameInput& input) {
    if (input.size.x <= 0 || input.size.y <= 0) {
        return; // minimised: nothing to draw, nothing to resize
    }
    gl::checkTargetSize(m_context.info(), input.size, "frame size");
    const auto start = std::chrono::steady_clock::now();
    rebuildSceneIfNeeded();
    if (input.size != m_targets.size) {
        resizeTargets(input.size);
    }
    m_enabled.clear();
    m_ownedTags = 0;
    m_replacementCount = 0;
    for (auto& e : m_settings->effects) {
        if (e->enabled()) {
            m_enabled.push_back(e.get());
            m_ownedTags |= e->ownedTags();
        }
    }
    for (Effect* e : m_enabled) {
        e->beginFrame(*m_scene);
        MeshReplacement replacement;
        if (e->replacesOwnedMesh(replacement)) {
            if (m_replacementCount == m_replacements.size()) {
                throw RuntimeError("internal error: more than " +
                                   std::to_string(m_replacements.size()) +
                                   " effects replace their meshes (" + std::string(e->name()) +
                                   ")");
            }
            m_replacements[m_replacementCount++] = replacement;
        }
    }
    SceneView camera = cameraView(input);
    updateUniforms(input, camera);
    camera.proj = m_frameData.proj; // as the effects adjusted it
    camera.projection = m_frameData.projection;
    m_targets.presentSource = &m_targets.color;
    m_viewSlot = 0;
    // A fresh store for this frame's view blocks: the last frame's may still be read.
    m_viewBlocks.respecify(m_viewBlocks.size(), nullptr);
    m_frameBlock.bind();
    m_lightsBlock.bind();
    m_surfaces.bind(kUnitSurfaces);

    FrameContext ctx{*this,     input,     m_frameData, camera, *m_scene,
                     *m_gpuScene, m_targets, m_shaders,   {}};
    for (std::size_t i = 0; i < m_passes.size(); ++i) {
        Pass& pass = m_passes[i];
        PassStats& stats = m_passStats[i];
        pass.timer->poll();
        stats.gpuMs = pass.timer->lastMs();
        stats.ranLastFrame = pass.desc.enabled();
        if (!stats.ranLastFrame) {
            continue;
        }
        resetState(input.size);
        pass.timer->begin();
        try {
            pass.desc.run(ctx);
        } catch (...) {
            // A pass that refuses bad input (a missing model file) must leave
            // the renderer usable: close its timer, drop its framebuffer.
            pass.timer->end();
            gl::Framebuffer::bindDefault();
            throw;
        }
        pass.timer->end();
    }
    gl::Framebuffer::bindDefault();
    for (Effect* e : m_enabled) {
        for (const PartTimer& part : e->partTimers()) {
            part.timer->poll();
        }
    }
    m_frameStats.drawCalls = ctx.draws.calls;
    m_frameStats.instancesDrawn = ctx.draws.instances;
    m_frameStats.instancesCulled = ctx.draws.culled;
    m_frameStats.triangles = ctx.draws.triangles;
    m_frameStats.cpuMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    ++m_frameStats.frameIndex;
}

void Renderer::drawLitScene(FrameContext& ctx, const SceneView& view) {
    const bool camera = view.kind == SceneView::Kind::Camera;
    if (!camera) {
        if (m_viewSlot >= kViewSlots) {
            throw RuntimeError("internal error: more than 32 scene views in one frame");
        }
        const FrameBlock block = frameBlockFor(view);
        const std::size_t offset = static_cast<std::size_t>(m_viewSlot++) * m_viewStride;
        m_viewBlocks.update(offset, sizeof(FrameBlock), &block);
        m_viewBlocks.bindRange(gl::kFrameBlock, offset, sizeof(FrameBlock));
    }
    if (m_settings->render.wireframe) {
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    }
    glEnable(GL_CLIP_DISTANCE0); // the fisheye's cut behind the camera (projection.glsl)
    SceneShading shading;
    for (const Effect* e : m_enabled) {
        e->shadeScene(shading, view);
    }
    const gl::Program* program = nullptr;
    for (Effect* e : m_enabled) {
        if (program == nullptr) {
            program = e->sceneProgram(shading);
        }
    }
    (program != nullptr ? *program : sceneProgramFor(shading)).use();
    for (const Effect* e : m_enabled) {
        e->bindShading(view);
    }
    ctx.shading = &shading;
    DrawFilter filter;
    filter.exclude = m_ownedTags | view.exclude;
    filter.fineMeshes = view.lens();
    const ViewSelection selection = ctx.viewSelection(view);
    ctx.drawScene(filter.within(selection));
    for (Effect* e : m_enabled) {
        e->drawInScene(ctx, view);
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    ctx.drawSky();
    for (Effect* e : m_enabled) {
        e->drawTransparent(ctx, view);
    }
    ctx.shading = nullptr;
    glDisable(GL_CLIP_DISTANCE0);
    if (!camera) {
        m_frameBlock.bind();
    }
}

void Renderer::allocateGBuffer(glm::ivec2 size) {
    GBuffer& g = m_targets.gbuffer;
    g.distance = gl::Texture2D(size, GL_R32F);
    g.distance.setFilter(GL_NEAREST, GL_NEAREST);
    g.planar = gl::Texture2D(size, GL_R32F); // linear: SSAO reads heights between pixels
    g.diffuse = gl::Texture2D(size, GL_SRGB8_ALPHA8);
    g.normal = gl::Texture2D(size, GL_RGBA16F);
    g.normal.setFilter(GL_NEAREST, GL_NEAREST);
    g.tangent = gl::Texture2D(size, GL_RGBA16F);
    g.tangent.setFilter(GL_NEAREST, GL_NEAREST);
    g.zbuffer = gl::Texture2D(size, GL_DEPTH_COMPONENT24);
    g.fbo = gl::Framebuffer::create("G-buffer");
    g.fbo.attachColor(0, g.distance);
    g.fbo.attachColor(1, g.diffuse);
    g.fbo.attachColor(2, g.normal);
    g.fbo.attachColor(3, g.tangent);
    g.fbo.attachColor(4, g.planar);
    g.fbo.attachDepth(g.zbuffer);
    g.fbo.setDrawBuffers(5);
    g.fbo.check();
}

void Renderer::gbufferPass(FrameContext& ctx) {
    GBuffer& g = ctx.targets.gbuffer;
    if (g.distance.size() != ctx.targets.size || g.distance.id() == 0) {
        allocateGBuffer(ctx.targets.size);
    }
    g.fbo.bindWithViewport(ctx.targets.size);
    const float far = ctx.camera.projection.y;
    const float farDepth[4] = {far, 0.0f, 0.0f, 0.0f}; // the sky: as far as the far plane
    const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    glClearBufferfv(GL_COLOR, 0, farDepth);
    glClearBufferfv(GL_COLOR, 1, zero);
    glClearBufferfv(GL_COLOR, 2, zero);
    glClearBufferfv(GL_COLOR, 3, zero);
    glClearBufferfv(GL_COLOR, 4, farDepth);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_CLIP_DISTANCE0);
    glEnable(GL_FRAMEBUFFER_SRGB); // the diffuse target is sRGB: encode what is written to it
    DrawFilter filter;
    for (Effect* e : m_enabled) {
        if (e->ownedTags() != 0 && e->drawInGBuffer(ctx)) {
            filter.exclude |= e->ownedTags();
        }
    }
    m_gbufferProgram->use();
    filter.fineMeshes = ctx.camera.lens();
    const ViewSelection selection = ctx.viewSelection(ctx.camera);
    ctx.drawScene(filter.within(selection));
    glDisable(GL_FRAMEBUFFER_SRGB);
    glDisable(GL_CLIP_DISTANCE0);
}

const gl::Program& Renderer::sceneProgramFor(const SceneShading& shading) {
    return m_sceneVariants.get(m_shaders, &shading, sceneProgramDesc);
}

void Renderer::startFramePrograms() {
    std::vector<Effect*> enabled;
    for (auto& e : m_settings->effects) {
        if (e->enabled()) {
            enabled.push_back(e.get());
        }
    }
    std::vector<SceneView> views;
    if (std::none_of(enabled.begin(), enabled.end(),
                     [](const Effect* e) { return e->replacesMainPass(); })) {
        views.emplace_back(); // the camera's
    }
    for (const Effect* e : enabled) {
        e->sceneViews(views);
    }
    for (const SceneView& view : views) {
        SceneShading shading; // as mainPass and the cube faces make it
        for (const Effect* e : enabled) {
            e->shadeScene(shading, view);
        }
        bool replaced = false;
        for (Effect* e : enabled) {
            replaced = e->startScenePrograms(shading) || replaced;
        }
        if (!replaced) {
            sceneProgramFor(shading);
        }
    }
    if (std::any_of(enabled.begin(), enabled.end(),
                    [](const Effect* e) { return e->needsGBuffer(); })) {
        for (Effect* e : enabled) {
            e->startGBufferPrograms();
        }
    }
}

const gl::Program& Renderer::activeSkyProgram() const {
    for (Effect* e : m_enabled) {
        if (const gl::Program* p = e->skyProgram()) {
            return *p;
        }
    }
    return *m_skyProgram;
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
    ctx.targets.presentSource->bind(kUnitSource);
    ctx.drawFullscreen();
}

void Renderer::blitOutputToDefault(glm::ivec2 windowSize) const {
    if (m_targets.size.x <= 0) {
        return;
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_targets.outputFbo.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, m_targets.size.x, m_targets.size.y, 0, 0, windowSize.x, windowSize.y,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    gl::Framebuffer::bindDefault();
}

Image Renderer::readOutput() const {
    if (m_targets.size.x <= 0) {
        throw RuntimeError("internal error: readOutput() before the first frame");
    }
    Image img(m_targets.size.x, m_targets.size.y, 4);
    m_targets.outputFbo.bind();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    glReadPixels(0, 0, img.width, img.height, GL_RGBA, GL_UNSIGNED_BYTE, img.pixels.data());
    gl::Framebuffer::bindDefault();
    flipRows(img);
    return img;
}

std::vector<std::pair<std::string, std::vector<FullscreenWork>>> Renderer::fullscreenWork() const {
    std::vector<std::pair<std::string, std::vector<FullscreenWork>>> out;
    for (std::size_t i = 0; i < m_passes.size(); ++i) {
        const PassDesc& d = m_passes[i].desc;
        if (d.work && m_passStats[i].ranLastFrame) {
            out.emplace_back(d.name, d.work(m_targets.size));
        }
    }
    return out;
}

std::vector<std::pair<std::string, std::vector<double>>> Renderer::takeTimerSamples() {
    std::vector<std::pair<std::string, std::vector<double>>> out;
    for (Pass& p : m_passes) {
        p.timer->poll();
        out.emplace_back(p.desc.name, p.timer->takeSamples());
    }
    return out;
}

void Renderer::keepTimerSamples(std::size_t count) {
    m_keptSamples = count;
    for (Pass& p : m_passes) {
        p.timer->keepSamples(count);
    }
    for (auto& e : m_settings->effects) {
        for (const PartTimer& part : e->partTimers()) {
            part.timer->keepSamples(count);
        }
    }
}

void Renderer::finishTimers() {
    glFinish();
    for (Pass& p : m_passes) {
        p.timer->finish();
    }
    for (auto& e : m_settings->effects) {
        for (const PartTimer& part : e->partTimers()) {
            part.timer->finish();
        }
    }
}

std::vector<std::pair<std::string, std::vector<double>>> Renderer::takePartSamples() {
    std::vector<std::pair<std::string, std::vector<double>>> out;
    for (auto& e : m_settings->effects) {
        for (const auto& [name, timer] : e->partTimers()) {
            timer->poll();
            out.emplace_back(name, timer->takeSamples());
        }
    }
    return out;
}

std::vector<PassStats> Renderer::partStats() const {
    std::vector<PassStats> out;
    for (Effect* e : m_enabled) {
        for (const auto& [name, timer] : e->partTimers()) {
            out.push_back({name, Stage::Main, true, timer->lastMs()});
        }
    }
    return out;
}

const TargetDesc* Renderer::findTarget(const std::string& name) const {
    for (const TargetDesc& t : m_targetDescs) {
        if (t.name == name) {
            return &t;
        }
    }
    return nullptr;
}

void Renderer::viewTargetInto(const TargetDesc& desc, int layer, gl::Texture2D& dst) {
    const gl::Texture* src = desc.texture();
    if (src == nullptr || src->id() == 0) {
        return;
    }
    const gl::Program& view = *m_viewProgram;
    m_viewFbo.attachColor(0, dst);
    m_viewFbo.setDrawBuffers(1);
    m_viewFbo.bindWithViewport(dst.size());
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    view.use();
    int kind = 0;
    GLuint unit = kUnitSource;
    if (src->target() == GL_TEXTURE_2D_ARRAY) {
        kind = 1;
        unit = kUnitViewArray;
    } else if (src->target() == GL_TEXTURE_CUBE_MAP) {
        kind = 2;
        unit = kUnitViewCube;
    }
    src->bind(unit);
    const bool depth = src->info().depth;
    if (depth) {
        m_viewSampler.bind(unit); // values, not comparisons, for a shadow map
    }
    view.set(kViewKind, kind);
    view.set(kViewLayer, std::clamp(layer, 0, layerCount(*src) - 1));
    view.set(kViewChannels, static_cast<int>(desc.channels));
    view.set(kViewRange, desc.range);
    view.set(kViewSrgb, desc.linearColor ? 1 : 0);
    m_emptyVao.bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    if (depth) {
        gl::Sampler::unbind(unit);
    }
    gl::Framebuffer::bindDefault();
}

Image Renderer::viewTarget(const TargetDesc& desc, int layer) {
    const gl::Texture* src = desc.texture();
    if (src == nullptr || src->id() == 0) {
        throw RuntimeError("target '" + desc.name + "' has no texture yet (render a frame first)");
    }
    gl::Texture2D dst(src->size(), GL_RGBA8);
    viewTargetInto(desc, layer, dst);
    m_viewFbo.attachColor(0, dst);
    m_viewFbo.bind();
    Image img(dst.size().x, dst.size().y, 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, img.width, img.height, GL_RGBA, GL_UNSIGNED_BYTE, img.pixels.data());
    m_viewFbo.detachColor(0); // dst dies here
    gl::Framebuffer::bindDefault();
    flipRows(img);
    return img;
}

std::vector<std::filesystem::path> Renderer::dumpTargets(const std::filesystem::path& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (!std::filesystem::is_directory(dir)) {
        throw UsageError("--dump-targets: cannot create directory '" + dir.string() + "'");
    }
    std::vector<std::filesystem::path> written;
    nlohmann::json index = nlohmann::json::array();
    for (const TargetDesc& desc : m_targetDescs) {
        const gl::Texture* src = desc.texture();
        if (src == nullptr || src->id() == 0) {
            continue;
        }
        const int layers = layerCount(*src);
        const gl::FormatInfo& fmt = src->info();
        for (int layer = 0; layer < layers; ++layer) {
            std::string stem = desc.name;
            if (layers > 1) {
                stem += '-';
                stem += std::to_string(layer);
            }
            const auto png = dir / (stem + ".png");
            savePng(png, viewTarget(desc, layer));
            written.push_back(png);
            nlohmann::json entry = {{"name", desc.name},
                                    {"layer", layer},
                                    {"png", png.filename().string()},
                                    {"format", std::string(fmt.name)},
                                    {"size", {src->size().x, src->size().y}},
                                    {"png_range", {desc.range.x, desc.range.y}},
                                    {"note", desc.note}};
            if (fmt.floating && layer == 0 && src->target() == GL_TEXTURE_2D) {
                const std::vector<std::byte> raw = src->read(0, 0, GL_FLOAT);
                const auto* values = reinterpret_cast<const float*>(raw.data());
                const int c = fmt.components;
                ImageF f(src->size().x, src->size().y, c == 1 ? 1 : 3);
                for (std::size_t p = 0; p < std::size_t(f.width) * f.height; ++p) {
                    for (int k = 0; k < f.channels; ++k) {
                        f.pixels[p * f.channels + k] = k < c ? values[p * c + k] : 0.0f;
                    }
                }
                flipRows(f); // GL rows are bottom first; ImageF is top first
                const auto pfm = dir / (stem + ".pfm");
                savePfm(pfm, f);
                written.push_back(pfm);
                entry["raw"] = pfm.filename().string();
            }
            index.push_back(entry);
        }
    }
    const auto indexPath = dir / "index.json";
    std::ofstream out(indexPath);
    out << index.dump(2) << "\n";
    if (!out) {
        throw UsageError("cannot write '" + indexPath.string() + "'");
    }
    written.push_back(indexPath);
    return written;
}

} // namespace pfx
