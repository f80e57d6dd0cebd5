// Depth of field on the GPU: focusing the near object keeps its edges sharp
// and blurs the far one, focusing the far one swaps that; s = 0 leaves the
// image as it was; the assignment's rejection rule keeps a sharp object from
// bleeding onto the blurred background (and without it, it does); the
// G-buffer's distance (precision = gbuffer) gives the float pass's image
// without a distance pass of its own.

#include "GlTestSupport.h"

#include "render/Presets.h"
#include "scene/MeshGen.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace pfx::test {
namespace {

constexpr glm::ivec2 kSize{256, 192};

glm::mat4 at(glm::vec3 p) {
    return glm::translate(glm::mat4(1.0f), p);
}

/// Near red box (3 m), far green box (15 m), grey wall behind (30 m); all emissive.
std::unique_ptr<Scene> dofScene() {
    auto s = std::make_unique<Scene>();
    s->add(s->addMesh("near", meshgen::box(glm::vec3(0.6f), 0.2f)),
           s->addMaterial(emissive({1.0f, 0.0f, 0.0f})), at({-0.55f, 0.0f, -3.0f}));
    s->add(s->addMesh("far", meshgen::box(glm::vec3(3.0f), 0.5f)),
           s->addMaterial(emissive({0.0f, 1.0f, 0.0f})), at({3.0f, 0.0f, -15.0f}));
    s->add(s->addMesh("wall", meshgen::box({80.0f, 60.0f, 0.5f}, 2.0f)),
           s->addMaterial(emissive({0.2f, 0.2f, 0.2f})), at({0.0f, 0.0f, -30.0f}));
    return s;
}

struct DofImage {
    Image image;
    glm::vec2 nearCenter;
    glm::vec2 farCenter;
};

Image render(const std::vector<std::pair<std::string, std::string>>& sets) {
    auto r = makeRenderer();
    r->setCustomScene(dofScene());
    r->params().set("dof.enabled", "true");
    for (const auto& [k, v] : sets) {
        r->params().set(k, v);
    }
    return renderImage(*r, kSize, CameraPose{{0.0f, 0.0f, 0.0f}, 0.0f, 0.0f});
}

/// How blurred an object's outline is: along the row through its centre, the
/// pixels part way between the object's colour and the grey wall (the object's
/// channel minus the other one, 15-85 % of full). A sharp outline has about
/// one such pixel per edge.
int blurWidth(const Image& img, glm::vec2 center, int channel, int span) {
    const int y = static_cast<int>(center.y);
    const int other = channel == 0 ? 1 : 0;
    int count = 0;
    for (int x = std::max(0, static_cast<int>(center.x) - span);
         x < std::min(img.width, static_cast<int>(center.x) + span); ++x) {
        const std::uint8_t* p = img.at(x, y);
        const float t = static_cast<float>(int(p[channel]) - int(p[other])) / 255.0f;
        count += (t > 0.15f && t < 0.85f) ? 1 : 0;
    }
    return count;
}

/// Focus pixel (from the bottom-left) for a point found at image position c (rows top first).
std::string focusAt(glm::vec2 c) {
    return std::to_string(c.x) + "," + std::to_string(static_cast<float>(kSize.y) - c.y);
}

class DofTest : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        const Image sharp = render({{"dof.s", "0"}});
        m_near = findColor(sharp, {255, 0, 0}, 30).center;
        m_far = findColor(sharp, {0, 255, 0}, 30).center;
        ASSERT_GT(findColor(sharp, {255, 0, 0}, 30).pixels, 100);
        ASSERT_GT(findColor(sharp, {0, 255, 0}, 30).pixels, 100);
    }
    glm::vec2 m_near{0.0f};
    glm::vec2 m_far{0.0f};
};

TEST_F(DofTest, FocusedObjectIsSharpAndTheOtherBlurred) {
    for (const char* precision : {"8bit", "float", "gbuffer"}) {
        SCOPED_TRACE(precision);
        const Image nearFocus = render({{"dof.s", "0.01"},
                                        {"dof.focus", "pixel"},
                                        {"dof.focus_px", focusAt(m_near)},
                                        {"dof.precision", precision}});
        const Image farFocus = render({{"dof.s", "0.01"},
                                       {"dof.focus", "pixel"},
                                       {"dof.focus_px", focusAt(m_far)},
                                       {"dof.precision", precision}});
        const int nearWhenNear = blurWidth(nearFocus, m_near, 0, 30);
        const int farWhenNear = blurWidth(nearFocus, m_far, 1, 30);
        const int nearWhenFar = blurWidth(farFocus, m_near, 0, 30);
        const int farWhenFar = blurWidth(farFocus, m_far, 1, 30);
        EXPECT_LE(nearWhenNear, 3) << saveForInspection(nearFocus, "dof-near");
        EXPECT_LE(farWhenFar, 3) << saveForInspection(farFocus, "dof-far");
        EXPECT_GE(farWhenNear, 6) << "focusing near did not blur the far box";
        EXPECT_GE(nearWhenFar, 6) << "focusing far did not blur the near box";
    }
}

TEST_F(DofTest, GBufferDistanceGivesTheFloatPassImageWithoutThePass) {
    // Both are the 32-bit distance |v| of the same surfaces. s is large so that
    // reading anything else (the planar depth -z, 2-10 % less off the axis)
    // would move the circles of confusion visibly.
    const auto renderWith = [&](const char* precision, std::vector<PassStats>& passes) {
        auto r = makeRenderer();
        r->setCustomScene(dofScene());
        for (const auto& [k, v] :
             std::vector<std::pair<std::string, std::string>>{{"dof.enabled", "true"},
                                                              {"dof.s", "0.05"},
                                                              {"dof.focus", "pixel"},
                                                              {"dof.focus_px", focusAt(m_near)},
                                                              {"dof.precision", precision}}) {
            r->params().set(k, v);
        }
        Image img = renderImage(*r, kSize, CameraPose{{0.0f, 0.0f, 0.0f}, 0.0f, 0.0f});
        passes = r->passStats();
        return img;
    };
    const auto ran = [](const std::vector<PassStats>& passes, const char* name) {
        return std::any_of(passes.begin(), passes.end(),
                           [&](const PassStats& p) { return p.name == name && p.ranLastFrame; });
    };
    std::vector<PassStats> floatPasses;
    std::vector<PassStats> gbufferPasses;
    const Image fromPass = renderWith("float", floatPasses);
    const Image fromGBuffer = renderWith("gbuffer", gbufferPasses);
    EXPECT_TRUE(ran(floatPasses, "dof.distance"));
    EXPECT_FALSE(ran(floatPasses, "gbuffer"));
    EXPECT_FALSE(ran(gbufferPasses, "dof.distance"));
    EXPECT_TRUE(ran(gbufferPasses, "gbuffer"));
    EXPECT_LT(differingFraction(fromPass, fromGBuffer, 2), 0.001)
        << saveForInspection(fromPass, "dof-float-pass") << " "
        << saveForInspection(fromGBuffer, "dof-gbuffer");
    EXPECT_GT(blurWidth(fromGBuffer, m_far, 1, 30), 6) << "the far box is not blurred";
}

TEST_F(DofTest, GBufferDistanceKeepsTheEncodedSkyAndScene) {
    // On the park, with sky: the G-buffer's distance is clamped to [dmin, dmax]
    // as the assignment's 8-bit encoding is, so its image is the assignment's but for the
    // 8-bit steps; the float mode's sky, at the far plane, is blurred far more.
    const Preset preset = findPreset("dof");
    const auto renderWith = [&](const char* precision) {
        auto r = makeRenderer(preset, {{"dof.precision", precision}});
        return renderImage(*r, kSize, *preset.camera);
    };
    const Image encoded = renderWith("8bit");
    const Image gbuffer = renderWith("gbuffer");
    const Image floating = renderWith("float");
    EXPECT_LT(differingFraction(gbuffer, encoded, 2), 0.01)
        << saveForInspection(gbuffer, "dof-gbuffer-park");
    EXPECT_GT(differingFraction(floating, encoded, 2), 0.1) << "the float mode's sky should differ";
}

TEST_F(DofTest, FocusFollowsTheMouse) {
    // The viewer's mode: d0 is the distance under the cursor (FrameInput::cursor).
    const auto renderWithCursor = [&](glm::vec2 imagePos) {
        auto r = makeRenderer();
        r->setCustomScene(dofScene());
        r->params().set("dof.enabled", "true");
        r->params().set("dof.s", "0.01");
        r->params().set("dof.focus", "mouse");
        FrameInput in;
        in.size = kSize;
        in.camera = CameraPose{{0.0f, 0.0f, 0.0f}, 0.0f, 0.0f};
        in.cursor =
            glm::ivec2(static_cast<int>(imagePos.x), kSize.y - 1 - static_cast<int>(imagePos.y));
        r->render(in);
        return r->readOutput();
    };
    const Image onNear = renderWithCursor(m_near);
    const Image onFar = renderWithCursor(m_far);
    EXPECT_LE(blurWidth(onNear, m_near, 0, 30), 3) << saveForInspection(onNear, "dof-mouse-near");
    EXPECT_GE(blurWidth(onNear, m_far, 1, 30), 6);
    EXPECT_LE(blurWidth(onFar, m_far, 1, 30), 3) << saveForInspection(onFar, "dof-mouse-far");
    EXPECT_GE(blurWidth(onFar, m_near, 0, 30), 6);
}

TEST_F(DofTest, ZeroScaleLeavesTheImageUnchanged) {
    auto plain = makeRenderer();
    plain->setCustomScene(dofScene());
    const Image off = renderImage(*plain, kSize, CameraPose{{0.0f, 0.0f, 0.0f}, 0.0f, 0.0f});
    for (const char* precision : {"8bit", "float", "gbuffer"}) {
        const Image zero = render({{"dof.s", "0"}, {"dof.precision", precision}});
        EXPECT_EQ(differingFraction(off, zero, 1), 0.0) << precision;
    }
}

TEST_F(DofTest, RejectionKeepsTheSharpObjectFromBleeding) {
    // Focus on the near red box: the wall behind is far out of focus. Just
    // outside the box's outline, wall pixels must not turn red.
    const auto redness = [&](const Image& img) {
        double sum = 0.0;
        int n = 0;
        const glm::ivec2 c(m_near);
        for (int y = c.y - 30; y <= c.y + 30; ++y) {
            for (int x = c.x - 30; x <= c.x + 30; ++x) {
                const std::uint8_t* p = img.at(x, y);
                const bool box = p[0] > 200 && p[1] < 60;
                const bool wall = std::abs(p[1] - 124) < 40 && !box; // grey 0.2 -> sRGB ~124
                if (wall || (!box && p[0] > p[1] + 10)) {
                    sum += std::max(0, int(p[0]) - int(p[1]));
                    ++n;
                }
            }
        }
        return n > 0 ? sum / n : 0.0;
    };
    const std::vector<std::pair<std::string, std::string>> focusNear = {
        {"dof.s", "0.01"}, {"dof.focus", "pixel"}, {"dof.focus_px", focusAt(m_near)}};
    auto withRule = focusNear;
    withRule.emplace_back("dof.reject", "true");
    auto withoutRule = focusNear;
    withoutRule.emplace_back("dof.reject", "false");
    const Image rejecting = render(withRule);
    const Image bleeding = render(withoutRule);
    EXPECT_LT(redness(rejecting), 3.0) << saveForInspection(rejecting, "dof-reject");
    EXPECT_GT(redness(bleeding), 10.0) << saveForInspection(bleeding, "dof-bleed");
}

} // namespace
} // namespace pfx::test
