// Relief mapping on the GPU, on a test wall whose maps hold a known pattern
// (a raised white bar across a deep grey field, loaded with relief.maps):
// - seen from above at an angle, the bar's edges appear where the CPU twin of
//   the search puts them, displaced from where bump mapping shows them;
// - more linear steps bring the picture closer to the exact search;
// - a semi-transparent wall shows what is behind it;
// - each wall's own light lights that wall only.

#include "GlTestSupport.h"

#include "core/Error.h"
#include "effects/relief/ReliefMath.h"
#include "render/Presets.h"
#include "scene/MeshGen.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <filesystem>

namespace pfx::test {
namespace {

constexpr glm::ivec2 kSize{256, 192};
constexpr int kMap = 256;
constexpr float kDepth = 0.12f; // relief depth, m
const glm::vec3 kEye{0.0f, 1.6f, 2.2f};

/// Depth of the bar pattern: a raised bar (depth 0) for v in [0.4, 0.6], deep (1) elsewhere.
float barDepth(glm::vec2 uv) {
    const float v = uv.y - std::floor(uv.y);
    return (v >= 0.4f && v < 0.6f) ? 0.0f : 1.0f;
}

/// Depth of the saw pattern: ramps from the outer surface to the deepest over each period.
float sawDepth(glm::vec2 uv) {
    return uv.y - std::floor(uv.y);
}

/// Writes a pattern's maps (relief: flat normals, the pattern's depth). Bar: a white bar
/// on grey. Saw: the colour is a grey ramp of v, so a pixel's grey tells where the search hit.
std::filesystem::path writeMaps(bool saw) {
    const auto dir =
        std::filesystem::temp_directory_path() / (saw ? "parkfx-relief-saw" : "parkfx-relief-bar");
    std::filesystem::create_directories(dir);
    Image color(kMap, kMap, 4);
    Image relief(kMap, kMap, 4);
    for (int y = 0; y < kMap; ++y) {
        for (int x = 0; x < kMap; ++x) {
            const glm::vec2 uv{(static_cast<float>(x) + 0.5f) / static_cast<float>(kMap),
                               (static_cast<float>(y) + 0.5f) / static_cast<float>(kMap)};
            const float d = saw ? sawDepth(uv) : barDepth(uv);
            const std::uint8_t c =
                saw ? static_cast<std::uint8_t>(40.0f + 200.0f * uv.y) : (d < 0.5f ? 255 : 60);
            std::uint8_t* pc = color.at(x, y);
            pc[0] = pc[1] = pc[2] = c;
            pc[3] = 255;
            std::uint8_t* pr = relief.at(x, y);
            pr[0] = 128;
            pr[1] = 128;
            pr[2] = 255;
            pr[3] = static_cast<std::uint8_t>(d * 255.0f);
        }
    }
    savePng(dir / "color.png", color);
    savePng(dir / "relief.png", relief);
    return dir;
}

/// A 2 x 2 m wall facing +Z at the origin (its front face at z = 0.05), tagged as relief wall 0.
std::unique_ptr<Scene> wallScene() {
    auto s = std::make_unique<Scene>();
    Material m;
    m.name = "wall";
    s->add(s->addMesh("wall", meshgen::box({2.0f, 2.0f, 0.1f}, 0.25f)), s->addMaterial(m),
           glm::mat4(1.0f), kTagRelief, 0);
    s->layout.reliefWalls[0] = glm::mat4(1.0f);
    s->layout.reliefWalls[1] = glm::translate(glm::mat4(1.0f), glm::vec3(30, 0, 0));
    s->layout.reliefWalls[2] = glm::translate(glm::mat4(1.0f), glm::vec3(60, 0, 0));
    return s;
}

Image renderWall(const std::vector<std::pair<std::string, std::string>>& sets, bool saw = false) {
    static const std::filesystem::path bar = writeMaps(false);
    static const std::filesystem::path sawMaps = writeMaps(true);
    const std::filesystem::path& maps = saw ? sawMaps : bar;
    auto r = makeRenderer();
    r->setCustomScene(wallScene());
    for (const auto& [k, v] :
         std::vector<std::pair<std::string, std::string>>{{"relief.enabled", "true"},
                                                          {"relief.maps", maps.string()},
                                                          {"relief.depth", std::to_string(kDepth)},
                                                          {"relief.sun_direction", "0,0,1"},
                                                          {"relief.intensity", "1"},
                                                          {"camera.fov", "50"}}) {
        r->params().set(k, v);
    }
    for (const auto& [k, v] : sets) {
        r->params().set(k, v);
    }
    return renderImage(*r, kSize, lookAt(kEye, {0.0f, 0.0f, 0.0f}));
}

/// The texture coordinate the twin finds through pixel (x, y) (rows top first): the
/// view ray meets the front face, then (relief) the search finds the hit.
std::optional<glm::vec2> twinHit(int x, int y, bool reliefSearch, int linear, int binary,
                                 const relief::DepthField& depth) {
    const float aspect = static_cast<float>(kSize.x) / static_cast<float>(kSize.y);
    const glm::mat4 proj = glm::perspective(glm::radians(50.0f), aspect, 0.1f, 400.0f);
    const glm::mat4 view = Camera(lookAt(kEye, {0, 0, 0})).view();
    const glm::vec2 pixel = glm::vec2(x, y) + 0.5f;
    const glm::vec2 ndc{pixel.x / static_cast<float>(kSize.x) * 2.0f - 1.0f,
                        1.0f - pixel.y / static_cast<float>(kSize.y) * 2.0f};
    const glm::vec4 far = glm::inverse(proj * view) * glm::vec4(ndc, 1.0f, 1.0f);
    const glm::vec3 dir = glm::normalize(glm::vec3(far) / far.w - kEye);
    const float t = (0.05f - kEye.z) / dir.z;
    const glm::vec3 p = kEye + dir * t;
    if (std::abs(p.x) > 0.95f || std::abs(p.y) > 0.95f) {
        return std::nullopt;
    }
    glm::vec2 uv{p.x + 1.0f, p.y + 1.0f}; // metric UVs from the face's lower-left corner
    if (reliefSearch) {
        const relief::Entry e = relief::entry(dir, uv, kDepth); // tangent space = world here
        uv = relief::search(depth, e, linear, binary).uv;
    }
    return uv;
}

/// Pixels of the wall where the rendering and the twin disagree about the bar.
int mismatches(const Image& img, bool reliefSearch, int linear, int binary) {
    int wrong = 0;
    for (int y = 0; y < kSize.y; ++y) {
        for (int x = kSize.x / 2 - 20; x < kSize.x / 2 + 20; ++x) {
            const auto hit = twinHit(x, y, reliefSearch, linear, binary, barDepth);
            if (!hit) {
                continue;
            }
            const bool white = luma(img, x, y) > 150.0f;
            wrong += white != (barDepth(*hit) < 0.5f) ? 1 : 0;
        }
    }
    return wrong;
}

using ReliefTest = GlTest;

TEST_F(ReliefTest, BarAppearsWhereTheSearchPutsItAndBumpShowsNoDisplacement) {
    const Image reliefImg = renderWall(
        {{"relief.mode", "relief"}, {"relief.linear_steps", "64"}, {"relief.binary_steps", "8"}});
    const Image bump = renderWall({{"relief.mode", "bump"}});
    // Each picture matches its own twin to within the bar's edge pixels (about a
    // pixel at each of the four edges the 40 sampled columns cross)...
    const int reliefOwn = mismatches(reliefImg, true, 64, 8);
    const int bumpOwn = mismatches(bump, false, 0, 0);
    EXPECT_LT(reliefOwn, 220) << saveForInspection(reliefImg, "relief-bar");
    EXPECT_LT(bumpOwn, 220) << saveForInspection(bump, "bump-bar");
    // ...and not the other's: the relief really moved the bar's edges, bump did not.
    EXPECT_GT(mismatches(reliefImg, false, 0, 0), reliefOwn * 2) << "relief shows no displacement";
    EXPECT_GT(mismatches(bump, true, 64, 8), bumpOwn * 2);
}

TEST_F(ReliefTest, TheGBufferHoldsTheSearchedSurface) {
    // SSAO's composite view shows the G-buffer's diffuse colour: the relief
    // walls must be there as the search finds them, not as plain boxes.
    const Image composite = renderWall({{"relief.mode", "relief"},
                                        {"relief.linear_steps", "64"},
                                        {"relief.binary_steps", "8"},
                                        {"ssao.enabled", "true"},
                                        {"ssao.view", "composite"},
                                        {"ssao.strength", "0"}});
    const int own = mismatches(composite, true, 64, 8);
    EXPECT_LT(own, 220) << saveForInspection(composite, "relief-gbuffer");
    EXPECT_GT(mismatches(composite, false, 0, 0), own * 2) << "the G-buffer shows no relief";
}

TEST_F(ReliefTest, MoreLinearStepsReduceTheStairSteps) {
    // The saw pattern's slopes: too few linear steps show as terraces. Against
    // the search with 256 linear and 12 binary steps (the bar test above checks
    // that one against the CPU twin), the error must fall with more steps.
    const auto render = [&](const char* linear, const char* binary) {
        return renderWall({{"relief.mode", "relief"},
                           {"relief.linear_steps", linear},
                           {"relief.binary_steps", binary}},
                          true);
    };
    const Image exact = render("256", "12");
    const auto error = [&](const Image& img) {
        double sum = 0.0;
        for (std::size_t i = 0; i < img.pixels.size(); ++i) {
            sum += std::abs(int(img.pixels[i]) - int(exact.pixels[i]));
        }
        return sum / static_cast<double>(img.pixels.size());
    };
    const double coarse = error(render("3", "0"));
    const double fine = error(render("48", "0"));
    EXPECT_GT(coarse, 2.0 * fine) << "3 steps: " << coarse << ", 48 steps: " << fine;
    EXPECT_GT(coarse, 0.5) << "3 steps look exact: the test cannot see terraces";
}

TEST_F(ReliefTest, SemiTransparentWallShowsWhatIsBehind) {
    const auto behind = [&](const char* opacity) {
        static const std::filesystem::path maps = writeMaps(false);
        auto r = makeRenderer();
        auto s = wallScene();
        s->add(s->addMesh("behind", meshgen::box({1.0f, 3.0f, 0.2f}, 0.25f)),
               s->addMaterial(emissive({1.0f, 0.0f, 0.0f})),
               glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -2.0f)));
        r->setCustomScene(std::move(s));
        r->params().set("relief.enabled", "true");
        r->params().set("relief.maps", maps.string());
        r->params().set("relief.opacity", std::string(opacity) + ",1,1");
        const Image img = renderImage(*r, kSize, lookAt({0.0f, 0.0f, 3.0f}, {0.0f, 0.0f, 0.0f}));
        const std::uint8_t* p =
            img.at(kSize.x / 2, kSize.y / 2 + 30); // the wall, in front of the box
        return static_cast<int>(p[0]) - static_cast<int>(p[1]);
    };
    EXPECT_LT(behind("1"), 10) << "an opaque wall showed the box behind it";
    EXPECT_GT(behind("0.5"), 25) << "the semi-transparent wall hid the box behind it";
}

TEST_F(ReliefTest, EachWallsLightLightsOnlyThatWall) {
    const Preset preset = findPreset("relief");
    const CameraPose pose{{24.0f, 3.0f, 9.0f}, 0.0f, -10.0f}; // all three walls in view
    const auto render = [&](const char* key) {
        auto r = makeRenderer();
        r->applyPreset(preset);
        r->params().set("scene.texture_size", "128");
        r->params().set("relief.map_size", "128");
        r->params().set("light.intensity", "0");
        if (key != nullptr) {
            r->params().set(key, "false");
        }
        return renderImage(*r, kSize, pose);
    };
    const Image all = render(nullptr);
    // The three walls' screen columns (x = 17, 24, 31 m, seen from x = 24 m).
    const auto columnOfWall = [&](float x) {
        const Camera c(pose);
        const glm::mat4 proj = glm::perspective(
            glm::radians(60.0f), static_cast<float>(kSize.x) / kSize.y, 0.1f, 400.0f);
        const glm::vec4 clip = proj * c.view() * glm::vec4(x, 1.0f, -4.35f, 1.0f);
        return static_cast<int>((clip.x / clip.w * 0.5f + 0.5f) * kSize.x);
    };
    const int columns[3] = {columnOfWall(17.0f), columnOfWall(24.0f), columnOfWall(31.0f)};
    const auto wallLuma = [&](const Image& img, int wall) {
        double sum = 0.0;
        for (int y = 70; y < 110; ++y) {
            for (int x = columns[wall] - 8; x <= columns[wall] + 8; ++x) {
                sum += luma(img, x, y);
            }
        }
        return sum / (40.0 * 17.0);
    };
    const char* lights[3] = {"relief.directional", "relief.point", "relief.spot"};
    for (int off = 0; off < 3; ++off) {
        const Image img = render(lights[off]);
        for (int wall = 0; wall < 3; ++wall) {
            const double before = wallLuma(all, wall);
            const double after = wallLuma(img, wall);
            if (wall == off) {
                EXPECT_LT(after, before - 15.0) << lights[off] << " off: its wall did not darken; "
                                                << saveForInspection(img, "relief-light-off");
            } else {
                EXPECT_NEAR(after, before, 1.0) << lights[off] << " off changed wall " << wall;
            }
        }
    }
}

TEST_F(ReliefTest, BadMapsAreRefusedAndTheLastGoodOnesKept) {
    auto r = makeRenderer();
    r->setCustomScene(wallScene());
    r->params().set("relief.enabled", "true");
    renderImage(*r, {64, 48}, lookAt(kEye, {0, 0, 0}));
    try {
        // A file parameter is read when it is set: refused there, or by the frame.
        r->params().set("relief.maps", "/no/such/relief/dir");
        renderImage(*r, {64, 48}, lookAt(kEye, {0, 0, 0}));
        FAIL() << "a missing maps directory was accepted";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("relief.maps"), std::string::npos) << e.what();
    }
    EXPECT_EQ(r->params().require("relief.maps").toString(), "");
    EXPECT_NO_THROW(renderImage(*r, {64, 48}, lookAt(kEye, {0, 0, 0})));
}

} // namespace
} // namespace pfx::test
