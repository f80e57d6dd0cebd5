// The registry of techniques: one line per technique, in pass-list order.
// The viewer, the command line, the presets and the shader lint read it.

#include "effects/dof/DepthOfField.h"
#include "effects/fisheye/Fisheye.h"
#include "effects/glass/Glass.h"
#include "effects/hatching/Hatching.h"
#include "effects/paint/Paint.h"
#include "effects/relief/Relief.h"
#include "effects/shadows/Shadows.h"
#include "effects/ssao/Ssao.h"
#include "render/Effect.h"

namespace pfx {

const std::vector<EffectInfo>& effectRegistry() {
    static const std::vector<EffectInfo> registry = {
        {"shadows", [] { return std::make_unique<Shadows>(); }, &Shadows::programVariants},
        // The glass's environment before the fisheye's panorama, which shows the glass.
        {"glass", [] { return std::make_unique<Glass>(); }, &Glass::programVariants},
        {"fisheye", [] { return std::make_unique<Fisheye>(); }, &Fisheye::programVariants},
        {"hatching", [] { return std::make_unique<Hatching>(); }, &Hatching::programVariants},
        {"paint", [] { return std::make_unique<Paint>(); }, &Paint::programVariants},
        {"relief", [] { return std::make_unique<Relief>(); }, &Relief::programVariants},
        {"ssao", [] { return std::make_unique<Ssao>(); }, &Ssao::programVariants},
        {"dof", [] { return std::make_unique<DepthOfField>(); }, &DepthOfField::programVariants},
    };
    return registry;
}

} // namespace pfx
