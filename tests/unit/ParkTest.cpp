// The procedural park: same seed, same park; another seed moves the trees;
// every reserved place exists; nothing random stands on a path; every mesh
// carries what the techniques need.

#include "scene/Park.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

namespace pfx {
namespace {

bool sameScene(const Scene& a, const Scene& b) {
    if (a.instances.size() != b.instances.size() || a.meshes.size() != b.meshes.size()) {
        return false;
    }
    for (std::size_t i = 0; i < a.instances.size(); ++i) {
        if (a.instances[i].model != b.instances[i].model ||
            a.instances[i].mesh != b.instances[i].mesh ||
            a.instances[i].material != b.instances[i].material) {
            return false;
        }
    }
    return true;
}

TEST(ParkTest, SameSeedSamePark) {
    EXPECT_TRUE(sameScene(buildPark({7, 44, 30}), buildPark({7, 44, 30})));
    EXPECT_FALSE(sameScene(buildPark({7, 44, 30}), buildPark({8, 44, 30})));
}

/// FNV-1a of every instance's mesh, material and model matrix (rounded to 1/1024, so the
/// last bit of a sine may differ without changing it).
std::uint64_t placementHash(const Scene& scene) {
    std::uint64_t h = 1469598103934665603ull;
    const auto mix = [&](std::int64_t v) {
        for (int b = 0; b < 8; ++b) {
            h = (h ^ static_cast<std::uint64_t>((v >> (8 * b)) & 0xff)) * 1099511628211ull;
        }
    };
    for (const Instance& i : scene.instances) {
        mix(i.mesh);
        mix(i.material);
        for (int c = 0; c < 4; ++c) {
            for (int r = 0; r < 4; ++r) {
                mix(static_cast<std::int64_t>(std::lround(i.model[c][r] * 1024.0f)));
            }
        }
    }
    return h;
}

TEST(ParkTest, SameSeedSameParkWhateverTheCompiler) {
    // The placement of the default park, pinned: the GCC release build and the clang
    // sanitizer build must both make this park (they once did not: two random draws in
    // one call's arguments, whose order of evaluation the compilers choose differently).
    // A deliberate change to the park's layout changes this number; print it and update.
    EXPECT_EQ(placementHash(buildPark({})), 0xf09ac6583b15b89full)
        << std::hex << "placement hash 0x" << placementHash(buildPark({}));
}

TEST(ParkTest, ReservedPlacesExist) {
    const Scene s = buildPark({});
    const ParkLayout& L = s.layout;
    const auto count = [&](std::uint32_t tag) {
        int n = 0;
        for (const Instance& i : s.instances) {
            n += (i.tags & tag) != 0 ? 1 : 0;
        }
        return n;
    };
    EXPECT_EQ(count(kTagGlass), 1);
    EXPECT_EQ(count(kTagPaintWall), 1);
    EXPECT_EQ(count(kTagRelief), 3);
    EXPECT_EQ(count(kTagGround), 2); // the lawn and the meadow outside the hedge
    EXPECT_GE(count(kTagPath), 5);
    EXPECT_GT(L.glassRadius, 0.0f);
    EXPECT_GT(L.glassCenter.y, 1.0f);
    EXPECT_GT(L.paintWallSize.x, 2.0f);
    EXPECT_GT(glm::length(L.spotDirection), 0.99f);
    EXPECT_LT(L.spotDirection.y, -0.3f) << "the spot lamp must point down";
    EXPECT_GE(L.lampLights.size(), 8u);
    // The DoF sculptures stand at clearly different distances from the viewpoint.
    const glm::vec3 eye = L.dofViewpoint.position;
    const float d0 = glm::distance(eye, L.sculptures[0]);
    const float d1 = glm::distance(eye, L.sculptures[1]);
    const float d2 = glm::distance(eye, L.sculptures[2]);
    EXPECT_LT(d0 * 1.8f, d1);
    EXPECT_LT(d1 * 1.3f, d2);
    // The three relief walls face the same way and stand apart.
    EXPECT_GT(glm::distance(glm::vec3(L.reliefWalls[0][3]), glm::vec3(L.reliefWalls[1][3])), 4.0f);
}

TEST(ParkTest, RandomTreesAndBushesKeepOffThePaths) {
    for (std::uint32_t seed : {1u, 2u, 99u}) {
        const Scene s = buildPark({seed, 60, 40});
        int trunks = 0;
        for (const Instance& in : s.instances) {
            if (s.meshNames[static_cast<std::size_t>(in.mesh)] != "trunk" &&
                s.meshNames[static_cast<std::size_t>(in.mesh)] != "conifer-trunk") {
                continue;
            }
            ++trunks;
            const glm::vec3 p(in.model[3]);
            if (std::max(std::abs(p.x), std::abs(p.z)) > kParkHalfSize + 1.0f) {
                // The woodland outside the hedge stands clear of it.
                EXPECT_GT(std::max(std::abs(p.x), std::abs(p.z)), kParkHalfSize + 5.0f);
                continue;
            }
            ++trunks;
            const bool onAvenue = std::abs(p.x) < 2.5f || std::abs(p.z) < 2.5f;
            const bool onRing = std::abs(glm::length(glm::vec2(p.x, p.z)) - 7.25f) < 2.5f;
            EXPECT_FALSE(onAvenue || onRing) << "tree on a path at " << p.x << "," << p.z;
            EXPECT_LT(std::abs(p.x), kParkHalfSize - 3.0f) << "tree in the hedge";
            EXPECT_LT(std::abs(p.z), kParkHalfSize - 3.0f) << "tree in the hedge";
        }
        EXPECT_GE(trunks, 30) << "seed " << seed;
    }
}

TEST(ParkTest, EveryMeshHasUnitNormalsTangentsAndUvs) {
    const Scene s = buildPark({});
    for (std::size_t m = 0; m < s.meshes.size(); ++m) {
        const MeshData& mesh = s.meshes[m];
        ASSERT_FALSE(mesh.vertices.empty()) << s.meshNames[m];
        ASSERT_EQ(mesh.indices.size() % 3, 0u);
        for (const Vertex& v : mesh.vertices) {
            ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-3f) << s.meshNames[m];
            ASSERT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-3f) << s.meshNames[m];
            ASSERT_NEAR(glm::dot(v.normal, glm::vec3(v.tangent)), 0.0f, 1e-3f) << s.meshNames[m];
            ASSERT_TRUE(std::isfinite(v.uv.x) && std::isfinite(v.uv.y)) << s.meshNames[m];
        }
    }
}

TEST(ParkTest, LawnIsFinelyTessellatedForTheVertexFisheye) {
    const Scene s = buildPark({});
    for (const Instance& in : s.instances) {
        if ((in.tags & kTagGround) == 0) {
            continue;
        }
        const MeshData& lawn = s.meshes[static_cast<std::size_t>(in.mesh)];
        EXPECT_GE(lawn.triangleCount(), 100u * 100u * 2u);
    }
    EXPECT_GT(s.triangleCount(), 100000u);
    EXPECT_FALSE(s.bounds.empty());
    EXPECT_GT(s.bounds.extent().x, 90.0f);
}

} // namespace
} // namespace pfx
