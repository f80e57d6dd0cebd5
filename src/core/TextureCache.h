#pragma once
/// parkfx's cache of the images it makes on the CPU at start-up (the park's surfaces, the
/// tonal art map, the relief maps: scene/CachedMaps.h), so that a start after the first
/// reads them instead of drawing them again.
///
/// A FileCache (core/FileCache.h): an entry a set of images, keyed by what was made and its
/// parameters ("surface grass 1024 seed 20160127"), made by one build of parkfx (the
/// identity is a hash of the running program's file: any other build, whose generators may
/// differ, makes its own). An entry whose images have not the shapes its user asks for is
/// refused and made again. The cache never changes what is drawn: the images are the bytes
/// the generator made.

#include "core/FileCache.h"
#include "core/Image.h"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string_view>
#include <vector>

namespace pfx {

class TextureCache : public FileCache {
public:
    /// `build` identifies the running program (a hash of its file).
    TextureCache(std::filesystem::path dir, std::uint64_t build);

    struct Shape {
        int width;
        int height;
        int channels;
        bool operator==(const Shape&) const = default;
    };
    /// The images stored under `key` when they have the shapes `shapes` lists, in order;
    /// else the images `make` returns (of those shapes), stored under `key`.
    std::vector<Image> get(std::string_view key, const std::vector<Shape>& shapes,
                           const std::function<std::vector<Image>()>& make);
};

/// The identity of the program in `file` for TextureCache (a checksum of its bytes); 0 when it
/// cannot be read.
std::uint64_t programBuild(const std::filesystem::path& file);

} // namespace pfx
