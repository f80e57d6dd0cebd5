#include "scene/MeshGen.h"

#include "core/Error.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

namespace pfx::meshgen {
namespace {

constexpr float kPi = 3.14159265358979323846f;
constexpr float kTwoPi = 2.0f * kPi;
/// Most vertices one generated surface patch may have (keeps indices and memory sane).
constexpr double kMaxPatchVertices = 16.0 * 1024.0 * 1024.0;
/// Below this length (after normalising the input), a direction counts as degenerate.
constexpr float kDegenerateLength = 1e-4f;

/// A point of a parametric surface patch; alongU / alongV only give directions.
struct PatchPoint {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec3 alongU; ///< any vector pointing along +u (texture) on the surface
    glm::vec3 alongV; ///< any vector pointing along +v (texture) on the surface
    glm::vec2 uv;
};

void require(bool ok, const char* generator, const std::string& what) {
    if (!ok) {
        throw UsageError(std::string("meshgen::") + generator + ": " + what);
    }
}

bool positive(float x) {
    return std::isfinite(x) && x > 0.0f;
}

bool finite(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// Some unit vector orthogonal to the unit vector n.
glm::vec3 anyOrthogonal(glm::vec3 n) {
    const glm::vec3 axis =
        std::abs(n.x) < 0.9f ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
    return glm::normalize(axis - n * glm::dot(n, axis));
}

/// The unit tangent orthogonal to the unit normal n, closest to alongU, with the handedness
/// that makes w * cross(n, t) point along alongV. Degenerate alongU: any orthogonal tangent.
glm::vec4 makeTangent(glm::vec3 n, glm::vec3 alongU, glm::vec3 alongV) {
    glm::vec3 t{0.0f};
    const float uLength = glm::length(alongU);
    if (uLength > 0.0f && std::isfinite(uLength)) {
        const glm::vec3 u = alongU / uLength;
        t = u - n * glm::dot(n, u);
    }
    const float tLength = glm::length(t);
    t = tLength > kDegenerateLength ? t / tLength : anyOrthogonal(n);
    const float w = glm::dot(glm::cross(n, t), alongV) < 0.0f ? -1.0f : 1.0f;
    return {t, w};
}

/// Unit vector in the XZ plane at angle phi around +Y (right-handed: 0 at +X, pi/2 at -Z).
glm::vec3 radialAt(float phi) {
    return {std::cos(phi), 0.0f, -std::sin(phi)};
}
/// d radialAt / d phi.
glm::vec3 aroundAt(float phi) {
    return {-std::sin(phi), 0.0f, -std::cos(phi)};
}
/// The angle of step i of n around a circle; i == n gives exactly the angle of i == 0.
float stepAngle(int i, int n) {
    return kTwoPi * static_cast<float>(i % n) / static_cast<float>(n);
}
float fraction(int i, int n) {
    return static_cast<float>(i) / static_cast<float>(n);
}

/// Adds an (nu + 1) x (nv + 1) vertex grid from point(i, j) and two triangles per cell. The
/// triangles are counter-clockwise seen from the normal side when d/di x d/dj of the position
/// points along the normal; `flip` reverses them otherwise. A cell with a collapsed edge (a
/// pole, apex or disc centre, where point() returns equal positions) gives a single triangle
/// that uses the collapsed vertex of column i.
template <typename PointFn>
void addPatch(MeshData& mesh, int nu, int nv, bool flip, PointFn point) {
    const double count = (static_cast<double>(nu) + 1.0) * (static_cast<double>(nv) + 1.0);
    require(count <= kMaxPatchVertices, "addPatch", "tessellation too fine");
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    for (int j = 0; j <= nv; ++j) {
        for (int i = 0; i <= nu; ++i) {
            const PatchPoint p = point(i, j);
            const glm::vec3 n = glm::normalize(p.normal);
            mesh.vertices.push_back({p.position, n, makeTangent(n, p.alongU, p.alongV), p.uv});
        }
    }
    const auto index = [&](int i, int j) {
        return base + static_cast<std::uint32_t>(j * (nu + 1) + i);
    };
    const auto same = [&](std::uint32_t a, std::uint32_t b) {
        return mesh.vertices[a].position == mesh.vertices[b].position;
    };
    const auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        mesh.indices.insert(mesh.indices.end(), {a, flip ? c : b, flip ? b : c});
    };
    for (int j = 0; j < nv; ++j) {
        for (int i = 0; i < nu; ++i) {
            const std::uint32_t a = index(i, j);
            const std::uint32_t b = index(i + 1, j);
            const std::uint32_t c = index(i + 1, j + 1);
            const std::uint32_t d = index(i, j + 1);
            if (same(c, d)) {
                if (!same(a, b)) {
                    emit(a, b, d);
                }
            } else if (same(a, b)) {
                emit(a, c, d);
            } else {
                emit(a, b, c);
                emit(a, c, d);
            }
        }
    }
}

/// A flat disc of `radius` at height y facing +Y (`up`) or -Y, in concentric rings so its
/// triangles stay small. Planar UVs span [0,1]^2 like the box's +Y / -Y faces: u along +X,
/// v towards -Z on top and +Z below (u right, v up seen from outside).
void addDisc(MeshData& mesh, float radius, float y, bool up, int slices) {
    const int rings =
        std::max(1, static_cast<int>(std::lround(static_cast<float>(slices) / kTwoPi)));
    const glm::vec3 normal{0.0f, up ? 1.0f : -1.0f, 0.0f};
    const glm::vec3 vDir{0.0f, 0.0f, up ? -1.0f : 1.0f};
    // i runs around, j outwards: d/di x d/dj points down, so the top disc flips.
    addPatch(mesh, slices, rings, up, [&](int i, int j) {
        const float rho = radius * fraction(j, rings);
        const glm::vec3 offset = j == 0 ? glm::vec3(0.0f) : radialAt(stepAngle(i, slices)) * rho;
        const glm::vec2 uv = 0.5f + 0.5f * glm::vec2(offset.x, glm::dot(offset, vDir)) / radius;
        return PatchPoint{offset + glm::vec3(0.0f, y, 0.0f), normal, {1.0f, 0.0f, 0.0f}, vDir, uv};
    });
}

/// Cells along a w x h rectangle so that no triangle edge (cell sides and diagonal) exceeds
/// maxEdge: the shorter side gets cells of at most maxEdge / sqrt(2), the longer side what the
/// diagonal leaves.
glm::ivec2 cellCounts(float w, float h, float maxEdge) {
    const double e = maxEdge;
    const double shortSide = std::min(w, h);
    const double longSide = std::max(w, h);
    const double nShort = std::max(1.0, std::ceil(shortSide / (e / std::sqrt(2.0))));
    const double dShort = shortSide / nShort;
    const double nLong = std::max(1.0, std::ceil(longSide / std::sqrt(e * e - dShort * dShort)));
    require((nShort + 1.0) * (nLong + 1.0) <= kMaxPatchVertices, "box",
            "maxEdge " + std::to_string(maxEdge) + " is too small for the box size");
    const auto s = static_cast<int>(nShort);
    const auto l = static_cast<int>(nLong);
    return w <= h ? glm::ivec2(s, l) : glm::ivec2(l, s);
}

} // namespace

// A flat grid: one patch, u along +X, v along -Z.
MeshData grid(glm::vec2 size, glm::ivec2 cells, float uvScale) {
    require(positive(size.x) && positive(size.y), "grid", "size must be positive");
    require(cells.x >= 1 && cells.y >= 1, "grid", "needs at least one cell each way");
    require(positive(uvScale), "grid", "uvScale must be positive");
    MeshData mesh;
    addPatch(mesh, cells.x, cells.y, false, [&](int i, int j) {
        const float x = size.x * (fraction(i, cells.x) - 0.5f);
        const float z = size.y * (0.5f - fraction(j, cells.y));
        return PatchPoint{{x, 0.0f, z},
                          {0.0f, 1.0f, 0.0f},
                          {1.0f, 0.0f, 0.0f},
                          {0.0f, 0.0f, -1.0f},
                          glm::vec2(x, -z) * uvScale};
    });
    return mesh;
}

// A box: six patches, each with u to the right and v up seen from outside.
MeshData box(glm::vec3 size, float maxEdge, BoxUv uv) {
    require(positive(size.x) && positive(size.y) && positive(size.z), "box",
            "size must be positive");
    require(positive(maxEdge), "box", "maxEdge must be positive");
    struct Face {
        glm::vec3 normal;
        glm::vec3 right; // +u
        glm::vec3 up;    // +v
    };
    const std::array<Face, 6> faces{{
        {{1.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f}, {0.0f, 1.0f, 0.0f}},
        {{-1.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, {0.0f, 1.0f, 0.0f}},
        {{0.0f, 1.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f}},
        {{0.0f, -1.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}},
        {{0.0f, 0.0f, 1.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}},
        {{0.0f, 0.0f, -1.0f}, {-1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}},
    }};
    MeshData mesh;
    for (const Face& face : faces) {
        const float width = glm::dot(size, glm::abs(face.right));
        const float height = glm::dot(size, glm::abs(face.up));
        const glm::vec3 centre = face.normal * (0.5f * glm::dot(size, glm::abs(face.normal)));
        const glm::ivec2 cells = cellCounts(width, height, maxEdge);
        // right x up == normal, so the patch needs no flip.
        addPatch(mesh, cells.x, cells.y, false, [&](int i, int j) {
            const glm::vec2 f{fraction(i, cells.x), fraction(j, cells.y)};
            const glm::vec2 metres = f * glm::vec2(width, height);
            const glm::vec3 p = centre + face.right * (metres.x - 0.5f * width) +
                                face.up * (metres.y - 0.5f * height);
            return PatchPoint{p, face.normal, face.right, face.up,
                              uv == BoxUv::PerFace ? f : metres};
        });
    }
    return mesh;
}

// A UV sphere: one patch from the south pole (j = 0) to the north pole (j = stacks); the pole
// vertices are repeated per slice with the direction of the middle of the slice.
MeshData sphere(float radius, int slices, int stacks) {
    require(positive(radius), "sphere", "radius must be positive");
    require(slices >= 3 && stacks >= 2, "sphere", "needs at least 3 slices and 2 stacks");
    MeshData mesh;
    addPatch(mesh, slices, stacks, false, [&](int i, int j) {
        const bool pole = j == 0 || j == stacks;
        const float u = pole ? (static_cast<float>(i % slices) + 0.5f) / static_cast<float>(slices)
                             : fraction(i, slices);
        const float phi = pole ? kTwoPi * u : stepAngle(i, slices);
        const float theta = kPi * fraction(j, stacks); // from the south pole
        const glm::vec3 radial = radialAt(phi);
        glm::vec3 n = std::sin(theta) * radial + glm::vec3(0.0f, -std::cos(theta), 0.0f);
        if (pole) {
            n = {0.0f, j == 0 ? -1.0f : 1.0f, 0.0f};
        }
        const glm::vec3 northwards =
            std::cos(theta) * radial + glm::vec3(0.0f, std::sin(theta), 0.0f);
        return PatchPoint{radius * n, n, aroundAt(phi), northwards, {u, fraction(j, stacks)}};
    });
    return mesh;
}

float sphereDepthError(int slices, int stacks) {
    const float across = kTwoPi / static_cast<float>(slices);
    const float along = kPi / static_cast<float>(stacks);
    return 1.0f - std::cos(0.5f * std::sqrt(across * across + along * along));
}

// A cylinder: the side patch (u around, v = y / height) plus optional disc caps.
MeshData cylinder(float radius, float height, int slices, int stacks, bool caps) {
    require(positive(radius) && positive(height), "cylinder", "radius and height must be positive");
    require(slices >= 3 && stacks >= 1, "cylinder", "needs at least 3 slices and 1 stack");
    MeshData mesh;
    addPatch(mesh, slices, stacks, false, [&](int i, int j) {
        const float phi = stepAngle(i, slices);
        const glm::vec3 radial = radialAt(phi);
        const float y = height * fraction(j, stacks);
        return PatchPoint{radius * radial + glm::vec3(0.0f, y, 0.0f),
                          radial,
                          aroundAt(phi),
                          {0.0f, 1.0f, 0.0f},
                          {fraction(i, slices), fraction(j, stacks)}};
    });
    if (caps) {
        addDisc(mesh, radius, 0.0f, false, slices);
        addDisc(mesh, radius, height, true, slices);
    }
    return mesh;
}

// A cone: the side patch (u around, v = y / height) up to an apex repeated per slice, plus
// the base disc.
MeshData cone(float radius, float height, int slices, int stacks) {
    require(positive(radius) && positive(height), "cone", "radius and height must be positive");
    require(slices >= 3 && stacks >= 1, "cone", "needs at least 3 slices and 1 stack");
    MeshData mesh;
    addPatch(mesh, slices, stacks, false, [&](int i, int j) {
        const bool apex = j == stacks;
        const float u = apex ? (static_cast<float>(i % slices) + 0.5f) / static_cast<float>(slices)
                             : fraction(i, slices);
        const float phi = apex ? kTwoPi * u : stepAngle(i, slices);
        const glm::vec3 radial = radialAt(phi);
        const float v = fraction(j, stacks);
        const glm::vec3 p = apex ? glm::vec3(0.0f, height, 0.0f)
                                 : radius * (1.0f - v) * radial + glm::vec3(0.0f, height * v, 0.0f);
        const glm::vec3 n = height * radial + glm::vec3(0.0f, radius, 0.0f);
        const glm::vec3 upwards = -radius * radial + glm::vec3(0.0f, height, 0.0f);
        return PatchPoint{p, n, aroundAt(phi), upwards, {u, v}};
    });
    addDisc(mesh, radius, 0.0f, false, slices);
    return mesh;
}

float coneDepthError(int slices) {
    return 1.0f - std::cos(kPi / static_cast<float>(slices));
}

// A torus: one patch, u around +Y, v around the tube (0 on the outer equator, then upwards).
MeshData torus(float ringRadius, float tubeRadius, int segments, int sides) {
    require(positive(tubeRadius) && positive(ringRadius) && ringRadius > tubeRadius, "torus",
            "needs ringRadius > tubeRadius > 0");
    require(segments >= 3 && sides >= 3, "torus", "needs at least 3 segments and 3 sides");
    MeshData mesh;
    addPatch(mesh, segments, sides, false, [&](int i, int j) {
        const float phi = stepAngle(i, segments);
        const float theta = stepAngle(j, sides);
        const glm::vec3 radial = radialAt(phi);
        const glm::vec3 up{0.0f, 1.0f, 0.0f};
        const glm::vec3 n = std::cos(theta) * radial + std::sin(theta) * up;
        const glm::vec3 aroundTube = -std::sin(theta) * radial + std::cos(theta) * up;
        return PatchPoint{ringRadius * radial + tubeRadius * n,
                          n,
                          aroundAt(phi),
                          aroundTube,
                          {fraction(i, segments), fraction(j, sides)}};
    });
    return mesh;
}

// A torus knot: the curve ((2 + cos q t) cos p t, sin q t, -(2 + cos q t) sin p t) * radius / 3
// (so it reaches `radius` from the Y axis), and a tube around it oriented by a
// rotation-minimising frame (double reflection) whose closing twist is spread evenly along the
// curve. u runs along the curve over a whole number of repeats chosen so texels are about
// square (v covers the tube's circumference once).
MeshData torusKnot(int p, int q, float radius, float tubeRadius, int segments, int sides) {
    require(p >= 1 && q >= 1 && std::gcd(p, q) == 1, "torusKnot",
            "p and q must be positive and coprime (got " + std::to_string(p) + ", " +
                std::to_string(q) + ")");
    require(positive(radius) && positive(tubeRadius), "torusKnot",
            "radius and tubeRadius must be positive");
    require(segments >= 8 && sides >= 3, "torusKnot", "needs at least 8 segments and 3 sides");
    const float scale = radius / 3.0f;
    const auto fp = static_cast<float>(p);
    const auto fq = static_cast<float>(q);
    std::vector<glm::vec3> centre(static_cast<std::size_t>(segments));
    std::vector<glm::vec3> along(centre.size());
    for (int i = 0; i < segments; ++i) {
        const float t = kTwoPi * fraction(i, segments);
        const float rho = 2.0f + std::cos(fq * t);
        const float drho = -fq * std::sin(fq * t);
        const float cp = std::cos(fp * t);
        const float sp = std::sin(fp * t);
        const auto k = static_cast<std::size_t>(i);
        centre[k] = scale * glm::vec3(rho * cp, std::sin(fq * t), -rho * sp);
        // |derivative| >= p * rho >= 1, so the direction is always defined.
        along[k] = glm::normalize(glm::vec3(drho * cp - fp * rho * sp, fq * std::cos(fq * t),
                                            -(drho * sp + fp * rho * cp)));
    }
    // Rotation-minimising reference vectors by double reflection (Wang et al. 2008), carried
    // once around the closed curve; `last` is where the frame of point 0 ends up.
    std::vector<glm::vec3> reference(centre.size());
    reference[0] = anyOrthogonal(along[0]);
    glm::vec3 last{0.0f};
    for (std::size_t k = 0; k < centre.size(); ++k) {
        const std::size_t next = (k + 1) % centre.size();
        const glm::vec3 v1 = centre[next] - centre[k];
        const float c1 = glm::dot(v1, v1);
        const glm::vec3 rL = reference[k] - (2.0f / c1) * glm::dot(v1, reference[k]) * v1;
        const glm::vec3 tL = along[k] - (2.0f / c1) * glm::dot(v1, along[k]) * v1;
        const glm::vec3 v2 = along[next] - tL;
        const float c2 = glm::dot(v2, v2);
        glm::vec3 r = c2 > 1e-12f ? rL - (2.0f / c2) * glm::dot(v2, rL) * v2 : rL;
        r = glm::normalize(r - along[next] * glm::dot(along[next], r));
        if (next == 0) {
            last = r;
        } else {
            reference[next] = r;
        }
    }
    // The twist between the carried-around frame and the start, undone gradually.
    const float twist = std::atan2(glm::dot(along[0], glm::cross(last, reference[0])),
                                   glm::dot(last, reference[0]));
    float length = 0.0f;
    for (std::size_t k = 0; k < centre.size(); ++k) {
        length += glm::distance(centre[k], centre[(k + 1) % centre.size()]);
    }
    const float repeats = std::max(1.0f, std::round(length / (kTwoPi * tubeRadius)));
    MeshData mesh;
    addPatch(mesh, segments, sides, false, [&](int i, int j) {
        const auto k = static_cast<std::size_t>(i % segments);
        const glm::vec3 t = along[k];
        const float correction = twist * fraction(static_cast<int>(k), segments);
        const glm::vec3 a = std::cos(correction) * reference[k] +
                            std::sin(correction) * glm::cross(t, reference[k]);
        const glm::vec3 b = glm::cross(a, t); // cross(t, d n / d theta) == n below
        const float theta = stepAngle(j, sides);
        const glm::vec3 n = std::cos(theta) * a + std::sin(theta) * b;
        const glm::vec3 aroundTube = -std::sin(theta) * a + std::cos(theta) * b;
        return PatchPoint{centre[k] + tubeRadius * n,
                          n,
                          t,
                          aroundTube,
                          {repeats * fraction(i, segments), fraction(j, sides)}};
    });
    return mesh;
}

void computeTangents(MeshData& mesh) {
    const std::size_t count = mesh.vertices.size();
    std::vector<glm::vec3> alongU(count, glm::vec3(0.0f));
    std::vector<glm::vec3> alongV(count, glm::vec3(0.0f));
    for (std::size_t k = 0; k + 2 < mesh.indices.size(); k += 3) {
        const std::array<std::uint32_t, 3> ids{mesh.indices[k], mesh.indices[k + 1],
                                               mesh.indices[k + 2]};
        const Vertex& v0 = mesh.vertices[ids[0]];
        const Vertex& v1 = mesh.vertices[ids[1]];
        const Vertex& v2 = mesh.vertices[ids[2]];
        const glm::vec3 e1 = v1.position - v0.position;
        const glm::vec3 e2 = v2.position - v0.position;
        const glm::vec2 d1 = v1.uv - v0.uv;
        const glm::vec2 d2 = v2.uv - v0.uv;
        const float det = d1.x * d2.y - d2.x * d1.y;
        if (!(std::abs(det) > 1e-6f * (glm::dot(d1, d1) + glm::dot(d2, d2)))) {
            continue; // degenerate (or non-finite) UVs: no direction to contribute
        }
        const glm::vec3 dPdu = (e1 * d2.y - e2 * d1.y) / det;
        const glm::vec3 dPdv = (e2 * d1.x - e1 * d2.x) / det;
        const float lu = glm::length(dPdu);
        const float lv = glm::length(dPdv);
        const float area = 0.5f * glm::length(glm::cross(e1, e2));
        if (!(lu > 0.0f && lv > 0.0f && std::isfinite(lu * lv * area))) {
            continue;
        }
        // Each triangle's unit directions, weighted by its area.
        for (const std::uint32_t id : ids) {
            alongU[id] += dPdu * (area / lu);
            alongV[id] += dPdv * (area / lv);
        }
    }
    for (std::size_t k = 0; k < count; ++k) {
        Vertex& v = mesh.vertices[k];
        v.tangent = makeTangent(v.normal, alongU[k], alongV[k]);
    }
}

void transform(MeshData& mesh, const glm::mat4& m) {
    const glm::mat3 linear{m};
    const float det = glm::determinant(linear);
    require(det != 0.0f && std::isfinite(det), "transform", "the matrix is singular");
    const glm::mat3 normalMatrix = glm::inverseTranspose(linear);
    for (Vertex& v : mesh.vertices) {
        v.position = glm::vec3(m * glm::vec4(v.position, 1.0f));
        // Tangent and bitangent are surface directions: they transform by m itself and stay
        // tangent to the transformed surface; the normal takes the inverse transpose.
        const glm::vec3 t{v.tangent};
        const glm::vec3 bitangent = v.tangent.w * glm::cross(v.normal, t);
        glm::vec3 n = normalMatrix * v.normal;
        const float nLength = glm::length(n);
        n = nLength > 0.0f && finite(n) ? n / nLength : glm::vec3(0.0f, 1.0f, 0.0f);
        v.normal = n;
        v.tangent = makeTangent(n, linear * t, linear * bitangent);
    }
    if (det < 0.0f) {
        for (std::size_t k = 0; k + 2 < mesh.indices.size(); k += 3) {
            std::swap(mesh.indices[k + 1], mesh.indices[k + 2]);
        }
    }
}

void append(MeshData& mesh, const MeshData& other) {
    const auto offset = static_cast<std::uint32_t>(mesh.vertices.size());
    mesh.vertices.insert(mesh.vertices.end(), other.vertices.begin(), other.vertices.end());
    mesh.indices.reserve(mesh.indices.size() + other.indices.size());
    for (const std::uint32_t index : other.indices) {
        mesh.indices.push_back(index + offset);
    }
}

} // namespace pfx::meshgen
