#include "scene/ProceduralTextures.h"

#include "core/Error.h"
#include "scene/Noise.h"
#include "scene/TextureMath.h"

#include <algorithm>
#include <cmath>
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

/// Fills a size x size image with shade(u, v), u and v in [0, 1) (u to the right, v down).
/// Every noise inside shade is sampled with a period that maps u = 1 and v = 1 onto whole
/// periods, so the image tiles exactly.
template <class Shade> Image fill(int size, Shade shade) {
    Image image(size, size, 4);
    const float inv = 1.0f / static_cast<float>(size);
    for (int y = 0; y < size; ++y) {
        const float v = static_cast<float>(y) * inv;
        for (int x = 0; x < size; ++x) {
            const Rgb c = shade(static_cast<float>(x) * inv, v);
            std::uint8_t* p = image.at(x, y);
            p[0] = toByte(c.r);
            p[1] = toByte(c.g);
            p[2] = toByte(c.b);
            p[3] = 255;
        }
    }
    return image;
}

/// Noise stretched along a slanted direction that still tiles: sampling at
/// period * (u, u * k + v) is an integer shear of the torus, so it repeats exactly
/// once per texture, and features come out about (k * k + 1) times longer than wide.
float slantedNoise(float u, float v, int period, int k, std::uint32_t seed) {
    const auto p = static_cast<float>(period);
    return perlin(p * u, p * (u * static_cast<float>(k) + v), 0.0f, period, seed);
}

/// Smooth 1D value noise in [-1, 1] with one random value per integer of t, repeating every
/// `period` (no repeat for period <= 0). Drawn across v it gives perfectly straight lines
/// along u (brushing, wood fibres).
float lineNoise(float t, int period, std::uint32_t seed) {
    const float f = std::floor(t);
    int i0 = static_cast<int>(f);
    int i1 = i0 + 1;
    if (period > 0) {
        i0 = (i0 % period + period) % period;
        i1 = (i1 % period + period) % period;
    }
    const float a = hashToUnit(hash(seed + static_cast<std::uint32_t>(i0)));
    const float b = hashToUnit(hash(seed + static_cast<std::uint32_t>(i1)));
    const float x = t - f;
    return 2.0f * (a + (b - a) * (x * x * (3.0f - 2.0f * x))) - 1.0f;
}

/// Unit vectors at 32 evenly spaced angles over a half turn (a blob's axis has no sign).
constexpr float kAxes[32][2] = {
    {1.0000f, 0.0000f},  {0.9952f, 0.0980f},  {0.9808f, 0.1951f},  {0.9569f, 0.2903f},
    {0.9239f, 0.3827f},  {0.8819f, 0.4714f},  {0.8315f, 0.5556f},  {0.7730f, 0.6344f},
    {0.7071f, 0.7071f},  {0.6344f, 0.7730f},  {0.5556f, 0.8315f},  {0.4714f, 0.8819f},
    {0.3827f, 0.9239f},  {0.2903f, 0.9569f},  {0.1951f, 0.9808f},  {0.0980f, 0.9952f},
    {0.0000f, 1.0000f},  {-0.0980f, 0.9952f}, {-0.1951f, 0.9808f}, {-0.2903f, 0.9569f},
    {-0.3827f, 0.9239f}, {-0.4714f, 0.8819f}, {-0.5556f, 0.8315f}, {-0.6344f, 0.7730f},
    {-0.7071f, 0.7071f}, {-0.7730f, 0.6344f}, {-0.8315f, 0.5556f}, {-0.8819f, 0.4714f},
    {-0.9239f, 0.3827f}, {-0.9569f, 0.2903f}, {-0.9808f, 0.1951f}, {-0.9952f, 0.0980f}};

/// What a point sees of a periodic grid of jittered, randomly turned, elongated shapes
/// ("blobs": leaves, grass blades, pebbles), one per cell.
struct Blob {
    bool hit = false; ///< some blob covers the point
    float lx = 0.0f;  ///< the point in the blob's frame, major axis along x, rim at 1
    float ly = 0.0f;
    float ax = 1.0f; ///< the blob's major axis in texture space (unit vector)
    float ay = 0.0f;
    float dist = 2.0f;    ///< sqrt(lx^2 + ly^2): 0 at the centre, 1 on the rim
    float second = 2.0f;  ///< the same for the next-nearest blob (BlobOrder::Nearest)
    std::uint32_t id = 0; ///< a hash of the blob, for its colour
};

enum class BlobOrder {
    Nearest, ///< the blob nearest in its own metric (packed pebbles)
    Topmost, ///< of the blobs whose lens shape covers the point, the one on top (leaves)
};

/// Blobs of semi-axes up to `major` x `minor` cells (major <= 1 so that the 3 x 3 cell
/// search is exact), one per cell, repeating every `period` cells (a power of two).
Blob blobAt(float x, float y, int period, std::uint32_t seed, float major, float minor,
            BlobOrder order) {
    const float fx0 = std::floor(x);
    const float fy0 = std::floor(y);
    const int cx = static_cast<int>(fx0);
    const int cy = static_cast<int>(fy0);
    const auto mask = static_cast<std::uint32_t>(period - 1);
    const float invMajor = 1.0f / major;
    const float invMinor = 1.0f / minor;
    std::uint32_t wx[3];
    for (int dx = -1; dx <= 1; ++dx) {
        wx[dx + 1] = static_cast<std::uint32_t>(cx + dx) & mask;
    }
    Blob best;
    float bestD2 = 4.0f;
    float secondD2 = 4.0f;
    std::uint32_t bestDepth = 0;
    for (int dy = -1; dy <= 1; ++dy) {
        const std::uint32_t row = seed + ((static_cast<std::uint32_t>(cy + dy) & mask) << 16);
        for (int dx = -1; dx <= 1; ++dx) {
            const std::uint32_t h = hash(row + wx[dx + 1]);
            // A second set of bits from h: one multiply-xorshift round is enough here.
            std::uint32_t g = (h ^ (h >> 15)) * 0x2c1b3c6du;
            g ^= g >> 12;
            // Offset from the blob's centre, its axis (5 bits of g) and its size (8 bits, the
            // blob 80..100 % of full size).
            const float ox = x - (fx0 + static_cast<float>(dx) +
                                  static_cast<float>(h & 0xffffu) * (1.0f / 65536.0f));
            const float oy = y - (fy0 + static_cast<float>(dy) +
                                  static_cast<float>(h >> 16) * (1.0f / 65536.0f));
            const float* axis = kAxes[g >> 27];
            const float invScale = 1.0f + 0.25f * static_cast<float>(g & 0xffu) * (1.0f / 255.0f);
            const float lx = (ox * axis[0] + oy * axis[1]) * (invMajor * invScale);
            const float ly = (oy * axis[0] - ox * axis[1]) * (invMinor * invScale);
            const float d2 = lx * lx + ly * ly;
            bool take = false;
            if (order == BlobOrder::Nearest) {
                if (d2 < bestD2) {
                    secondD2 = bestD2;
                    bestD2 = d2;
                    take = true;
                } else if (d2 < secondD2) {
                    secondD2 = d2;
                }
            } else {
                // Lens-shaped leaf, pointed at both ends; the highest one wins.
                const std::uint32_t depth = (g << 5) | 1u;
                take = depth > bestDepth && std::fabs(ly) < 1.0f - lx * lx;
                if (take) {
                    bestDepth = depth;
                    bestD2 = d2;
                }
            }
            if (take) {
                best.lx = lx;
                best.ly = ly;
                best.ax = axis[0];
                best.ay = axis[1];
                best.id = h;
                best.hit = true;
            }
        }
    }
    best.id = hash(best.id ^ 0x68e31da4u); // decorrelated from the blob's position
    best.dist = std::sqrt(bestD2);
    if (order == BlobOrder::Nearest) {
        best.second = std::sqrt(secondD2);
        best.hit = best.dist < 1.0f;
    }
    return best;
}

// Lawn seen from above: mottled dark green ground with short blades lying every way, each
// of its own shade, and a few soft dry, yellowish patches.
Image makeGrass(int size, std::uint32_t seed) {
    const std::uint32_t sTone = layerSeed(seed, 1);
    const std::uint32_t sDry = layerSeed(seed, 2);
    const std::uint32_t sBlade = layerSeed(seed, 3);
    const std::uint32_t sFine = layerSeed(seed, 4);
    static constexpr Rgb kSoil{0.09f, 0.14f, 0.05f};
    static constexpr Rgb kDark{0.15f, 0.27f, 0.07f};
    static constexpr Rgb kMid{0.28f, 0.45f, 0.12f};
    static constexpr Rgb kLight{0.42f, 0.58f, 0.18f};
    static constexpr Rgb kDry{0.62f, 0.60f, 0.28f};
    return fill(size, [&](float u, float v) {
        const float tone = fbmUv(u, v, 3, 4, sTone);
        const float dry = smoothstep(0.05f, 0.4f, fbmUv(u, v, 3, 2, sDry));
        const float fine = perlin(u * 128.0f, v * 128.0f, 0.0f, 128, sFine);
        // Ground between the blades: dark, mottled.
        Rgb c = mix(kSoil, kDark, saturate(0.6f + 0.8f * fine + 1.5f * tone));
        c = mix(c, kDry * 0.55f, dry * 0.6f);
        // Layers of thin pointed blades, finer ones below; the upper layers are brighter.
        constexpr int kLayers = 3;
        for (int layer = 0; layer < kLayers; ++layer) {
            const int period = layer == 0 ? 128 : 64;
            const auto scale = static_cast<float>(period);
            const auto offset = 0.37f * static_cast<float>(layer);
            const Blob b = blobAt(u * scale + offset, v * scale + offset, period,
                                  sBlade + static_cast<std::uint32_t>(layer) * 0x68e31da4u, 0.95f,
                                  0.16f, BlobOrder::Topmost);
            if (!b.hit) {
                continue;
            }
            const float shade = hashToUnit(b.id);
            Rgb blade = mix(kMid, kLight, shade);
            blade = mix(blade, kDry, dry * (0.5f + 0.5f * hashToUnit(hash(b.id))));
            // Darker at the base of the blade (lx = -1) than at its tip.
            const float alongBlade = 0.5f + 0.5f * b.lx;
            const float depth = 0.75f + 0.25f * static_cast<float>(layer) / (kLayers - 1);
            c = blade * ((0.7f + 0.3f * alongBlade) * depth);
        }
        return c * (0.85f + 0.3f * (tone + 0.5f) * 0.5f + 0.1f * fine);
    });
}

// Tree bark (u around the trunk, v along it): long grey-brown plates running up the trunk,
// separated by dark interlacing furrows, with rough, lichen-dusted surfaces.
Image makeBark(int size, std::uint32_t seed) {
    const std::uint32_t sLeft = layerSeed(seed, 1);
    const std::uint32_t sRight = layerSeed(seed, 2);
    const std::uint32_t sRough = layerSeed(seed, 3);
    const std::uint32_t sTone = layerSeed(seed, 4);
    const std::uint32_t sWarp = layerSeed(seed, 5);
    static constexpr Rgb kPlate{0.36f, 0.28f, 0.21f};
    static constexpr Rgb kPlateLight{0.52f, 0.43f, 0.34f};
    static constexpr Rgb kFurrow{0.09f, 0.06f, 0.04f};
    static constexpr Rgb kLichen{0.46f, 0.49f, 0.38f};
    // Two families of long features leaning either way; the zero lines of their sum are wavy
    // furrows that mostly run along v and now and then join.
    const auto field = [&](float u, float v) {
        return slantedNoise(u, v, 4, 3, sLeft) + slantedNoise(u, v, 4, -3, sRight) +
               0.25f * slantedNoise(u, v, 8, 4, sLeft ^ 0x3f1u);
    };
    return fill(size, [&](float u, float v) {
        const float wu = u + 0.015f * perlin(u * 8.0f, v * 8.0f, 0.0f, 8, sWarp);
        // Distance to the nearest zero line (value over gradient), in units of the tile, so
        // the furrows keep an even width.
        constexpr float kStep = 1.0f / 1024.0f;
        const float n = field(wu, v);
        const float gu = (field(wu + kStep, v) - n) / kStep;
        const float gv = (field(wu, v + kStep) - n) / kStep;
        const float dist = std::fabs(n) / (std::sqrt(gu * gu + gv * gv) + 1e-3f);
        const float furrowWidth =
            0.008f + 0.008f * (0.7f * perlin(u * 8.0f, v * 8.0f, 0.0f, 8, sWarp ^ 0x99u) + 0.5f);
        const float furrow = 1.0f - smoothstep(furrowWidth * 0.5f, furrowWidth * 1.5f, dist);
        // Plates are rounded (lighter away from the furrows), rough, and finely striated
        // along the trunk.
        const float crown = smoothstep(0.0f, 0.04f, dist);
        const float streak = lineNoise(wu * 160.0f, 160, sRough ^ 0x77u);
        const float rough = fbmUv(u, v, 2, 64, sRough);
        const float tone = fbmUv(u, v, 3, 4, sTone);
        Rgb c =
            mix(kPlate, kPlateLight, saturate(0.3f + 1.5f * rough + 0.5f * crown + 0.2f * streak));
        c = mix(c, kLichen, smoothstep(0.12f, 0.4f, tone) * 0.55f);
        c = c * ((0.9f + 0.25f * tone) * (0.7f + 0.3f * crown));
        return mix(c, kFurrow, furrow);
    });
}

/// Lambert shading of a blob seen as a dome: its normal from the point's place in the blob,
/// lit from the upper left of the texture.
float domeLight(const Blob& b, float height) {
    const float nz = std::sqrt(saturate(1.0f - b.dist * b.dist)) * height;
    const float nu = b.lx * b.ax - b.ly * b.ay;
    const float nv = b.lx * b.ay + b.ly * b.ax;
    const float inv = 1.0f / std::sqrt(nu * nu + nv * nv + nz * nz + 1e-6f);
    return saturate((-0.45f * nu - 0.55f * nv + 0.70f * nz) * inv);
}

// Tree canopy: overlapping pointed leaves in two layers, the lower one in shade, dark gaps
// between them, lit and shaded clusters and small sunlit speckles.
Image makeFoliage(int size, std::uint32_t seed) {
    const std::uint32_t sTop = layerSeed(seed, 1);
    const std::uint32_t sUnder = layerSeed(seed, 2);
    const std::uint32_t sCluster = layerSeed(seed, 3);
    const std::uint32_t sSpeck = layerSeed(seed, 4);
    static constexpr Rgb kDeep{0.03f, 0.07f, 0.02f};
    static constexpr Rgb kDark{0.10f, 0.21f, 0.05f};
    static constexpr Rgb kMid{0.24f, 0.42f, 0.11f};
    static constexpr Rgb kYellow{0.34f, 0.45f, 0.10f};
    static constexpr Rgb kSpeck{0.52f, 0.66f, 0.26f};
    const auto leafColour = [](const Blob& b) {
        const float tone = hashToUnit(b.id);
        const Rgb base = mix(kDark, tone < 0.85f ? kMid : kYellow, 0.3f + 0.7f * tone);
        // Folded along the midrib: one half faces the light more than the other.
        const float side = b.ly > 0.0f ? 1.0f : 0.78f;
        const float rib = smoothstep(0.0f, 0.08f, std::fabs(b.ly));
        const float rim =
            1.0f - 0.35f * smoothstep(0.5f, 1.0f, std::fabs(b.ly) / (1.0f - b.lx * b.lx + 1e-3f));
        const float tilt = 0.75f + 0.4f * hashToUnit(hash(b.id));
        return base * (side * (0.85f + 0.15f * rib) * rim * tilt);
    };
    return fill(size, [&](float u, float v) {
        const float light = saturate(0.55f + 1.6f * fbmUv(u, v, 3, 4, sCluster));
        const Blob top = blobAt(u * 16.0f, v * 16.0f, 16, sTop, 0.95f, 0.45f, BlobOrder::Topmost);
        const Blob under =
            blobAt(u * 16.0f, v * 16.0f, 16, sUnder, 0.95f, 0.45f, BlobOrder::Topmost);
        Rgb c = kDeep;
        if (top.hit) {
            c = leafColour(top);
        } else if (under.hit) {
            c = leafColour(under) * 0.5f;
        }
        c = c * (0.45f + 0.7f * light);
        if (top.hit) {
            const float speck = perlin(u * 64.0f, v * 64.0f, 0.0f, 64, sSpeck);
            c = mix(c, kSpeck, smoothstep(0.4f, 0.65f, speck) * light * 0.7f);
        }
        return c;
    });
}

// Wooden planks (bench seats, decking): long boards running along u with warm brown grain
// lines, thin dark seams between boards and one staggered end joint per board.
Image makeWood(int size, std::uint32_t seed) {
    const std::uint32_t sWarp = layerSeed(seed, 1);
    const std::uint32_t sBoard = layerSeed(seed, 2);
    const std::uint32_t sFibre = layerSeed(seed, 3);
    const std::uint32_t sTone = layerSeed(seed, 4);
    constexpr int kBoards = 5;
    static constexpr Rgb kEarly{0.60f, 0.42f, 0.26f};
    static constexpr Rgb kLate{0.38f, 0.24f, 0.13f};
    static constexpr Rgb kSeam{0.09f, 0.06f, 0.03f};
    static constexpr Rgb kWeathered{0.47f, 0.38f, 0.29f};
    return fill(size, [&](float u, float v) {
        // Half a board of offset puts the tile's top and bottom edge inside a board, where the
        // wrap is invisible, rather than on a seam.
        const float bv = v * static_cast<float>(kBoards) + 0.5f;
        const float boardF = std::floor(bv);
        const float acrossBoard = bv - boardF;
        const auto board = static_cast<std::uint32_t>(static_cast<int>(boardF) % kBoards);
        const std::uint32_t boardHash = hash(sBoard + board);
        // Each board is one plank per tile, its end joint at a place of its own. `along` runs
        // 0..1 from the joint, continuously across the tile edge.
        const float along = fract(u + hashToUnit(boardHash));
        const float jointDist = std::fmin(along, 1.0f - along);
        const float seamDist =
            std::fmin(acrossBoard, 1.0f - acrossBoard) / static_cast<float>(kBoards);
        const float seam = 1.0f - smoothstep(0.0015f, 0.006f, std::fmin(seamDist, jointDist));
        // Grain: growth rings cut lengthwise give long, wavy lines along u with uneven
        // spacing. They run slightly across the board (so they break at the joint), and each
        // board has its own offset into the log. Fine fibres follow the rings.
        const float slant = (hashToUnit(hash(boardHash)) - 0.5f) * 6.0f;
        const float warp = fbmUv(u, v, 3, 2, sWarp + boardHash, 0.35f);
        const float rings = v * 32.0f + 5.0f * warp + slant * along + 20.0f * hashToUnit(boardHash);
        const float ring = fract(rings);
        const float late = smoothstep(0.35f, 0.9f, ring) * (1.0f - smoothstep(0.9f, 1.0f, ring));
        const float fibre = lineNoise(rings * 12.0f, 0, sFibre) *
                            (0.6f + 0.4f * perlin(u * 16.0f, v * 16.0f, 0.0f, 16, sFibre));
        const float tone = fbmUv(u, v, 3, 2, sTone);
        Rgb c = mix(kEarly, kLate, saturate(late * late * 0.75f + 0.15f * fibre + 0.05f));
        // Boards differ a little: some darker, some weathered towards grey-brown.
        const float boardTone = hashToUnit(hash(boardHash ^ 0x1b873593u));
        c = mix(c, kWeathered, 0.4f * hashToUnit(hash(boardHash ^ 0x2545f491u)));
        // Boards are a little darker towards their worn, rounded edges.
        const float edge = smoothstep(0.0f, 0.25f, std::fmin(acrossBoard, 1.0f - acrossBoard));
        c = c * ((0.75f + 0.45f * boardTone + 0.2f * tone) * (0.85f + 0.15f * edge));
        return mix(c, kSeam, seam);
    });
}

// Speckled grey granite (pedestals, fountain rim): mottled grey ground mass with dark,
// white and a few pinkish crystals; no mortar, so it tiles on any shape.
Image makeStone(int size, std::uint32_t seed) {
    const std::uint32_t sTone = layerSeed(seed, 1);
    const std::uint32_t sGrain = layerSeed(seed, 2);
    const std::uint32_t sFine = layerSeed(seed, 3);
    const std::uint32_t sVein = layerSeed(seed, 4);
    static constexpr Rgb kGround{0.56f, 0.56f, 0.55f};
    static constexpr Rgb kDark{0.25f, 0.25f, 0.26f};
    static constexpr Rgb kWhite{0.76f, 0.75f, 0.73f};
    static constexpr Rgb kPink{0.66f, 0.57f, 0.54f};
    return fill(size, [&](float u, float v) {
        const float tone = fbmUv(u, v, 4, 4, sTone);
        const noise::Cell grain = worley(u * 64.0f, v * 64.0f, 64, sGrain);
        const float pick = hashToUnit(grain.id);
        const float vary = hashToUnit(hash(grain.id));
        // Crystal colours: mostly ground mass of varying grey, some dark mica, white quartz
        // and pink feldspar; crystal borders blend into the ground.
        Rgb crystal = kGround * (0.88f + 0.24f * vary);
        if (pick < 0.16f) {
            crystal = kDark * (0.8f + 0.4f * vary);
        } else if (pick < 0.26f) {
            crystal = kWhite;
        } else if (pick < 0.31f) {
            crystal = kPink;
        }
        const float edge = smoothstep(0.0f, 0.15f, grain.f2 - grain.f1);
        Rgb c = mix(kGround, crystal, 0.3f + 0.55f * edge);
        const float fine = perlin(u * 128.0f, v * 128.0f, 0.0f, 128, sFine);
        // Faint lighter veins and larger cloudy variations in the stone.
        const float vein = 1.0f - std::fabs(fbmUv(u, v, 3, 2, sVein)) * 14.0f;
        c = c * (0.93f + 0.4f * tone + 0.06f * fine);
        return mix(c, kWhite, saturate(vein) * 0.2f);
    });
}

// Park path gravel: light beige and grey pebbles, each with a tone of its own and rounded
// shading, dark gaps between them filled with finer grit.
Image makeGravel(int size, std::uint32_t seed) {
    const std::uint32_t sPebble = layerSeed(seed, 1);
    const std::uint32_t sGrit = layerSeed(seed, 2);
    const std::uint32_t sTone = layerSeed(seed, 3);
    const std::uint32_t sFine = layerSeed(seed, 4);
    static constexpr Rgb kBeige{0.84f, 0.77f, 0.64f};
    static constexpr Rgb kGrey{0.74f, 0.73f, 0.70f};
    static constexpr Rgb kWarm{0.80f, 0.68f, 0.54f};
    static constexpr Rgb kGap{0.30f, 0.27f, 0.23f};
    return fill(size, [&](float u, float v) {
        const Blob pebble =
            blobAt(u * 32.0f, v * 32.0f, 32, sPebble, 0.85f, 0.62f, BlobOrder::Nearest);
        const float pick = hashToUnit(pebble.id);
        const float bright = hashToUnit(hash(pebble.id));
        Rgb c =
            pick < 0.5f ? mix(kBeige, kGrey, pick * 2.0f) : mix(kGrey, kWarm, (pick - 0.5f) * 2.0f);
        c = c * ((0.85f + 0.25f * bright) * (0.55f + 0.55f * domeLight(pebble, 1.4f)));
        // Where two pebbles meet there is a dark crease as well.
        const float cover = (1.0f - smoothstep(0.82f, 1.0f, pebble.dist)) *
                            smoothstep(0.0f, 0.12f, pebble.second - pebble.dist);
        // Grit in the gaps: small cells of their own tone.
        const noise::Cell grit = worley(u * 128.0f, v * 128.0f, 128, sGrit);
        const Rgb gritColour =
            mix(kGap, kBeige * 0.75f, hashToUnit(grit.id) * 0.8f) * (1.0f - grit.f1 * 0.6f);
        c = mix(gritColour, c, cover);
        const float fine = perlin(u * 128.0f, v * 128.0f, 0.0f, 128, sFine);
        const float tone = fbmUv(u, v, 3, 4, sTone);
        return c * (0.95f + 0.25f * tone + 0.06f * fine);
    });
}

// Rendered wall plaster (pavilion, kiosk): off-white to pale ochre with soft stains and a
// fine trowelled grain.
Image makePlaster(int size, std::uint32_t seed) {
    const std::uint32_t sTint = layerSeed(seed, 1);
    const std::uint32_t sStain = layerSeed(seed, 2);
    const std::uint32_t sGrain = layerSeed(seed, 3);
    const std::uint32_t sTrowel = layerSeed(seed, 4);
    static constexpr Rgb kWhite{0.88f, 0.85f, 0.78f};
    static constexpr Rgb kOchre{0.85f, 0.74f, 0.54f};
    static constexpr Rgb kStain{0.66f, 0.60f, 0.50f};
    return fill(size, [&](float u, float v) {
        const float tint = fbmUv(u, v, 3, 2, sTint);
        const float stain = smoothstep(0.15f, 0.5f, fbmUv(u, v, 4, 4, sStain));
        const float grain = 0.7f * perlin(u * 128.0f, v * 128.0f, 0.0f, 128, sGrain);
        const float trowel = fbmUv(u, v, 3, 8, sTrowel);
        Rgb c = mix(kWhite, kOchre, saturate(0.45f + 1.5f * tint));
        c = mix(c, kStain, stain * 0.3f);
        return c * (0.97f + 0.10f * grain + 0.06f * trowel);
    });
}

// Dark painted metal (lamp posts, bench frames, railings): near-black green paint with faint
// brushing along u and slight mottling.
Image makeMetal(int size, std::uint32_t seed) {
    const std::uint32_t sBrush = layerSeed(seed, 1);
    const std::uint32_t sMottle = layerSeed(seed, 2);
    const std::uint32_t sFine = layerSeed(seed, 3);
    static constexpr Rgb kPaint{0.12f, 0.14f, 0.13f};
    static constexpr Rgb kWorn{0.22f, 0.23f, 0.22f};
    return fill(size, [&](float u, float v) {
        // Brush lines: straight streaks along u, each line fading in and out along its length
        // (the fade repeats a few times down the tile, hidden under the random lines).
        const float brush =
            0.6f * lineNoise(v * 256.0f, 256, sBrush) *
                (0.5f + 0.5f * perlin(u * 8.0f, v * 64.0f, 0.0f, 8, sBrush)) +
            0.4f * lineNoise(v * 96.0f, 96, sBrush ^ 0x55u) *
                (0.5f + 0.5f * perlin(u * 4.0f, v * 16.0f, 0.0f, 4, sBrush ^ 0x55u));
        const float mottle = fbmUv(u, v, 4, 4, sMottle);
        const float fine = perlin(u * 128.0f, v * 128.0f, 0.0f, 128, sFine);
        const Rgb c = mix(kPaint, kWorn, smoothstep(0.2f, 0.6f, mottle) * 0.4f);
        return c * (1.0f + 0.3f * brush + 0.45f * mottle + 0.1f * fine);
    });
}

// Pond water: deep blue-green with soft, warped ripple highlights.
Image makeWater(int size, std::uint32_t seed) {
    const std::uint32_t sWarp = layerSeed(seed, 1);
    const std::uint32_t sRipple = layerSeed(seed, 2);
    const std::uint32_t sDepth = layerSeed(seed, 3);
    static constexpr Rgb kDeep{0.08f, 0.24f, 0.28f};
    static constexpr Rgb kShallow{0.18f, 0.40f, 0.42f};
    static constexpr Rgb kGlint{0.55f, 0.72f, 0.74f};
    return fill(size, [&](float u, float v) {
        const float wu = fbmUv(u, v, 2, 4, sWarp);
        const float wv = fbmUv(u, v, 2, 4, sWarp ^ 0x9e37u);
        // Ripples: ridges of warped noise (the warp is periodic, so the result tiles).
        const float ru = u + 0.08f * wu;
        const float rv = v + 0.08f * wv;
        const float r1 = 1.0f - std::fabs(fbm(ru * 8.0f, rv * 8.0f, 2, 8, sRipple));
        const float r2 = 1.0f - std::fabs(perlin(ru * 16.0f, rv * 16.0f, 0.0f, 16, sRipple + 1u));
        const float ripple = r1 * r1 * r1 * 0.65f + r2 * r2 * r2 * 0.35f;
        const float depth = fbmUv(u, v, 3, 2, sDepth);
        Rgb c = mix(kDeep, kShallow, saturate(0.5f + 1.4f * depth));
        c = c * (0.85f + 0.3f * ripple);
        c = mix(c, kGlint, smoothstep(0.55f, 0.95f, ripple) * 0.35f);
        return c;
    });
}

} // namespace

std::string_view surfaceName(Surface s) {
    switch (s) {
    case Surface::Grass:
        return "grass";
    case Surface::Bark:
        return "bark";
    case Surface::Foliage:
        return "foliage";
    case Surface::Wood:
        return "wood";
    case Surface::Stone:
        return "stone";
    case Surface::Gravel:
        return "gravel";
    case Surface::Plaster:
        return "plaster";
    case Surface::Metal:
        return "metal";
    case Surface::Water:
        return "water";
    case Surface::Count:
        break;
    }
    throw RuntimeError("internal error: surfaceName of an invalid surface " +
                       std::to_string(static_cast<int>(s)));
}

Image makeSurfaceTexture(Surface surface, int size, std::uint32_t seed) {
    checkSize(size, "surface texture");
    // Each surface gets its own stream of seeds, so two surfaces never share a pattern.
    const std::uint32_t s = hash(seed ^ hash(static_cast<std::uint32_t>(surface) + 0x3c6ef372u));
    switch (surface) {
    case Surface::Grass:
        return makeGrass(size, s);
    case Surface::Bark:
        return makeBark(size, s);
    case Surface::Foliage:
        return makeFoliage(size, s);
    case Surface::Wood:
        return makeWood(size, s);
    case Surface::Stone:
        return makeStone(size, s);
    case Surface::Gravel:
        return makeGravel(size, s);
    case Surface::Plaster:
        return makePlaster(size, s);
    case Surface::Metal:
        return makeMetal(size, s);
    case Surface::Water:
        return makeWater(size, s);
    case Surface::Count:
        break;
    }
    throw RuntimeError("internal error: makeSurfaceTexture of an invalid surface " +
                       std::to_string(static_cast<int>(surface)));
}

Image makeNoiseTexture(int size, int cellsX, int cellsY, int octaves, std::uint32_t seed) {
    checkSize(size, "noise texture");
    const auto powerOfTwo = [](int n) { return n >= 1 && (n & (n - 1)) == 0; };
    if (!powerOfTwo(cellsX) || !powerOfTwo(cellsY) || octaves < 1 || octaves > 9 ||
        std::max(cellsX, cellsY) * (1 << (octaves - 1)) > 256) {
        throw RuntimeError("internal error: noise texture of " + std::to_string(cellsX) + " x " +
                           std::to_string(cellsY) + " cells and " + std::to_string(octaves) +
                           " octaves (cells powers of two, cells * 2^(octaves-1) <= 256)");
    }
    std::vector<float> values(static_cast<std::size_t>(size) * static_cast<std::size_t>(size));
    float lo = 1e9f;
    float hi = -1e9f;
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(size);
            const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(size);
            const float n =
                noise::fbm(u * static_cast<float>(cellsX), v * static_cast<float>(cellsY), octaves,
                           cellsX, cellsY, seed);
            values[static_cast<std::size_t>(y) * static_cast<std::size_t>(size) +
                   static_cast<std::size_t>(x)] = n;
            lo = std::min(lo, n);
            hi = std::max(hi, n);
        }
    }
    Image img(size, size, 1);
    const float range = hi > lo ? hi - lo : 1.0f;
    for (std::size_t i = 0; i < values.size(); ++i) {
        img.pixels[i] = toByte((values[i] - lo) / range);
    }
    return img;
}

} // namespace pfx
