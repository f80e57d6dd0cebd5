// Golden images of the presets: a second line behind the property tests,
// catching any unintended change of the picture (with tolerances for
// rounding differences). Regenerate with PARKFX_UPDATE_GOLDEN=1 after an
// intended change, and look at the new images before committing them.

#include "GlTestSupport.h"

#include "render/Presets.h"

#include <algorithm>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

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

/// Every built-in preset: a new one has a golden image as soon as it is added.
std::vector<std::string> presetNames() {
    std::vector<std::string> names;
    for (const Preset& p : builtinPresets()) {
        names.push_back(p.name);
    }
    return names;
}

INSTANTIATE_TEST_SUITE_P(Presets, GoldenTest, ::testing::ValuesIn(presetNames()),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                             std::string name = param.param;
                             std::replace(name.begin(), name.end(), '-', '_');
                             return name;
                         });

/// Variations that have no preset of their own.
struct Variation {
    const char* name;
    const char* preset;
    std::vector<std::pair<std::string, std::string>> sets;
    CameraPose camera;
};

/// Names the variation in CTest's listing (instead of its bytes).
[[maybe_unused]] void PrintTo(const Variation& v, std::ostream* os) {
    *os << v.name;
}

class GoldenVariationTest : public GlTest, public ::testing::WithParamInterface<Variation> {};

TEST_P(GoldenVariationTest, MatchesItsGoldenImage) {
    const Variation& v = GetParam();
    auto r = makeRenderer();
    r->applyPreset(findPreset(v.preset));
    r->params().set("scene.texture_size", "128");
    for (const auto& [key, value] : v.sets) {
        r->params().set(key, value);
    }
    expectMatchesGolden(renderImage(*r, {256, 192}, v.camera), v.name);
}

INSTANTIATE_TEST_SUITE_P(
    Variations, GoldenVariationTest,
    ::testing::Values(Variation{"relief-split",
                                "relief",
                                {{"relief.split", "true"}},
                                CameraPose{{15.2f, 1.0f, -1.6f}, 42.0f, -4.0f}},
                      Variation{"hatching-improved",
                                "hatching",
                                {{"hatching.light", "scene"},
                                 {"hatching.weights", "fragment"},
                                 {"hatching.outline", "true"},
                                 {"hatching.tint", "true"},
                                 {"light.sun", "true"}},
                                CameraPose{{6.0f, 2.6f, 32.0f}, -40.0f, -14.0f}}),
    [](const ::testing::TestParamInfo<Variation>& param) {
        std::string name = param.param.name;
        std::replace(name.begin(), name.end(), '-', '_');
        return name;
    });

} // namespace
} // namespace pfx::test
