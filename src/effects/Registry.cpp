// The registry of techniques: one line per technique, in pass-list order.
// The viewer, the command line, the presets and the shader lint read it.

#include "render/Effect.h"

namespace pfx {

const std::vector<EffectInfo>& effectRegistry() {
    static const std::vector<EffectInfo> registry = {
        // Techniques add themselves here, e.g.
        // {"dof", [] { return std::make_unique<DepthOfField>(); }, &DepthOfField::programVariants},
    };
    return registry;
}

} // namespace pfx
