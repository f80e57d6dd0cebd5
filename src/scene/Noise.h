#pragma once
/// Deterministic, tileable gradient noise for procedural textures.
/// `period` makes the noise repeat every `period` units in x and y
/// (a power of two up to 256), so textures made from it tile seamlessly.

#include <cstdint>

namespace pfx::noise {

/// Perlin gradient noise in about [-1, 1]; repeats every `period` in x and y.
float perlin(float x, float y, float z, int period, std::uint32_t seed);
/// The same with a period of its own in each of x and y.
float perlin(float x, float y, float z, int periodX, int periodY, std::uint32_t seed);

/// Sum of `octaves` octaves (frequency x2, amplitude x gain each), normalised to about [-1, 1];
/// base period `period` (each octave's period doubles so it still tiles).
float fbm(float x, float y, int octaves, int period, std::uint32_t seed, float gain = 0.5f);
/// The same with a base period of its own in each of x and y.
float fbm(float x, float y, int octaves, int periodX, int periodY, std::uint32_t seed,
          float gain = 0.5f);

/// Cellular (Worley) noise: distance to the nearest and second-nearest feature
/// point, cells of size 1, repeating every `period` cells.
struct Cell {
    float f1;
    float f2;
    std::uint32_t id; ///< a hash of the nearest cell, for per-cell colour
};
Cell worley(float x, float y, int period, std::uint32_t seed);

/// A 32-bit integer hash (for per-cell random values).
std::uint32_t hash(std::uint32_t x);
/// hash -> [0, 1)
float hashToUnit(std::uint32_t h);

} // namespace pfx::noise
