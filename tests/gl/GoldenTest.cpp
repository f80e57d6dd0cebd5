// Golden images of the presets: a second line behind the property tests,
// catching any unintended change of the picture (with tolerances for
// rounding differences). Regenerate with PARKFX_UPDATE_GOLDEN=1 after an
// intended change, and look at the new images before committing them.

#include "GlTestSupport.h"

#include "render/Presets.h"

namespace pfx::test {
namespace {

class GoldenTest : public GlTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(GoldenTest, PresetMatchesItsGoldenImage) {
    const Preset preset = findPreset(GetParam());
    auto r = makeRenderer();
    r->applyPreset(preset);
    r->params().set("scene.texture_size", "128");
    const Image img = renderImage(*r, {256, 192}, *preset.camera, preset.frames);
    expectMatchesGolden(img, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Presets, GoldenTest,
                         ::testing::Values("park", "dusk", "fisheye", "glass", "dof", "ssao",
                                           "shadows-vsm", "shadows-pcf", "shadows-csm"));

} // namespace
} // namespace pfx::test
