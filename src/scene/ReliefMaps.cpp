#include "scene/ReliefMaps.h"

#include "core/Error.h"
#include "core/Paths.h"
#include "scene/Noise.h"
#include "scene/TextureMath.h"

#include <stb_image.h>

#include <cmath>
#include <iterator>
#include <string>
#include <vector>

namespace pfx {

namespace {

using noise::fbm;
using noise::hash;
using noise::hashToUnit;
using noise::perlin;
using noise::worley;
using namespace texmath;

/// Integer cell index wrapped into [0, period), period a power of two.
std::uint32_t wrapCell(int i, int period) {
    return static_cast<std::uint32_t>(i) & static_cast<std::uint32_t>(period - 1);
}

/// Signed distance to a box of half sizes (hx, hy) centred at the origin, its corners rounded
/// with radius r (negative inside).
float roundedBox(float px, float py, float hx, float hy, float r) {
    const float qx = std::fabs(px) - hx + r;
    const float qy = std::fabs(py) - hy + r;
    const float ox = std::fmax(qx, 0.0f);
    const float oy = std::fmax(qy, 0.0f);
    return std::sqrt(ox * ox + oy * oy) + std::fmin(std::fmax(qx, qy), 0.0f) - r;
}

/// Polynomial smooth minimum: min(a, b) with the crease rounded over a width of k.
float smoothMin(float a, float b, float k) {
    const float h = std::fmax(k - std::fabs(a - b), 0.0f) / k;
    return std::fmin(a, b) - h * h * k * 0.25f;
}

/// Rounded edge profile 1 - (1 - t)^(halfPowers / 2): 0 at t <= 0 (the bottom of the joint),
/// 1 at t >= 1 (the face), steep at the bottom and tangent to the face at the top.
float roundEdge(float t, int halfPowers) {
    const float s = 1.0f - saturate(t);
    float r = (halfPowers & 1) != 0 ? std::sqrt(s) : 1.0f;
    for (int i = 0; i < halfPowers / 2; ++i) {
        r *= s;
    }
    return 1.0f - r;
}

/// What one texel of a pattern is: its depth in [0, 1] (0 = outer surface) and its colour.
struct Sample {
    float depth;
    Rgb color;
};

/// Samples shade(u, v) at every pixel centre, then derives the normals from the float depth's
/// central differences (wrapping around, as the texture repeats) and quantises all to RGBA8.
template <class Shade> ReliefMaps build(int size, Shade shade) {
    ReliefMaps maps{Image(size, size, 4), Image(size, size, 4)};
    std::vector<float> depth(static_cast<std::size_t>(size) * size);
    const float inv = 1.0f / static_cast<float>(size);
    for (int y = 0; y < size; ++y) {
        const float v = (static_cast<float>(y) + 0.5f) * inv;
        for (int x = 0; x < size; ++x) {
            const Sample s = shade((static_cast<float>(x) + 0.5f) * inv, v);
            depth[static_cast<std::size_t>(y) * size + x] = saturate(s.depth);
            std::uint8_t* p = maps.color.at(x, y);
            p[0] = toByte(s.color.r);
            p[1] = toByte(s.color.g);
            p[2] = toByte(s.color.b);
            p[3] = 255;
        }
    }
    // dd/du = (d[x + 1] - d[x - 1]) / (2 / size); the normal of z = -k d is (k dd/du, k dd/dv, 1).
    const float slope = kReliefNormalDepth * 0.5f * static_cast<float>(size);
    const int mask = size - 1;
    for (int y = 0; y < size; ++y) {
        const float* row = &depth[static_cast<std::size_t>(y) * size];
        const float* up = &depth[static_cast<std::size_t>((y - 1) & mask) * size];
        const float* down = &depth[static_cast<std::size_t>((y + 1) & mask) * size];
        for (int x = 0; x < size; ++x) {
            const float gu = (row[(x + 1) & mask] - row[(x - 1) & mask]) * slope;
            const float gv = (down[x] - up[x]) * slope;
            const float invLength = 1.0f / std::sqrt(gu * gu + gv * gv + 1.0f);
            std::uint8_t* p = maps.relief.at(x, y);
            p[0] = toByte(gu * invLength * 0.5f + 0.5f);
            p[1] = toByte(gv * invLength * 0.5f + 0.5f);
            p[2] = toByte(invLength * 0.5f + 0.5f);
            p[3] = toByte(row[x]);
        }
    }
    return maps;
}

// Running-bond brick wall: 4 courses of 2 bricks per texture, each course shifted by half a
// brick. Recessed, slightly concave mortar joints; brick faces near the surface with rounded,
// here and there chipped edges and a pitted surface; red, orange and brown bricks, each of its
// own shade, in light grey mortar.
ReliefMaps makeBricks(int size, std::uint32_t seed) {
    const std::uint32_t sBrick = layerSeed(seed, 1);
    const std::uint32_t sWarp = layerSeed(seed, 2);
    const std::uint32_t sChip = layerSeed(seed, 3);
    const std::uint32_t sFace = layerSeed(seed, 4);
    const std::uint32_t sPit = layerSeed(seed, 5);
    const std::uint32_t sTone = layerSeed(seed, 6);
    const std::uint32_t sSand = layerSeed(seed, 7);
    const std::uint32_t sDust = layerSeed(seed, 8);
    constexpr int kCourses = 4;
    constexpr int kPerCourse = 2;
    constexpr float kHalfW = 0.5f / kPerCourse;
    constexpr float kHalfH = 0.5f / kCourses;
    constexpr float kMortar = 0.009f; // half the joint width (texture widths)
    constexpr float kCorner = 0.006f;
    constexpr float kBevel = 0.012f; // width of the rounded brick edge
    constexpr float kMortarDepth = 0.86f;
    static constexpr Rgb kPalette[] = {{0.56f, 0.24f, 0.16f}, {0.64f, 0.32f, 0.19f},
                                       {0.48f, 0.21f, 0.15f}, {0.55f, 0.35f, 0.24f},
                                       {0.68f, 0.40f, 0.25f}, {0.40f, 0.20f, 0.15f}};
    constexpr int kPaletteSize = static_cast<int>(std::size(kPalette));
    static constexpr Rgb kMortarColor{0.66f, 0.64f, 0.60f};
    static constexpr Rgb kSoot{0.22f, 0.14f, 0.11f};
    static constexpr Rgb kDust{0.66f, 0.58f, 0.52f};
    return build(size, [&](float u, float v) {
        // Slightly wavy joints: the brick grid is looked up at a warped point.
        const float wu = u + 0.003f * perlinUv(u, v, 8, sWarp);
        const float wv = v + 0.003f * perlinUv(u, v, 8, sWarp ^ 0x5bd1u);
        // Offsets of half a course and a quarter brick put the texture's edges inside bricks,
        // not along joints.
        const float cv = wv * kCourses + 0.5f;
        const int course = static_cast<int>(std::floor(cv));
        const float cu = wu * kPerCourse + ((course & 1) != 0 ? 0.75f : 0.25f);
        const int column = static_cast<int>(std::floor(cu));
        const std::uint32_t id =
            hash(sBrick + wrapCell(course, kCourses) * 16u + wrapCell(column, kPerCourse));
        // The point relative to the brick's centre, in texture widths.
        const float px = (cu - static_cast<float>(column) - 0.5f) / kPerCourse;
        const float py = (cv - static_cast<float>(course) - 0.5f) / kCourses;
        // Distance into the brick from its edge. Each brick is a little smaller than its slot,
        // by an amount of its own.
        const float shrinkW = kMortar + 0.004f * hashToUnit(hash(id ^ 0x4u));
        const float shrinkH = kMortar + 0.003f * hashToUnit(hash(id ^ 0x5u));
        const float inside = -roundedBox(px, py, kHalfW - shrinkW, kHalfH - shrinkH, kCorner);
        const float t = inside / kBevel;
        const float edge = roundEdge(t, 5);
        // Chips: here and there the edge is broken off in a rough slope down to about half the
        // joint's depth, `chip` wide.
        const float chip = 0.035f * smoothstep(0.0f, 0.35f, fbmUv(u, v, 3, 16, sChip));
        const float chipRamp = saturate(1.0f - inside / std::fmax(chip, 1e-4f));
        const float chipCut = chip > 0.0f
                                  ? (0.5f + 0.08f * perlinUv(u, v, 128, sChip ^ 0x1fu)) * chipRamp *
                                        std::sqrt(chipRamp) * smoothstep(0.0f, 0.01f, chip)
                                  : 0.0f;
        // The face: a per-brick offset and slight tilt, broad unevenness, fine roughness and a
        // few pits of different sizes.
        const float tilt =
            (hashToUnit(hash(id ^ 0x1u)) - 0.5f) * px + (hashToUnit(hash(id ^ 0x2u)) - 0.5f) * py;
        const noise::Cell pit = worley(u * 24.0f, v * 24.0f, 24, sPit);
        const float pitPick = hashToUnit(pit.id);
        const float pitDepth =
            pitPick < 0.2f ? 0.14f * (1.0f - smoothstep(0.0f, 0.15f + 1.2f * pitPick, pit.f1))
                           : 0.0f;
        const float face = 0.02f + 0.04f * hashToUnit(id) + 0.1f * tilt +
                           0.05f * (fbmUv(u, v, 4, 8, sFace) + 0.5f) +
                           0.03f * (fbmUv(u, v, 2, 64, sFace ^ 0x2bu) + 0.5f) + pitDepth;
        // The mortar: deepest along the middle of the joint, sandy.
        const float sand = perlinUv(u, v, 128, sSand);
        const float mortar =
            kMortarDepth + 0.06f * smoothstep(0.0f, kMortar, -inside) + 0.03f * sand;
        const float depth = mix(mortar, std::fmax(face, chipCut), edge);
        // Colour: the brick's shade, mottled, shading from one end to the other (some with a
        // dark, over-fired end), darker towards its edges and in the pits.
        const std::uint32_t pick = hash(id ^ 0x3u);
        Rgb brick = mix(kPalette[pick % kPaletteSize], kPalette[(pick >> 8) % kPaletteSize],
                        0.35f * hashToUnit(pick));
        const float along = px / kHalfW * ((pick & 0x10000u) != 0 ? 1.0f : -1.0f);
        const float burnt = (pick >> 24) < 64u ? smoothstep(0.2f, 1.0f, along) : 0.0f;
        const float tone = fbmUv(u, v, 4, 8, sTone);
        const float fine = perlinUv(u, v, 64, sTone ^ 0x77u);
        brick = brick * ((0.9f + 0.35f * tone + 0.1f * fine + 0.08f * along) *
                         (1.0f - 0.3f * smoothstep(0.03f, 0.1f, pitDepth)));
        brick = brick * (1.0f - 0.12f * chipRamp * smoothstep(0.0f, 0.01f, chip));
        brick = mix(brick, kSoot, 0.55f * burnt + 0.25f * (1.0f - smoothstep(0.0f, 2.0f, t)));
        brick = mix(brick, kDust, 0.3f * smoothstep(0.1f, 0.5f, fbmUv(u, v, 3, 4, sDust)));
        const Rgb mortarColor = kMortarColor * (0.92f + 0.12f * sand + 0.1f * tone);
        return Sample{depth, mix(mortarColor, brick, smoothstep(0.0f, 0.25f, t))};
    });
}

/// One cell of a periodic jittered-grid Voronoi pattern, seen from a point.
struct Stone {
    float edge;    ///< distance to the cell's border (cell units), corners rounded
    float centreX; ///< the point relative to the cell's feature point (cell units)
    float centreY;
    std::uint32_t id; ///< a hash of the cell, for its colour
};

/// A periodic jittered-grid Voronoi pattern: one feature point per unit cell, jittered by up
/// to +-jitter/2 about the cell's centre, repeating every `period` cells (a power of two). The
/// points are hashed once, into a table.
class StoneField {
public:
    StoneField(int period, std::uint32_t seed, float jitter) : period_(period) {
        points_.resize(static_cast<std::size_t>(period) * period);
        for (int j = 0; j < period; ++j) {
            for (int i = 0; i < period; ++i) {
                const std::uint32_t h = hash(seed + (static_cast<std::uint32_t>(j) << 16) +
                                             static_cast<std::uint32_t>(i));
                Point& p = points_[static_cast<std::size_t>(j) * period + i];
                p.x = 0.5f + jitter * (static_cast<float>(h & 0xffffu) * (1.0f / 65536.0f) - 0.5f);
                p.y = 0.5f + jitter * (static_cast<float>(h >> 16) * (1.0f / 65536.0f) - 0.5f);
                p.id = hash(h ^ 0x68e31da4u);
            }
        }
    }

    /// The cell that holds (x, y). The border distance is a smooth minimum, over a width of
    /// `round`, of the distances to the bisectors with the neighbouring points: those of the
    /// 5 x 5 cells around the nearest point's cell, less the corners (ample for jitter 0.8).
    Stone at(float x, float y, float round) const {
        const int cx = static_cast<int>(std::floor(x));
        const int cy = static_cast<int>(std::floor(y));
        int bi = cx;
        int bj = cy;
        float ax = 0.0f;
        float ay = 0.0f;
        float best = 1e30f;
        std::uint32_t id = 0;
        for (int j = cy - 1; j <= cy + 1; ++j) {
            for (int i = cx - 1; i <= cx + 1; ++i) {
                const Point& p = point(i, j);
                const float fx = static_cast<float>(i) + p.x;
                const float fy = static_cast<float>(j) + p.y;
                const float d2 = (fx - x) * (fx - x) + (fy - y) * (fy - y);
                if (d2 < best) {
                    best = d2;
                    bi = i;
                    bj = j;
                    ax = fx;
                    ay = fy;
                    id = p.id;
                }
            }
        }
        // The eight neighbouring cells first (they give a close bound soon), then the outer
        // ring, whose bisectors are mostly too far away to matter and are skipped cheaply.
        static constexpr int kOrder[20][2] = {{-1, -1}, {0, -1}, {1, -1}, {-1, 0},  {1, 0},
                                              {-1, 1},  {0, 1},  {1, 1},  {-1, -2}, {0, -2},
                                              {1, -2},  {-1, 2}, {0, 2},  {1, 2},   {-2, -1},
                                              {-2, 0},  {-2, 1}, {2, -1}, {2, 0},   {2, 1}};
        const float ox = x - ax;
        const float oy = y - ay;
        float edge = 1e30f;
        for (const auto& o : kOrder) {
            const Point& p = point(bi + o[0], bj + o[1]);
            const float dx = static_cast<float>(bi + o[0]) + p.x - ax;
            const float dy = static_cast<float>(bj + o[1]) + p.y - ay;
            // Distance from (x, y) to the bisector of a and b = a + (dx, dy): n / |b - a|.
            const float l2 = dx * dx + dy * dy;
            const float n = 0.5f * l2 - ox * dx - oy * dy;
            const float reach = edge + round;
            if (n > 0.0f && reach > 0.0f && n * n > reach * reach * l2) {
                continue; // beyond the current minimum's smoothing width: no effect
            }
            edge = smoothMin(edge, n / std::sqrt(l2), round);
        }
        return {edge, x - ax, y - ay, id};
    }

private:
    struct Point {
        float x; ///< position in its cell, [0, 1)
        float y;
        std::uint32_t id;
    };
    const Point& point(int i, int j) const {
        return points_[wrapCell(j, period_) * static_cast<std::size_t>(period_) +
                       wrapCell(i, period_)];
    }

    int period_;
    std::vector<Point> points_;
};

// Cobblestone paving: 8 x 8 rounded stones per texture from a periodic jittered Voronoi
// pattern, domed (highest near their middle, falling off toward their rims), each a grey or
// brown of its own with speckles and a worn, dirtier rim; deep, dark sandy gaps between them.
ReliefMaps makeCobblestones(int size, std::uint32_t seed) {
    const std::uint32_t sStone = layerSeed(seed, 1);
    const std::uint32_t sWarp = layerSeed(seed, 2);
    const std::uint32_t sRough = layerSeed(seed, 3);
    const std::uint32_t sSpeck = layerSeed(seed, 4);
    const std::uint32_t sTone = layerSeed(seed, 5);
    const std::uint32_t sSand = layerSeed(seed, 6);
    constexpr int kCells = 8;
    constexpr float kGap = 0.02f;    // half the gap width (cells)
    constexpr float kRadius = 0.25f; // how far in from the rim the dome reaches its top (cells)
    static constexpr Rgb kPalette[] = {{0.47f, 0.46f, 0.44f}, {0.42f, 0.37f, 0.31f},
                                       {0.38f, 0.40f, 0.42f}, {0.53f, 0.48f, 0.41f},
                                       {0.33f, 0.32f, 0.31f}, {0.50f, 0.42f, 0.36f}};
    constexpr int kPaletteSize = static_cast<int>(std::size(kPalette));
    static constexpr Rgb kGapColor{0.17f, 0.15f, 0.13f};
    static constexpr Rgb kSandColor{0.36f, 0.32f, 0.26f};
    static constexpr Rgb kDirt{0.23f, 0.20f, 0.17f};
    const StoneField stones(kCells, sStone, 0.8f);
    return build(size, [&](float u, float v) {
        // Irregular outlines: the cell pattern is looked up at a warped point.
        const float x = u * kCells + 0.12f * fbmUv(u, v, 2, 16, sWarp);
        const float y = v * kCells + 0.12f * fbmUv(u, v, 2, 16, sWarp ^ 0x3c6eu);
        const Stone stone = stones.at(x, y, 0.2f);
        const float size01 = hashToUnit(hash(stone.id ^ 0x9u));
        const float t = (stone.edge - kGap * (0.8f + 0.5f * size01)) / kRadius;
        const float rim = roundEdge(t, 7);
        // Top: a gentle dome over the whole stone, its own height and slight tilt, worn
        // roughness.
        const float r2 = stone.centreX * stone.centreX + stone.centreY * stone.centreY;
        const float tilt = (hashToUnit(hash(stone.id ^ 0x1u)) - 0.5f) * stone.centreX +
                           (hashToUnit(hash(stone.id ^ 0x2u)) - 0.5f) * stone.centreY;
        const float rough = fbmUv(u, v, 3, 32, sRough);
        const float top =
            0.35f * r2 + 0.08f * hashToUnit(stone.id) + 0.08f * tilt + 0.03f * (rough + 0.5f);
        // Gaps: deep, with some sand settled in them.
        const float sand = fbmUv(u, v, 2, 64, sSand);
        const float gap = 0.93f + 0.07f * sand;
        const float depth = mix(gap, top, rim);
        // Colour: the stone's own grey or brown, speckled, dirtier toward the rim.
        const std::uint32_t pick = hash(stone.id ^ 0x3u);
        Rgb c = mix(kPalette[pick % kPaletteSize], kPalette[(pick >> 8) % kPaletteSize],
                    0.3f * hashToUnit(pick));
        const float speck = perlinUv(u, v, 128, sSpeck) + 0.6f * perlinUv(u, v, 256, sSpeck);
        const float tone = fbmUv(u, v, 3, 16, sTone);
        c = c * (0.85f + 0.3f * hashToUnit(hash(stone.id ^ 0x4u)) + 0.3f * tone + 0.15f * speck);
        c = mix(c, kDirt, 0.45f * (1.0f - smoothstep(0.0f, 0.9f, t)));
        const Rgb gapColor = mix(kGapColor, kSandColor, saturate(0.5f + 1.2f * sand));
        return Sample{depth, mix(gapColor, c, smoothstep(-0.05f, 0.15f, t))};
    });
}

// Glazed ceramic wall tiles: 4 x 4 square tiles per texture with flat faces (slightly uneven
// from tile to tile) and small rounded bevels, set in recessed grey grout; each tile glazed
// in a colour of a terracotta, blue, green and cream palette, the glaze faintly mottled and
// thinner over the bevels, where the lighter body shows through.
ReliefMaps makeTiles(int size, std::uint32_t seed) {
    const std::uint32_t sTile = layerSeed(seed, 1);
    const std::uint32_t sGlaze = layerSeed(seed, 2);
    const std::uint32_t sWave = layerSeed(seed, 3);
    const std::uint32_t sSand = layerSeed(seed, 4);
    constexpr int kTiles = 4;
    constexpr float kHalf = 0.5f / kTiles;
    constexpr float kGrout = 0.006f; // half the grout line's width (texture widths)
    constexpr float kCorner = 0.006f;
    constexpr float kBevel = 0.008f;
    constexpr float kFaceDepth = 0.1f;
    constexpr float kGroutDepth = 0.7f;
    static constexpr Rgb kPalette[] = {
        {0.72f, 0.37f, 0.23f}, {0.62f, 0.30f, 0.19f}, {0.15f, 0.29f, 0.53f}, {0.33f, 0.52f, 0.70f},
        {0.20f, 0.45f, 0.35f}, {0.42f, 0.55f, 0.30f}, {0.86f, 0.81f, 0.68f}};
    constexpr int kPaletteSize = static_cast<int>(std::size(kPalette));
    static constexpr Rgb kGroutColor{0.58f, 0.57f, 0.54f};
    static constexpr Rgb kBody{0.80f, 0.70f, 0.58f};
    return build(size, [&](float u, float v) {
        // Half a tile of offset puts the texture's edges across tiles, not along grout lines.
        const float tu = u * kTiles + 0.5f;
        const float tv = v * kTiles + 0.5f;
        const int column = static_cast<int>(std::floor(tu));
        const int row = static_cast<int>(std::floor(tv));
        const std::uint32_t id =
            hash(sTile + wrapCell(row, kTiles) * 16u + wrapCell(column, kTiles));
        const float px = (tu - static_cast<float>(column) - 0.5f) / kTiles;
        const float py = (tv - static_cast<float>(row) - 0.5f) / kTiles;
        const float inside = -roundedBox(px, py, kHalf - kGrout, kHalf - kGrout, kCorner);
        const float t = inside / kBevel;
        const float edge = roundEdge(t, 4);
        // The face: flat, each tile set a little proud or tilted, a faint waviness.
        const float tilt =
            (hashToUnit(hash(id ^ 0x1u)) - 0.5f) * px + (hashToUnit(hash(id ^ 0x2u)) - 0.5f) * py;
        const float face = kFaceDepth + 0.03f * (hashToUnit(id) - 0.5f) + 0.12f * tilt +
                           0.006f * perlinUv(u, v, 16, sWave);
        const float sand = perlinUv(u, v, 128, sSand);
        const float grout = kGroutDepth + 0.05f * smoothstep(0.0f, kGrout, -inside) + 0.02f * sand;
        const float depth = mix(grout, face, edge);
        // Colour: the tile's glaze, faintly mottled.
        const std::uint32_t pick = hash(id ^ 0x3u);
        Rgb glaze = kPalette[pick % kPaletteSize];
        const float mottle = fbmUv(u, v, 3, 16, sGlaze);
        glaze = glaze * (0.95f + 0.1f * hashToUnit(pick) + 0.08f * mottle);
        // Where the glaze thins over the bevel the lighter body shows through.
        glaze = mix(glaze, kBody, 0.35f * (1.0f - smoothstep(0.3f, 1.2f, t)));
        const Rgb groutColor = kGroutColor * (0.93f + 0.12f * sand);
        return Sample{depth, mix(groutColor, glaze, smoothstep(0.0f, 0.3f, t))};
    });
}

} // namespace

std::string_view reliefPatternName(ReliefPattern p) {
    switch (p) {
    case ReliefPattern::Bricks:
        return "bricks";
    case ReliefPattern::Cobblestones:
        return "cobblestones";
    case ReliefPattern::Tiles:
        return "tiles";
    case ReliefPattern::Count:
        break;
    }
    throw RuntimeError("internal error: reliefPatternName of an invalid pattern " +
                       std::to_string(static_cast<int>(p)));
}

ReliefMaps makeReliefMaps(ReliefPattern pattern, int size, std::uint32_t seed) {
    checkSize(size, "relief map");
    const std::uint32_t s = hash(seed ^ hash(static_cast<std::uint32_t>(pattern) + 0x7f4a7c15u));
    switch (pattern) {
    case ReliefPattern::Bricks:
        return makeBricks(size, s);
    case ReliefPattern::Cobblestones:
        return makeCobblestones(size, s);
    case ReliefPattern::Tiles:
        return makeTiles(size, s);
    case ReliefPattern::Count:
        break;
    }
    throw RuntimeError("internal error: makeReliefMaps of an invalid pattern " +
                       std::to_string(static_cast<int>(pattern)));
}

ReliefMaps loadReliefMaps(const std::filesystem::path& dir) {
    const std::filesystem::path colorPath = dir / "color.png";
    const std::filesystem::path reliefPath = dir / "relief.png";
    std::error_code ec;
    if (!std::filesystem::exists(dir, ec)) {
        throw UsageError("relief map directory '" + utf8(dir) +
                         "' does not exist (it should hold '" + utf8(colorPath) + "' and '" +
                         utf8(reliefPath) + "')");
    }
    if (!std::filesystem::is_directory(dir, ec)) {
        throw UsageError("relief map directory '" + utf8(dir) +
                         "' is not a directory (it should hold '" + utf8(colorPath) + "' and '" +
                         utf8(reliefPath) + "')");
    }
    ReliefMaps maps;
    maps.color = loadImage(colorPath, 4, "relief colour map");
    maps.relief = loadImage(reliefPath, 4, "relief map");
    // loadImage has read the file, so stbi_info can only fail on a race; then skip the check.
    int w = 0;
    int h = 0;
    int channels = 4;
    if (stbi_info(utf8(reliefPath).c_str(), &w, &h, &channels) != 0 && channels != 4) {
        throw UsageError("relief map '" + utf8(reliefPath) + "' has " + std::to_string(channels) +
                         " channels; it must be RGBA (normal in rgb, depth in alpha)");
    }
    if (maps.color.width != maps.relief.width || maps.color.height != maps.relief.height) {
        throw UsageError("relief map '" + utf8(reliefPath) + "' is " +
                         std::to_string(maps.relief.width) + "x" +
                         std::to_string(maps.relief.height) + " but colour map '" +
                         utf8(colorPath) + "' is " + std::to_string(maps.color.width) + "x" +
                         std::to_string(maps.color.height) + "; both must be the same size");
    }
    return maps;
}

} // namespace pfx
