#include "scene/TonalArtMaps.h"

#include "core/Error.h"
#include "core/Paths.h"
#include "core/Rng.h"
#include "scene/Noise.h"
#include "scene/TextureMath.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace pfx {

namespace {

using noise::hash;
using noise::hashToUnit;
using texmath::linearToSrgb;
using texmath::saturate;
using texmath::smoothstep;
using texmath::srgbToLinear;

constexpr int kMinSize = 32;
constexpr int kMaxSize = 1024;
/// Levels at least this wide are drawn with strokes; smaller ones are box-filtered.
constexpr int kMinDrawnSide = 8;
/// Random candidates per added stroke; the one that falls most on paper is drawn.
constexpr int kCandidates = 8;
/// A stroke that would overshoot a level's target is tried shorter (by this factor), down to
/// kMinLength texture widths.
constexpr float kShorten = 0.7f;
constexpr float kMinLength = 0.12f;
/// A bound on the strokes one level of one tone may take (never reached in practice).
constexpr int kMaxStrokesPerFill = 200000;
constexpr float kDegree = 3.14159265358979f / 180.0f;

/// One pencil stroke, in texture space (u along rows, v down the columns, both in [0, 1)).
struct Stroke {
    float u = 0.0f; ///< centre
    float v = 0.0f;
    float cosA = 1.0f; ///< direction (cos, sin) of the angle from +u towards +v
    float sinA = 0.0f;
    float length = 0.0f;   ///< texture widths
    float bow = 0.0f;      ///< sideways sag at the middle, in units of the length
    float width = 1.3f;    ///< pixels, the same on every level
    float darkness = 0.7f; ///< peak darkness of the graphite, (0, 1)
    std::uint32_t id = 0;  ///< seed of the pressure variation along the stroke
};

/// One mip level being drawn: 1 = white paper, 0 = black; kept in float while strokes pile up.
/// The values are sRGB-encoded (the texture is sRGB); the darkness is counted in linear light,
/// which is what the GL averages when it filters the texture and what the eye averages over
/// strokes too fine to see apart, so a level's tone is the same near and far.
struct Level {
    int side = 0;
    std::vector<float> value;
    std::vector<float> grain; ///< per-pixel paper grain the graphite catches, about [0.8, 1.1]
    double sum = 0.0;         ///< sum of the values in linear light
    /// The mean value over square cells of 1 << cellShift pixels: how light the neighbourhood
    /// is, for spreading the strokes evenly.
    int cellShift = 0;
    int cellsPerSide = 0;
    std::vector<float> cells;

    std::size_t cellOf(int index) const {
        const int x = index & (side - 1);
        const int y = index / side;
        return static_cast<std::size_t>((y >> cellShift) * cellsPerSide + (x >> cellShift));
    }

    double darkness() const {
        return 1.0 - sum / (static_cast<double>(side) * static_cast<double>(side));
    }
};

/// The directions (degrees from +u towards +v) tone t adds strokes in and their weights:
/// horizontal hatching for the light tones, then vertical cross-hatching, and in the darkest
/// tone diagonals as well.
struct Directions {
    float angle[3];
    float weight[3];
    int count;
};

constexpr Directions kToneDirections[kHatchTones] = {
    {{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, 1},   // tone 0: horizontal
    {{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, 1},   // tone 1: horizontal
    {{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, 1},   // tone 2: horizontal
    {{90.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, 1},  // tone 3: vertical
    {{0.0f, 90.0f, 0.0f}, {0.5f, 0.5f, 0.0f}, 2},  // tone 4: horizontal and vertical
    {{45.0f, 0.0f, 90.0f}, {0.6f, 0.2f, 0.2f}, 3}, // tone 5: diagonal, horizontal, vertical
};

/// Smooth 1D value noise in [-1, 1], cells of size 1.
float valueNoise(float x, std::uint32_t seed) {
    const float cell = std::floor(x);
    const float f = x - cell;
    const auto i = static_cast<std::uint32_t>(static_cast<std::int32_t>(cell));
    const float a = hashToUnit(hash(seed + i * 0x9e3779b9u));
    const float b = hashToUnit(hash(seed + (i + 1u) * 0x9e3779b9u));
    return 2.0f * (a + (b - a) * f * f * (3.0f - 2.0f * f)) - 1.0f;
}

/// Visits every pixel of a `side` x `side` level the stroke touches, wrapping around the edges:
/// visit(index, darkness) with the graphite's darkness at that pixel (before the paper grain).
/// The stroke is anti-aliased: its coverage is the overlap of a box of the stroke's width in
/// pixels with the pixel (across) and with the stroke's extent (along, at the ends).
template <class Visit> void rasterize(const Stroke& s, int side, const Visit& visit) {
    const float scale = static_cast<float>(side);
    const float px = s.u * scale - 0.5f; // pixel-index space: pixel x's centre is at x
    const float py = s.v * scale - 0.5f;
    const float half = 0.5f * s.length * scale;
    const float halfWidth = 0.5f * s.width;
    const float bow = s.bow * s.length * scale;
    const int mask = side - 1;
    // Walk along the major axis, one run of pixels across the stroke per step.
    const bool xMajor = std::fabs(s.cosA) >= std::fabs(s.sinA);
    const float da = xMajor ? s.cosA : s.sinA;
    const float db = xMajor ? s.sinA : s.cosA;
    const float pa = xMajor ? px : py;
    const float pb = xMajor ? py : px;
    const float slope = db / da;
    const float reachA = half * std::fabs(da) + halfWidth + 1.0f;
    const float reachB = (halfWidth + 1.0f) / std::fabs(da) + std::fabs(bow);
    const int a0 = static_cast<int>(std::floor(pa - reachA));
    const int a1 = static_cast<int>(std::ceil(pa + reachA));
    const float invHalf = 1.0f / half;
    const float invScale = 1.0f / scale;
    for (int a = a0; a <= a1; ++a) {
        const float centreB = pb + (static_cast<float>(a) - pa) * slope;
        const int b0 = static_cast<int>(std::floor(centreB - reachB));
        const int b1 = static_cast<int>(std::ceil(centreB + reachB));
        for (int b = b0; b <= b1; ++b) {
            const int x = xMajor ? a : b;
            const int y = xMajor ? b : a;
            const float dx = static_cast<float>(x) - px;
            const float dy = static_cast<float>(y) - py;
            const float along = dx * s.cosA + dy * s.sinA;
            const float endCover = saturate(half + 0.5f - std::fabs(along));
            if (endCover <= 0.0f) {
                continue;
            }
            const float t = std::fmax(-1.0f, std::fmin(1.0f, along * invHalf));
            const float across = -dx * s.sinA + dy * s.cosA - bow * (1.0f - t * t);
            const float cover = saturate(halfWidth + 0.5f - std::fabs(across));
            if (cover <= 0.0f) {
                continue;
            }
            // Pencil pressure: tapered ends and a slow waver along the stroke (in texture
            // space, so it is the same on every level).
            const float taper = 0.45f + 0.55f * smoothstep(0.0f, 0.3f, 1.0f - std::fabs(t));
            const float waver = 1.0f + 0.18f * valueNoise(along * invScale * 14.0f, s.id);
            const int index = (y & mask) * side + (x & mask);
            visit(index, cover * endCover * s.darkness * taper * waver);
        }
    }
}

/// What stroke s would do to a level: the darkness it would add in linear light (in pixels of
/// full black; what the fill counts), and for the candidates' score, the darkness it would add
/// on white paper (in stored values) and the added darkness weighted by how light the pixels'
/// neighbourhoods are (Praun et al. pick the stroke that adds the most tone where it is
/// needed; this prefers strokes over light paper, which spreads them evenly).
struct Effect {
    double added = 0.0;
    double onPaper = 0.0;
    double light = 0.0;

    double score() const { return onPaper > 0.0 ? light / onPaper : 0.0; }
};

Effect effect(const Stroke& s, const Level& level) {
    Effect e;
    rasterize(s, level.side, [&](int index, float d) {
        const auto i = static_cast<std::size_t>(index);
        const float dark = std::fmin(0.95f, d * level.grain[i]);
        const float v = level.value[i];
        const float added = srgbToLinear(v) - srgbToLinear(v * (1.0f - dark));
        e.added += static_cast<double>(added);
        e.onPaper += static_cast<double>(dark);
        e.light += static_cast<double>(added * level.cells[level.cellOf(index)]);
    });
    return e;
}

/// Darkens the level by the stroke: graphite over graphite multiplies.
void draw(const Stroke& s, Level& level) {
    double removed = 0.0;
    const float perCell = 1.0f / static_cast<float>(1 << (2 * level.cellShift));
    rasterize(s, level.side, [&](int index, float d) {
        const auto i = static_cast<std::size_t>(index);
        const float dark = std::fmin(0.95f, d * level.grain[i]);
        const float before = level.value[i];
        const float delta = before * dark;
        level.value[i] -= delta;
        level.cells[level.cellOf(index)] -= delta * perCell;
        removed += static_cast<double>(srgbToLinear(before) - srgbToLinear(level.value[i]));
    });
    level.sum -= removed;
}

/// A random stroke for tone `tone` on a level `side` pixels wide.
Stroke randomStroke(Rng& rng, int tone, int side) {
    const Directions& dirs = kToneDirections[tone];
    float pick = rng.uniform();
    float angle = dirs.angle[dirs.count - 1];
    for (int i = 0; i < dirs.count; ++i) {
        if (pick < dirs.weight[i]) {
            angle = dirs.angle[i];
            break;
        }
        pick -= dirs.weight[i];
    }
    angle = (angle + rng.range(-3.0f, 3.0f)) * kDegree;
    // 0.3 - 0.8 texture widths on the coarse levels; the fine levels add shorter strokes.
    const float shorter =
        side <= 32 ? 1.0f : std::fmax(0.5f, std::pow(32.0f / static_cast<float>(side), 0.25f));
    Stroke s;
    s.u = rng.uniform();
    s.v = rng.uniform();
    s.cosA = std::cos(angle);
    s.sinA = std::sin(angle);
    s.length = rng.range(0.3f, 0.8f) * shorter;
    s.bow = rng.range(-0.012f, 0.012f);
    s.width = rng.range(1.2f, 1.5f);
    s.darkness = rng.range(0.55f, 0.85f);
    s.id = rng.next();
    return s;
}

/// Adds strokes for tone `tone` to level `l` (and, with them, to every finer level) until its
/// mean darkness reaches `target`: each time the best of kCandidates random strokes, shortened
/// when it would overshoot the target by more than stopping short would miss it.
void fill(std::vector<Level>& levels, int l, int tone, float target, Rng& rng) {
    Level& level = levels[static_cast<std::size_t>(l)];
    const double pixels = static_cast<double>(level.side) * static_cast<double>(level.side);
    for (int n = 0; n < kMaxStrokesPerFill; ++n) {
        const double now = level.darkness();
        if (now >= target) {
            return;
        }
        Stroke best;
        Effect bestEffect;
        double bestScore = -1.0;
        for (int c = 0; c < kCandidates; ++c) {
            const Stroke s = randomStroke(rng, tone, level.side);
            const Effect e = effect(s, level);
            const double score = e.score();
            if (score > bestScore) {
                bestScore = score;
                best = s;
                bestEffect = e;
            }
        }
        while (now + bestEffect.added / pixels - target > target - now) {
            if (best.length * kShorten < kMinLength) {
                return; // the stroke would overshoot more than this level misses by
            }
            best.length *= kShorten;
            bestEffect = effect(best, level);
        }
        for (int finer = l; finer >= 0; --finer) {
            draw(best, levels[static_cast<std::size_t>(finer)]);
        }
    }
}

Image toImage(const std::vector<float>& value, int side) {
    Image image(side, side, 1);
    for (std::size_t i = 0; i < value.size(); ++i) {
        image.pixels[i] = texmath::toByte(value[i]);
    }
    return image;
}

/// The 2 x 2 box-filtered half of a `side` x `side` float image (of linear values).
std::vector<float> halve(const std::vector<float>& value, int side) {
    const int half = side / 2;
    std::vector<float> out(static_cast<std::size_t>(half) * static_cast<std::size_t>(half));
    for (int y = 0; y < half; ++y) {
        for (int x = 0; x < half; ++x) {
            const std::size_t i = static_cast<std::size_t>(2 * y) * side + 2 * x;
            out[static_cast<std::size_t>(y) * half + x] =
                0.25f * (value[i] + value[i + 1] + value[i + side] + value[i + side + 1]);
        }
    }
    return out;
}

int log2Exact(int size) {
    int l = 0;
    while ((1 << l) < size) {
        ++l;
    }
    return l;
}

} // namespace

TonalArtMap makeTonalArtMap(int size, std::uint32_t seed) {
    if (size < kMinSize || size > kMaxSize || (size & (size - 1)) != 0) {
        throw RuntimeError("internal error: tonal art map size " + std::to_string(size) +
                           " is not a power of two in [" + std::to_string(kMinSize) + ", " +
                           std::to_string(kMaxSize) + "]");
    }
    const int levelCount = log2Exact(size) + 1;
    const int drawnCount = log2Exact(size / kMinDrawnSide) + 1;
    std::vector<Level> drawn(static_cast<std::size_t>(drawnCount));
    for (int l = 0; l < drawnCount; ++l) {
        Level& level = drawn[static_cast<std::size_t>(l)];
        level.side = size >> l;
        const std::size_t pixels = static_cast<std::size_t>(level.side) * level.side;
        level.value.assign(pixels, 1.0f);
        level.grain.resize(pixels);
        const std::uint32_t grainSeed = texmath::layerSeed(seed, 100u + static_cast<unsigned>(l));
        for (std::size_t i = 0; i < pixels; ++i) {
            level.grain[i] = 0.8f + 0.3f * hashToUnit(hash(grainSeed + static_cast<unsigned>(i)));
        }
        level.sum = static_cast<double>(pixels);
        level.cellShift = std::max(0, std::min(3, log2Exact(level.side) - 4));
        level.cellsPerSide = level.side >> level.cellShift;
        level.cells.assign(static_cast<std::size_t>(level.cellsPerSide) * level.cellsPerSide, 1.0f);
    }

    TonalArtMap map;
    map.size = size;
    map.levels.resize(static_cast<std::size_t>(levelCount));
    Rng rng(hash(seed ^ 0x7a3c9e15u), 0x54414d5f7374726bull);
    for (int tone = 0; tone < kHatchTones; ++tone) {
        // Coarsest level first: its strokes go to all finer levels too (Praun et al.).
        for (int l = drawnCount - 1; l >= 0; --l) {
            fill(drawn, l, tone, kHatchToneDarkness[static_cast<std::size_t>(tone)], rng);
        }
        for (int l = 0; l < drawnCount; ++l) {
            const Level& level = drawn[static_cast<std::size_t>(l)];
            map.levels[static_cast<std::size_t>(l)][static_cast<std::size_t>(tone)] =
                toImage(level.value, level.side);
        }
        // Below kMinDrawnSide a stroke of a pixel or more would be most of the level: those
        // levels are box-filtered in linear light, which keeps the mean.
        std::vector<float> small = drawn.back().value;
        std::transform(small.begin(), small.end(), small.begin(), srgbToLinear);
        for (int l = drawnCount, side = kMinDrawnSide; l < levelCount; ++l) {
            small = halve(small, side);
            side /= 2;
            std::vector<float> encoded(small.size());
            std::transform(small.begin(), small.end(), encoded.begin(), linearToSrgb);
            map.levels[static_cast<std::size_t>(l)][static_cast<std::size_t>(tone)] =
                toImage(encoded, side);
        }
    }
    return map;
}

Image packTones(const TonalArtMap& map, int level, int first) {
    if (first != 0 && first != 3) {
        throw RuntimeError("internal error: packTones first tone " + std::to_string(first) +
                           " is neither 0 nor 3");
    }
    if (level < 0 || level >= static_cast<int>(map.levels.size())) {
        throw RuntimeError("internal error: packTones level " + std::to_string(level) +
                           " is not in [0, " + std::to_string(map.levels.size()) + ")");
    }
    const auto& tones = map.levels[static_cast<std::size_t>(level)];
    const Image& r = tones[static_cast<std::size_t>(first)];
    Image packed(r.width, r.height, 3);
    for (int c = 0; c < 3; ++c) {
        const Image& tone = tones[static_cast<std::size_t>(first + c)];
        if (tone.width != r.width || tone.height != r.height || tone.channels != 1) {
            throw RuntimeError("internal error: packTones tones of level " + std::to_string(level) +
                               " differ in size or are not grey");
        }
        for (std::size_t i = 0; i < tone.pixels.size(); ++i) {
            packed.pixels[i * 3 + static_cast<std::size_t>(c)] = tone.pixels[i];
        }
    }
    return packed;
}

TonalArtMap loadTonalArtMap(const std::filesystem::path& dir) {
    const auto tonePath = [&](int tone) {
        return dir / ("tone" + std::to_string(tone + 1) + ".png");
    };
    const std::string holds = "it should hold '" + utf8(tonePath(0)) + "' .. '" +
                              utf8(tonePath(kHatchTones - 1)) + "', tone1.png the lightest";
    std::error_code ec;
    if (!std::filesystem::exists(dir, ec)) {
        throw UsageError("tonal art map directory '" + utf8(dir) + "' does not exist (" + holds +
                         ")");
    }
    if (!std::filesystem::is_directory(dir, ec)) {
        throw UsageError("tonal art map directory '" + utf8(dir) + "' is not a directory (" +
                         holds + ")");
    }
    TonalArtMap map;
    map.levels.resize(1);
    auto& tones = map.levels[0];
    for (int t = 0; t < kHatchTones; ++t) {
        const std::filesystem::path path = tonePath(t);
        Image image = loadImage(path, 1, "tonal art map tone");
        const std::string sizeText =
            std::to_string(image.width) + "x" + std::to_string(image.height);
        if (image.width != image.height) {
            throw UsageError("tonal art map tone '" + utf8(path) + "' is " + sizeText +
                             "; the tones must be square");
        }
        if (t > 0 && image.width != tones[0].width) {
            throw UsageError("tonal art map tone '" + utf8(path) + "' is " + sizeText + " but '" +
                             utf8(tonePath(0)) + "' is " + std::to_string(tones[0].width) + "x" +
                             std::to_string(tones[0].height) +
                             "; all six tones must be the same size");
        }
        tones[static_cast<std::size_t>(t)] = std::move(image);
    }
    map.size = tones[0].width;
    return map;
}

} // namespace pfx
