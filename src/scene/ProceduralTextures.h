#pragma once
/// Procedural surface textures of the park: colour images (sRGB, RGBA8,
/// alpha 255), square, seamlessly tileable, the same for the same seed.

#include "core/Image.h"

#include <cstdint>
#include <string_view>

namespace pfx {

enum class Surface { Grass, Bark, Foliage, Wood, Stone, Gravel, Plaster, Metal, Water, Count };

inline constexpr int kSurfaceCount = static_cast<int>(Surface::Count);

/// Lowercase name of a surface ("grass", "bark", ...); throws RuntimeError for Count.
std::string_view surfaceName(Surface s);

/// A `size` x `size` tileable colour texture (size a power of two, 16..2048; any other size
/// throws RuntimeError "internal error: ..."). Features are laid out in texture space, so a
/// smaller size looks like a downscaled larger one; u runs right and v down the image (bark: u
/// around the trunk, v along it; wood: boards along u).
Image makeSurfaceTexture(Surface surface, int size, std::uint32_t seed);

/// A `size` x `size` tileable grey image (1 channel) of `octaves` octaves of Perlin noise,
/// `cellsX` cells across and `cellsY` up the lowest octave (cells longer than wide when
/// cellsY < cellsX), each octave twice the frequency and half the amplitude, stretched so
/// its darkest texel is 0 and its brightest 255. The paint simulation's noise texture.
/// size as above; cells powers of two and each * 2^(octaves - 1) at most 256
/// (RuntimeError otherwise).
Image makeNoiseTexture(int size, int cellsX, int cellsY, int octaves, std::uint32_t seed);

} // namespace pfx
