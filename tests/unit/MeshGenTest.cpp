#include "scene/MeshGen.h"

#include "core/Error.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <string>

using namespace pfx;

namespace {

constexpr float kTolerance = 1e-4f;
/// Cosine that a vertex's tangent / bitangent must at least share with its triangle's dP/du /
/// dP/dv when the triangles are small (their derivatives are then close to the vertex's).
constexpr float kFineAgreement = 0.7f;
/// For very coarse or skewed (non-uniformly scaled) meshes: only the right half-space.
constexpr float kSignAgreement = 0.0f;

bool finite(glm::vec2 v) {
    return std::isfinite(v.x) && std::isfinite(v.y);
}
bool finite(glm::vec3 v) {
    return finite(glm::vec2(v)) && std::isfinite(v.z);
}
bool finite(glm::vec4 v) {
    return finite(glm::vec3(v)) && std::isfinite(v.w);
}

std::string str(glm::vec3 v) {
    std::ostringstream s;
    s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
    return s.str();
}

/// Counts violations of one property and remembers the first, so a broken generator reports
/// one line per property instead of thousands.
struct Violations {
    int count = 0;
    std::string first;
    void check(bool ok, const std::string& what) {
        if (!ok && count++ == 0) {
            first = what;
        }
    }
};

/// The point the normal at p must point away from; empty: no outward test.
using CentreOf = std::function<glm::vec3(glm::vec3)>;

/// Every invariant MeshGen.h promises, for every vertex and triangle.
void expectWellFormed(const MeshData& mesh, const CentreOf& centreOf,
                      float minAgreement = kFineAgreement) {
    ASSERT_FALSE(mesh.vertices.empty());
    ASSERT_FALSE(mesh.indices.empty());
    ASSERT_EQ(mesh.indices.size() % 3, 0u);
    for (const std::uint32_t index : mesh.indices) {
        ASSERT_LT(index, mesh.vertices.size());
    }
    Violations nonFinite, normalLength, tangentLength, orthogonal, handedness, outward;
    glm::vec2 uvMin{1e30f};
    glm::vec2 uvMax{-1e30f};
    for (std::size_t k = 0; k < mesh.vertices.size(); ++k) {
        const Vertex& v = mesh.vertices[k];
        const std::string at = "vertex " + std::to_string(k) + " at " + str(v.position);
        nonFinite.check(finite(v.position) && finite(v.normal) && finite(v.tangent) && finite(v.uv),
                        at);
        normalLength.check(std::abs(glm::length(v.normal) - 1.0f) < kTolerance, at);
        const glm::vec3 t{v.tangent};
        tangentLength.check(std::abs(glm::length(t) - 1.0f) < kTolerance, at);
        orthogonal.check(std::abs(glm::dot(t, v.normal)) < kTolerance, at);
        handedness.check(v.tangent.w == 1.0f || v.tangent.w == -1.0f, at);
        if (centreOf) {
            outward.check(glm::dot(v.normal, v.position - centreOf(v.position)) > 0.0f,
                          at + " normal " + str(v.normal));
        }
        uvMin = glm::min(uvMin, v.uv);
        uvMax = glm::max(uvMax, v.uv);
    }
    EXPECT_EQ(nonFinite.count, 0) << "NaN or infinity at " << nonFinite.first;
    EXPECT_EQ(normalLength.count, 0) << "normal not unit at " << normalLength.first;
    EXPECT_EQ(tangentLength.count, 0) << "tangent not unit at " << tangentLength.first;
    EXPECT_EQ(orthogonal.count, 0) << "tangent not orthogonal to normal at " << orthogonal.first;
    EXPECT_EQ(handedness.count, 0) << "tangent.w not +-1 at " << handedness.first;
    EXPECT_EQ(outward.count, 0) << "normal points inward at " << outward.first;
    EXPECT_GT(uvMax.x - uvMin.x, 0.0f) << "u is constant";
    EXPECT_GT(uvMax.y - uvMin.y, 0.0f) << "v is constant";

    Violations degenerate, winding, tangentDirection, bitangentDirection;
    for (std::size_t k = 0; k < mesh.indices.size(); k += 3) {
        const Vertex* v[3] = {&mesh.vertices[mesh.indices[k]], &mesh.vertices[mesh.indices[k + 1]],
                              &mesh.vertices[mesh.indices[k + 2]]};
        const std::string at = "triangle " + std::to_string(k / 3) + " at " + str(v[0]->position);
        const glm::vec3 e1 = v[1]->position - v[0]->position;
        const glm::vec3 e2 = v[2]->position - v[0]->position;
        const glm::vec3 faceNormal = glm::cross(e1, e2);
        degenerate.check(glm::length(faceNormal) > 1e-12f, at);
        winding.check(glm::dot(faceNormal, v[0]->normal + v[1]->normal + v[2]->normal) > 0.0f, at);
        // The triangle's own dP/du and dP/dv, from its UVs.
        const glm::vec2 d1 = v[1]->uv - v[0]->uv;
        const glm::vec2 d2 = v[2]->uv - v[0]->uv;
        const float det = d1.x * d2.y - d2.x * d1.y;
        if (std::abs(det) < 1e-9f) {
            continue;
        }
        const glm::vec3 dPdu = glm::normalize((e1 * d2.y - e2 * d1.y) / det);
        const glm::vec3 dPdv = glm::normalize((e2 * d1.x - e1 * d2.x) / det);
        for (const Vertex* corner : v) {
            const glm::vec3 t{corner->tangent};
            const glm::vec3 b = corner->tangent.w * glm::cross(corner->normal, t);
            tangentDirection.check(glm::dot(t, dPdu) > minAgreement,
                                   at + " tangent " + str(t) + " dP/du " + str(dPdu));
            bitangentDirection.check(glm::dot(b, dPdv) > minAgreement,
                                     at + " bitangent " + str(b) + " dP/dv " + str(dPdv));
        }
    }
    EXPECT_EQ(degenerate.count, 0) << "zero-area " << degenerate.first;
    EXPECT_EQ(winding.count, 0) << "clockwise (seen from the normals) " << winding.first;
    EXPECT_EQ(tangentDirection.count, 0) << "tangent is not along +u: " << tangentDirection.first;
    EXPECT_EQ(bitangentDirection.count, 0)
        << "bitangent is not along +v: " << bitangentDirection.first;
}

CentreOf fixedCentre(glm::vec3 c) {
    return [c](glm::vec3) { return c; };
}

float longestEdge(const MeshData& mesh) {
    float longest = 0.0f;
    for (std::size_t k = 0; k < mesh.indices.size(); k += 3) {
        for (std::size_t e = 0; e < 3; ++e) {
            const glm::vec3 a = mesh.vertices[mesh.indices[k + e]].position;
            const glm::vec3 b = mesh.vertices[mesh.indices[k + (e + 1) % 3]].position;
            longest = std::max(longest, glm::distance(a, b));
        }
    }
    return longest;
}

/// The vertices of the box face whose normal is `normal`.
std::vector<Vertex> faceVertices(const MeshData& mesh, glm::vec3 normal) {
    std::vector<Vertex> result;
    for (const Vertex& v : mesh.vertices) {
        if (glm::dot(v.normal, normal) > 0.999f) {
            result.push_back(v);
        }
    }
    return result;
}

} // namespace

TEST(MeshGenGrid, CellCountBoundsAndUvs) {
    const MeshData mesh = meshgen::grid({4.0f, 2.0f}, {8, 3}, 0.5f);
    EXPECT_EQ(mesh.triangleCount(), 2u * 8u * 3u);
    EXPECT_EQ(mesh.vertices.size(), 9u * 4u);
    const Bounds b = mesh.bounds();
    EXPECT_NEAR(b.min.x, -2.0f, 1e-6f);
    EXPECT_NEAR(b.max.x, 2.0f, 1e-6f);
    EXPECT_NEAR(b.min.z, -1.0f, 1e-6f);
    EXPECT_NEAR(b.max.z, 1.0f, 1e-6f);
    EXPECT_EQ(b.min.y, 0.0f);
    EXPECT_EQ(b.max.y, 0.0f);
    for (const Vertex& v : mesh.vertices) {
        EXPECT_EQ(v.normal, glm::vec3(0.0f, 1.0f, 0.0f));
        EXPECT_NEAR(v.uv.x, v.position.x * 0.5f, 1e-6f);
        EXPECT_NEAR(v.uv.y, -v.position.z * 0.5f, 1e-6f);
    }
    expectWellFormed(mesh, {});
}

TEST(MeshGenBox, WellFormedBothUvModes) {
    for (const meshgen::BoxUv uv : {meshgen::BoxUv::Metric, meshgen::BoxUv::PerFace}) {
        const MeshData mesh = meshgen::box({2.0f, 1.0f, 0.6f}, 0.3f, uv);
        expectWellFormed(mesh, fixedCentre(glm::vec3(0.0f)));
        const Bounds b = mesh.bounds();
        EXPECT_NEAR(b.min.x, -1.0f, 1e-6f);
        EXPECT_NEAR(b.max.y, 0.5f, 1e-6f);
        EXPECT_NEAR(b.max.z, 0.3f, 1e-6f);
    }
}

TEST(MeshGenBox, MaxEdgeRespected) {
    const struct {
        glm::vec3 size;
        float maxEdge;
    } cases[] = {{{1.0f, 1.0f, 1.0f}, 0.5f},
                 {{2.0f, 1.0f, 0.6f}, 0.3f},
                 {{10.0f, 0.1f, 3.0f}, 0.5f},
                 {{0.2f, 0.2f, 0.2f}, 5.0f},
                 {{3.0f, 2.0f, 1.0f}, 0.07f}};
    for (const auto& c : cases) {
        const MeshData mesh = meshgen::box(c.size, c.maxEdge);
        EXPECT_LE(longestEdge(mesh), c.maxEdge * (1.0f + 1e-5f)) << str(c.size);
        expectWellFormed(mesh, fixedCentre(glm::vec3(0.0f)));
    }
    // A box smaller than maxEdge still has two triangles per face.
    EXPECT_EQ(meshgen::box({0.2f, 0.2f, 0.2f}, 5.0f).triangleCount(), 12u);
}

TEST(MeshGenBox, PerFaceUvsSpanUnitSquareSeenFromOutside) {
    const MeshData mesh = meshgen::box({2.0f, 1.0f, 0.6f}, 0.25f, meshgen::BoxUv::PerFace);
    const glm::vec3 normals[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                  {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
    // u to the right, v up, seen from outside; +Y: v towards -Z, -Y: v towards +Z.
    const glm::vec3 ups[6] = {{0, 1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}, {0, 1, 0}, {0, 1, 0}};
    for (int f = 0; f < 6; ++f) {
        const std::vector<Vertex> face = faceVertices(mesh, normals[f]);
        ASSERT_FALSE(face.empty());
        glm::vec2 lo{1e30f};
        glm::vec2 hi{-1e30f};
        const glm::vec3 right = glm::cross(ups[f], normals[f]);
        for (const Vertex& v : face) {
            lo = glm::min(lo, v.uv);
            hi = glm::max(hi, v.uv);
            const glm::vec3 t{v.tangent};
            EXPECT_NEAR(glm::dot(t, right), 1.0f, 1e-5f) << "face " << f;
            EXPECT_NEAR(glm::dot(v.tangent.w * glm::cross(v.normal, t), ups[f]), 1.0f, 1e-5f)
                << "face " << f;
        }
        EXPECT_EQ(lo, glm::vec2(0.0f)) << "face " << f;
        EXPECT_EQ(hi, glm::vec2(1.0f)) << "face " << f;
    }
    // The faces come in the documented order: +X, -X, +Y, -Y, +Z, -Z.
    ASSERT_FALSE(mesh.vertices.empty());
    EXPECT_EQ(mesh.vertices.front().normal, glm::vec3(1.0f, 0.0f, 0.0f));
    EXPECT_EQ(mesh.vertices.back().normal, glm::vec3(0.0f, 0.0f, -1.0f));
}

TEST(MeshGenBox, MetricUvsAreMetres) {
    const glm::vec3 size{2.0f, 1.0f, 0.6f};
    const MeshData mesh = meshgen::box(size, 0.25f, meshgen::BoxUv::Metric);
    const std::vector<Vertex> px = faceVertices(mesh, {1.0f, 0.0f, 0.0f});
    const std::vector<Vertex> py = faceVertices(mesh, {0.0f, 1.0f, 0.0f});
    float uMax = 0.0f;
    float vMax = 0.0f;
    for (const Vertex& v : px) {
        // +X face: u grows towards -Z from the +Z edge, v grows upwards from the bottom.
        EXPECT_NEAR(v.uv.x, size.z * 0.5f - v.position.z, 1e-5f);
        EXPECT_NEAR(v.uv.y, v.position.y + size.y * 0.5f, 1e-5f);
        uMax = std::max(uMax, v.uv.x);
        vMax = std::max(vMax, v.uv.y);
    }
    EXPECT_NEAR(uMax, size.z, 1e-5f);
    EXPECT_NEAR(vMax, size.y, 1e-5f);
    for (const Vertex& v : py) {
        EXPECT_NEAR(v.uv.x, v.position.x + size.x * 0.5f, 1e-5f);
        EXPECT_NEAR(v.uv.y, size.z * 0.5f - v.position.z, 1e-5f);
    }
}

TEST(MeshGenSphere, WellFormedAndOnTheSurface) {
    const struct {
        int slices;
        int stacks;
    } cases[] = {{32, 16}, {3, 2}, {7, 5}, {64, 33}};
    for (const auto& c : cases) {
        SCOPED_TRACE(std::to_string(c.slices) + "x" + std::to_string(c.stacks));
        const MeshData mesh = meshgen::sphere(1.5f, c.slices, c.stacks);
        const bool coarse = c.slices < 6 || c.stacks < 4;
        expectWellFormed(mesh, fixedCentre(glm::vec3(0.0f)),
                         coarse ? kSignAgreement : kFineAgreement);
        // One triangle per slice at each pole, two per cell elsewhere.
        EXPECT_EQ(mesh.triangleCount(), static_cast<std::size_t>(2 * c.slices * (c.stacks - 1)));
        for (const Vertex& v : mesh.vertices) {
            EXPECT_NEAR(glm::length(v.position), 1.5f, 1e-5f);
            EXPECT_NEAR(glm::dot(v.normal, v.position / 1.5f), 1.0f, 1e-5f);
            EXPECT_GE(v.uv.x, 0.0f);
            EXPECT_LE(v.uv.x, 1.0f);
            EXPECT_GE(v.uv.y, 0.0f);
            EXPECT_LE(v.uv.y, 1.0f);
        }
    }
}

TEST(MeshGenSphere, UvConvention) {
    const MeshData mesh = meshgen::sphere(1.0f, 16, 8);
    for (const Vertex& v : mesh.vertices) {
        // v from the south pole (0) to the north pole (1).
        EXPECT_NEAR(v.uv.y, std::acos(-v.position.y) / 3.14159265f, 1e-4f);
        // u = 0 at +X, growing around +Y (towards -Z first).
        if (v.uv.x == 0.0f) {
            EXPECT_GE(v.position.x, 0.0f);
            EXPECT_NEAR(v.position.z, 0.0f, 1e-6f);
        }
        if (std::abs(v.uv.x - 0.25f) < 1e-6f && std::abs(v.position.y) < 0.99f) {
            EXPECT_LT(v.position.z, 0.0f);
        }
    }
}

TEST(MeshGenCylinder, WellFormedWithAndWithoutCaps) {
    const float r = 0.4f;
    const float h = 2.0f;
    const MeshData capped = meshgen::cylinder(r, h, 24, 4, true);
    expectWellFormed(capped, fixedCentre({0.0f, h * 0.5f, 0.0f}));
    const MeshData open = meshgen::cylinder(r, h, 24, 4, false);
    expectWellFormed(open, [](glm::vec3 p) { return glm::vec3(0.0f, p.y, 0.0f); });
    EXPECT_EQ(open.triangleCount(), 2u * 24u * 4u);
    EXPECT_GT(capped.triangleCount(), open.triangleCount());
    const Bounds b = capped.bounds();
    EXPECT_NEAR(b.min.y, 0.0f, 1e-6f);
    EXPECT_NEAR(b.max.y, h, 1e-6f);
    EXPECT_NEAR(b.max.x, r, 1e-6f);
    // The caps have their own vertices with flat normals and UVs in [0,1]^2.
    int top = 0;
    int bottom = 0;
    for (const Vertex& v : capped.vertices) {
        if (v.normal == glm::vec3(0.0f, 1.0f, 0.0f)) {
            ++top;
            EXPECT_NEAR(v.position.y, h, 1e-6f);
        } else if (v.normal == glm::vec3(0.0f, -1.0f, 0.0f)) {
            ++bottom;
            EXPECT_NEAR(v.position.y, 0.0f, 1e-6f);
        } else {
            EXPECT_NEAR(v.normal.y, 0.0f, 1e-6f);
            continue;
        }
        EXPECT_GE(v.uv.x, 0.0f);
        EXPECT_LE(v.uv.x, 1.0f);
        EXPECT_GE(v.uv.y, 0.0f);
        EXPECT_LE(v.uv.y, 1.0f);
    }
    EXPECT_GT(top, 24);
    EXPECT_EQ(top, bottom);
    for (const Vertex& v : open.vertices) {
        EXPECT_NEAR(glm::length(glm::vec2(v.position.x, v.position.z)), r, 1e-5f);
    }
}

TEST(MeshGenCone, WellFormed) {
    for (const int stacks : {1, 4}) {
        const MeshData mesh = meshgen::cone(0.5f, 1.5f, 24, stacks);
        expectWellFormed(mesh, fixedCentre({0.0f, 1.5f * 0.25f, 0.0f}));
        const Bounds b = mesh.bounds();
        EXPECT_NEAR(b.min.y, 0.0f, 1e-6f);
        EXPECT_NEAR(b.max.y, 1.5f, 1e-6f);
        // Side normals lean outwards by the slope: (h cos, r, h sin) / |.|.
        const float expectedY = 0.5f / std::sqrt(0.5f * 0.5f + 1.5f * 1.5f);
        int side = 0;
        for (const Vertex& v : mesh.vertices) {
            if (v.normal.y > 0.0f) {
                ++side;
                EXPECT_NEAR(v.normal.y, expectedY, 1e-5f);
            }
        }
        EXPECT_GT(side, 0);
    }
}

TEST(MeshGenTorus, WellFormedOutwardFromTubeCentre) {
    const float ring = 1.0f;
    const float tube = 0.3f;
    const auto tubeCentre = [ring](glm::vec3 p) {
        return ring * glm::normalize(glm::vec3(p.x, 0.0f, p.z));
    };
    const MeshData mesh = meshgen::torus(ring, tube, 48, 16);
    expectWellFormed(mesh, tubeCentre);
    EXPECT_EQ(mesh.triangleCount(), 2u * 48u * 16u);
    for (const Vertex& v : mesh.vertices) {
        EXPECT_NEAR(glm::distance(v.position, tubeCentre(v.position)), tube, 1e-5f);
    }
    expectWellFormed(
        meshgen::torus(2.0f, 0.1f, 8, 4),
        [](glm::vec3 p) { return 2.0f * glm::normalize(glm::vec3(p.x, 0.0f, p.z)); },
        kSignAgreement);
}

TEST(MeshGenTorusKnot, WellFormedTubeAroundTheKnot) {
    const struct {
        int p;
        int q;
        float tube;
        int segments;
        int sides;
    } cases[] = {{2, 3, 0.12f, 256, 24},
                 {3, 2, 0.1f, 200, 12},
                 {3, 7, 0.05f, 512, 8},
                 {1, 1, 0.2f, 64, 6},
                 {5, 2, 0.08f, 300, 16}};
    const float radius = 1.2f;
    const float scale = radius / 3.0f;
    for (const auto& c : cases) {
        SCOPED_TRACE("(" + std::to_string(c.p) + ", " + std::to_string(c.q) + ")");
        const MeshData mesh = meshgen::torusKnot(c.p, c.q, radius, c.tube, c.segments, c.sides);
        expectWellFormed(mesh, {});
        EXPECT_EQ(mesh.triangleCount(), static_cast<std::size_t>(2 * c.segments * c.sides));
        float uMax = 0.0f;
        for (const Vertex& v : mesh.vertices) {
            // Stepping back along the normal by the tube radius lands on the knot, which lies on
            // the torus with ring radius 2 * scale and tube radius scale: outward normals.
            const glm::vec3 k = (v.position - c.tube * v.normal) / scale;
            const float rho = glm::length(glm::vec2(k.x, k.z));
            EXPECT_NEAR((rho - 2.0f) * (rho - 2.0f) + k.y * k.y, 1.0f, 1e-3f);
            EXPECT_GE(v.uv.y, 0.0f);
            EXPECT_LE(v.uv.y, 1.0f);
            EXPECT_GE(v.uv.x, 0.0f);
            uMax = std::max(uMax, v.uv.x);
        }
        // u tiles: it ends on a whole number of repeats.
        EXPECT_GE(uMax, 1.0f);
        EXPECT_EQ(uMax, std::round(uMax));
        // The seam closes: every vertex at u == 0 has a twin at u == uMax.
        for (const Vertex& a : mesh.vertices) {
            if (a.uv.x != 0.0f) {
                continue;
            }
            const auto twin =
                std::find_if(mesh.vertices.begin(), mesh.vertices.end(),
                             [&](const Vertex& b) { return b.uv.x == uMax && b.uv.y == a.uv.y; });
            ASSERT_NE(twin, mesh.vertices.end());
            EXPECT_LT(glm::distance(twin->position, a.position), 1e-6f);
            EXPECT_GT(glm::dot(twin->normal, a.normal), 0.9999f);
        }
    }
}

TEST(MeshGenTangents, KnownQuad) {
    MeshData quad;
    const glm::vec3 z{0.0f, 0.0f, 1.0f};
    quad.vertices = {{{0, 0, 0}, z, {0, 1, 0, 1}, {0, 0}},
                     {{2, 0, 0}, z, {0, 1, 0, 1}, {1, 0}},
                     {{2, 1, 0}, z, {0, 1, 0, 1}, {1, 1}},
                     {{0, 1, 0}, z, {0, 1, 0, 1}, {0, 1}}};
    quad.indices = {0, 1, 2, 0, 2, 3};
    meshgen::computeTangents(quad);
    for (const Vertex& v : quad.vertices) {
        EXPECT_NEAR(glm::distance(glm::vec3(v.tangent), glm::vec3(1, 0, 0)), 0.0f, 1e-6f);
        EXPECT_EQ(v.tangent.w, 1.0f);
    }
    // Mirrored u: the tangent turns to -X and the handedness keeps the bitangent on +Y.
    for (Vertex& v : quad.vertices) {
        v.uv.x = 1.0f - v.uv.x;
    }
    meshgen::computeTangents(quad);
    for (const Vertex& v : quad.vertices) {
        EXPECT_NEAR(glm::distance(glm::vec3(v.tangent), glm::vec3(-1, 0, 0)), 0.0f, 1e-6f);
        EXPECT_EQ(v.tangent.w, -1.0f);
        const glm::vec3 b = v.tangent.w * glm::cross(v.normal, glm::vec3(v.tangent));
        EXPECT_NEAR(glm::distance(b, glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
    }
    // Degenerate UVs: still a unit tangent orthogonal to the normal.
    for (Vertex& v : quad.vertices) {
        v.uv = glm::vec2(0.5f);
    }
    meshgen::computeTangents(quad);
    for (const Vertex& v : quad.vertices) {
        EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-6f);
        EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), v.normal), 0.0f, 1e-6f);
        EXPECT_EQ(std::abs(v.tangent.w), 1.0f);
    }
}

TEST(MeshGenTangents, RecomputedMatchGenerated) {
    const MeshData original = meshgen::torus(1.0f, 0.4f, 32, 12);
    MeshData mesh = original;
    for (Vertex& v : mesh.vertices) {
        v.tangent = glm::vec4(0.0f, 0.0f, 0.0f, 0.0f);
    }
    meshgen::computeTangents(mesh);
    expectWellFormed(mesh, {});
    for (std::size_t k = 0; k < mesh.vertices.size(); ++k) {
        EXPECT_GT(
            glm::dot(glm::vec3(mesh.vertices[k].tangent), glm::vec3(original.vertices[k].tangent)),
            0.99f);
        EXPECT_EQ(mesh.vertices[k].tangent.w, original.vertices[k].tangent.w);
    }
}

TEST(MeshGenTransform, MirrorFlipsWinding) {
    const MeshData original = meshgen::box({1.0f, 2.0f, 3.0f}, 0.5f);
    MeshData mirrored = original;
    meshgen::transform(mirrored, glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f)));
    ASSERT_EQ(mirrored.indices.size(), original.indices.size());
    EXPECT_EQ(mirrored.indices[0], original.indices[0]);
    EXPECT_EQ(mirrored.indices[1], original.indices[2]);
    EXPECT_EQ(mirrored.indices[2], original.indices[1]);
    // Still counter-clockwise seen from outside, normals outward, tangents along +u.
    expectWellFormed(mirrored, fixedCentre(glm::vec3(0.0f)));
    EXPECT_EQ(mirrored.vertices[0].normal, glm::vec3(-1.0f, 0.0f, 0.0f));
    // A rotation keeps the winding.
    MeshData rotated = original;
    meshgen::transform(rotated,
                       glm::rotate(glm::mat4(1.0f), 0.7f, glm::normalize(glm::vec3(1, 2, 3))));
    EXPECT_EQ(rotated.indices, original.indices);
    expectWellFormed(rotated, fixedCentre(glm::vec3(0.0f)));
}

TEST(MeshGenTransform, NonUniformScaleKeepsNormalsPerpendicular) {
    MeshData mesh = meshgen::sphere(1.0f, 24, 12);
    const glm::vec3 scale{2.0f, 1.0f, 0.5f};
    const glm::vec3 offset{3.0f, -1.0f, 2.0f};
    meshgen::transform(mesh, glm::scale(glm::translate(glm::mat4(1.0f), offset), scale));
    // The orthonormalised tangent frame cannot follow the skewed dP/du, dP/dv closely.
    expectWellFormed(mesh, fixedCentre(offset), kSignAgreement);
    for (const Vertex& v : mesh.vertices) {
        // The ellipsoid's gradient.
        const glm::vec3 q = (v.position - offset) / scale;
        const glm::vec3 gradient = glm::normalize(q / scale);
        EXPECT_GT(glm::dot(v.normal, gradient), 0.99999f);
    }
    MeshData mirrored = meshgen::torus(1.0f, 0.25f, 24, 8);
    meshgen::transform(mirrored, glm::scale(glm::mat4(1.0f), glm::vec3(1.5f, -0.5f, 1.0f)));
    expectWellFormed(mirrored, {}, kSignAgreement);
}

TEST(MeshGenTransform, ShearMovesTangentsWithTheSurface) {
    // z += x: the grid stays in the XZ plane, but +u (was +X) now runs along (1, 0, 1).
    glm::mat4 shear(1.0f);
    shear[0][2] = 1.0f;
    MeshData mesh = meshgen::grid({2.0f, 2.0f}, {4, 4});
    meshgen::transform(mesh, shear);
    MeshData recomputed = mesh;
    meshgen::computeTangents(recomputed);
    const glm::vec3 expected = glm::normalize(glm::vec3(1.0f, 0.0f, 1.0f));
    for (std::size_t k = 0; k < mesh.vertices.size(); ++k) {
        const Vertex& v = mesh.vertices[k];
        EXPECT_NEAR(glm::distance(v.normal, glm::vec3(0.0f, 1.0f, 0.0f)), 0.0f, 1e-6f);
        EXPECT_NEAR(glm::distance(glm::vec3(v.tangent), expected), 0.0f, 1e-6f);
        EXPECT_GT(glm::dot(glm::vec3(v.tangent), glm::vec3(recomputed.vertices[k].tangent)),
                  0.9999f);
        EXPECT_EQ(v.tangent.w, recomputed.vertices[k].tangent.w);
    }
    expectWellFormed(mesh, {}, kSignAgreement);
}

TEST(MeshGenAppend, OffsetsIndices) {
    MeshData mesh = meshgen::grid({1.0f, 1.0f}, {1, 1});
    const MeshData other = meshgen::grid({1.0f, 1.0f}, {2, 1});
    const std::size_t before = mesh.vertices.size();
    meshgen::append(mesh, other);
    EXPECT_EQ(mesh.vertices.size(), before + other.vertices.size());
    EXPECT_EQ(mesh.triangleCount(), 2u + 4u);
    for (std::size_t k = 0; k < other.indices.size(); ++k) {
        EXPECT_EQ(mesh.indices[6 + k], other.indices[k] + before);
    }
    MeshData empty;
    meshgen::append(empty, other);
    EXPECT_EQ(empty.indices, other.indices);
}

TEST(MeshBounds, MeshAndTransformed) {
    const MeshData mesh = meshgen::sphere(2.0f, 32, 16);
    const Bounds b = mesh.bounds();
    EXPECT_NEAR(b.min.x, -2.0f, 1e-5f);
    EXPECT_NEAR(b.max.y, 2.0f, 1e-6f);
    EXPECT_NEAR(b.min.y, -2.0f, 1e-6f);
    Bounds unit;
    unit.add(glm::vec3(-1.0f));
    unit.add(glm::vec3(1.0f));
    const glm::mat4 m = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(5.0f, 0.0f, 0.0f)),
                                    glm::radians(45.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    const Bounds t = unit.transformed(m);
    EXPECT_NEAR(t.min.x, 5.0f - std::sqrt(2.0f), 1e-5f);
    EXPECT_NEAR(t.max.x, 5.0f + std::sqrt(2.0f), 1e-5f);
    EXPECT_NEAR(t.max.y, 1.0f, 1e-5f);
    EXPECT_NEAR(t.max.z, std::sqrt(2.0f), 1e-5f);
    EXPECT_TRUE(Bounds{}.transformed(m).empty());
    EXPECT_TRUE(MeshData{}.bounds().empty());
}

TEST(MeshGenErrors, InvalidParametersThrowUsageError) {
    EXPECT_THROW(meshgen::grid({0.0f, 1.0f}, {1, 1}), UsageError);
    EXPECT_THROW(meshgen::grid({1.0f, 1.0f}, {0, 1}), UsageError);
    EXPECT_THROW(meshgen::box({1.0f, -1.0f, 1.0f}), UsageError);
    EXPECT_THROW(meshgen::box({1.0f, 1.0f, 1.0f}, 0.0f), UsageError);
    EXPECT_THROW(meshgen::box({1000.0f, 1000.0f, 1000.0f}, 1e-4f), UsageError);
    EXPECT_THROW(meshgen::sphere(1.0f, 2, 8), UsageError);
    EXPECT_THROW(meshgen::sphere(std::nanf(""), 8, 8), UsageError);
    EXPECT_THROW(meshgen::cylinder(1.0f, 0.0f), UsageError);
    EXPECT_THROW(meshgen::cone(-1.0f, 1.0f), UsageError);
    EXPECT_THROW(meshgen::torus(0.5f, 1.0f), UsageError);
    EXPECT_THROW(meshgen::torusKnot(2, 4, 1.0f, 0.1f), UsageError);
    EXPECT_THROW(meshgen::torusKnot(0, 3, 1.0f, 0.1f), UsageError);
    MeshData mesh = meshgen::grid({1.0f, 1.0f}, {1, 1});
    EXPECT_THROW(meshgen::transform(mesh, glm::mat4(0.0f)), UsageError);
}
