#pragma once
/// Every setting of the program: the base renderer's groups and each
/// registered effect's, gathered in one ParamSet. Building it needs no GL
/// context, so the command line can list and validate parameters before it
/// opens one. The ParamSet points into this object: it is neither copied nor moved.

#include "core/Params.h"
#include "render/BaseSettings.h"
#include "render/Effect.h"

#include <memory>
#include <vector>

namespace pfx {

struct Preset;

class Settings {
public:
    Settings();
    Settings(const Settings&) = delete;
    Settings& operator=(const Settings&) = delete;

    ParamSet& params() { return m_params; }
    const ParamSet& params() const { return m_params; }

    /// Resets every parameter to its default, then applies the preset's; throws UsageError.
    void applyPreset(const Preset& preset);

    SceneSettings scene;
    CameraSettings camera;
    LightSettings light;
    RenderSettings render;
    std::vector<std::unique_ptr<Effect>> effects;

private:
    ParamSet m_params;
};

} // namespace pfx
