#pragma once
/// The textures and maps parkfx makes on the CPU, through an TextureCache (core/TextureCache.h):
/// read from it where it holds them, else made and stored. Each gives the bytes its maker
/// (scene/ProceduralTextures.h, TonalArtMaps.h, ReliefMaps.h) gives; a null cache makes them.
/// Safe to call from several threads at once.

#include "core/TextureCache.h"
#include "scene/ProceduralTextures.h"
#include "scene/ReliefMaps.h"
#include "scene/TonalArtMaps.h"

#include <cstdint>

namespace pfx {

Image cachedSurfaceTexture(TextureCache* cache, Surface surface, int size, std::uint32_t seed);
TonalArtMap cachedTonalArtMap(TextureCache* cache, int size, std::uint32_t seed);
ReliefMaps cachedReliefMaps(TextureCache* cache, ReliefPattern pattern, int size,
                            std::uint32_t seed);

} // namespace pfx
