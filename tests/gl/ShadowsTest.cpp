// Shadows on the GPU, on a test scene (a square occluder 2.5 m above a white
// floor, the spot lamp 6 m up and 2 m to the side, so the shadow falls
// beside the occluder as the camera looks straight down):
// - every mode darkens the floor under the occluder by a clear margin;
// - the hard map's edge has no in-between values, PCF's and VSM's ramp
//   monotonically;
// - VSM's moments are Z and Z^2 (+ the small derivative term) of the floor;
// - each cascade shades the view depths the CPU's split scheme gives it;
// - a camera move of less than a texel leaves the sun's shadow at fixed
//   world points unchanged (and without snapping it does not).

#include "GlTestSupport.h"

#include "effects/shadows/ShadowMath.h"
#include "effects/shadows/Shadows.h"
#include "render/Settings.h"
#include "scene/MeshGen.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstring>

namespace pfx::test {
namespace {

constexpr glm::ivec2 kSize{256, 192};
const glm::vec3 kLamp{-2.0f, 6.0f, 0.0f};
const glm::vec3 kLampDirection = glm::normalize(glm::vec3(2.0f, -6.0f, 0.0f));
// The occluder's square (x, z in [-0.5, 0.5]) casts onto x in [0.571, 2.286], z in [-0.857, 0.857].
constexpr float kShadowCenterX = 1.43f;
constexpr float kShadowEdgeX = 2.286f;
const CameraPose kTopView{{0.0f, 9.0f, 0.001f}, 0.0f, -89.0f};

glm::mat4 at(glm::vec3 p) {
    return glm::translate(glm::mat4(1.0f), p);
}

Material white() {
    Material m;
    m.name = "white";
    m.ambient = glm::vec3(0.0f);
    m.diffuse = glm::vec3(0.8f);
    return m;
}

std::unique_ptr<Scene> occluderScene() {
    auto s = std::make_unique<Scene>();
    const int mat = s->addMaterial(white());
    s->add(s->addMesh("floor", meshgen::grid({40.0f, 40.0f}, {40, 40})), mat, glm::mat4(1.0f));
    s->instances.back().castsShadow = false;
    s->add(s->addMesh("occluder", meshgen::box({1.0f, 0.1f, 1.0f}, 0.25f)), mat,
           at({0.0f, 2.5f, 0.0f}));
    s->layout.spotPosition = kLamp;
    s->layout.spotDirection = kLampDirection;
    return s;
}

std::unique_ptr<Renderer>
spotRenderer(const std::vector<std::pair<std::string, std::string>>& sets) {
    auto r = makeRenderer();
    r->setCustomScene(occluderScene());
    for (const auto& [k, v] :
         std::vector<std::pair<std::string, std::string>>{{"light.intensity", "0"},
                                                          {"light.ambient", "0,0,0"},
                                                          {"light.spot", "true"},
                                                          {"light.spot_color", "1,1,1"},
                                                          {"light.spot_intensity", "1"},
                                                          {"light.spot_softness", "0"},
                                                          {"shadows.enabled", "true"},
                                                          {"shadows.spot_size", "512"}}) {
        r->params().set(k, v);
    }
    for (const auto& [k, v] : sets) {
        r->params().set(k, v);
    }
    return r;
}

Image renderSpot(const std::vector<std::pair<std::string, std::string>>& sets) {
    auto r = spotRenderer(sets);
    return renderImage(*r, kSize, kTopView);
}

/// Luma along the image row through the centre, from x0 to x1.
std::vector<float> row(const Image& img, int x0, int x1) {
    std::vector<float> v;
    for (int x = x0; x <= x1; ++x) {
        v.push_back(luma(img, x, kSize.y / 2));
    }
    return v;
}

/// The image column where world x lands on the centre row, seen from kTopView.
int columnOf(float worldX) {
    const float f = static_cast<float>(kSize.y) * 0.5f / std::tan(glm::radians(30.0f));
    return static_cast<int>(static_cast<float>(kSize.x) * 0.5f + worldX / 9.0f * f);
}

using ShadowsTest = GlTest;

TEST_F(ShadowsTest, EveryModeDarkensTheFloorUnderTheOccluder) {
    for (const char* mode : {"hard", "pcf", "vsm"}) {
        const Image img = renderSpot({{"shadows.spot_mode", mode}});
        const float under = luma(img, columnOf(kShadowCenterX), kSize.y / 2);
        const float outside = luma(img, columnOf(-2.0f), kSize.y / 2);
        EXPECT_GT(outside, under + 80.0f)
            << mode << ": " << saveForInspection(img, std::string("shadow-") + mode);
    }
    const Image off = renderSpot({{"shadows.spot_mode", "off"}});
    const Image hard = renderSpot({{"shadows.spot_mode", "hard"}});
    EXPECT_GT(luma(off, columnOf(kShadowCenterX), kSize.y / 2),
              luma(hard, columnOf(kShadowCenterX), kSize.y / 2) + 80.0f)
        << "with shadows off the shadow's place is lit";
}

/// In-between pixels across the shadow's edge (20-80 % from shadow to light)
/// and whether the ramp runs one way only.
struct Edge {
    int between = 0;
    bool monotone = true;
};

Edge edgeOf(const Image& img) {
    // Across the shadow's far edge, from inside the shadow out into the light.
    const std::vector<float> v =
        row(img, columnOf(kShadowEdgeX - 0.6f), columnOf(kShadowEdgeX + 0.6f));
    const float lo = *std::min_element(v.begin(), v.end());
    const float hi = *std::max_element(v.begin(), v.end());
    Edge e;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const float t = (v[i] - lo) / std::max(hi - lo, 1.0f);
        e.between += (t > 0.2f && t < 0.8f) ? 1 : 0;
        if (i > 0 && v[i] < v[i - 1] - 2.0f) {
            e.monotone = false; // it should only get brighter outwards
        }
    }
    return e;
}

TEST_F(ShadowsTest, HardEdgeIsStepPcfAndVsmRamp) {
    const Edge hard = edgeOf(renderSpot({{"shadows.spot_mode", "hard"}}));
    const Edge pcf = edgeOf(renderSpot(
        {{"shadows.spot_mode", "pcf"}, {"shadows.pcf_kernel", "7"}, {"shadows.pcf_radius", "3"}}));
    const Edge vsm = edgeOf(renderSpot({{"shadows.spot_mode", "vsm"},
                                        {"shadows.vsm_blur", "8"},
                                        {"shadows.vsm_filter", "linear"}}));
    EXPECT_LE(hard.between, 1) << "the hard shadow's edge has in-between values";
    EXPECT_GE(pcf.between, 3);
    EXPECT_TRUE(pcf.monotone);
    EXPECT_GE(vsm.between, 3);
    EXPECT_TRUE(vsm.monotone);
}

TEST_F(ShadowsTest, VsmMomentsAreTheLightsLinearDepth) {
    auto r = spotRenderer({{"shadows.spot_mode", "vsm"}});
    renderImage(*r, kSize, kTopView);
    const gl::Texture* moments = r->findTarget("shadows.spot.moments")->texture();
    ASSERT_NE(moments, nullptr);
    const auto raw = moments->read(0, GL_RG, GL_FLOAT);
    const int side = moments->size().x;
    const auto texel = [&](int x, int y) {
        const std::size_t k = (static_cast<std::size_t>(y) * side + x) * 2;
        float v[2];
        std::memcpy(v, raw.data() + k * sizeof(float), sizeof(v));
        return glm::vec2(v[0], v[1]);
    };
    const Settings& s = r->settings();
    const glm::mat4 m = shadow::spotViewProjection(kLamp, kLampDirection, s.light.spotAngle, 0.1f,
                                                   s.light.spotRange);
    for (const glm::vec3& p :
         {glm::vec3(3.0f, 0, 0.5f), glm::vec3(-3.0f, 0, 1.0f), glm::vec3(0.5f, 0, -3.5f)}) {
        const glm::vec4 c = m * glm::vec4(p, 1.0f);
        const glm::vec2 uv = glm::vec2(c) / c.w * 0.5f + 0.5f;
        const glm::ivec2 t = glm::ivec2(uv * static_cast<float>(side));
        const glm::vec2 got = texel(t.x, t.y);
        // The texel's centre on the floor: Z = distance / far of that point.
        const float z = glm::length(p - kLamp) / s.light.spotRange;
        EXPECT_NEAR(got.x, z, 0.005f) << p.x << "," << p.z;
        const float variance = got.y - got.x * got.x;
        EXPECT_GE(variance, -1e-6f);
        EXPECT_LT(variance, 1e-4f) << "M2 is not Z^2 plus a small derivative term";
    }
}

TEST_F(ShadowsTest, EachCascadeShadesTheDepthsTheSplitsGiveIt) {
    auto r = makeRenderer();
    auto scene = std::make_unique<Scene>();
    scene->add(scene->addMesh("floor", meshgen::grid({400.0f, 400.0f}, {100, 100})),
               scene->addMaterial(white()), glm::mat4(1.0f));
    r->setCustomScene(std::move(scene));
    for (const auto& [k, v] :
         std::vector<std::pair<std::string, std::string>>{{"light.intensity", "0"},
                                                          {"light.ambient", "0.5,0.5,0.5"},
                                                          {"light.sun", "true"},
                                                          {"shadows.enabled", "true"},
                                                          {"shadows.sun_mode", "pcf"},
                                                          {"shadows.cascades", "4"},
                                                          {"shadows.cascade_debug", "true"},
                                                          {"shadows.sun_distance", "80"}}) {
        r->params().set(k, v);
    }
    const CameraPose pose{{0.0f, 2.0f, 0.0f}, 0.0f, -10.0f};
    const Image img = renderImage(*r, kSize, pose);
    const auto& shadows = r->settings();
    const std::vector<float> splits = shadow::cascadeSplits(
        shadows.camera.nearPlane, 80.0f, 4, shadows.params().require("shadows.lambda").as<float>());
    const Camera cam(pose);
    const glm::mat4 invViewProj = glm::inverse(r->projection(kSize) * cam.view());
    int checked = 0;
    int wrong = 0;
    for (int y = kSize.y / 2 + 2; y < kSize.y; y += 3) {
        const int x = kSize.x / 2;
        // The floor point seen through this pixel, and its planar view depth.
        const glm::vec2 ndc{0.0f, 1.0f - (static_cast<float>(y) + 0.5f) / kSize.y * 2.0f};
        const glm::vec4 farPoint = invViewProj * glm::vec4(ndc, 1.0f, 1.0f);
        const glm::vec3 dir = glm::normalize(glm::vec3(farPoint) / farPoint.w - pose.position);
        if (dir.y >= -1e-3f) {
            continue;
        }
        const glm::vec3 hit = pose.position + dir * (-pose.position.y / dir.y);
        const float depth = glm::dot(hit - pose.position, cam.forward());
        const int expected = shadow::cascadeIndex(splits, depth);
        const bool nearSplit = std::any_of(
            splits.begin(), splits.end(), [&](float s) { return std::abs(depth - s) < 0.04f * s; });
        if (nearSplit || depth > 78.0f) {
            continue;
        }
        const std::uint8_t* p = img.at(x, y);
        // Debug tints: 0 red, 1 green, 2 blue, 3 yellow.
        const int r8 = p[0];
        const int g8 = p[1];
        const int b8 = p[2];
        const int got = (r8 > g8 + 20 && r8 > b8 + 20)   ? 0
                        : (g8 > r8 + 20 && g8 > b8 + 20) ? 1
                        : (b8 > r8 + 20 && b8 > g8 + 20) ? 2
                        : (r8 > b8 + 40 && g8 > b8 + 40) ? 3
                                                         : -1;
        ++checked;
        wrong += got == expected ? 0 : 1;
    }
    EXPECT_GT(checked, 20) << saveForInspection(img, "csm-debug");
    EXPECT_EQ(wrong, 0) << saveForInspection(img, "csm-debug");
}

/// Hard sun shadow at world point p from a cascade read back as depths (GL rows bottom first).
float sunFactor(const std::vector<float>& depth, int side, const glm::mat4& m, glm::vec3 p) {
    const glm::vec3 c = glm::vec3(m * glm::vec4(p, 1.0f)) * 0.5f + 0.5f;
    const glm::ivec2 t = glm::clamp(glm::ivec2(glm::vec2(c) * static_cast<float>(side)),
                                    glm::ivec2(0), glm::ivec2(side - 1));
    return c.z <= depth[static_cast<std::size_t>(t.y) * side + t.x] ? 1.0f : 0.0f;
}

/// Moves the camera by a fraction of the first cascade's texel and counts
/// world points whose shadow changes.
int shadowChangesAfterATinyMove(bool snap) {
    auto r = makeRenderer();
    auto scene = std::make_unique<Scene>();
    const int mat = scene->addMaterial(white());
    scene->add(scene->addMesh("floor", meshgen::grid({200.0f, 200.0f}, {50, 50})), mat,
               glm::mat4(1.0f));
    scene->instances.back().castsShadow = false;
    const int post = scene->addMesh("post", meshgen::cylinder(0.15f, 3.0f, 12, 4, true));
    for (int i = 0; i < 12; ++i) {
        const float fi = static_cast<float>(i);
        scene->add(post, mat, at({-6.0f + 1.1f * fi, 0.0f, -8.0f + 0.37f * fi}));
    }
    r->setCustomScene(std::move(scene));
    for (const auto& [k, v] : std::vector<std::pair<std::string, std::string>>{
             {"light.sun", "true"},
             {"shadows.enabled", "true"},
             {"shadows.sun_mode", "pcf"},
             {"shadows.cascades", "1"},
             {"shadows.sun_distance", "30"},
             {"shadows.cascade_size", "512"},
             {"shadows.snap", snap ? "true" : "false"}}) {
        r->params().set(k, v);
    }
    CameraPose pose{{0.3f, 2.0f, 4.0f}, 10.0f, -15.0f};
    std::vector<std::vector<float>> depths;
    std::vector<glm::mat4> matrices;
    const auto* effect = [&]() -> const Shadows* {
        for (const auto& e : r->settings().effects) {
            if (const auto* s = dynamic_cast<const Shadows*>(e.get())) {
                return s;
            }
        }
        return nullptr;
    }();
    float texel = 0.0f;
    for (int frame = 0; frame < 2; ++frame) {
        renderImage(*r, {128, 96}, pose);
        const gl::Texture* tex = r->findTarget("shadows.sun.depth")->texture();
        const auto raw = tex->read(0, GL_DEPTH_COMPONENT, GL_FLOAT);
        const std::size_t layer = static_cast<std::size_t>(tex->size().x) * tex->size().y;
        std::vector<float> d(layer);
        std::memcpy(d.data(), raw.data(), layer * sizeof(float)); // cascade 0
        depths.push_back(std::move(d));
        matrices.push_back(effect->block().sunMatrix[0]);
        texel = effect->cascades()[0].texelWorld;
        pose.position += glm::vec3(0.37f, 0.0f, 0.21f) * texel; // well under a texel
    }
    int changed = 0;
    for (float x = -8.0f; x <= 8.0f; x += 0.0731f) {
        for (float z = -12.0f; z <= 0.0f; z += 0.0817f) {
            const glm::vec3 p{x, 0.0f, z};
            changed += sunFactor(depths[0], 512, matrices[0], p) !=
                               sunFactor(depths[1], 512, matrices[1], p)
                           ? 1
                           : 0;
        }
    }
    return changed;
}

TEST_F(ShadowsTest, SnappedCascadesDoNotShimmerWhenTheCameraMoves) {
    EXPECT_EQ(shadowChangesAfterATinyMove(true), 0);
    EXPECT_GT(shadowChangesAfterATinyMove(false), 0) << "the test cannot see shimmering";
}

} // namespace
} // namespace pfx::test
