// The showcase preset (the viewer's default, the README's first image): every technique
// of the assignment shows in its first frame. With one technique switched off the frame
// changes, in a region of its own, by more than rounding; so a technique that went missing
// from the showcase (or stopped drawing there) fails here.

#include "GlTestSupport.h"

#include "render/Presets.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace pfx::test {
namespace {

using ShowcaseTest = GlTest;

constexpr glm::ivec2 kSize{320, 180};

Image showcaseFrame(const std::vector<std::pair<std::string, std::string>>& sets) {
    const Preset preset = findPreset("showcase");
    auto r = makeRenderer(preset, sets);
    return renderImage(*r, kSize, *preset.camera, 2);
}

TEST_F(ShowcaseTest, EveryTechniqueOfTheAssignmentIsOnAndShows) {
    const Preset preset = findPreset("showcase");
    const Image all = showcaseFrame({});
    // Each technique, with the least share of the frame it must change (measured at
    // 320x180: about three times as much; the relief walls and the paint wall are small,
    // far away).
    const std::vector<std::pair<std::string, double>> techniques = {
        {"fisheye", 0.25}, {"glass", 0.0008},  {"dof", 0.02},      {"hatching", 0.004},
        {"paint", 0.0008}, {"shadows", 0.007}, {"relief", 0.0008}, {"ssao", 0.025},
    };
    for (const auto& [name, least] : techniques) {
        const std::string key = name + ".enabled";
        ASSERT_TRUE(preset.params.contains(key) && preset.params[key].get<bool>())
            << "the showcase does not turn " << name << " on";
        const Image without = showcaseFrame({{key, "false"}});
        const double changed = differingFraction(all, without, 12);
        EXPECT_GT(changed, least) << name << " changes only " << changed * 100.0
                                  << " % of the showcase's frame";
        std::printf("showcase without %-9s: %.4f of the pixels change\n", name.c_str(), changed);
    }
}

TEST_F(ShowcaseTest, TheShowcaseIsInColour) {
    // Not the washed-out pencil drawing of the `all` preset: the lawn is green, the sky blue.
    const Image img = showcaseFrame({});
    double saturation = 0.0;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            const std::uint8_t* p = img.at(x, y);
            const int hi = std::max({p[0], p[1], p[2]});
            const int lo = std::min({p[0], p[1], p[2]});
            saturation += hi > 0 ? static_cast<double>(hi - lo) / hi : 0.0;
        }
    }
    EXPECT_GT(saturation / (img.width * img.height), 0.3);
}

TEST_F(ShowcaseTest, ItsTourStartsAtItsCameraAndReturnsThere) {
    const Preset preset = findPreset("showcase");
    ASSERT_GE(preset.tour.size(), 8u) << "the tour should stop at each technique";
    const CameraPath tour = CameraPath::keys(preset.tour, preset.source);
    EXPECT_EQ(tour.at(0.0), *preset.camera);
    EXPECT_EQ(tour.at(tour.duration()), *preset.camera); // it loops without a jump
}

} // namespace
} // namespace pfx::test
