// Update rates: the glass's cube map (glass.update_every) and the spot lamp's
// shadow map (shadows.spot_update_every) are made every N frames, at once when
// their settings change, and the image between updates is the updated one.

#include "GlTestSupport.h"

#include "render/Presets.h"
#include "render/Renderer.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace pfx::test {
namespace {

constexpr glm::ivec2 kSize{128, 96};

/// Instances drawn in each of `frames` frames (a skipped map draws none of its own);
/// `change` runs before frame `changeAt`.
std::vector<int> instancesPerFrame(Renderer& r, const CameraPose& camera, int frames,
                                   int changeAt = -1, const std::string& change = {}) {
    std::vector<int> out;
    for (int i = 0; i < frames; ++i) {
        if (i == changeAt) {
            r.params().assign(change);
        }
        renderImage(r, kSize, camera);
        out.push_back(r.frameStats().instancesDrawn);
    }
    return out;
}

using UpdateRateTest = GlTest;

TEST_F(UpdateRateTest, TheSpotShadowMapIsMadeEveryNFramesAndAtOnceWhenChanged) {
    const Preset p = findPreset("shadows-vsm");
    auto r = makeRenderer();
    r->applyPreset(p);
    r->params().set("scene.texture_size", "128");
    r->params().set("shadows.spot_update_every", "3");
    const std::vector<int> n = instancesPerFrame(*r, *p.camera, 7, 5, "shadows.vsm_blur=1");
    // Frames 0 and 3 make the map; 5 too, because the blur changed.
    EXPECT_GT(n[0], n[1]);
    EXPECT_EQ(n[1], n[2]);
    EXPECT_EQ(n[3], n[0]);
    EXPECT_EQ(n[4], n[1]);
    EXPECT_EQ(n[5], n[0]) << "a changed setting must make the map at once";
    EXPECT_EQ(n[6], n[1]);
}

TEST_F(UpdateRateTest, AKeptMapGivesTheSameImage) {
    const Preset p = findPreset("shadows-vsm");
    const auto render = [&](const char* every) {
        auto r = makeRenderer(p, {{"shadows.spot_update_every", every}});
        return renderImage(*r, kSize, *p.camera, 2); // frame 1 keeps frame 0's map
    };
    EXPECT_EQ(differingFraction(render("1"), render("4")), 0.0);
}

TEST_F(UpdateRateTest, TheGlassCubeMapIsMadeEveryNFramesAndAtOnceForANewSize) {
    const Preset p = findPreset("glass");
    auto r = makeRenderer();
    r->applyPreset(p);
    r->params().set("scene.texture_size", "128");
    r->params().set("glass.update_every", "2");
    const std::vector<int> n = instancesPerFrame(*r, *p.camera, 5, 3, "glass.cube_size=64");
    EXPECT_GT(n[0], n[1]);
    EXPECT_EQ(n[2], n[0]);
    EXPECT_EQ(n[3], n[0]) << "a new cube size must render the faces at once";
    EXPECT_EQ(n[4], n[1]);
}

} // namespace
} // namespace pfx::test
