// The registry of techniques: one line per technique, in pass-list order.
// The viewer, the command line, the presets and the shader lint read it.

#include "effects/fisheye/Fisheye.h"
#include "effects/glass/Glass.h"
#include "render/Effect.h"

namespace pfx {

const std::vector<EffectInfo>& effectRegistry() {
    static const std::vector<EffectInfo> registry = {
        {"fisheye", [] { return std::make_unique<Fisheye>(); }, &Fisheye::programVariants},
        {"glass", [] { return std::make_unique<Glass>(); }, &Glass::programVariants},
    };
    return registry;
}

} // namespace pfx
