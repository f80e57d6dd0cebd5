// The fisheye lens on the GPU against its CPU twin: markers at known view
// directions appear where a sin(theta/2) puts them (per vertex and per
// pixel), and a straight row of markers off the axis is imaged on a curve
// (while the perspective camera keeps it straight).

#include "GlTestSupport.h"

#include "effects/fisheye/FisheyeMath.h"
#include "scene/MeshGen.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace pfx::test {
namespace {

constexpr glm::ivec2 kSize{256, 192};
constexpr float kFar = 400.0f;

struct Marker {
    glm::vec3 position; // world = view space: the camera sits at the origin looking along -Z
    glm::ivec3 color;
};

/// Small emissive spheres, one colour each; with `diffuse`, that colour is their diffuse
/// colour too (what the G-buffer holds).
std::unique_ptr<Scene> markerScene(const std::vector<Marker>& markers, float radius,
                                   bool diffuse = false) {
    auto s = std::make_unique<Scene>();
    const int sphere = s->addMesh("marker", meshgen::sphere(radius, 24, 12));
    for (const Marker& m : markers) {
        Material mat = emissive(glm::vec3(m.color) / 255.0f);
        if (diffuse) {
            mat.diffuse = mat.emissive;
        }
        s->add(sphere, s->addMaterial(mat), glm::translate(glm::mat4(1.0f), m.position));
    }
    return s;
}

glm::vec3 viewDirection(float thetaDeg, float phiDeg) {
    const float t = glm::radians(thetaDeg);
    const float p = glm::radians(phiDeg);
    return {std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), -std::cos(t)};
}

/// With a `target` name, the image is that render target's view (SSAO and depth of field
/// are switched on, so that the G-buffer and the distance pass are drawn).
Image renderMarkers(const std::vector<Marker>& markers, float radius, const std::string& lens,
                    const std::string& mode, const std::string& target = "") {
    auto r = makeRenderer();
    r->setCustomScene(markerScene(markers, radius, !target.empty()));
    if (!target.empty()) {
        r->params().set("ssao.enabled", "true");
        r->params().set("dof.enabled", "true");
    }
    r->params().set("camera.far", std::to_string(kFar));
    r->params().set("camera.fov", "110"); // wide, for the perspective control
    if (!lens.empty()) {
        r->params().set("fisheye.enabled", "true");
        r->params().set("fisheye.fit", "fov");
        r->params().set("fisheye.fov", lens);
        r->params().set("fisheye.mode", mode);
    }
    const Image picture = renderImage(*r, kSize, CameraPose{{0.0f, 0.0f, 0.0f}, 0.0f, 0.0f});
    return target.empty() ? picture : targetImage(*r, target);
}

/// Where the CPU twin puts view-space point v (image rows top first).
glm::vec2 predicted(glm::vec3 v, float fovDeg) {
    const glm::vec2 p =
        fisheye::pixelPosition(v, fisheye::aForFieldOfView(fovDeg), kFar, glm::vec2(kSize));
    return {p.x, static_cast<float>(kSize.y) - p.y};
}

const std::vector<Marker> kDirections = {
    {viewDirection(0.0f, 0.0f) * 6.0f, {255, 0, 0}},
    {viewDirection(30.0f, 0.0f) * 6.0f, {0, 255, 0}},
    {viewDirection(60.0f, 90.0f) * 6.0f, {0, 0, 255}},
    {viewDirection(45.0f, 210.0f) * 6.0f, {255, 255, 0}},
    {viewDirection(75.0f, 320.0f) * 6.0f, {255, 0, 255}},
    {viewDirection(85.0f, 180.0f) * 6.0f, {0, 255, 255}},
};

void expectMarkersWhereTheTwinSays(const Image& img, float tolerancePx, const std::string& what) {
    for (const Marker& m : kDirections) {
        const Blob b = findColor(img, m.color, 60);
        ASSERT_GT(b.pixels, 0) << what << ": marker " << m.color.r << "," << m.color.g << ","
                               << m.color.b << " not in the image; "
                               << saveForInspection(img, "fisheye-markers-" + what);
        const glm::vec2 want = predicted(m.position, 180.0f);
        EXPECT_NEAR(b.center.x, want.x, tolerancePx) << what;
        EXPECT_NEAR(b.center.y, want.y, tolerancePx) << what;
    }
}

using FisheyeTest = GlTest;

TEST_F(FisheyeTest, VertexLensPutsMarkersWhereTheTwinSays) {
    expectMarkersWhereTheTwinSays(renderMarkers(kDirections, 0.08f, "180", "vertex"), 1.5f,
                                  "vertex");
}

TEST_F(FisheyeTest, PixelLensPutsMarkersWhereTheTwinSays) {
    expectMarkersWhereTheTwinSays(renderMarkers(kDirections, 0.08f, "180", "pixel"), 2.0f, "pixel");
}

TEST_F(FisheyeTest, PixelLensBendsTheScreenSpaceInputsToo) {
    // The pixel mode's picture comes from a cube map; the G-buffer (SSAO, the hatching
    // outline) and the distance pass (depth of field) are drawn through the lens per
    // vertex, so they show each marker where the picture does.
    expectMarkersWhereTheTwinSays(
        renderMarkers(kDirections, 0.08f, "180", "pixel", "gbuffer.diffuse"), 2.0f,
        "pixel-gbuffer");
    // The distances (of larger markers): those of the vertex mode, pixel for pixel.
    const auto distances = [](const std::string& lens, const std::string& mode) {
        return renderMarkers(kDirections, 0.6f, lens, mode, "dof.distance");
    };
    const Image pixel = distances("180", "pixel");
    const Image vertex = distances("180", "vertex");
    EXPECT_LT(differingFraction(pixel, vertex, 2), 0.001)
        << saveForInspection(pixel, "fisheye-pixel-distance");
    EXPECT_GT(differingFraction(vertex, distances("", ""), 2), 0.01)
        << "the lens does not change the distances: the comparison sees nothing";
}

/// Largest distance of the middle markers from the line through the end ones, in pixels.
float bendOfRow(const Image& img, const std::vector<Marker>& row) {
    std::vector<glm::vec2> centers;
    for (const Marker& m : row) {
        const Blob b = findColor(img, m.color, 50);
        EXPECT_GT(b.pixels, 0) << saveForInspection(img, "fisheye-row");
        centers.push_back(b.center);
    }
    const glm::vec2 a = centers.front();
    const glm::vec2 d = glm::normalize(centers.back() - a);
    float worst = 0.0f;
    for (const glm::vec2& c : centers) {
        const glm::vec2 off = c - a;
        worst = std::max(worst, std::abs(off.x * d.y - off.y * d.x));
    }
    return worst;
}

TEST_F(FisheyeTest, StraightRowOffTheAxisIsImagedOnACurve) {
    // Channels 0 or 255 only: emission is linear and the image sRGB-encoded.
    const glm::ivec3 colors[5] = {
        {255, 0, 0}, {255, 255, 0}, {255, 0, 255}, {0, 255, 0}, {0, 0, 255}};
    std::vector<Marker> row;
    for (int i = 0; i < 5; ++i) {
        const float x = -3.2f + 1.6f * static_cast<float>(i);
        row.push_back({{x, 1.6f, -3.0f}, colors[i]});
    }
    // The bend the twin predicts: the middle marker's distance from the ends' chord.
    const glm::vec2 a = predicted(row.front().position, 180.0f);
    const glm::vec2 m = predicted(row[2].position, 180.0f);
    const float expectedBend = std::abs(m.y - a.y);
    ASSERT_GT(expectedBend, 4.0f);
    const float curved = bendOfRow(renderMarkers(row, 0.06f, "180", "vertex"), row);
    const float straight = bendOfRow(renderMarkers(row, 0.06f, "", ""), row);
    EXPECT_LT(straight, 1.0f) << "the perspective camera bent a straight row";
    EXPECT_NEAR(curved, expectedBend, 1.5f) << "the fisheye did not bend the row as predicted";
}

} // namespace
} // namespace pfx::test
