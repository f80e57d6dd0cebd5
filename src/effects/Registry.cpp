// The registry of techniques: one line per technique, in pass-list order.
// The viewer, the command line, the presets and the shader lint read it.

#include "effects/bloom/Bloom.h"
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
        effectEntry<Shadows>("shadows"),
        // The glass's environment before the fisheye's panorama, which shows the glass.
        effectEntry<Glass>("glass"),
        effectEntry<Fisheye>("fisheye"),
        effectEntry<Hatching>("hatching"),
        effectEntry<Paint>("paint"),
        effectEntry<Relief>("relief"),
        effectEntry<Ssao>("ssao"),
        effectEntry<DepthOfField>("dof"),
        effectEntry<Bloom>("bloom"),
    };
    return registry;
}

} // namespace pfx
