// The park: fixed structures first (paths, fountain, pavilion with the paint
// wall, relief walls, glass pedestal, sculptures, the spot-lamp corner, lamp
// posts, benches, hedges), then seeded trees and bushes in the free lawn.
// Coordinates: metres, +Y up, the fountain at the origin, avenues along ±X and ±Z.

#include "scene/Park.h"

#include "core/Rng.h"
#include "scene/MeshGen.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace pfx {
namespace {

constexpr float kRingInner = 6.0f;
constexpr float kRingOuter = 8.5f;
constexpr float kAvenueHalfWidth = 1.5f;
constexpr float kAvenueLength = kParkHalfSize - 2.0f - kRingOuter + 0.5f;
constexpr float kHedgeLength = kParkHalfSize - 1.0f - 3.0f; // each of the eight pieces
constexpr float kPathLift = 0.03f;                          // paths sit this far above the lawn
constexpr float kPi = 3.14159265358979f;

glm::mat4 at(float x, float y, float z) {
    return glm::translate(glm::mat4(1.0f), {x, y, z});
}
glm::mat4 at(glm::vec3 p) {
    return glm::translate(glm::mat4(1.0f), p);
}
glm::mat4 rotY(float degrees) {
    return glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::vec3(0, 1, 0));
}
glm::mat4 scaled(glm::vec3 s) {
    return glm::scale(glm::mat4(1.0f), s);
}
glm::mat4 scaled(float s) {
    return glm::scale(glm::mat4(1.0f), glm::vec3(s));
}

/// A flat annulus (a disc when inner is 0) in the XZ plane, normal +Y, UVs in metres.
MeshData annulus(float inner, float outer, int segments, int rings) {
    MeshData m;
    for (int r = 0; r <= rings; ++r) {
        const float radius =
            inner + (outer - inner) * static_cast<float>(r) / static_cast<float>(rings);
        for (int s = 0; s <= segments; ++s) {
            const float a = 2.0f * kPi * static_cast<float>(s) / static_cast<float>(segments);
            Vertex v;
            v.position = {radius * std::cos(a), 0.0f, -radius * std::sin(a)};
            v.normal = {0, 1, 0};
            v.tangent = {1, 0, 0, 1};
            v.uv = {v.position.x, -v.position.z};
            m.vertices.push_back(v);
        }
    }
    const auto idx = [&](int r, int s) {
        return static_cast<std::uint32_t>(r * (segments + 1) + s);
    };
    for (int r = 0; r < rings; ++r) {
        for (int s = 0; s < segments; ++s) {
            // Counter-clockwise seen from above (+Y): angle grows towards -Z.
            m.indices.insert(m.indices.end(), {idx(r, s), idx(r + 1, s), idx(r + 1, s + 1)});
            m.indices.insert(m.indices.end(), {idx(r, s), idx(r + 1, s + 1), idx(r, s + 1)});
        }
    }
    if (inner <= 0.0f) {
        // Drop the triangles that collapsed at the centre.
        std::vector<std::uint32_t> kept;
        for (std::size_t i = 0; i < m.indices.size(); i += 3) {
            const glm::vec3 a = m.vertices[m.indices[i]].position;
            const glm::vec3 b = m.vertices[m.indices[i + 1]].position;
            const glm::vec3 c = m.vertices[m.indices[i + 2]].position;
            if (glm::length(glm::cross(b - a, c - a)) > 1e-9f) {
                kept.insert(kept.end(), m.indices.begin() + std::ptrdiff_t(i),
                            m.indices.begin() + std::ptrdiff_t(i + 3));
            }
        }
        m.indices = std::move(kept);
    }
    return m;
}

MeshData placed(MeshData m, const glm::mat4& t) {
    meshgen::transform(m, t);
    return m;
}

struct Materials {
    int grass, gravel, stone, bark, foliage, foliageLight, conifer, wood, metal, plaster, roof,
        water, lampGlass, orange, red, teal, glass, hedge;
};

Materials addMaterials(Scene& s) {
    const auto mat = [&](const char* name, Surface surface, float uvScale, glm::vec3 tint,
                         glm::vec3 spec, float shininess) {
        Material m;
        m.name = name;
        m.surface = static_cast<int>(surface);
        m.uvScale = uvScale;
        m.ambient = tint;
        m.diffuse = tint;
        m.specular = spec;
        m.shininess = shininess;
        return s.addMaterial(m);
    };
    const auto plain = [&](const char* name, glm::vec3 color, glm::vec3 spec, float shininess) {
        Material m;
        m.name = name;
        m.ambient = color;
        m.diffuse = color;
        m.specular = spec;
        m.shininess = shininess;
        return s.addMaterial(m);
    };
    Materials m{};
    m.grass = mat("grass", Surface::Grass, 0.25f, {0.95f, 1.0f, 0.95f}, glm::vec3(0.04f), 8.0f);
    m.gravel = mat("gravel", Surface::Gravel, 0.5f, glm::vec3(1.0f), glm::vec3(0.06f), 16.0f);
    m.stone = mat("stone", Surface::Stone, 0.5f, glm::vec3(1.0f), glm::vec3(0.15f), 24.0f);
    m.bark = mat("bark", Surface::Bark, 1.0f, glm::vec3(1.0f), glm::vec3(0.03f), 8.0f);
    m.foliage = mat("foliage", Surface::Foliage, 1.5f, {0.85f, 1.0f, 0.8f}, glm::vec3(0.02f), 8.0f);
    m.foliageLight =
        mat("foliage-light", Surface::Foliage, 1.5f, {1.1f, 1.2f, 0.75f}, glm::vec3(0.02f), 8.0f);
    m.conifer =
        mat("conifer", Surface::Foliage, 2.0f, {0.55f, 0.75f, 0.6f}, glm::vec3(0.02f), 8.0f);
    m.wood = mat("wood", Surface::Wood, 1.0f, glm::vec3(1.0f), glm::vec3(0.18f), 32.0f);
    m.metal = mat("metal", Surface::Metal, 1.0f, {0.8f, 0.9f, 0.85f}, glm::vec3(0.55f), 64.0f);
    m.plaster = mat("plaster", Surface::Plaster, 0.5f, glm::vec3(1.0f), glm::vec3(0.05f), 8.0f);
    m.roof = mat("roof", Surface::Plaster, 0.5f, {0.85f, 0.36f, 0.24f}, glm::vec3(0.12f), 16.0f);
    m.water = mat("water", Surface::Water, 0.3f, {0.8f, 0.9f, 1.0f}, glm::vec3(0.9f), 128.0f);
    m.lampGlass = plain("lamp-glass", {1.0f, 0.92f, 0.75f}, glm::vec3(0.3f), 32.0f);
    s.materials[static_cast<std::size_t>(m.lampGlass)].emissive = {1.6f, 1.3f, 0.8f};
    s.materials[static_cast<std::size_t>(m.lampGlass)].lampGlow = true;
    m.orange = plain("sculpture-orange", {0.95f, 0.32f, 0.04f}, glm::vec3(0.5f), 64.0f);
    m.red = plain("sculpture-red", {0.75f, 0.05f, 0.04f}, glm::vec3(0.5f), 64.0f);
    m.teal = plain("sculpture-teal", {0.03f, 0.45f, 0.45f}, glm::vec3(0.5f), 64.0f);
    m.glass = plain("glass-object", {0.55f, 0.7f, 0.8f}, glm::vec3(1.0f), 128.0f);
    m.hedge = mat("hedge", Surface::Foliage, 1.0f, {0.65f, 0.85f, 0.6f}, glm::vec3(0.02f), 8.0f);
    return m;
}

/// Free-lawn test for randomly placed trees and bushes.
struct Clearances {
    std::vector<glm::vec4> discs; ///< x, z, radius (y unused), w unused
    std::vector<glm::vec4> rects; ///< min x, min z, max x, max z

    bool free(glm::vec2 p, float radius) const {
        if (std::abs(p.x) > kParkHalfSize - 4.0f || std::abs(p.y) > kParkHalfSize - 4.0f) {
            return false;
        }
        if (std::abs(p.x) < kAvenueHalfWidth + 1.5f + radius ||
            std::abs(p.y) < kAvenueHalfWidth + 1.5f + radius) {
            return false; // keep off the avenues
        }
        if (glm::length(p) < kRingOuter + 2.5f + radius) {
            return false;
        }
        for (const glm::vec4& d : discs) {
            if (glm::distance(p, glm::vec2(d.x, d.y)) < d.z + radius) {
                return false;
            }
        }
        for (const glm::vec4& r : rects) {
            if (p.x > r.x - radius && p.x < r.z + radius && p.y > r.y - radius &&
                p.y < r.w + radius) {
                return false;
            }
        }
        return true;
    }
};

struct Builder {
    Scene& s;
    Materials m;
    Clearances clear;
    int sphere = -1, trunk = -1, coniferTrunk = -1, cone = -1, benchWood = -1, benchMetal = -1,
        lampPole = -1, lampCap = -1;

    void deciduousTree(glm::vec3 p, float size, float turn, Rng& rng) {
        const glm::mat4 base = at(p) * rotY(turn) * scaled(size);
        s.add(trunk, m.bark, base);
        // A crown of overlapping spheres round the top of the trunk.
        const int clusters = 4 + rng.integer(0, 2);
        for (int i = 0; i < clusters; ++i) {
            const float a = 2.0f * kPi * (static_cast<float>(i) + rng.range(-0.2f, 0.2f)) /
                            static_cast<float>(clusters);
            const float r = i == 0 ? 0.0f : rng.range(0.7f, 1.1f);
            const glm::vec3 c =
                i == 0 ? glm::vec3(0, 3.9f, 0)
                       : glm::vec3(r * std::cos(a), rng.range(3.0f, 3.8f), r * std::sin(a));
            const float radius = i == 0 ? 1.6f : rng.range(1.0f, 1.35f);
            s.add(sphere, i % 2 == 0 ? m.foliage : m.foliageLight,
                  base * at(c) * scaled(glm::vec3(radius, radius * 0.85f, radius)));
        }
        clear.discs.emplace_back(p.x, p.z, 2.2f * size, 0.0f);
    }

    void coniferTree(glm::vec3 p, float size, float turn) {
        const glm::mat4 base = at(p) * rotY(turn) * scaled(size);
        s.add(coniferTrunk, m.bark, base);
        const float radii[3] = {1.7f, 1.35f, 0.95f};
        const float heights[3] = {2.4f, 2.1f, 1.8f};
        const float bottoms[3] = {0.9f, 2.1f, 3.2f};
        for (int i = 0; i < 3; ++i) {
            s.add(cone, m.conifer,
                  base * at(0, bottoms[i], 0) * scaled(glm::vec3(radii[i], heights[i], radii[i])));
        }
        clear.discs.emplace_back(p.x, p.z, 1.9f * size, 0.0f);
    }

    void bench(glm::vec3 p, float facingDegrees) {
        // Local bench faces +Z (a person sitting looks along +Z).
        const glm::mat4 t = at(p) * rotY(facingDegrees);
        s.add(benchWood, m.wood, t);
        s.add(benchMetal, m.metal, t);
        clear.discs.emplace_back(p.x, p.z, 1.4f, 0.0f);
    }

    void lampPost(glm::vec3 p, bool light) {
        s.add(lampPole, m.metal, at(p));
        s.add(sphere, m.lampGlass, at(p + glm::vec3(0, 4.15f, 0)) * scaled(0.2f), kTagLamp);
        s.add(lampCap, m.metal, at(p + glm::vec3(0, 4.28f, 0)));
        if (light) {
            s.layout.lampLights.push_back(p + glm::vec3(0, 4.15f, 0));
        }
        clear.discs.emplace_back(p.x, p.z, 1.0f, 0.0f);
    }
};

MeshData benchMesh(bool wood) {
    using meshgen::box;
    MeshData out;
    if (wood) {
        for (int i = 0; i < 3; ++i) { // seat slats
            meshgen::append(out, placed(box({1.9f, 0.05f, 0.13f}, 0.25f),
                                        at(0, 0.45f, 0.2f - 0.16f * static_cast<float>(i))));
        }
        for (int i = 0; i < 2; ++i) { // backrest slats, leaning back
            meshgen::append(out, placed(box({1.9f, 0.13f, 0.04f}, 0.25f),
                                        at(0, 0.65f + 0.18f * static_cast<float>(i),
                                           -0.17f - 0.04f * static_cast<float>(i)) *
                                            glm::rotate(glm::mat4(1.0f), glm::radians(-12.0f),
                                                        glm::vec3(1, 0, 0))));
        }
    } else {
        for (float x : {-0.8f, 0.8f}) {
            meshgen::append(out, placed(box({0.06f, 0.45f, 0.06f}, 0.25f), at(x, 0.225f, 0.2f)));
            meshgen::append(out, placed(box({0.06f, 0.95f, 0.06f}, 0.25f), at(x, 0.475f, -0.2f)));
            meshgen::append(out, placed(box({0.06f, 0.05f, 0.5f}, 0.25f), at(x, 0.41f, 0.0f)));
            meshgen::append(out, placed(box({0.06f, 0.05f, 0.45f}, 0.25f), at(x, 0.66f, 0.02f)));
        }
    }
    return out;
}

} // namespace

Scene buildPark(const ParkOptions& options) {
    using namespace meshgen;
    Scene s;
    Builder b{s, addMaterials(s), {}};
    const Materials& m = b.m;
    ParkLayout& L = s.layout;

    // --- Meshes shared by many instances.
    b.sphere = s.addMesh("sphere", sphere(1.0f, 32, 16));
    b.trunk = s.addMesh("trunk", cylinder(0.2f, 3.4f, 16, 8, false));
    b.coniferTrunk = s.addMesh("conifer-trunk", cylinder(0.16f, 1.6f, 12, 4, false));
    b.cone = s.addMesh("cone", cone(1.0f, 1.0f, 24, 6));
    b.benchWood = s.addMesh("bench-wood", benchMesh(true));
    b.benchMetal = s.addMesh("bench-metal", benchMesh(false));
    b.lampPole = s.addMesh("lamp-pole", cylinder(0.07f, 4.05f, 12, 16, true));
    b.lampCap = s.addMesh("lamp-cap", cone(0.3f, 0.22f, 16, 2));

    // --- Lawn and paths.
    // The ground is finely tessellated for the fisheye lens's per-vertex
    // projection; other views draw a coarse copy (lit per pixel: the same image).
    const glm::vec2 lawnSize{2 * kParkHalfSize, 2 * kParkHalfSize};
    const int lawn = s.addMesh("lawn", grid(lawnSize, {200, 200}));
    s.add(lawn, m.grass, glm::mat4(1.0f), kTagGround);
    s.instances.back().castsShadow = false;
    s.instances.back().coarseMesh = s.addMesh("lawn-coarse", grid(lawnSize, {20, 20}));
    const int avenue = s.addMesh(
        "avenue", grid({2 * kAvenueHalfWidth, kAvenueLength}, {6, int(kAvenueLength / 0.5f)}));
    for (int i = 0; i < 4; ++i) {
        const float mid = kRingOuter - 0.5f + kAvenueLength * 0.5f;
        s.add(avenue, m.gravel, rotY(90.0f * static_cast<float>(i)) * at(0, kPathLift, mid),
              kTagPath);
        s.instances.back().castsShadow = false;
    }
    const int ring = s.addMesh("ring-path", annulus(kRingInner, kRingOuter, 128, 5));
    s.add(ring, m.gravel, at(0, kPathLift, 0), kTagPath);
    s.instances.back().castsShadow = false;

    // --- Fountain at the centre.
    L.fountainCenter = {0, 0, 0};
    s.add(s.addMesh("fountain-wall", cylinder(4.2f, 0.55f, 96, 2, false)), m.stone, at(0, 0, 0));
    s.add(s.addMesh("fountain-rim", torus(4.1f, 0.2f, 128, 12)), m.stone, at(0, 0.55f, 0));
    s.add(s.addMesh("fountain-water", cylinder(4.0f, 0.45f, 96, 1, true)), m.water, at(0, 0, 0),
          kTagWater);
    s.add(s.addMesh("fountain-column", cylinder(0.3f, 1.6f, 24, 6, true)), m.stone, at(0, 0, 0));
    s.add(b.sphere, m.stone, at(0, 1.6f, 0) * scaled(glm::vec3(1.3f, 0.3f, 1.3f)));
    s.add(b.sphere, m.stone, at(0, 2.05f, 0) * scaled(0.32f));

    // --- Pavilion (north-west) with the paint wall as its back wall.
    {
        const glm::vec3 c{-22.0f, 0.0f, -21.0f};
        s.add(s.addMesh("pavilion-floor", box({9.0f, 0.3f, 6.5f})), m.stone,
              at(c + glm::vec3(0, 0.15f, 0)));
        const int column = s.addMesh("pavilion-column", cylinder(0.2f, 3.0f, 20, 8, true));
        for (float x : {-4.0f, 4.0f}) {
            for (float z : {-2.7f, 2.7f}) {
                s.add(column, m.plaster, at(c + glm::vec3(x, 0.3f, z)));
            }
        }
        s.add(s.addMesh("pavilion-roof-slab", box({9.8f, 0.25f, 7.2f})), m.wood,
              at(c + glm::vec3(0, 3.42f, 0)));
        const float k = 1.0f / std::sqrt(2.0f);
        s.add(s.addMesh("pavilion-roof", cone(1.0f, 1.0f, 4, 4)), m.roof,
              at(c + glm::vec3(0, 3.55f, 0)) * scaled(glm::vec3(5.2f / k, 1.9f, 3.9f / k)) *
                  rotY(45.0f));
        L.paintWallSize = {7.4f, 3.0f, 0.3f};
        L.paintWall = at(c + glm::vec3(0, 0.3f + 1.5f, -2.95f));
        s.add(s.addMesh("paint-wall", box(L.paintWallSize, 0.25f, BoxUv::PerFace)), m.plaster,
              L.paintWall, kTagPaintWall);
        b.clear.rects.emplace_back(c.x - 6.5f, c.z - 5.0f, c.x + 6.5f, c.z + 5.5f);
        b.bench(c + glm::vec3(-3.3f, 0.3f, 0.2f), 90.0f); // by a side, clear of the paint wall
    }

    // --- Three stone-wall pieces (relief mapping) north of the east avenue, facing it.
    {
        L.reliefWallSize = {4.0f, 2.0f, 0.5f};
        const int wall = s.addMesh("relief-wall", box(L.reliefWallSize, 0.25f));
        const float xs[3] = {17.0f, 24.0f, 31.0f};
        for (int i = 0; i < 3; ++i) {
            L.reliefWalls[static_cast<std::size_t>(i)] = at(xs[i], 1.0f, -4.6f);
            s.add(wall, m.stone, L.reliefWalls[static_cast<std::size_t>(i)], kTagRelief, i);
        }
        b.clear.rects.emplace_back(13.5f, -8.0f, 34.5f, -3.0f);
    }

    // --- Pedestal with the glass object (south-west, on a gravel plaza).
    {
        const glm::vec3 p{-12.0f, 0.0f, 12.0f};
        s.add(s.addMesh("plaza", annulus(0.0f, 2.8f, 64, 4)), m.gravel,
              at(p + glm::vec3(0, kPathLift, 0)), kTagPath);
        s.instances.back().castsShadow = false;
        s.add(s.addMesh("pedestal-base", box({1.3f, 0.2f, 1.3f})), m.stone,
              at(p + glm::vec3(0, 0.1f, 0)));
        s.add(s.addMesh("pedestal", cylinder(0.42f, 1.1f, 32, 6, true)), m.stone,
              at(p + glm::vec3(0, 0.2f, 0)));
        L.glassRadius = 0.75f;
        L.glassCenter = p + glm::vec3(0, 1.3f + L.glassRadius + 0.05f, 0);
        // Standing up, so it shows its loops to the avenues.
        s.add(s.addMesh("glass-knot", torusKnot(2, 3, 0.55f, 0.17f, 256, 24)), m.glass,
              at(L.glassCenter) *
                  glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(1, 0, 0)),
              kTagGlass);
        b.clear.discs.emplace_back(p.x, p.z, 4.5f, 0.0f);
        b.bench(p + glm::vec3(0.0f, 0.0f, -3.6f), 0.0f);
    }

    // --- Sculptures along the south avenue at three distances from the DoF viewpoint.
    {
        const int plinth = s.addMesh("plinth", box({0.8f, 0.9f, 0.8f}));
        const int column = s.addMesh("sculpture-column", cylinder(0.3f, 1.3f, 32, 8, true));
        const int ringMesh = s.addMesh("sculpture-ring", torus(0.5f, 0.14f, 48, 16));
        L.sculptures = {glm::vec3(-2.7f, 0.0f, 30.0f), glm::vec3(2.8f, 0.0f, 21.5f),
                        glm::vec3(-2.8f, 0.0f, 13.5f)};
        for (const glm::vec3& p : L.sculptures) {
            s.add(plinth, m.stone, at(p + glm::vec3(0, 0.45f, 0)), kTagSculpture);
            b.clear.discs.emplace_back(p.x, p.z, 1.6f, 0.0f);
        }
        s.add(b.sphere, m.orange, at(L.sculptures[0] + glm::vec3(0, 1.35f, 0)) * scaled(0.45f),
              kTagSculpture);
        s.add(column, m.red, at(L.sculptures[1] + glm::vec3(0, 0.9f, 0)), kTagSculpture);
        s.add(ringMesh, m.teal,
              at(L.sculptures[2] + glm::vec3(0, 1.55f, 0)) *
                  glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(1, 0, 0)) *
                  rotY(0.0f),
              kTagSculpture);
        L.dofViewpoint = {{0.6f, 1.5f, 35.5f}, -4.0f, -3.0f};
    }

    // --- The spot-lamp corner by the north avenue: a bench and a tree whose
    // shadows fall west across the path.
    Rng fixedRng(7);
    {
        // A low lamp a few metres east of the bench and the tree, aimed at the
        // avenue: their shadows are long enough to reach across it.
        b.bench({2.6f, 0.0f, -18.2f}, -90.0f);
        b.deciduousTree({3.4f, 0.0f, -21.0f}, 1.0f, 20.0f, fixedRng);
        const glm::vec3 foot{8.5f, 0.0f, -19.4f};
        const float poleHeight = 4.2f;
        s.add(s.addMesh("spot-pole", cylinder(0.09f, poleHeight, 12, 16, true)), m.metal, at(foot));
        s.add(s.addMesh("spot-arm", box({1.0f, 0.08f, 0.08f}, 0.25f)), m.metal,
              at(foot + glm::vec3(-0.5f, poleHeight - 0.1f, 0.0f)));
        L.spotPosition = foot + glm::vec3(-0.95f, poleHeight - 0.35f, 0.0f);
        L.spotDirection = glm::normalize(glm::vec3(0.0f, 0.0f, -19.6f) - L.spotPosition);
        s.add(b.lampCap, m.metal, at(L.spotPosition + glm::vec3(0, 0.1f, 0)));
        s.add(b.sphere, m.lampGlass, at(L.spotPosition) * scaled(0.15f), kTagLamp);
        b.clear.rects.emplace_back(1.0f, -25.0f, 10.0f, -15.0f);
        b.clear.rects.emplace_back(-10.0f, -25.0f, -1.0f, -14.0f); // the shadow presets' view
    }

    // --- Lamp posts along the avenues (their point lights light the dusk mode).
    for (int side = 0; side < 4; ++side) {
        for (int k = 0; k < 3; ++k) {
            // East avenue: the middle post stands in the gap between two relief walls.
            const float along = side == 1 && k == 1 ? 27.5f : 14.0f + 11.0f * static_cast<float>(k);
            const float across = (k % 2 == 0 ? 1.0f : -1.0f) * (kAvenueHalfWidth + 0.7f);
            glm::vec3 p = side == 0   ? glm::vec3(across, 0, along)
                          : side == 1 ? glm::vec3(along, 0, -across)
                          : side == 2 ? glm::vec3(-across, 0, -along)
                                      : glm::vec3(-along, 0, across);
            if ((side == 2 || side == 1) && k == 0) {
                // Keep the spot-lamp corner's east side and the relief walls' front clear.
                p = side == 2 ? glm::vec3(-p.x, p.y, p.z) : glm::vec3(p.x, p.y, -p.z);
            }
            b.lampPost(p, true);
        }
    }

    // --- Benches round the fountain and along the avenues.
    for (int i = 0; i < 4; ++i) {
        const float a = glm::radians(45.0f + 90.0f * static_cast<float>(i));
        const glm::vec3 p{9.6f * std::cos(a), 0.0f, 9.6f * std::sin(a)};
        // Face the fountain: local +Z towards the origin.
        b.bench(p, glm::degrees(std::atan2(-p.x, -p.z)));
    }
    b.bench({-kAvenueHalfWidth - 0.9f, 0.0f, -33.0f}, 90.0f);
    b.bench({kAvenueHalfWidth + 0.9f, 0.0f, 38.0f}, -90.0f);
    b.bench({38.0f, 0.0f, kAvenueHalfWidth + 0.9f}, 180.0f);
    b.bench({-36.0f, 0.0f, -kAvenueHalfWidth - 0.9f}, 0.0f);

    // --- Hedges round the park with gaps for the avenues.
    {
        const float len = kHedgeLength;
        const int hedge = s.addMesh("hedge", box({len, 1.3f, 1.0f}, 0.5f));
        for (int side = 0; side < 4; ++side) {
            for (float sign : {-1.0f, 1.0f}) {
                const float mid = sign * (3.0f + len * 0.5f);
                s.add(hedge, m.hedge,
                      rotY(90.0f * static_cast<float>(side)) *
                          at(mid, 0.65f, kParkHalfSize - 1.0f));
            }
        }
    }

    // --- Outside the hedge: a meadow to the horizon and a belt of woodland,
    // so the horizon, the reflections and the blurred background are not empty.
    {
        const int meadow = s.addMesh("meadow", grid({600.0f, 600.0f}, {120, 120}));
        s.add(meadow, m.grass, at(0, -0.05f, 0), kTagGround);
        s.instances.back().castsShadow = false;
        s.instances.back().coarseMesh =
            s.addMesh("meadow-coarse", grid({600.0f, 600.0f}, {12, 12}));
        Rng woods(options.seed * 7919u + 13u);
        for (int placed = 0; placed < 140;) {
            const float a = woods.range(0.0f, 2.0f * kPi);
            const float r = woods.range(kParkHalfSize + 8.0f, kParkHalfSize + 70.0f);
            const glm::vec3 p{r * std::cos(a), 0.0f, r * std::sin(a)};
            if (std::max(std::abs(p.x), std::abs(p.z)) < kParkHalfSize + 6.0f) {
                continue; // the park's corners reach further out than its sides
            }
            ++placed;
            const float size = woods.range(1.1f, 1.9f);
            if (woods.uniform() < 0.55f) {
                b.coniferTree(p, size, woods.range(0.0f, 360.0f));
            } else {
                b.deciduousTree(p, size, woods.range(0.0f, 360.0f), woods);
            }
        }
    }

    // --- Seeded trees and bushes in the free lawn.
    Rng rng(options.seed);
    int placedTrees = 0;
    for (int attempt = 0; attempt < options.trees * 60 && placedTrees < options.trees; ++attempt) {
        const glm::vec2 p{rng.range(-kParkHalfSize, kParkHalfSize),
                          rng.range(-kParkHalfSize, kParkHalfSize)};
        const float size = rng.range(0.8f, 1.3f);
        const bool conifer = rng.uniform() < 0.4f;
        if (!b.clear.free(p, (conifer ? 1.8f : 2.3f) * size)) {
            continue;
        }
        const float turn = rng.range(0.0f, 360.0f);
        if (conifer) {
            b.coniferTree({p.x, 0.0f, p.y}, size, turn);
        } else {
            b.deciduousTree({p.x, 0.0f, p.y}, size, turn, rng);
        }
        ++placedTrees;
    }
    int placedBushes = 0;
    for (int attempt = 0; attempt < options.bushes * 60 && placedBushes < options.bushes;
         ++attempt) {
        const glm::vec2 p{rng.range(-kParkHalfSize, kParkHalfSize),
                          rng.range(-kParkHalfSize, kParkHalfSize)};
        const float r = rng.range(0.6f, 1.1f);
        if (!b.clear.free(p, r)) {
            continue;
        }
        // One draw at a time, in this order: the order in which a call's arguments are
        // evaluated differs between compilers, and the park must not.
        const float turn = rng.range(0.0f, 360.0f);
        const int material = rng.uniform() < 0.5f ? m.foliage : m.hedge;
        s.add(b.sphere, material,
              at(p.x, r * 0.45f, p.y) * rotY(turn) * scaled(glm::vec3(r * 1.2f, r * 0.75f, r)));
        b.clear.discs.emplace_back(p.x, p.y, r * 1.3f, 0.0f);
        ++placedBushes;
    }

    L.bounds.add(glm::vec3(-kParkHalfSize, -0.1f, -kParkHalfSize));
    L.bounds.add(glm::vec3(kParkHalfSize, 8.0f, kParkHalfSize));
    // Coarser spheres (crowns, bushes, globes) and cones (conifers) for where they look
    // small (render.lod): each is drawn only while its faces lie within half a pixel of
    // the true surface. (Added last: the other meshes keep their indices.)
    constexpr float kLodPixels = 0.5f;
    for (const glm::ivec2 cells : {glm::ivec2(16, 8), glm::ivec2(8, 4)}) {
        const std::string name = std::to_string(cells.x) + "x" + std::to_string(cells.y);
        s.addLod(b.sphere, s.addMesh("sphere-" + name, sphere(1.0f, cells.x, cells.y)),
                 kLodPixels / sphereDepthError(cells.x, cells.y));
    }
    for (const int slices : {12, 6}) {
        // One stack: the side's rows lie in the same planes (the lens's bending needs
        // them only where the cone is large).
        const int coarser =
            s.addMesh("cone-" + std::to_string(slices), cone(1.0f, 1.0f, slices, 1));
        s.addLod(b.cone, coarser, kLodPixels / coneDepthError(slices));
    }
    // Coarse copies of the flat, finely cut paths and hedges for the views without the
    // lens (lit per pixel: the same image), like the lawn's. (Added last, like the
    // levels of detail.)
    const auto coarseCopy = [&](const char* fine, const char* coarse, MeshData mesh) {
        int copy = -1;
        for (Instance& in : s.instances) {
            if (s.meshNames[static_cast<std::size_t>(in.mesh)] == fine) {
                if (copy < 0) {
                    copy = s.addMesh(coarse, std::move(mesh));
                }
                in.coarseMesh = copy;
            }
        }
    };
    coarseCopy("avenue", "avenue-coarse",
               grid({2 * kAvenueHalfWidth, kAvenueLength}, {1, int(kAvenueLength / 6.0f)}));
    coarseCopy("hedge", "hedge-coarse", box({kHedgeLength, 1.3f, 1.0f}, 6.0f));
    s.computeBounds();
    return s;
}

} // namespace pfx
