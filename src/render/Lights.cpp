// The Lights block of the light.* settings (render/Lights.h).

#include "render/Lights.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace pfx {
namespace {

struct SkyPalette {
    glm::vec4 zenith;
    glm::vec4 horizon;
    glm::vec4 ground;
    glm::vec4 sun; ///< the sun's disc and glow
};

/// light.sky: 0 day, 1 dusk.
constexpr std::array<SkyPalette, 2> kSkies = {{
    {{0.16f, 0.34f, 0.75f, 0},
     {0.62f, 0.75f, 0.9f, 0},
     {0.28f, 0.3f, 0.28f, 0},
     {1.0f, 0.9f, 0.7f, 0}},
    {{0.05f, 0.07f, 0.2f, 0},
     {0.8f, 0.42f, 0.22f, 0},
     {0.07f, 0.06f, 0.06f, 0},
     {1.0f, 0.45f, 0.15f, 0}},
}};

} // namespace

LightsBlock packLights(const LightSettings& ls, const ParkLayout& layout) {
    LightsBlock l;
    l.ambient = glm::vec4(ls.ambient, 0.0f);
    const glm::vec3 sunDir =
        glm::length(ls.sunDirection) > 1e-6f ? glm::normalize(ls.sunDirection) : glm::vec3(0, 1, 0);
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
    const SkyPalette& sky = kSkies[static_cast<std::size_t>(std::clamp(ls.sky, 0, 1))];
    l.skyZenith = sky.zenith;
    l.skyHorizon = sky.horizon;
    l.skyGround = sky.ground;
    l.skySun = sky.sun;
    l.emission = {ls.lamps ? 1.0f : 0.15f, 0.0f, 0.0f, 0.0f};
    return l;
}

} // namespace pfx
