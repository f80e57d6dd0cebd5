// Levels of detail (render.lod): the spheres that look small in a view are drawn
// with coarser meshes, in every view that draws the park (the camera, the fisheye
// lens, the cube faces, the shadow maps), each view by its own pixels; the image
// stays that of the fine spheres but for outlines moved by under half a pixel.

#include "GlTestSupport.h"

#include "render/Presets.h"
#include "render/Renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

namespace pfx::test {
namespace {

constexpr glm::ivec2 kSize{256, 192};

struct Frame {
    Image image;
    FrameStats stats;
};

using Sets = std::vector<std::pair<std::string, std::string>>;

Frame renderWith(const std::string& preset, bool lod, glm::ivec2 size = kSize,
                 const Sets& sets = {}) {
    Sets all = sets;
    all.emplace_back("scene.texture_size", "128");
    all.emplace_back("render.lod", lod ? "true" : "false");
    const Preset p = findPreset(preset);
    auto r = makeRenderer(p, all);
    Frame f;
    f.image = renderImage(*r, size, *p.camera, p.frames);
    f.stats = r->frameStats();
    return f;
}

using LodTest = GlTest;

TEST_F(LodTest, EveryViewDrawsFewerTrianglesForNearlyTheSameImage) {
    // The camera (park), the lens (fisheye), cube faces (glass), the spot lamp's
    // and the sun's shadow maps (shadows-vsm, shadows-csm).
    for (const std::string preset : {"park", "fisheye", "glass", "shadows-vsm", "shadows-csm"}) {
        const Frame on = renderWith(preset, true);
        const Frame off = renderWith(preset, false);
        // The same instances considered (runs split by level draw fewer culled gaps).
        EXPECT_EQ(on.stats.instancesDrawn + on.stats.instancesCulled,
                  off.stats.instancesDrawn + off.stats.instancesCulled)
            << preset;
        EXPECT_LT(on.stats.triangles, off.stats.triangles * 3 / 4)
            << preset << ": " << on.stats.triangles << " of " << off.stats.triangles;
        // Outlines move by under half a pixel: few pixels change much.
        EXPECT_LT(differingFraction(on.image, off.image, 24), 0.01)
            << preset << ": " << saveForInspection(on.image, "lod-" + preset);
    }
}

TEST_F(LodTest, ALargerImageDrawsFinerSpheres) {
    const Frame smallOn = renderWith("park", true, {160, 120});
    const Frame largeOn = renderWith("park", true, {1280, 960});
    const Frame smallOff = renderWith("park", false, {160, 120});
    const Frame largeOff = renderWith("park", false, {1280, 960});
    EXPECT_EQ(smallOff.stats.triangles, largeOff.stats.triangles);
    EXPECT_LT(smallOn.stats.triangles, largeOn.stats.triangles);
    EXPECT_LT(largeOn.stats.triangles, largeOff.stats.triangles);
}

TEST_F(LodTest, AShadowMapPicksLevelsByItsOwnTexels) {
    // The same camera image size, shadow maps of different sizes.
    const auto triangles = [](const char* side, bool lod) {
        return renderWith("shadows-csm", lod, kSize, {{"shadows.cascade_size", side}})
            .stats.triangles;
    };
    // Without levels of detail the sizes differ only by what each cascade's snapping to
    // its texels culls at its edges (a sphere or so); with them, by many coarser spheres.
    const long long withoutLod = triangles("4096", false) - triangles("512", false);
    const long long withLod = triangles("4096", true) - triangles("512", true);
    EXPECT_GT(withLod, 20 * std::max(std::llabs(withoutLod), 960LL))
        << withLod << " against " << withoutLod;
}

} // namespace
} // namespace pfx::test
