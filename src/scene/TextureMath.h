#pragma once
/// Small helpers the procedural texture generators share (ProceduralTextures,
/// ReliefMaps): sRGB-space colours, GLSL-like scalar functions, seeds and
/// tileable noise over the unit square.

#include "core/Error.h"
#include "scene/Noise.h"

#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

namespace pfx::texmath {

constexpr int kMinSize = 16;
constexpr int kMaxSize = 2048;

/// Generated textures are square powers of two in [kMinSize, kMaxSize]; anything else is
/// a caller's bug.
inline void checkSize(int size, std::string_view what) {
    if (size < kMinSize || size > kMaxSize || (size & (size - 1)) != 0) {
        throw RuntimeError("internal error: " + std::string(what) + " size " +
                           std::to_string(size) + " is not a power of two in [" +
                           std::to_string(kMinSize) + ", " + std::to_string(kMaxSize) + "]");
    }
}

/// A colour in sRGB-encoded [0, 1] (the textures are authored and mixed in sRGB).
struct Rgb {
    float r;
    float g;
    float b;
};

inline Rgb operator*(Rgb c, float s) {
    return {c.r * s, c.g * s, c.b * s};
}

inline float saturate(float x) {
    return x < 0.0f ? 0.0f : (x > 1.0f ? 1.0f : x);
}

inline float smoothstep(float e0, float e1, float x) {
    const float t = saturate((x - e0) / (e1 - e0));
    return t * t * (3.0f - 2.0f * t);
}

inline float mix(float a, float b, float t) {
    return a + (b - a) * t;
}

inline Rgb mix(Rgb a, Rgb b, float t) {
    return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

inline float fract(float x) {
    return x - std::floor(x);
}

/// The sRGB transfer function (IEC 61966-2-1), as the GL decodes an sRGB texture: encoded
/// [0, 1] to linear light [0, 1], and back.
inline float srgbToLinear(float v) {
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

inline float linearToSrgb(float l) {
    return l <= 0.0031308f ? l * 12.92f : 1.055f * std::pow(l, 1.0f / 2.4f) - 0.055f;
}

inline std::uint8_t toByte(float v) {
    return static_cast<std::uint8_t>(saturate(v) * 255.0f + 0.5f);
}

/// Independent sub-seeds for the layers of one texture.
inline std::uint32_t layerSeed(std::uint32_t seed, std::uint32_t layer) {
    return noise::hash(seed + layer * 0x9e3779b9u);
}

/// Tileable perlin noise over the unit square with `period` cells per texture.
inline float perlinUv(float u, float v, int period, std::uint32_t seed) {
    const auto p = static_cast<float>(period);
    return noise::perlin(u * p, v * p, 0.0f, period, seed);
}

/// Tileable fbm over the unit square with `period` base cells.
inline float fbmUv(float u, float v, int octaves, int period, std::uint32_t seed,
                   float gain = 0.5f) {
    const auto p = static_cast<float>(period);
    return noise::fbm(u * p, v * p, octaves, period, seed, gain);
}

} // namespace pfx::texmath
