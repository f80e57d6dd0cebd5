// Depth of field (assignment, task 3). Pass 1 is the scene image (the main pass).
// Pass 2 renders the distance d = |v| of each visible point: the assignment's mode into
// an 8-bit red channel as (d - dmin)/(dmax - dmin) (an R8 texture: the assignment's
// 256 levels in one byte a pixel, not four as RGBA8 would take), dmin / dmax the
// nearest and farthest points of the scene's box from the camera (computed on
// the CPU each frame), cleared to white; improved mode as a 32-bit float;
// or no pass of its own: the G-buffer's distance (precision = gbuffer), which
// costs nothing more where the G-buffer is drawn anyway (SSAO, outlines).
// Pass 3 finds d0, the decoded distance under the mouse cursor, on the GPU
// (a 1x1 target: no read-back, no stall). Pass 4, full screen: coc(d) =
// |d - d0| * s; the 32 offsets scaled by the centre's coc; the average of the
// centre and the samples whose coc is at least half the centre's.

#include "effects/dof/DepthOfField.h"

#include "gl/ShaderLibrary.h"
#include "gl/State.h"
#include "render/FrameContext.h"

#include <cmath>

namespace pfx {
namespace {

using Precision = DepthOfField::Precision;

std::vector<std::string> precisionDefines(Precision precision) {
    switch (precision) {
    case DepthOfField::kFloat:
        return {"DOF_FLOAT"};
    case DepthOfField::kGBuffer:
        return {"DOF_FLOAT", "DOF_GBUFFER"};
    default:
        return {};
    }
}

/// A program's name: its base and the distance texture it reads.
std::string programName(const char* base, Precision precision) {
    constexpr const char* kSuffix[] = {"", "-float", "-gbuffer"};
    return std::string(base) + kSuffix[precision];
}

} // namespace

void DepthOfField::Params::describe(ParamBuilder& b) {
    b.flag("enabled", enabled, "depth of field");
    b.number("s", s, 0.0f, 0.2f, "blur scale: coc = |d - d0| * s (the assignment: 0.01)", "1/m");
    b.choice("precision", precision, {"8bit", "float", "gbuffer"},
             "distance texture: 8bit = the assignment's 8-bit encoding (256 levels); "
             "float = 32-bit distance; "
             "gbuffer = the G-buffer's 32-bit distance clamped to dmin..dmax as the assignment's "
             "encoding is, no scene pass of its own (relief walls at their relief depth)");
    b.choice("focus", focus, {"mouse", "pixel", "distance"},
             "what sets d0: the pixel under the mouse (headless: dof.focus_px if set, else "
             "dof.focus_distance), the pixel dof.focus_px, or dof.focus_distance");
    b.vec2("focus_px", focusPixel, -1.0f, 16384.0f,
           "focus pixel x,y from the bottom-left corner (-1: the centre)", "px");
    b.number("focus_distance", focusDistance, 0.0f, 2000.0f, "d0 with focus = distance", "m");
    b.flag("reject", reject,
           "skip samples whose coc is under half the centre's (the assignment's rule against "
           "bleeding)");
    b.number("smoothing", smoothing, 0.0f, 5.0f,
             "improved: time for the focus to ease to a new distance (0 = at once)", "s");
    b.flag("aspect", aspect, "improved: round circles of confusion on non-square images");
    b.number("max_coc", maxCoc, 0.0f, 0.5f, "improved: largest coc, in screen units (0 = none)");
    b.flag("focus_plane", focusPlane, "debug view: in focus green, nearer red, farther blue");
}

DepthOfField::DistanceProgram::DistanceProgram(Precision precision)
    : desc{programName("dof-distance", precision), "scene/scene.vert", "dof/distance.frag",
           precisionDefines(precision)} {}

DepthOfField::FocusProgram::FocusProgram(Precision precision)
    : desc{programName("dof-focus", precision), "common/fullscreen.vert", "dof/focus.frag",
           precisionDefines(precision)} {}

DepthOfField::BlurProgram::BlurProgram(Precision precision)
    : desc{programName("dof-blur", precision), "common/fullscreen.vert", "dof/blur.frag",
           precisionDefines(precision)} {}

std::vector<gl::ProgramDesc> DepthOfField::programs() {
    std::vector<gl::ProgramDesc> v;
    for (Precision p : {kEncoded8Bit, kFloat, kGBuffer}) {
        if (p != kGBuffer) {
            v.push_back(DistanceProgram(p).desc);
        }
        v.push_back(FocusProgram(p).desc);
        v.push_back(BlurProgram(p).desc);
    }
    return v;
}

void DepthOfField::init(EffectSetup& setup) {
    gl::ShaderLibrary& shaders = setup.shaders();
    for (Precision p : {kEncoded8Bit, kFloat, kGBuffer}) {
        if (p != kGBuffer) {
            m_distanceProgram[p] = &shaders.get(DistanceProgram(p).desc);
        }
        m_focusProgram[p] = &shaders.get(FocusProgram(p).desc);
        m_blurProgram[p] = &shaders.get(BlurProgram(p).desc);
    }
    for (int i = 0; i < 2; ++i) {
        m_focus[i] = gl::Texture2D({1, 1}, GL_R32F);
        m_focus[i].setFilter(GL_NEAREST, GL_NEAREST);
        m_focusFbo[i] = gl::Framebuffer::forColor("DoF focus " + std::to_string(i), m_focus[i]);
    }
    const auto on = [this] { return m_params.enabled; };
    const auto readsGBuffer = [this] { return m_params.precision == kGBuffer; };
    setup.addPass({"dof.distance", Stage::GBuffer,
                   [this] { return m_params.enabled && m_params.precision != kGBuffer; },
                   [this](FrameContext& ctx) { distancePass(ctx); }});
    setup.addPass({"dof.focus",
                   Stage::Post,
                   on,
                   [this](FrameContext& ctx) { focusPass(ctx); },
                   {},
                   {},
                   false,
                   readsGBuffer});
    setup.addPass({"dof.blur",
                   Stage::Post,
                   on,
                   [this](FrameContext& ctx) { blurPass(ctx); },
                   [this](glm::ivec2 size) {
                       // The centre and the 32 offsets: distance (nearest) and colour
                       // (filtered) each (an upper bound for the colour: rejected samples
                       // skip it); the focus once.
                       constexpr TexelFormat kDistance[] = {TexelFormat::R8, TexelFormat::R32F,
                                                            TexelFormat::R32F};
                       const TexelFormat distance =
                           kDistance[static_cast<std::size_t>(m_params.precision)];
                       return std::vector<FullscreenWork>{{"blur",
                                                           static_cast<double>(size.x) * size.y,
                                                           TexelFormat::Rgba16F,
                                                           {{distance, 33.0},
                                                            {TexelFormat::Rgba16FLinear, 33.0},
                                                            {TexelFormat::R32F, 1.0}}}};
                   },
                   {},
                   false,
                   readsGBuffer});
    setup.addTarget({"dof.distance",
                     [this] { return m_distanceRead; },
                     {0.0f, 1.0f},
                     TargetChannels::R,
                     false,
                     "distance from the camera: 8bit encoded (d-dmin)/(dmax-dmin), or float "
                     "metres (its own or the G-buffer's; shown 0..1)"});
    setup.addTarget({"dof.output",
                     [this] { return &m_output; },
                     {0.0f, 1.0f},
                     TargetChannels::Rgb,
                     true,
                     "the blurred image"});
}

void DepthOfField::ensureTargets(glm::ivec2 size) {
    if (size == m_size && m_distancePrecision == m_params.precision && m_output.id() != 0) {
        return;
    }
    m_size = size;
    m_distancePrecision = m_params.precision;
    if (m_params.precision == kGBuffer) { // the G-buffer's distance: no target of its own
        m_distanceFbo = gl::Framebuffer();
        m_distance = gl::Texture2D();
        m_depth = gl::Renderbuffer();
    } else {
        m_distance = gl::Texture2D(size, m_params.precision == kFloat ? GL_R32F : GL_R8);
        m_distance.setFilter(GL_NEAREST, GL_NEAREST);
        m_depth = gl::Renderbuffer(size, GL_DEPTH_COMPONENT24);
        m_distanceFbo = gl::Framebuffer::create("DoF distance");
        m_distanceFbo.attachColor(0, m_distance);
        m_distanceFbo.attachDepth(m_depth);
        m_distanceFbo.setDrawBuffers(1);
        m_distanceFbo.check();
    }
    m_output = gl::Texture2D(size, GL_RGBA16F);
    m_outputFbo = gl::Framebuffer::forColor("DoF output", m_output);
}

void DepthOfField::updateRange(const FrameContext& ctx) {
    const ParkLayout& layout = ctx.scene.layout;
    m_range = dof::distanceRange(layout.bounds.empty() ? ctx.scene.bounds : layout.bounds,
                                 ctx.camera.eye);
}

void DepthOfField::distancePass(FrameContext& ctx) {
    ensureTargets(ctx.targets.size);
    updateRange(ctx);
    m_distanceFbo.bindWithViewport(m_size);
    // Cleared to white (8-bit: the farthest distance) or to the far plane (float).
    const float far = m_params.precision == kFloat ? ctx.camera.projection.y : 1.0f;
    const float clear[4] = {far, far, far, 1.0f};
    glClearBufferfv(GL_COLOR, 0, clear);
    glClear(GL_DEPTH_BUFFER_BIT);
    gl::setClipDistance(ctx.info, true);
    const gl::Program& p = *m_distanceProgram[static_cast<std::size_t>(m_params.precision)];
    p.use();
    p.set(m_distanceHandles.range, glm::vec2(m_range.dmin, m_range.dmax));
    DrawFilter all;
    all.materials = false;
    all.fineMeshes = ctx.camera.lens();
    const ViewSelection selection = ctx.viewSelection(ctx.camera);
    ctx.drawScene(all.within(selection));
    gl::setClipDistance(ctx.info, false);
}

void DepthOfField::focusPass(FrameContext& ctx) {
    if (m_params.precision == kGBuffer) { // no distance pass ran this frame
        ensureTargets(ctx.targets.size);
        updateRange(ctx);
        m_distanceRead = &ctx.targets.gbuffer.distance;
    } else {
        m_distanceRead = &m_distance;
    }
    const int next = 1 - m_focusCurrent;
    m_focusFbo[static_cast<std::size_t>(next)].bindWithViewport({1, 1});
    glDisable(GL_DEPTH_TEST);
    const gl::Program& p = *m_focusProgram[static_cast<std::size_t>(m_params.precision)];
    p.use();
    // mouse: the cursor; headless (no cursor) dof.focus_px, or without one
    // dof.focus_distance. pixel: dof.focus_px (-1: the centre). distance: as given.
    const bool hasPixel = m_params.focusPixel.x >= 0.0f && m_params.focusPixel.y >= 0.0f;
    glm::ivec2 pixel = hasPixel ? glm::ivec2(m_params.focusPixel) : m_size / 2;
    bool fixedDistance = m_params.focus == kFocusDistance;
    if (m_params.focus == kFocusMouse) {
        if (ctx.input.cursor) {
            pixel = *ctx.input.cursor;
        } else if (!hasPixel) {
            fixedDistance = true;
        }
    }
    pixel = glm::clamp(pixel, glm::ivec2(0), m_size - glm::ivec2(1));
    const FocusProgram& h = m_focusHandles;
    p.set(h.range, glm::vec2(m_range.dmin, m_range.dmax));
    p.set(h.pixel, pixel);
    p.set(h.mode, fixedDistance ? 2 : 0);
    p.set(h.fixedDistance, m_params.focusDistance);
    const float blend = m_params.smoothing <= 0.0f
                            ? 1.0f
                            : 1.0f - std::exp(-ctx.input.dt * 3.0f / m_params.smoothing);
    p.set(h.blend, blend);
    p.set(h.first, m_focusValid ? 0 : 1);
    m_distanceRead->bind(h.distance);
    m_focus[static_cast<std::size_t>(m_focusCurrent)].bind(h.previous);
    ctx.drawFullscreen();
    m_focusCurrent = next;
    m_focusValid = true;
}

void DepthOfField::blurPass(FrameContext& ctx) {
    m_outputFbo.bindWithViewport(m_size);
    glDisable(GL_DEPTH_TEST);
    const gl::Program& p = *m_blurProgram[static_cast<std::size_t>(m_params.precision)];
    p.use();
    const BlurProgram& h = m_blurHandles;
    p.set(h.range, glm::vec2(m_range.dmin, m_range.dmax));
    std::uint64_t& uploaded = m_offsetsUploadedTo[static_cast<std::size_t>(m_params.precision)];
    if (uploaded != p.generation()) { // constant, but a rebuilt program starts without them
        p.setArray(h.offsets, std::span<const glm::vec2>(dof::kOffsets));
        uploaded = p.generation();
    }
    p.set(h.scale, m_params.s);
    p.set(h.reject, m_params.reject ? 1 : 0);
    p.set(h.aspect, m_params.aspect ? 1 : 0);
    p.set(h.maxCoc, m_params.maxCoc);
    p.set(h.focusPlane, m_params.focusPlane ? 1 : 0);
    ctx.targets.presentSource->bind(h.scene);
    m_distanceRead->bind(h.distance);
    m_focus[static_cast<std::size_t>(m_focusCurrent)].bind(h.focus);
    ctx.drawFullscreen();
    ctx.targets.presentSource = &m_output;
}

} // namespace pfx
