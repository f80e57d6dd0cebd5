// The glass object and its environment cube map on the GPU:
// - the map rendered from the object's centre, sampled along each axis with
//   OpenGL's face table, returns the marker placed on that axis (and an
//   off-axis marker lands where the table says: no mirrored face);
// - in a scene of smooth sky, values either side of every face edge agree
//   (no seams);
// - the assignment's per-vertex glass matches a CPU twin of its rays in a world
//   that is white for x > 0 and black for x < 0: the colour channels split
//   where the twin's red and blue rays land on different sides, and at
//   grazing angles the reflection wins.

#include "GlTestSupport.h"

#include "core/Error.h"
#include "effects/glass/Glass.h"
#include "effects/glass/GlassMath.h"
#include "render/Presets.h"
#include "scene/MeshGen.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace pfx::test {
namespace {

constexpr glm::ivec2 kSize{256, 192};

/// The six faces of a read-back cube map (RGBA float) and OpenGL's lookup.
struct CubeImage {
    int size = 0;
    std::vector<float> texels; // face after face, rows bottom-up as GL stores them

    glm::vec3 at(int face, int i, int j) const {
        const std::size_t k = ((static_cast<std::size_t>(face) * size + j) * size + i) * 4;
        return {texels[k], texels[k + 1], texels[k + 2]};
    }
    /// The GL specification's face table (8.13): major axis, then s and t.
    glm::vec3 sample(glm::vec3 d) const {
        const glm::vec3 a = glm::abs(d);
        int face = 0;
        float sc = 0.0f;
        float tc = 0.0f;
        float ma = 0.0f;
        if (a.x >= a.y && a.x >= a.z) {
            face = d.x > 0 ? 0 : 1;
            sc = d.x > 0 ? -d.z : d.z;
            tc = -d.y;
            ma = a.x;
        } else if (a.y >= a.z) {
            face = d.y > 0 ? 2 : 3;
            sc = d.x;
            tc = d.y > 0 ? d.z : -d.z;
            ma = a.y;
        } else {
            face = d.z > 0 ? 4 : 5;
            sc = d.z > 0 ? d.x : -d.x;
            tc = -d.y;
            ma = a.z;
        }
        const float s = (sc / ma + 1.0f) * 0.5f;
        const float t = (tc / ma + 1.0f) * 0.5f;
        const int i = std::clamp(static_cast<int>(s * static_cast<float>(size)), 0, size - 1);
        const int j = std::clamp(static_cast<int>(t * static_cast<float>(size)), 0, size - 1);
        return at(face, i, j);
    }
};

CubeImage readCube(Renderer& r) {
    const TargetDesc* t = r.findTarget("glass.cubemap");
    EXPECT_NE(t, nullptr);
    const gl::Texture* tex = t->texture();
    CubeImage c;
    c.size = tex->size().x;
    const auto raw = tex->read(0, GL_RGBA, GL_FLOAT);
    c.texels.resize(raw.size() / sizeof(float));
    std::memcpy(c.texels.data(), raw.data(), raw.size());
    return c;
}

glm::mat4 at(glm::vec3 p, float s = 1.0f) {
    return glm::scale(glm::translate(glm::mat4(1.0f), p), glm::vec3(s));
}

/// A scene whose glass object sits at the origin (it is left out of its own map).
std::unique_ptr<Scene> glassScene(MeshData glassMesh) {
    auto s = std::make_unique<Scene>();
    const int glass = s->addMesh("glass", std::move(glassMesh));
    const int mat = s->addMaterial(emissive(glm::vec3(1.0f, 0.0f, 1.0f), "glass"));
    s->add(glass, mat, glm::mat4(1.0f), kTagGlass);
    s->layout.glassCenter = glm::vec3(0.0f);
    s->layout.glassRadius = 1.0f;
    return s;
}

std::unique_ptr<Renderer> glassRenderer(std::unique_ptr<Scene> scene) {
    auto r = makeRenderer();
    r->setCustomScene(std::move(scene));
    r->params().set("glass.enabled", "true");
    r->params().set("glass.cube_size", "128");
    r->params().set("glass.mipmaps", "false");
    return r;
}

using GlassTest = GlTest;

TEST_F(GlassTest, CubeMapFacesFollowOpenGlsConvention) {
    auto s = glassScene(meshgen::sphere(0.3f, 16, 8));
    const int box = s->addMesh("marker", meshgen::box(glm::vec3(2.0f), 0.5f));
    const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const glm::vec3 colors[6] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {1, 0, 1}, {0, 1, 1}};
    for (int i = 0; i < 6; ++i) {
        s->add(box, s->addMaterial(emissive(colors[i])), at(axes[i] * 6.0f));
    }
    // An off-axis marker on every face: a mirrored or rotated face would show it elsewhere.
    const auto offAxis = [&](int i, float sign) {
        const glm::vec3 u = axes[(i / 2 * 2 + 2) % 6];
        const glm::vec3 w = axes[(i / 2 * 2 + 4) % 6];
        return glm::normalize(axes[i] + sign * 0.45f * u + 0.25f * w);
    };
    const int whiteMat = s->addMaterial(emissive({1, 1, 1}));
    for (int i = 0; i < 6; ++i) {
        s->add(box, whiteMat, at(offAxis(i, 1.0f) * 8.0f, 0.25f));
    }
    auto r = glassRenderer(std::move(s));
    renderImage(*r, kSize, lookAt({0, 0, 4}, {0, 0, 0}));
    const CubeImage cube = readCube(*r);
    for (int i = 0; i < 6; ++i) {
        const glm::vec3 got = cube.sample(axes[i]);
        EXPECT_NEAR(got.r, colors[i].r, 0.02f) << "axis " << i;
        EXPECT_NEAR(got.g, colors[i].g, 0.02f) << "axis " << i;
        EXPECT_NEAR(got.b, colors[i].b, 0.02f) << "axis " << i;
    }
    for (int i = 0; i < 6; ++i) {
        const glm::vec3 there = cube.sample(offAxis(i, 1.0f));
        EXPECT_GT(glm::min(there.r, glm::min(there.g, there.b)), 0.9f)
            << "face " << i << ": the off-axis marker is not where the face table puts it";
        const glm::vec3 mirrored = cube.sample(offAxis(i, -1.0f));
        EXPECT_LT(glm::min(mirrored.r, glm::min(mirrored.g, mirrored.b)), 0.5f)
            << "face " << i << " is mirrored";
    }
}

TEST_F(GlassTest, CubeMapHasNoSeams) {
    auto r = glassRenderer(glassScene(meshgen::sphere(0.3f, 16, 8))); // sky only
    renderImage(*r, kSize, lookAt({0, 0, 4}, {0, 0, 0}));
    const CubeImage cube = readCube(*r);
    // Across each of the 12 edges, at several points along it, the step
    // between the two sides of the edge must be no larger than the sky's own
    // change over the same angle inside one face (a misplaced face would
    // bring colours from far away).
    const float e = 0.02f;
    float worst = 0.0f;
    for (float u = -0.8f; u <= 0.81f; u += 0.2f) {
        for (int axis = 0; axis < 3; ++axis) {
            for (float a : {-1.0f, 1.0f}) {
                for (float b : {-1.0f, 1.0f}) {
                    // The edge where coordinate `axis` runs free and the other two are a, b.
                    glm::vec3 p1;
                    glm::vec3 p2;
                    const int c1 = (axis + 1) % 3;
                    const int c2 = (axis + 2) % 3;
                    p1[axis] = p2[axis] = u;
                    p1[c1] = a;
                    p1[c2] = b * (1.0f - e);
                    p2[c1] = a * (1.0f - e);
                    p2[c2] = b;
                    glm::vec3 p3 = p1; // as far again from the edge, on p1's face
                    p3[c2] = b * (1.0f - 3.0f * e);
                    const float across = glm::length(cube.sample(p1) - cube.sample(p2));
                    const float within = glm::length(cube.sample(p1) - cube.sample(p3));
                    worst = std::max(worst, across - 1.5f * within);
                }
            }
        }
    }
    EXPECT_LT(worst, 0.02f) << "a face edge shows a jump";
}

/// The twin's colour of the assignment's glass sphere (radius 1 at the origin)
/// seen from `eye` through pixel (x, y), in a world white for x > 0, black
/// for x < 0; nothing if the pixel misses the sphere or a ray runs too close
/// to the boundary to tell.
struct TwinPixel {
    glm::vec3 color;
    float fresnel;
};

std::optional<TwinPixel> twin(glm::vec3 eye, const glm::mat4& viewProj, int x, int y,
                              glm::vec3 eta) {
    const glm::vec2 ndc{(static_cast<float>(x) + 0.5f) / kSize.x * 2.0f - 1.0f,
                        1.0f - (static_cast<float>(y) + 0.5f) / kSize.y * 2.0f};
    const glm::vec4 far = glm::inverse(viewProj) * glm::vec4(ndc, 1.0f, 1.0f);
    const glm::vec3 dir = glm::normalize(glm::vec3(far) / far.w - eye);
    const float b = glm::dot(eye, dir);
    const float disc = b * b - (glm::dot(eye, eye) - 1.0f);
    if (disc < 0.0f) {
        return std::nullopt;
    }
    const glm::vec3 p = eye + dir * (-b - std::sqrt(disc));
    const glm::vec3 n = glm::normalize(p);
    const glm::vec3 v = glm::normalize(eye - p);
    if (glm::dot(n, v) < 0.15f) {
        return std::nullopt; // the silhouette's last pixels: tessellation decides there
    }
    const auto side = [](glm::vec3 ray, float& value) {
        const glm::vec3 u = glm::normalize(ray);
        value = u.x > 0.0f ? 1.0f : 0.0f;
        return std::abs(u.x) > 0.03f;
    };
    TwinPixel t{};
    float refl = 0.0f;
    bool clear = side(glass::reflected(n, v), refl);
    glm::vec3 refr;
    for (int c = 0; c < 3; ++c) {
        clear = side(glass::refracted(n, v, eta[c]), refr[c]) && clear;
    }
    if (!clear) {
        return std::nullopt;
    }
    t.fresnel = glass::squaredFresnel(glm::dot(n, v));
    t.color = glass::mixFresnel(refr, glm::vec3(refl), t.fresnel);
    return t;
}

float srgb(float c) {
    c = std::clamp(c, 0.0f, 1.0f);
    return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

TEST_F(GlassTest, PerVertexGlassMatchesTheTwinOfItsRays) {
    // The world: an inside-out sphere, white where x > 0, black where x < 0.
    MeshData room = meshgen::sphere(40.0f, 96, 48);
    for (std::size_t i = 0; i < room.indices.size(); i += 3) {
        std::swap(room.indices[i + 1], room.indices[i + 2]); // face inwards
    }
    MeshData white;
    MeshData black;
    for (std::size_t i = 0; i < room.indices.size(); i += 3) {
        const glm::vec3 c =
            (room.vertices[room.indices[i]].position + room.vertices[room.indices[i + 1]].position +
             room.vertices[room.indices[i + 2]].position) /
            3.0f;
        MeshData& into = c.x > 0.0f ? white : black;
        for (int k = 0; k < 3; ++k) {
            into.indices.push_back(static_cast<std::uint32_t>(into.vertices.size()));
            into.vertices.push_back(room.vertices[room.indices[i + static_cast<std::size_t>(k)]]);
        }
    }
    auto s = glassScene(meshgen::sphere(1.0f, 160, 80));
    s->add(s->addMesh("white", std::move(white)), s->addMaterial(emissive({1, 1, 1})),
           glm::mat4(1.0f));
    s->add(s->addMesh("black", std::move(black)), s->addMaterial(emissive({0, 0, 0})),
           glm::mat4(1.0f));
    auto r = glassRenderer(std::move(s));
    r->params().set("camera.fov", "40");
    // The assignment's formula with the channels' coefficients spread wider than its
    // 1.15 / 1.14 / 1.13, so the colour fringes are many pixels wide.
    const glm::vec3 eta{1.25f, 1.15f, 1.05f};
    r->params().set("glass.eta", "1.25,1.15,1.05");
    const glm::vec3 eye{0.6f, 0.3f, 4.0f};
    const Image img = renderImage(*r, kSize, lookAt(eye, {0.6f, 0.3f, 0.0f}));
    const glm::mat4 viewProj =
        r->projection(kSize) * Camera(lookAt(eye, {0.6f, 0.3f, 0.0f})).view();

    int compared = 0;
    int wrong = 0;
    int split = 0;
    int splitSeen = 0;
    int grazing = 0;
    int grazingRight = 0;
    for (int y = 0; y < kSize.y; ++y) {
        for (int x = 0; x < kSize.x; ++x) {
            const auto t = twin(eye, viewProj, x, y, eta);
            if (!t) {
                continue;
            }
            const std::uint8_t* px = img.at(x, y);
            bool ok = true;
            for (int c = 0; c < 3; ++c) {
                ok = ok && std::abs(static_cast<float>(px[c]) - 255.0f * srgb(t->color[c])) < 24.0f;
            }
            ++compared;
            wrong += ok ? 0 : 1;
            if (std::abs(t->color.r - t->color.b) > 0.3f) { // the twin splits red from blue here
                ++split;
                splitSeen += static_cast<float>(static_cast<int>(px[0]) - static_cast<int>(px[2])) *
                                         (t->color.r - t->color.b) >
                                     40.0f
                                 ? 1
                                 : 0;
            }
            if (t->fresnel > 0.5f) {
                ++grazing;
                grazingRight += ok ? 1 : 0;
            }
        }
    }
    ASSERT_GT(compared, 3000) << saveForInspection(img, "glass-twin");
    EXPECT_LT(static_cast<double>(wrong) / compared, 0.03) << saveForInspection(img, "glass-twin");
    ASSERT_GT(split, 20) << "the twin predicts no dispersion here: the test sees nothing";
    EXPECT_GT(static_cast<double>(splitSeen) / split, 0.8) << "colour channels not separated";
    ASSERT_GT(grazing, 50);
    EXPECT_GT(static_cast<double>(grazingRight) / grazing, 0.95)
        << "at grazing angles the reflection does not dominate";
}

} // namespace
} // namespace pfx::test

namespace pfx::test {
namespace {

TEST_F(GlassTest, UserModelLoadsAndABadFileKeepsTheLastGoodOne) {
    const auto dir = std::filesystem::temp_directory_path() / "parkfx-glass-model-test";
    std::filesystem::create_directories(dir);
    const auto good = (dir / "tetra.obj").string();
    const auto bad = (dir / "garbage.obj").string();
    {
        std::ofstream f(good);
        f << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
        std::ofstream g(bad);
        g << "this is not an OBJ file\nf 9 9 9\n";
    }
    auto r = makeRenderer();
    r->applyPreset(findPreset("glass"));
    r->params().set("scene.texture_size", "128");
    const CameraPose pose = *findPreset("glass").camera;
    const Image knot = renderImage(*r, {128, 96}, pose);

    r->params().set("glass.model", good);
    const Image tetra = renderImage(*r, {128, 96}, pose);
    EXPECT_GT(differingFraction(knot, tetra, 16), 0.01) << "the model did not replace the knot";

    for (const std::string& path : {bad, (dir / "missing.obj").string()}) {
        try {
            // A file parameter is read when it is set: refused there, or by the frame.
            r->params().set("glass.model", path);
            renderImage(*r, {128, 96}, pose);
            FAIL() << path << " was accepted";
        } catch (const UsageError& e) {
            EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        }
        EXPECT_EQ(r->params().require("glass.model").toString(), good)
            << "a bad file did not leave the last good model";
        EXPECT_EQ(differingFraction(renderImage(*r, {128, 96}, pose), tetra), 0.0);
    }
    std::filesystem::remove_all(dir);
}

TEST_F(GlassTest, WhatReplacesTheKnotReplacesItInEveryPass) {
    // The G-buffer, the sun's shadow map and the depth of field's distance pass all draw
    // the scene: each must see the model or the check cube that the camera sees, not the
    // knot they replace.
    const auto dir = std::filesystem::temp_directory_path() / "parkfx-glass-passes-test";
    std::filesystem::create_directories(dir);
    const auto slab = (dir / "slab.obj").string();
    {
        std::ofstream f(slab); // a flat slab, nothing like the knot's loops
        f << "v -1 -0.1 -1\nv 1 -0.1 -1\nv 1 0.1 -1\nv -1 0.1 -1\n"
             "v -1 -0.1 1\nv 1 -0.1 1\nv 1 0.1 1\nv -1 0.1 1\n"
             "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 5 8 4 1\n";
    }
    auto r = makeRenderer();
    r->applyPreset(findPreset("glass"));
    r->params().set("scene.texture_size", "128");
    r->params().set("ssao.enabled", "true"); // the G-buffer is drawn
    r->params().set("light.sun", "true");
    r->params().set("shadows.enabled", "true");
    r->params().set("shadows.sun_mode", "pcf");
    r->params().set("dof.enabled", "true");
    const CameraPose pose = *findPreset("glass").camera;
    const glm::ivec2 size{128, 96};
    struct Seen {
        Image gbuffer, sun, distance;
    };
    const auto render = [&] {
        Seen s;
        renderImage(*r, size, pose);
        s.gbuffer = targetImage(*r, "gbuffer.diffuse");
        s.sun = targetImage(*r, "shadows.sun.depth");
        s.distance = targetImage(*r, "dof.distance");
        return s;
    };
    const Seen knot = render();
    r->params().set("glass.model", slab);
    const Seen model = render();
    r->params().set("glass.model", "");
    r->params().set("glass.check_cube", "true");
    const Seen cube = render();
    struct Case {
        const char* what;
        const Seen* seen;
        bool uncoversTheKnot; // the flat slab leaves most of the knot's place empty; the cube
                              // encloses it
    };
    for (const auto& [what, other, uncovers] :
         {Case{"the model", &model, true}, Case{"the check cube", &cube, false}}) {
        EXPECT_GT(differingFraction(knot.gbuffer, other->gbuffer, 16), 0.01)
            << what << " is not in the G-buffer";
        // Drawn instead of the knot, not as well: where only the knot was, a depth or
        // distance is farther now (what lies behind it); where only the replacement is,
        // nearer. (Drawn as well, nothing would come out farther.)
        const auto moved = [](const Image& before, const Image& after, int threshold) {
            int farther = 0;
            int nearer = 0;
            for (int y = 0; y < before.height; ++y) {
                for (int x = 0; x < before.width; ++x) {
                    const int b = before.at(x, y)[0];
                    const int a = after.at(x, y)[0];
                    farther += a > b + threshold ? 1 : 0;
                    nearer += a < b - threshold ? 1 : 0;
                }
            }
            const double pixels = static_cast<double>(before.width) * before.height;
            return std::pair{farther / pixels, nearer / pixels};
        };
        const auto [sunFarther, sunNearer] = moved(knot.sun, other->sun, 1);
        const auto [farther, nearer] = moved(knot.distance, other->distance, 4);
        if (uncovers) {
            EXPECT_GT(sunFarther, 0.0002) << "the knot still casts its shadow with " << what;
            EXPECT_GT(farther, 0.01) << "the knot is still in the distance pass with " << what;
        }
        EXPECT_GT(sunNearer, 0.001) << what << " casts no shadow of its own";
        EXPECT_GT(nearer, 0.003) << what << " is not in the distance pass";
    }
    std::filesystem::remove_all(dir);
}

} // namespace
} // namespace pfx::test
