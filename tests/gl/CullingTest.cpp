// Culling (render.culling): the objects outside each view are left out, and the
// image is exactly the image without it.

#include "GlTestSupport.h"

#include "render/Presets.h"
#include "render/Renderer.h"

#include <gtest/gtest.h>

#include <string>

namespace pfx::test {
namespace {

constexpr glm::ivec2 kSize{160, 120};

struct Frame {
    Image image;
    FrameStats stats;
};

Frame renderWith(const std::string& preset, const CameraPose& camera, bool culling) {
    auto r = makeRenderer();
    r->applyPreset(findPreset(preset));
    r->params().set("scene.texture_size", "128");
    if (preset == "fisheye") {
        r->params().set("fisheye.fov", "100"); // a lens narrow enough to leave some out
    }
    r->params().set("render.culling", culling ? "true" : "false");
    // Levels of detail off: the level a run of instances is drawn at depends on what is
    // culled around it (GpuScene::draw), so only culling is compared here.
    r->params().set("render.lod", "false");
    Frame f;
    f.image = renderImage(*r, kSize, camera);
    f.stats = r->frameStats();
    return f;
}

using CullingTest = GlTest;

// From the park's south-west corner looking out of the park: almost nothing is in view.
const CameraPose kOutwards{{-30.0f, 2.0f, 30.0f}, 225.0f, 0.0f};
// From the same corner looking in.
const CameraPose kInwards{{-30.0f, 2.0f, 30.0f}, 45.0f, -5.0f};

TEST_F(CullingTest, AViewOutOfTheParkDrawsFewInstancesAndTheSameImage) {
    const Frame on = renderWith("park", kOutwards, true);
    const Frame off = renderWith("park", kOutwards, false);
    EXPECT_EQ(off.stats.instancesCulled, 0);
    EXPECT_GT(on.stats.instancesCulled, off.stats.instancesDrawn / 2)
        << "drawn " << on.stats.instancesDrawn << " of " << off.stats.instancesDrawn;
    EXPECT_EQ(on.stats.instancesDrawn + on.stats.instancesCulled, off.stats.instancesDrawn);
    EXPECT_EQ(differingFraction(on.image, off.image), 0.0);
}

TEST_F(CullingTest, EveryViewIsCulledAndNoneLosesAnything) {
    // Shadow maps (spot and cascades), cube faces (glass, per-pixel fisheye), the
    // G-buffer (SSAO, DoF) and the per-vertex lens: each image equals the unculled one.
    for (const std::string preset :
         {"shadows-vsm", "shadows-csm", "glass", "fisheye", "ssao", "dof"}) {
        const Preset p = findPreset(preset);
        const CameraPose camera = *p.camera;
        const Frame on = renderWith(preset, camera, true);
        const Frame off = renderWith(preset, camera, false);
        EXPECT_GT(on.stats.instancesCulled, 0) << preset;
        EXPECT_EQ(on.stats.instancesDrawn + on.stats.instancesCulled, off.stats.instancesDrawn)
            << preset;
        EXPECT_EQ(differingFraction(on.image, off.image), 0.0)
            << preset << ": " << saveForInspection(on.image, "culling-" + preset);
    }
}

TEST_F(CullingTest, OnlyTheLensDrawsTheFinelyTessellatedGroundPathsAndHedges) {
    const auto triangles = [&](bool lens) {
        auto r = makeRenderer();
        r->applyPreset(findPreset("park"));
        r->params().set("scene.texture_size", "128");
        r->params().set("render.culling", "false");
        r->params().set("render.lod", "false"); // the lens's sizes differ from the camera's
        r->params().set("fisheye.enabled", lens ? "true" : "false");
        renderImage(*r, kSize, kInwards);
        return r->frameStats().triangles;
    };
    // The lawn (200 x 200 cells) and the meadow (120 x 120) against their coarse
    // copies (20 x 20, 12 x 12), two triangles a cell; the four avenues (6 x 80 cells
    // against 1 x 6) and the eight hedges (boxes of 3488 triangles against 68).
    const long long fineMinusCoarse = 2LL * (200 * 200 + 120 * 120 - 20 * 20 - 12 * 12) +
                                      4LL * 2 * (6 * 80 - 1 * 6) + 8LL * (3488 - 68);
    EXPECT_EQ(triangles(true) - triangles(false), fineMinusCoarse);
}

TEST_F(CullingTest, LookingInDrawsMoreThanLookingOut) {
    const Frame in = renderWith("park", kInwards, true);
    const Frame out = renderWith("park", kOutwards, true);
    EXPECT_GT(in.stats.instancesDrawn, out.stats.instancesDrawn * 3);
}

} // namespace
} // namespace pfx::test
