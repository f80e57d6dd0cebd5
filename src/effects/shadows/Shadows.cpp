// Shadows (assignment, task 6). Shadow maps render the casters from the light.
// Plain: the receiver is lit where its light depth is no more than the map's.
// PCF: k x k hardware comparisons (each a bilinear 2 x 2) averaged. VSM (the
// assignment's): the map holds M1 = Z and M2 = Z^2 + 0.25 (dFdx(Z)^2 + dFdy(Z)^2) of
// the light's linear depth in 32-bit floats; a receiver at depth t gets
// mu = M1, sigma^2 = M2 - M1^2 (at least a minimum) and the light fraction
// p_max(t) = sigma^2 / (sigma^2 + (t - mu)^2) for t > mu, 1 otherwise (region
// 1 x 1; the improved forms blur or mip-filter the moments and cut light
// bleeding). The sun: cascaded shadow maps, split by the practical scheme,
// each cascade an orthographic box round its slice's bounding sphere, snapped
// to whole texels so shadows do not shimmer; filtered by PCF or VSM.

#include "effects/shadows/Shadows.h"

#include "gl/ShaderLibrary.h"
#include "gl/State.h"
#include "render/FrameContext.h"
#include "render/Settings.h"

#include <glm/gtc/matrix_transform.hpp>

#include <array>
#include <cmath>

namespace pfx {
namespace {

constexpr std::array<int, 4> kMapSides = {512, 1024, 2048, 4096};
constexpr float kSpotNear = 0.1f;

/// What goes into a map. Depth maps: the casters (receivers that cast nothing,
/// the lawn and the paths, are left out). Variance maps: everything, because
/// filtered moments must blend an occluder with the receiver behind it, not
/// with an empty "infinitely far" background (that would light the penumbra).
DrawFilter casterFilter(bool moments) {
    DrawFilter f;
    f.shadowCastersOnly = !moments;
    f.materials = false;
    return f;
}

} // namespace

void Shadows::Params::describe(ParamBuilder& b) {
    b.flag("enabled", enabled, "shadows from the spot lamp and the sun (when those lights are on)");
    b.choice("spot_mode", spotMode, {"off", "hard", "pcf", "vsm"},
             "the spot lamp's shadows: plain shadow map, PCF, or variance shadow map");
    b.size("spot_size", spotSize, {"512", "1024", "2048", "4096"}, "spot shadow map size");
    b.choice("sun_mode", sunMode, {"off", "pcf", "vsm"},
             "the sun's cascaded shadow maps, filtered by PCF or VSM");
    b.integer("cascades", cascades, 1, 4, "number of cascades");
    b.number("lambda", lambda, 0.0f, 1.0f,
             "practical split scheme: 0 uniform, 1 logarithmic splits");
    b.number("sun_distance", sunDistance, 5.0f, 1000.0f,
             "how far from the camera the sun's shadows reach", "m");
    b.size("cascade_size", cascadeSize, {"512", "1024", "2048", "4096"}, "size of each cascade");
    b.flag("cascade_debug", cascadeDebug, "tint each cascade (red, green, blue, yellow)");
    b.flag("snap", snap,
           "snap each cascade to whole texels, so shadows do not shimmer when the camera moves");
    b.integer("pcf_kernel", pcfKernel, 1, 7, "PCF: taps along each side of the kernel");
    b.number("pcf_radius", pcfRadius, 0.25f, 8.0f, "PCF: spacing of the taps", "texels");
    b.integer("vsm_blur", vsmBlur, 0, 16,
              "VSM: separable Gaussian blur of the moments (0 = the assignment's 1 x 1 region)",
              "texels");
    b.choice("vsm_filter", vsmFilter, {"nearest", "linear", "mipmap"},
             "VSM: how the moments are sampled (nearest = the assignment's 1 x 1 region)");
    b.number("vsm_min_sigma", vsmMinSigma, 0.0f, 0.5f,
             "VSM: least standard deviation of the light's depth (the minimum variance)", "m");
    b.number("vsm_bias", vsmBias, 0.0f, 0.5f, "VSM: receiver depth bias", "m");
    b.number("vsm_bleed", vsmBleed, 0.0f, 0.95f,
             "VSM: light-bleeding reduction (p mapped through linstep(amount, 1, p))");
    b.number("bias_constant", biasConstant, 0.0f, 20.0f,
             "constant depth bias of the casters (polygon offset units)");
    b.number("bias_slope", biasSlope, 0.0f, 10.0f,
             "slope-scaled depth bias of the casters (polygon offset factor)");
    b.number("normal_offset", normalOffset, 0.0f, 10.0f,
             "receivers look up the map this far out along their normal", "texels");
    b.integer("spot_update_every", spotUpdateEvery, 1, 60,
              "render the spot lamp's shadow map every N frames (1: every frame); a change "
              "of its settings renders it at once (the cascades follow the camera: every frame)",
              "frames");
}

int Shadows::Params::spotSide() const {
    return kMapSides[static_cast<std::size_t>(spotSize)];
}
int Shadows::Params::cascadeSide() const {
    return kMapSides[static_cast<std::size_t>(cascadeSize)];
}

Shadows::CasterProgram::CasterProgram(const char* name, const char* fragment,
                                      std::vector<std::string> defines)
    : desc{name, "shadows/caster.vert", fragment, std::move(defines)} {}

Shadows::BlurProgram::BlurProgram(bool array)
    : desc{array ? "shadow-blur-array" : "shadow-blur", "common/fullscreen.vert",
           "shadows/blur.frag"} {
    if (array) {
        desc.defines.push_back("SHADOW_ARRAY");
    }
}

std::vector<gl::ProgramDesc> Shadows::programs() {
    return {CasterProgram("shadow-depth", "shadows/depth.frag", {}).desc,
            CasterProgram("shadow-moments-radial", "shadows/moments.frag", {"SHADOW_RADIAL"}).desc,
            CasterProgram("shadow-moments", "shadows/moments.frag", {}).desc,
            BlurProgram(false).desc, BlurProgram(true).desc};
}

std::vector<ShadingOption> Shadows::shadingOptions() {
    return {{"SHADOWS",
             {"uSpotDepth", "uSpotCompare", "uSpotMoments", "uSunCompare", "uSunMoments"},
             {"Shadow"}}};
}

void Shadows::init(EffectSetup& setup) {
    m_settings = &setup.settings();
    m_floatLinear = gl::canMakeMipmaps(setup.glInfo(), GL_RG32F);
    gl::ShaderLibrary& shaders = setup.shaders();
    m_depthProgram = &shaders.get(m_caster.desc);
    m_momentsRadialProgram = &shaders.get(
        CasterProgram("shadow-moments-radial", "shadows/moments.frag", {"SHADOW_RADIAL"}).desc);
    m_momentsProgram =
        &shaders.get(CasterProgram("shadow-moments", "shadows/moments.frag", {}).desc);
    m_blurProgram = &shaders.get(m_blur.desc);
    m_blurArrayProgram = &shaders.get(BlurProgram(true).desc);

    const float one = 1.0f;
    const float far[2] = {1.0f, 1.0f};
    m_dummyDepth = gl::Texture2D({1, 1}, GL_DEPTH_COMPONENT32F, 1, &one);
    m_dummyMoments = gl::Texture2D({1, 1}, GL_RG32F, 1, far);
    m_dummyDepthArray = gl::Texture2DArray({1, 1}, 1, GL_DEPTH_COMPONENT32F);
    m_dummyDepthArray.uploadLayer(0, &one);
    m_dummyMomentsArray = gl::Texture2DArray({1, 1}, 1, GL_RG32F);
    m_dummyMomentsArray.uploadLayer(0, far);
    m_compareSampler = gl::Sampler::create(GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE);
    m_compareSampler.setDepthCompare(true);
    m_valueSampler = gl::Sampler::create(GL_NEAREST, GL_NEAREST, GL_CLAMP_TO_EDGE);
    m_valueSampler.setDepthCompare(false);
    m_ubo = gl::UniformBlock<ShadowBlock>(setup.blockBinding("Shadow"));
    // What the lit programs read with SHADOWS: the maps (or 1x1 stand-ins while a map is
    // not in use, so every declared sampler reads a valid texture) and the block.
    const auto spotMap = [this]() -> const gl::Texture& {
        if (spotActive() && m_spotDepth.id() != 0) {
            return m_spotDepth;
        }
        return m_dummyDepth;
    };
    setup.addShading({"SHADOWS",
                      [this](const SceneView&) { return spotActive() || sunActive(); },
                      {{spotMap, &m_valueSampler},
                       {spotMap, &m_compareSampler},
                       {[this]() -> const gl::Texture& {
                           if (spotActive() && m_spotDepth.id() != 0 && m_spotMoments.id() != 0) {
                               return m_spotMoments;
                           }
                           return m_dummyMoments;
                       }},
                       {[this]() -> const gl::Texture& {
                            if (sunActive() && m_sunDepth.id() != 0) {
                                return m_sunDepth;
                            }
                            return m_dummyDepthArray;
                        },
                        &m_compareSampler},
                       {[this]() -> const gl::Texture& {
                           if (sunActive() && m_sunDepth.id() != 0 && m_sunMoments.id() != 0) {
                               return m_sunMoments;
                           }
                           return m_dummyMomentsArray;
                       }}},
                      {&m_ubo.buffer()}});

    setup.addPass({"shadows.spot", Stage::ShadowMaps, [this] { return spotActive(); },
                   [this](FrameContext& ctx) { spotPass(ctx); }});
    setup.addPass({"shadows.sun", Stage::ShadowMaps, [this] { return sunActive(); },
                   [this](FrameContext& ctx) { sunPass(ctx); }});
    setup.addTarget({"shadows.spot.depth",
                     [this] { return &m_spotDepth; },
                     {0.9f, 1.0f},
                     TargetChannels::R,
                     false,
                     "the spot lamp's shadow map (window depth, 0.9..1 shown)"});
    setup.addTarget({"shadows.spot.moments",
                     [this] { return &m_spotMoments; },
                     {0.0f, 1.0f},
                     TargetChannels::RG,
                     false,
                     "VSM moments: red M1 = Z (distance / far), green M2"});
    setup.addTarget({"shadows.sun.depth",
                     [this] { return &m_sunDepth; },
                     {0.0f, 1.0f},
                     TargetChannels::R,
                     false,
                     "the sun's cascades (orthographic depth), a layer each"});
    setup.addTarget({"shadows.sun.moments",
                     [this] { return &m_sunMoments; },
                     {0.0f, 1.0f},
                     TargetChannels::RG,
                     false,
                     "the cascades' VSM moments, a layer each"});
}

bool Shadows::spotActive() const {
    return m_params.enabled && m_params.spotMode != kSpotOff && m_settings->light.spot;
}

bool Shadows::sunActive() const {
    return m_params.enabled && m_params.sunMode != kSunOff && m_settings->light.sun;
}

bool Shadows::ensureSpot(bool moments) {
    const int side = m_params.spotSide();
    if (side == m_spotAllocated && moments == m_spotHasMoments) {
        return false;
    }
    m_spotAllocated = side;
    m_spotHasMoments = moments;
    m_spotDepth = gl::Texture2D({side, side}, GL_DEPTH_COMPONENT32F);
    m_spotFbo = gl::Framebuffer::create("spot shadow map");
    m_spotFbo.attachDepth(m_spotDepth);
    if (moments) {
        m_spotMoments = gl::Texture2D({side, side}, GL_RG32F, gl::kFullMipChain);
        m_spotFbo.attachColor(0, m_spotMoments);
        m_spotFbo.setDrawBuffers(1);
    } else {
        m_spotMoments = gl::Texture2D();
        m_spotFbo.setDrawBuffers(0);
    }
    m_spotFbo.check();
    m_filterApplied = -1;
    return true;
}

void Shadows::ensureSun(bool moments) {
    const int side = m_params.cascadeSide();
    if (side == m_sunAllocated && moments == m_sunHasMoments) {
        return;
    }
    m_sunAllocated = side;
    m_sunHasMoments = moments;
    m_sunDepth = gl::Texture2DArray({side, side}, 4, GL_DEPTH_COMPONENT32F);
    m_sunMoments = moments ? gl::Texture2DArray({side, side}, 4, GL_RG32F, gl::kFullMipChain)
                           : gl::Texture2DArray();
    for (int i = 0; i < 4; ++i) {
        gl::Framebuffer& fb = m_sunFbo[static_cast<std::size_t>(i)];
        fb = gl::Framebuffer::create("sun cascade " + std::to_string(i));
        fb.attachDepthLayer(m_sunDepth, i);
        if (moments) {
            fb.attachColorLayer(0, m_sunMoments, i);
            fb.setDrawBuffers(1);
        } else {
            fb.setDrawBuffers(0);
        }
        fb.check();
    }
    m_filterApplied = -1;
}

void Shadows::applyMomentFilter(gl::Texture& moments) {
    if (moments.id() == 0) {
        return;
    }
    // The moments are 32-bit floats: where they cannot be filtered (WebGL2 without
    // OES_texture_float_linear, which also makes no mipmaps of them) they are sampled
    // nearest, as the driver notes say.
    if (m_params.vsmFilter == kVsmNearest || !m_floatLinear) {
        moments.setFilter(GL_NEAREST, GL_NEAREST);
    } else if (m_params.vsmFilter == kVsmLinear) {
        moments.setFilter(GL_LINEAR, GL_LINEAR);
    } else {
        moments.setFilter(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
    }
}

void Shadows::blurMoments(FrameContext& ctx, const gl::Texture& moments, int layer, int size) {
    if (m_blurTemp.size() != glm::ivec2(size)) {
        m_blurTemp = gl::Texture2D({size, size}, GL_RG32F);
        m_blurTemp.setFilter(GL_NEAREST, GL_NEAREST);
        m_blurTempFbo = gl::Framebuffer::forColor("VSM blur", m_blurTemp);
        m_blurBackFbo = gl::Framebuffer::create("VSM blur back");
    }
    const bool array = moments.target() == GL_TEXTURE_2D_ARRAY;
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    // X: moments -> temp.
    const BlurProgram& h = m_blur;
    const gl::Program& px = array ? *m_blurArrayProgram : *m_blurProgram;
    px.use();
    px.set(h.radius, m_params.vsmBlur);
    px.set(h.direction, glm::ivec2(1, 0));
    px.set(h.layer, layer);
    m_blurTempFbo.bindWithViewport({size, size});
    moments.bind(h.moments);
    ctx.drawFullscreen();
    // Y: temp -> moments (level 0 of the layer).
    const gl::Program& py = *m_blurProgram;
    py.use();
    py.set(h.radius, m_params.vsmBlur);
    py.set(h.direction, glm::ivec2(0, 1));
    if (array) {
        m_blurBackFbo.attachColorLayer(0, moments, layer);
    } else {
        m_blurBackFbo.attachColor(0, static_cast<const gl::Texture2D&>(moments));
    }
    m_blurBackFbo.setDrawBuffers(1);
    m_blurBackFbo.bindWithViewport({size, size});
    m_blurTemp.bind(h.moments);
    ctx.drawFullscreen();
    glEnable(GL_DEPTH_TEST);
}

void Shadows::syncMomentFilter() {
    if (m_filterApplied != m_params.vsmFilter) {
        applyMomentFilter(m_spotMoments);
        applyMomentFilter(m_sunMoments);
        m_filterApplied = m_params.vsmFilter;
    }
}

void Shadows::drawSpotMap(FrameContext& ctx, const glm::mat4& viewProj, bool moments, int side) {
    const ParkLayout& layout = ctx.scene.layout;
    const float far = m_settings->light.spotRange;
    m_spotFbo.bindWithViewport({side, side});
    const float farMoments[4] = {1.0f, 1.0f, 0.0f, 0.0f};
    if (moments) {
        glClearBufferfv(GL_COLOR, 0, farMoments);
    }
    glClear(GL_DEPTH_BUFFER_BIT);
    const gl::Program& p = moments ? *m_momentsRadialProgram : *m_depthProgram;
    p.use();
    p.set(m_caster.lightViewProj, viewProj);
    p.set(m_caster.light, glm::vec4(layout.spotPosition, far));
    if (!moments) {
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(m_params.biasSlope, m_params.biasConstant);
    }
    DrawFilter casters = casterFilter(moments);
    const ViewSelection selection = ctx.viewSelection(viewProj, {side, side});
    ctx.drawScene(casters.within(selection));
    glDisable(GL_POLYGON_OFFSET_FILL);
    if (moments) {
        // The filter first: the blur reads the moments through it (a filter the texture
        // cannot take would read black in WebGL2).
        syncMomentFilter();
        if (m_params.vsmBlur > 0) {
            blurMoments(ctx, m_spotMoments, 0, side);
        }
        if (m_params.vsmFilter == kVsmMipmap && m_floatLinear) {
            m_spotMoments.generateMipmaps();
        }
    }
}

void Shadows::spotPass(FrameContext& ctx) {
    const bool moments = m_params.spotMode == kSpotVsm;
    const bool fresh = ensureSpot(moments);
    const LightSettings& ls = m_settings->light;
    const ParkLayout& layout = ctx.scene.layout;
    const int side = m_params.spotSide();
    const float far = ls.spotRange;
    const glm::mat4 viewProj = shadow::spotViewProjection(layout.spotPosition, layout.spotDirection,
                                                          ls.spotAngle, kSpotNear, far);
    // Everything the map's texels depend on: a change makes it again at once.
    const SpotMapKey key = {static_cast<float>(m_params.spotMode),
                            static_cast<float>(side),
                            static_cast<float>(m_params.vsmBlur),
                            static_cast<float>(m_params.vsmFilter),
                            m_params.biasConstant,
                            m_params.biasSlope,
                            ls.spotAngle,
                            far};
    if (m_spotCadence.due(m_params.spotUpdateEvery, fresh || key != m_spotKey)) {
        m_spotKey = key;
        drawSpotMap(ctx, viewProj, moments, side);
    }
    const float fov = glm::radians(std::min(2.0f * ls.spotAngle + 4.0f, 170.0f));
    m_block.spotMatrix = viewProj;
    m_block.spotParams = {static_cast<float>(m_params.spotMode), m_params.normalOffset, far,
                          std::tan(fov * 0.5f) * 2.0f / static_cast<float>(side)};
    const float sigma = m_params.vsmMinSigma / far;
    m_block.spotFilter = {static_cast<float>(m_params.pcfKernel), m_params.pcfRadius, sigma * sigma,
                          m_params.vsmBleed};
    m_block.spotPosition = glm::vec4(layout.spotPosition, m_params.vsmBias / far);
    uploadBlock();
}

void Shadows::sunPass(FrameContext& ctx) {
    const bool moments = m_params.sunMode == kSunVsm;
    ensureSun(moments);
    const CameraSettings& cam = m_settings->camera;
    const int count = m_params.cascades;
    const int side = m_params.cascadeSide();
    const float farShadow = std::min(m_params.sunDistance, cam.farPlane);
    shadow::cascadeSplits(cam.nearPlane, farShadow, count, m_params.lambda, m_splits);
    const glm::vec3 toSun = glm::vec3(ctx.lights.sunDirection);
    const float aspect = static_cast<float>(ctx.targets.size.x) /
                         static_cast<float>(std::max(ctx.targets.size.y, 1));
    m_cascades.clear();
    const gl::Program& p = moments ? *m_momentsProgram : *m_depthProgram;
    DrawFilter casters = casterFilter(moments);
    for (int i = 0; i < count; ++i) {
        const float from = i == 0 ? cam.nearPlane : m_splits[static_cast<std::size_t>(i - 1)];
        const shadow::Cascade c = shadow::cascadeFor(
            ctx.frame.invView, glm::radians(cam.fov), aspect, from,
            m_splits[static_cast<std::size_t>(i)], toSun, side, ctx.scene.bounds, m_params.snap);
        m_cascades.push_back(c);
        m_sunFbo[static_cast<std::size_t>(i)].bindWithViewport({side, side});
        const float farMoments[4] = {1.0f, 1.0f, 0.0f, 0.0f};
        if (moments) {
            glClearBufferfv(GL_COLOR, 0, farMoments);
        }
        glClear(GL_DEPTH_BUFFER_BIT);
        p.use();
        p.set(m_caster.lightViewProj, c.viewProj);
        if (!moments) {
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(m_params.biasSlope, m_params.biasConstant);
        }
        const ViewSelection selection = ctx.viewSelection(c.viewProj, {side, side});
        ctx.drawScene(casters.within(selection));
        glDisable(GL_POLYGON_OFFSET_FILL);
        if (moments && m_params.vsmBlur > 0) {
            syncMomentFilter(); // before the blur reads them, as in the spot pass
            blurMoments(ctx, m_sunMoments, i, side);
        }
        m_block.sunMatrix[i] = c.viewProj;
        const float range = std::max(c.depthFar - c.depthNear, 1e-3f);
        const float sigma = m_params.vsmMinSigma / range;
        m_block.sunTexel[i] = {c.texelWorld, m_params.vsmBias / range, sigma * sigma, 0.0f};
        m_block.sunSplits[i] = m_splits[static_cast<std::size_t>(i)];
    }
    if (moments) {
        syncMomentFilter();
        if (m_params.vsmFilter == kVsmMipmap && m_floatLinear) {
            m_sunMoments.generateMipmaps();
        }
    }
    m_block.sunParams = {static_cast<float>(m_params.sunMode), static_cast<float>(count),
                         m_params.normalOffset, m_params.cascadeDebug ? 1.0f : 0.0f};
    m_block.sunFilter = {static_cast<float>(m_params.pcfKernel), m_params.pcfRadius, 0.0f,
                         m_params.vsmBleed};
    uploadBlock();
}

void Shadows::uploadBlock() {
    ShadowBlock block = m_block;
    if (!spotActive()) {
        block.spotParams.x = 0.0f;
    }
    if (!sunActive()) {
        block.sunParams.x = 0.0f;
    }
    m_ubo.upload(block);
}

} // namespace pfx
