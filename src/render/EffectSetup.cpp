// What a technique declares in its init() (render/Effect.h), handed to the
// renderer's parts: the pass list, the lit scene, the profiler, the targets.

#include "render/Effect.h"

#include "core/Error.h"
#include "render/Renderer.h"

#include <algorithm>

namespace pfx {

gl::ShaderLibrary& EffectSetup::shaders() {
    return m_renderer.m_shaders;
}

const gl::GlInfo& EffectSetup::glInfo() const {
    return m_renderer.m_context.info();
}

TextureCache* EffectSetup::textureCache() const {
    return m_renderer.m_context.textureCache().get();
}

const Settings& EffectSetup::settings() const {
    return *m_renderer.m_settings;
}

GLuint EffectSetup::blockBinding(std::string_view block) const {
    return m_renderer.m_shaders.blocks().at(block);
}

void EffectSetup::addPass(PassDesc pass) {
    m_renderer.addPass(std::move(pass));
}

void EffectSetup::addTarget(TargetDesc target) {
    m_renderer.m_inspector.add(std::move(target));
}

void EffectSetup::addAction(EffectAction action) {
    m_renderer.m_actions.push_back(std::move(action));
}

gl::GpuTimer& EffectSetup::addPartTimer(std::string name) {
    return m_renderer.m_profiler.addPart(std::move(name), m_owner);
}

void EffectSetup::addStat(std::string name, std::function<double()> value) {
    m_renderer.m_stats.push_back({m_owner, std::move(name), std::move(value)});
}

void EffectSetup::adjustCamera(std::function<void(FrameBlock&)> adjust) {
    m_renderer.m_cameraAdjusts.emplace_back(m_owner, std::move(adjust));
}

void EffectSetup::addShading(ShadingPart part) {
    const auto it = std::find_if(m_info.shading.begin(), m_info.shading.end(),
                                 [&](const ShadingOption& o) { return o.define == part.define; });
    if (it == m_info.shading.end()) {
        throw RuntimeError("internal error: " + m_info.name + " adds shading '" + part.define +
                           "', which its registry entry does not list");
    }
    m_renderer.m_lit.addShading(m_owner, *it, std::move(part));
}

void EffectSetup::addObject(SceneObject object) {
    m_renderer.m_lit.addObject(m_owner, std::move(object));
}

void EffectSetup::replaceParkShading(ParkShading shading) {
    m_renderer.m_lit.setParkShading(m_owner, std::move(shading));
}

} // namespace pfx
