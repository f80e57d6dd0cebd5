#include "render/Settings.h"

#include "render/Presets.h"

namespace pfx {

Settings::Settings() {
    m_params.add("scene", [this](ParamBuilder& b) { scene.describe(b); });
    m_params.add("camera", [this](ParamBuilder& b) { camera.describe(b); });
    m_params.add("light", [this](ParamBuilder& b) { light.describe(b); });
    m_params.add("render", [this](ParamBuilder& b) { render.describe(b); });
    for (const EffectInfo& info : effectRegistry()) {
        effects.push_back(info.create());
        Effect& e = *effects.back();
        m_params.add(std::string(e.name()), [&e](ParamBuilder& b) { e.describe(b); });
    }
}

void Settings::applyPreset(const Preset& preset) {
    m_params.resetAll();
    m_params.apply(preset.params,
                   preset.source.empty() ? "preset '" + preset.name + "'" : preset.source);
}

} // namespace pfx
