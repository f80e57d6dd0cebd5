// SSAO on the GPU: a plane facing the camera is unoccluded; the inside
// corner where a wall meets the floor gets clearly more AO than the open
// floor; with 4 x 4 blocks the AO pass runs on a quarter-by-quarter grid and
// the upsampled AO is constant over every block; more rays lower the noise;
// the bilateral blur keeps a depth edge sharper than the Gaussian one; the lit
// view darkens the lit scene where the AO is, through the per-pixel fisheye's
// panorama as through the per-vertex lens.

#include "GlTestSupport.h"

#include "effects/ssao/Ssao.h"
#include "render/Embedded.h"
#include "scene/MeshGen.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <string>

namespace pfx::test {
namespace {

constexpr glm::ivec2 kSize{256, 192};

glm::mat4 at(glm::vec3 p) {
    return glm::translate(glm::mat4(1.0f), p);
}

Material grey() {
    Material m;
    m.name = "grey";
    m.ambient = m.diffuse = glm::vec3(0.7f);
    return m;
}

/// A float image of a target's red channel (rows bottom first, as GL stores them).
struct AoImage {
    glm::ivec2 size{0};
    std::vector<float> values;
    float at(int x, int y) const {
        EXPECT_TRUE(x >= 0 && y >= 0 && x < size.x && y < size.y) << x << "," << y;
        return values.at(static_cast<std::size_t>(y) * static_cast<std::size_t>(size.x) +
                         static_cast<std::size_t>(x));
    }
};

AoImage readRed(const gl::Texture& t) {
    AoImage a;
    a.size = t.size();
    const auto raw = t.read(0, GL_RED, GL_FLOAT);
    a.values.resize(raw.size() / sizeof(float));
    std::memcpy(a.values.data(), raw.data(), raw.size());
    return a;
}

struct AoRun {
    AoImage raw;      ///< the block grid (r: AO)
    AoImage rawDepth; ///< the block grid (g: depth of the pixel that computed the block)
    AoImage full;     ///< smoothed / upsampled, full resolution
    AoImage depth;    ///< the G-buffer's planar depth
};

AoImage readGreen(const gl::Texture& t) {
    AoImage a;
    a.size = t.size();
    const auto raw = t.read(0, GL_RG, GL_FLOAT);
    const std::size_t n = raw.size() / (2 * sizeof(float));
    a.values.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        std::memcpy(&a.values[i], raw.data() + (2 * i + 1) * sizeof(float), sizeof(float));
    }
    return a;
}

AoRun renderAoOn(std::unique_ptr<Renderer> r, std::unique_ptr<Scene> scene, const CameraPose& pose,
                 const std::vector<std::pair<std::string, std::string>>& sets) {
    r->setCustomScene(std::move(scene));
    r->params().set("ssao.enabled", "true");
    r->params().set("ssao.view", "ao");
    for (const auto& [k, v] : sets) {
        r->params().set(k, v);
    }
    renderImage(*r, kSize, pose);
    return {readRed(*r->findTarget("ssao.raw")->texture()),
            readGreen(*r->findTarget("ssao.raw")->texture()),
            readRed(*r->findTarget("ssao.ao")->texture()),
            readRed(*r->findTarget("gbuffer.planar")->texture())};
}

AoRun renderAo(std::unique_ptr<Scene> scene, const CameraPose& pose,
               const std::vector<std::pair<std::string, std::string>>& sets) {
    return renderAoOn(makeRenderer(), std::move(scene), pose, sets);
}

/// Floor (y = 0) meeting a wall (z = -4) along a crease; the camera looks at it.
std::unique_ptr<Scene> cornerScene() {
    auto s = std::make_unique<Scene>();
    const int mat = s->addMaterial(grey());
    s->add(s->addMesh("floor", meshgen::grid({20.0f, 20.0f}, {40, 40})), mat, glm::mat4(1.0f));
    s->add(s->addMesh("wall", meshgen::box({20.0f, 8.0f, 0.4f}, 0.5f)), mat,
           at({0.0f, 4.0f, -4.2f}));
    return s;
}

const CameraPose kCornerView{{0.0f, 1.6f, 1.0f}, 0.0f, -20.0f};

/// The image row (GL rows, bottom first) where the crease (y = 0, z = -4) appears.
int creaseRow() {
    const Camera c(kCornerView);
    const float fov = glm::radians(60.0f);
    const glm::mat4 proj =
        glm::perspective(fov, static_cast<float>(kSize.x) / kSize.y, 0.1f, 400.0f);
    const glm::vec4 clip = proj * c.view() * glm::vec4(0.0f, 0.0f, -4.0f, 1.0f);
    return static_cast<int>((clip.y / clip.w * 0.5f + 0.5f) * static_cast<float>(kSize.y));
}

double meanOver(const AoImage& a, int x0, int x1, int y0, int y1) {
    double sum = 0.0;
    int n = 0;
    for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
            sum += a.at(x, y);
            ++n;
        }
    }
    return sum / n;
}

double varianceOver(const AoImage& a, int x0, int x1, int y0, int y1) {
    const double mean = meanOver(a, x0, x1, y0, y1);
    double sq = 0.0;
    int n = 0;
    for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
            sq += (a.at(x, y) - mean) * (a.at(x, y) - mean);
            ++n;
        }
    }
    return sq / n;
}

using SsaoTest = GlTest;

TEST_F(SsaoTest, PlaneFacingTheCameraIsUnoccluded) {
    auto s = std::make_unique<Scene>();
    s->add(s->addMesh("plane", meshgen::box({30.0f, 30.0f, 0.2f}, 1.0f)), s->addMaterial(grey()),
           at({0.0f, 0.0f, -6.0f}));
    const AoRun run = renderAo(std::move(s), {{0, 0, 0}, 0, 0}, {{"ssao.blur", "none"}});
    EXPECT_LT(meanOver(run.raw, 0, run.raw.size.x - 1, 0, run.raw.size.y - 1), 0.01);
}

TEST_F(SsaoTest, CompositeWithoutOcclusionIsTheDiffuseColour) {
    auto s = std::make_unique<Scene>();
    s->add(s->addMesh("plane", meshgen::box({30.0f, 30.0f, 0.2f}, 1.0f)), s->addMaterial(grey()),
           at({0.0f, 0.0f, -6.0f}));
    auto r = makeRenderer();
    r->setCustomScene(std::move(s));
    r->params().set("ssao.enabled", "true");
    r->params().set("ssao.view", "composite");
    r->params().set("ssao.strength", "0");
    const Image img = renderImage(*r, kSize, {{0, 0, 0}, 0, 0});
    // Diffuse 0.7 (linear) shown as sRGB: 0.854 -> 218.
    EXPECT_NEAR(img.at(kSize.x / 2, kSize.y / 2)[0], 218, 2);
}

TEST_F(SsaoTest, OffCentreWallSeenObliquelyIsUnoccluded) {
    // A wall to the right, parallel to the view: only the exact height-field
    // transform (with the pixel's offset from the image centre) keeps it flat.
    auto s = std::make_unique<Scene>();
    s->add(s->addMesh("wall", meshgen::box({0.2f, 30.0f, 60.0f}, 1.0f)), s->addMaterial(grey()),
           at({2.5f, 0.0f, -20.0f}));
    const AoRun run = renderAo(std::move(s), {{0, 0, 0}, 0, 0}, {{"ssao.blur", "none"}});
    // The wall fills the right part of the image.
    EXPECT_LT(meanOver(run.raw, 200, 250, 20, 170), 0.02);
}

TEST_F(SsaoTest, InsideCornerIsMoreOccludedThanTheOpenFloor) {
    const AoRun run =
        renderAo(cornerScene(), kCornerView, {{"ssao.blur", "none"}, {"ssao.rays", "32"}});
    const int crease = creaseRow();
    ASSERT_GT(crease, 20);
    ASSERT_LT(crease, kSize.y - 20);
    const double atCrease = meanOver(run.raw, 40, 215, crease - 3, crease - 1);
    const double openFloor = meanOver(run.raw, 40, 215, 5, 15);
    EXPECT_GT(atCrease, openFloor + 0.15) << "crease " << atCrease << ", floor " << openFloor;
    EXPECT_LT(openFloor, 0.05);
}

TEST_F(SsaoTest, FourByFourBlocksComputeOncePerBlock) {
    const AoRun run =
        renderAo(cornerScene(), kCornerView,
                 {{"ssao.blur", "none"}, {"ssao.block_x", "4"}, {"ssao.block_y", "4"}});
    EXPECT_EQ(run.raw.size, (kSize + glm::ivec2(3)) / 4) << "the AO pass did not run on blocks";
    int varying = 0;
    for (int by = 0; by < kSize.y / 4; ++by) {
        for (int bx = 0; bx < kSize.x / 4; ++bx) {
            const float v = run.full.at(bx * 4, by * 4);
            for (int y = 0; y < 4; ++y) {
                for (int x = 0; x < 4; ++x) {
                    varying += run.full.at(bx * 4 + x, by * 4 + y) != v ? 1 : 0;
                }
            }
        }
    }
    EXPECT_EQ(varying, 0);
    // Each block was computed at its representative pixel (its centre): the depth
    // the AO pass read is the G-buffer's there.
    int mismatched = 0;
    for (int by = 0; by < run.raw.size.y; ++by) {
        for (int bx = 0; bx < run.raw.size.x; ++bx) {
            const glm::ivec2 rep = ssao::representativePixel({bx, by}, {4, 4}, kSize);
            const float want = run.depth.at(rep.x, rep.y);
            const float got = run.rawDepth.at(bx, by);
            mismatched += std::abs(got - want) > 0.002f * want + 1e-3f ? 1 : 0;
        }
    }
    EXPECT_EQ(mismatched, 0) << "blocks were not computed at their centre pixels";
    const double atCrease = meanOver(run.full, 40, 215, creaseRow() - 3, creaseRow() - 1);
    EXPECT_GT(atCrease, 0.1) << "the blocks lost the AO";
}

// The height-field march takes the rays by azimuth, each pixel from its own start (a
// speed-up): the assignment's AO counts hits, so every block's value is the one the kernel's
// plain order gives, bit for bit (a wrong start or wrap would skip or repeat rays).
TEST_F(SsaoTest, TheMarchByAzimuthCountsTheSameHitsAsThePlainOrder) {
    std::map<std::string, std::string> files = embeddedShaders();
    std::string& ao = files.at("ssao/ao.frag");
    const std::string on = "#define AO_COHERENT 1";
    const auto at = ao.find(on);
    ASSERT_NE(at, std::string::npos) << "ao.frag no longer has the switch";
    ao.replace(at, on.size(), "#define AO_COHERENT 0");
    for (const char* rays : {"16", "5", "1"}) {
        const std::vector<std::pair<std::string, std::string>> sets = {{"ssao.blur", "none"},
                                                                       {"ssao.rays", rays}};
        const AoRun byAzimuth = renderAo(cornerScene(), kCornerView, sets);
        const AoRun inOrder =
            renderAoOn(makeRenderer(std::make_shared<gl::MemoryShaderFiles>(files, "plain order")),
                       cornerScene(), kCornerView, sets);
        ASSERT_EQ(byAzimuth.raw.values.size(), inOrder.raw.values.size());
        int differing = 0;
        double occluded = 0.0;
        for (std::size_t i = 0; i < inOrder.raw.values.size(); ++i) {
            differing += byAzimuth.raw.values[i] != inOrder.raw.values[i] ? 1 : 0;
            occluded += inOrder.raw.values[i];
        }
        EXPECT_EQ(differing, 0) << rays << " rays";
        EXPECT_GT(occluded, 0.0) << "nothing occluded: the comparison shows nothing";
    }
}

TEST_F(SsaoTest, MoreRaysLowerTheNoise) {
    const int crease = creaseRow();
    const auto noise = [&](const char* rays) {
        const AoRun run =
            renderAo(cornerScene(), kCornerView, {{"ssao.blur", "none"}, {"ssao.rays", rays}});
        return varianceOver(run.raw, 40, 215, crease - 8, crease - 4);
    };
    const double few = noise("4");
    const double many = noise("64");
    EXPECT_GT(few, 0.0);
    EXPECT_LT(many, 0.5 * few) << "4 rays: " << few << ", 64 rays: " << many;
}

TEST_F(SsaoTest, BilateralBlurKeepsADepthEdgeSharperThanGaussian) {
    // A box in front of a wall: the wall next to the box's outline is occluded
    // (the box stands above it in the height field), the box's own face is not.
    auto s = std::make_unique<Scene>();
    const int mat = s->addMaterial(grey());
    s->add(s->addMesh("wall", meshgen::box({30.0f, 30.0f, 0.2f}, 1.0f)), mat,
           at({0.0f, 0.0f, -6.0f}));
    s->add(s->addMesh("box", meshgen::box({1.6f, 1.6f, 1.6f}, 0.2f)), mat, at({0.0f, 0.0f, -4.0f}));
    const CameraPose pose{{0, 0, 0}, 0, 0};
    const auto boxFaceAo = [&](const char* blur) {
        const AoRun run = renderAo(std::make_unique<Scene>(*s), pose,
                                   {{"ssao.blur", blur}, {"ssao.blur_radius", "6"}});
        // The box's face spans the image centre; its right outline is at about
        // x = 128 + 0.8/3.2 * f. Take the box pixels 1-3 px inside that outline.
        const float f = static_cast<float>(kSize.y) * 0.5f / std::tan(glm::radians(30.0f));
        const int edge = static_cast<int>(128.0f + 0.8f / 3.2f * f);
        return meanOver(run.full, edge - 3, edge - 1, 80, 110);
    };
    const double bilateral = boxFaceAo("bilateral");
    const double gaussian = boxFaceAo("gaussian");
    EXPECT_LT(bilateral, 0.02);
    EXPECT_GT(gaussian, bilateral + 0.03) << "bilateral " << bilateral << ", gaussian " << gaussian;
}

/// The lit corner scene with the AO at `strength` (ssao.view = lit), under `sets`.
Image renderLitCorner(const std::string& strength,
                      const std::vector<std::pair<std::string, std::string>>& sets) {
    auto r = makeRenderer();
    r->setCustomScene(cornerScene());
    r->params().set("ssao.enabled", "true");
    r->params().set("ssao.view", "lit");
    r->params().set("ssao.rays", "32");
    r->params().set("ssao.strength", strength);
    for (const auto& [k, v] : sets) {
        r->params().set(k, v);
    }
    return renderImage(*r, kSize, kCornerView);
}

/// How much darker (luma, 0..255) each pixel of `lit` is than of `open`.
std::vector<double> darkening(const Image& open, const Image& lit) {
    std::vector<double> d;
    for (int y = 0; y < open.height; ++y) {
        for (int x = 0; x < open.width; ++x) {
            d.push_back(static_cast<double>(luma(open, x, y) - luma(lit, x, y)));
        }
    }
    return d;
}

double mean(const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) {
        s += x;
    }
    return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
    const double ma = mean(a);
    const double mb = mean(b);
    double ab = 0.0;
    double aa = 0.0;
    double bb = 0.0;
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
        ab += (a[i] - ma) * (b[i] - mb);
        aa += (a[i] - ma) * (a[i] - ma);
        bb += (b[i] - mb) * (b[i] - mb);
    }
    return aa > 0.0 && bb > 0.0 ? ab / std::sqrt(aa * bb) : 0.0;
}

TEST_F(SsaoTest, LitViewDarkensTheLitSceneAtTheCreaseNotOnTheOpenFloor) {
    const std::vector<double> d = darkening(renderLitCorner("0", {}), renderLitCorner("2", {}));
    const int crease = kSize.y - 1 - creaseRow(); // image rows, top first
    double atCrease = 0.0;
    double openFloor = 0.0;
    int n = 0;
    for (int x = 40; x < 216; ++x, ++n) {
        for (int k = 1; k <= 3; ++k) {
            atCrease += d[static_cast<std::size_t>((crease + k) * kSize.x + x)] / 3.0;
        }
        for (int y = kSize.y - 16; y < kSize.y - 5; ++y) {
            openFloor += d[static_cast<std::size_t>(y * kSize.x + x)] / 11.0;
        }
    }
    atCrease /= n;
    openFloor /= n;
    EXPECT_GT(atCrease, openFloor + 10.0) << "crease " << atCrease << ", floor " << openFloor;
    EXPECT_LT(openFloor, 3.0);
}

TEST_F(SsaoTest, ThePixelFisheyesPanoramaTakesTheAoWhereTheLensShowsIt) {
    // The per-pixel fisheye draws cube faces round the camera, not the camera's image:
    // the AO must still darken each point where the lens shows it, as it does under
    // the per-vertex lens (the same picture, made the other way).
    std::vector<double> d[2];
    const char* modes[2] = {"vertex", "pixel"};
    for (int i = 0; i < 2; ++i) {
        const std::vector<std::pair<std::string, std::string>> lens = {{"fisheye.enabled", "true"},
                                                                       {"fisheye.mode", modes[i]}};
        d[i] = darkening(renderLitCorner("0", lens), renderLitCorner("2", lens));
    }
    EXPECT_GT(mean(d[0]), 2.0) << "the vertex lens shows no AO";
    EXPECT_GT(mean(d[1]), 0.6 * mean(d[0])) << "the panorama shows less AO than the lens";
    EXPECT_GT(correlation(d[0], d[1]), 0.7) << "the AO is elsewhere in the panorama";
}

} // namespace
} // namespace pfx::test
