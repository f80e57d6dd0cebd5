#pragma once
/// Texture sets for relief mapping (Policarpo, Oliveira, Comba 2005): a colour map and a
/// relief map (tangent-space normal in rgb, depth in alpha), made procedurally from formulas
/// (bricks, cobblestones, tiles) or loaded from image files.

#include "core/Image.h"

#include <cstdint>
#include <filesystem>
#include <string_view>

namespace pfx {

enum class ReliefPattern { Bricks, Cobblestones, Tiles, Count };

inline constexpr int kReliefPatternCount = static_cast<int>(ReliefPattern::Count);

/// "bricks", "cobblestones", "tiles"; throws RuntimeError for Count.
std::string_view reliefPatternName(ReliefPattern p);

/// The relief's full depth, in units of the texture's width, that the normals are computed for.
inline constexpr float kReliefNormalDepth = 0.06f;

/// A colour map and a relief map of the same square size, both RGBA8, both seamlessly tileable.
/// Pixel (x, y) (y = row index in memory order) is texture coordinate u = (x + 0.5) / size,
/// v = (y + 0.5) / size (rows run along +v). colour: sRGB colour, alpha 255.
/// relief: rgb = tangent-space unit normal n * 0.5 + 0.5 with x along +u, y along +v, z out of
/// the surface; a = depth d in [0, 1] * 255 (0 = the outer surface, 255 = the deepest point).
/// The normal is the normal of the surface z = -d(u, v) * kReliefNormalDepth (u, v in texture
/// widths), i.e. n = normalize(kReliefNormalDepth * dd/du, kReliefNormalDepth * dd/dv, 1).
struct ReliefMaps {
    Image color;
    Image relief;
};

/// size: a power of two in [16, 2048] (RuntimeError otherwise). Features are laid out in
/// texture space (one texture is about 1 m of wall or paving), so a smaller size looks like a
/// downscaled larger one. The depth is computed in float, the normals from its wrapped central
/// differences, and both are then quantised to 8 bits. The same seed gives the same maps.
ReliefMaps makeReliefMaps(ReliefPattern pattern, int size, std::uint32_t seed);

/// Loads dir/color.png (any colour image) and dir/relief.png (RGBA: normal in rgb, depth in a),
/// via pfx::loadImage. Throws pfx::UsageError naming the file for: a missing directory, a missing
/// file, a file that is not an image, and colour and relief images of different sizes (the
/// message says both sizes). Images need not be square or powers of two. Both are returned as
/// RGBA8 as stored (the colour map's alpha is 255 where the file has none); a relief.png
/// without an alpha channel (no depth) is refused with a UsageError as well.
ReliefMaps loadReliefMaps(const std::filesystem::path& dir);

} // namespace pfx
