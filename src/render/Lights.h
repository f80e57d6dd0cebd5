#pragma once
/// The frame's lights and sky as the Lights block holds them (shaders/common/
/// lighting.glsl, sky.glsl): the light.* settings and the park's lamp places.

#include "render/BaseSettings.h"
#include "render/Uniforms.h"
#include "scene/Scene.h"

namespace pfx {

/// The Lights block of `settings` in `layout`: the point light (when its intensity is
/// above 0) and the lamps' point lights up to kMaxPointLights, the sun, the spot lamp,
/// the sky's palette (day or dusk) and the lamp globes' glow.
LightsBlock packLights(const LightSettings& settings, const ParkLayout& layout);

} // namespace pfx
