#include "scene/CachedMaps.h"

#include <string>

namespace pfx {
namespace {

std::string key(std::string_view what, std::string_view name, int size, std::uint32_t seed) {
    return std::string(what) + " " + std::string(name) + " " + std::to_string(size) + " seed " +
           std::to_string(seed);
}

} // namespace

Image cachedSurfaceTexture(TextureCache* cache, Surface surface, int size, std::uint32_t seed) {
    if (cache == nullptr) {
        return makeSurfaceTexture(surface, size, seed);
    }
    std::vector<Image> images =
        cache->get(key("surface", surfaceName(surface), size, seed), {{size, size, 4}},
                   [&] { return std::vector<Image>{makeSurfaceTexture(surface, size, seed)}; });
    return std::move(images[0]);
}

TonalArtMap cachedTonalArtMap(TextureCache* cache, int size, std::uint32_t seed) {
    if (cache == nullptr) {
        return makeTonalArtMap(size, seed);
    }
    // Level by level, tone by tone, down to 1 x 1 (the maker's layout).
    std::vector<TextureCache::Shape> shapes;
    for (int side = size; side >= 1; side /= 2) {
        for (int t = 0; t < kHatchTones; ++t) {
            shapes.push_back({side, side, 1});
        }
    }
    std::vector<Image> images = cache->get(key("tonal-art-map", "pencil", size, seed), shapes, [&] {
        TonalArtMap map = makeTonalArtMap(size, seed);
        std::vector<Image> all;
        for (auto& level : map.levels) {
            for (Image& tone : level) {
                all.push_back(std::move(tone));
            }
        }
        return all;
    });
    TonalArtMap map;
    map.size = size;
    map.levels.resize(images.size() / kHatchTones);
    for (std::size_t i = 0; i < images.size(); ++i) {
        map.levels[i / kHatchTones][i % kHatchTones] = std::move(images[i]);
    }
    return map;
}

ReliefMaps cachedReliefMaps(TextureCache* cache, ReliefPattern pattern, int size,
                            std::uint32_t seed) {
    if (cache == nullptr) {
        return makeReliefMaps(pattern, size, seed);
    }
    std::vector<Image> images =
        cache->get(key("relief", reliefPatternName(pattern), size, seed),
                   {{size, size, 4}, {size, size, 4}}, [&] {
                       ReliefMaps maps = makeReliefMaps(pattern, size, seed);
                       return std::vector<Image>{std::move(maps.color), std::move(maps.relief)};
                   });
    return {std::move(images[0]), std::move(images[1])};
}

} // namespace pfx
