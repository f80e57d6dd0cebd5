#pragma once
/// Tonal art maps for pencil hatching (Praun, Hoppe, Webb, Finkelstein, "Real-Time Hatching",
/// SIGGRAPH 2001): six greyscale hatching tones of ever denser strokes, each with a full mip
/// chain whose levels are drawn with strokes (not downsampled), the strokes the same width in
/// pixels on every level, so that a tone keeps its darkness and its line quality under
/// minification. Made procedurally or loaded from image files.

#include "core/Image.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace pfx {

/// The number of hatching tones in a tonal art map.
inline constexpr int kHatchTones = 6;

/// levels[l][t]: tone t (0 = lightest, 5 = darkest) at mip level l, a 1-channel Image
/// (pfx::Image with channels = 1) of side size >> l; 255 = white paper, 0 = graphite.
/// levels.size() = log2(size) + 1 (down to 1 x 1). All levels tile seamlessly (wrap).
///
/// Pixel (x, y) (y = row index in memory order, top row first as pfx::Image stores it) is
/// texture coordinate u = (x + 0.5) / side, v = (y + 0.5) / side. The first hatching direction
/// runs along rows (+u, "horizontal"); the cross-hatching of the darker tones runs along
/// columns (+v) and, in the darkest tone, also diagonally.
///
/// The tones nest: at every level each pixel of tone t + 1 is at most as bright as the same
/// pixel of tone t (tone t + 1 is tone t with strokes added). Across levels, a stroke drawn on a
/// coarse level is drawn on every finer level too, at the same place and length in texture
/// space and with the same width in pixels. Levels of at least 8 x 8 pixels are drawn; the
/// smaller ones (4 x 4, 2 x 2, 1 x 1) are box-filtered from the 8 x 8 level in linear light.
///
/// The values are sRGB-encoded (the GL samples the maps as sRGB textures), and every tone
/// and level is measured in linear light: the GL filters the texture there and the eye
/// averages unresolved strokes there, so a tone matched that way looks the same near and far.
struct TonalArtMap {
    int size = 0;
    std::vector<std::array<Image, kHatchTones>> levels;
};

/// Mean darkness in linear light (1 - the mean of the decoded values) each generated tone is
/// drawn to, on every drawn level.
/// (The stored values of level 0 average about 0.10, 0.22, 0.36, 0.50, 0.64 and 0.80 of black.)
inline constexpr std::array<float, kHatchTones> kHatchToneDarkness = {0.16f,  0.34f, 0.535f,
                                                                      0.695f, 0.83f, 0.94f};

/// Draws a tonal art map of side `size`: a power of two in [32, 1024], else RuntimeError
/// ("internal error: ..."). Each tone's strokes are added greedily (the best of a few random
/// candidates, the one that falls most on paper) until each level's mean darkness reaches
/// kHatchToneDarkness[t], coarsest level first. Deterministic per seed (same seed, same bytes).
TonalArtMap makeTonalArtMap(int size, std::uint32_t seed);

/// Three tones of one level packed as an RGB image (channels = 3): r = tone first,
/// g = first + 1, b = first + 2. first must be 0 or 3, and level in [0, levels.size())
/// (RuntimeError otherwise).
Image packTones(const TonalArtMap& map, int level, int first);

/// Loads dir/tone1.png .. dir/tone6.png (tone1 = lightest), any format pfx::loadImage reads,
/// converted to grey (1 channel). Only level 0 is filled (levels.size() == 1); the GPU makes the
/// mips. Throws UsageError naming the file for: a missing directory (the message says which
/// files it should hold), a missing file, a non-image file (loadImage's own message), sizes that
/// differ (both sizes in the message) and non-square images. The size need not be a power of
/// two.
TonalArtMap loadTonalArtMap(const std::filesystem::path& dir);

} // namespace pfx
