#include "scene/Noise.h"

#include <cmath>

namespace pfx::noise {

namespace {

/// Improved-noise gradients: the 12 cube edges, padded to 16 with four repeats
/// so that 4 hash bits pick one without a modulo.
constexpr float kGrad[16][3] = {
    {1, 1, 0}, {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0}, {1, 0, 1}, {-1, 0, 1}, {1, 0, -1}, {-1, 0, -1},
    {0, 1, 1}, {0, -1, 1}, {0, 1, -1}, {0, -1, -1}, {1, 1, 0}, {0, -1, 1}, {-1, 1, 0}, {0, -1, -1}};

constexpr std::uint32_t kGolden = 0x9e3779b9u;

/// floor() as an int, without the libm call (noise coordinates are far inside the int range).
int fastFloor(float x) {
    const int i = static_cast<int>(x);
    return static_cast<float>(i) > x ? i - 1 : i;
}

float fade(float t) {
    return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f);
}

float lerp(float a, float b, float t) {
    return a + (b - a) * t;
}

/// Lattice coordinate wrapped into [0, period) (no wrap for period <= 0).
std::uint32_t wrap(int i, int period) {
    if (period <= 0) {
        return static_cast<std::uint32_t>(i);
    }
    if ((period & (period - 1)) == 0) {
        return static_cast<std::uint32_t>(i) & static_cast<std::uint32_t>(period - 1);
    }
    int m = i % period;
    if (m < 0) {
        m += period;
    }
    return static_cast<std::uint32_t>(m);
}

/// Gradient of the lattice corner hashed to `h`, dotted with the offset (x, y, z).
float gradDot(std::uint32_t h, float x, float y, float z) {
    const float* g = kGrad[h >> 28];
    return g[0] * x + g[1] * y + g[2] * z;
}

/// lowbias32 (Chris Wellons' hash-prospector): a bijective 32-bit hash with full avalanche.
/// Kept here so that the noise functions inline it.
constexpr std::uint32_t lowbias32(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

/// The seed turned into the key of the lattice hash: each lattice point's hash is
/// lowbias32(key + x + (y << 16) + z * kLayer), which plays the part of Perlin's permutation
/// table (a different pseudo-random permutation for every seed).
std::uint32_t seedKey(std::uint32_t seed) {
    return lowbias32(seed ^ 0x5bd1e995u) + kGolden;
}

constexpr std::uint32_t kLayer = 0x632be5abu;

/// Lattice coordinates wrapped into [0, period) for the cell i..i+1.
struct Wrapped {
    std::uint32_t i0, i1;
};

Wrapped wrapPair(int i, int period) {
    return {wrap(i, period), wrap(i + 1, period)};
}

} // namespace

std::uint32_t hash(std::uint32_t x) {
    return lowbias32(x);
}

float hashToUnit(std::uint32_t h) {
    return static_cast<float>(h >> 8) * (1.0f / 16777216.0f);
}

float perlin(float x, float y, float z, int period, std::uint32_t seed) {
    return perlin(x, y, z, period, period, seed);
}

float perlin(float x, float y, float z, int periodX, int periodY, std::uint32_t seed) {
    const int ix = fastFloor(x);
    const int iy = fastFloor(y);
    const int iz = fastFloor(z);
    const float fx = x - static_cast<float>(ix);
    const float fy = y - static_cast<float>(iy);
    const float fz = z - static_cast<float>(iz);
    const Wrapped wx = wrapPair(ix, periodX);
    const Wrapped wy = wrapPair(iy, periodY);
    const std::uint32_t key = seedKey(seed) + static_cast<std::uint32_t>(iz) * kLayer;
    const std::uint32_t r0 = key + (wy.i0 << 16);
    const std::uint32_t r1 = key + (wy.i1 << 16);
    const float u = fade(fx);
    const float v = fade(fy);

    const float layer0 = lerp(lerp(gradDot(lowbias32(r0 + wx.i0), fx, fy, fz),
                                   gradDot(lowbias32(r0 + wx.i1), fx - 1, fy, fz), u),
                              lerp(gradDot(lowbias32(r1 + wx.i0), fx, fy - 1, fz),
                                   gradDot(lowbias32(r1 + wx.i1), fx - 1, fy - 1, fz), u),
                              v);
    float value = layer0;
    if (fz != 0.0f) {
        // The z = integer slice needs only one layer of corners (the common 2D case).
        const float gz = fz - 1.0f;
        const std::uint32_t s0 = r0 + kLayer;
        const std::uint32_t s1 = r1 + kLayer;
        const float layer1 = lerp(lerp(gradDot(lowbias32(s0 + wx.i0), fx, fy, gz),
                                       gradDot(lowbias32(s0 + wx.i1), fx - 1, fy, gz), u),
                                  lerp(gradDot(lowbias32(s1 + wx.i0), fx, fy - 1, gz),
                                       gradDot(lowbias32(s1 + wx.i1), fx - 1, fy - 1, gz), u),
                                  v);
        value = lerp(layer0, layer1, fade(fz));
    }
    // The sum is within [-1, 1] up to rounding (the extremes, near a cell centre with all four
    // gradients pointing at it, come close to +-1); the clamp makes the bound exact.
    return value < -1.0f ? -1.0f : (value > 1.0f ? 1.0f : value);
}

float fbm(float x, float y, int octaves, int period, std::uint32_t seed, float gain) {
    return fbm(x, y, octaves, period, period, seed, gain);
}

float fbm(float x, float y, int octaves, int periodX, int periodY, std::uint32_t seed, float gain) {
    float sum = 0.0f;
    float norm = 0.0f;
    float amplitude = 1.0f;
    float frequency = 1.0f;
    int octavePeriodX = periodX;
    int octavePeriodY = periodY;
    for (int i = 0; i < octaves; ++i) {
        const std::uint32_t octaveSeed = lowbias32(seed + static_cast<std::uint32_t>(i) * kGolden);
        // A per-octave shift keeps the lattice points (where every octave is 0) apart; any shift
        // keeps the period.
        const float ox = static_cast<float>(octaveSeed & 0xffffu) * (64.0f / 65536.0f);
        const float oy = static_cast<float>(octaveSeed >> 16) * (64.0f / 65536.0f);
        sum += amplitude * perlin(x * frequency + ox, y * frequency + oy, 0.0f, octavePeriodX,
                                  octavePeriodY, octaveSeed);
        norm += amplitude;
        amplitude *= gain;
        frequency *= 2.0f;
        octavePeriodX = periodX > 0 ? octavePeriodX * 2 : periodX;
        octavePeriodY = periodY > 0 ? octavePeriodY * 2 : periodY;
    }
    return norm > 0.0f ? sum / norm : 0.0f;
}

Cell worley(float x, float y, int period, std::uint32_t seed) {
    const int cx = fastFloor(x);
    const int cy = fastFloor(y);
    const float fx = x - static_cast<float>(cx);
    const float fy = y - static_cast<float>(cy);
    const std::uint32_t key = seedKey(seed ^ 0x85ebca6bu);
    float d1 = 1e30f;
    float d2 = 1e30f;
    std::uint32_t nearest = 0;
    const std::uint32_t wx[3] = {wrap(cx - 1, period), wrap(cx, period), wrap(cx + 1, period)};
    for (int dy = -1; dy <= 1; ++dy) {
        const std::uint32_t row = key + (wrap(cy + dy, period) << 16);
        for (int dx = -1; dx <= 1; ++dx) {
            const std::uint32_t h = lowbias32(row + wx[dx + 1]);
            // One feature point per cell, its position taken from the two halves of the hash.
            const float px =
                static_cast<float>(dx) + static_cast<float>(h & 0xffffu) * (1.0f / 65536.0f) - fx;
            const float py =
                static_cast<float>(dy) + static_cast<float>(h >> 16) * (1.0f / 65536.0f) - fy;
            const float d = px * px + py * py;
            // Keep the two smallest distances (written without branches). A 3 x 3 search finds
            // the nearest point exactly; the second nearest can in rare corner cases lie
            // further out, which only makes f2 a little too large there.
            nearest = d < d1 ? h : nearest;
            const float larger = d1 > d ? d1 : d;
            d2 = d2 < larger ? d2 : larger;
            d1 = d1 < d ? d1 : d;
        }
    }
    return {std::sqrt(d1), std::sqrt(d2), lowbias32(nearest ^ 0xa511e9b3u)};
}

} // namespace pfx::noise
