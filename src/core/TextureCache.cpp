#include "core/TextureCache.h"

#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

namespace pfx {
namespace {

// The payload: the number of images, then each one's width, height and channels (32 bits
// each) and its pixels.
void put32(std::string& out, std::uint32_t v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

std::string pack(const std::vector<Image>& images) {
    std::size_t bytes = 4;
    for (const Image& image : images) {
        bytes += 12 + image.pixels.size();
    }
    std::string out;
    out.reserve(bytes);
    put32(out, static_cast<std::uint32_t>(images.size()));
    for (const Image& image : images) {
        put32(out, static_cast<std::uint32_t>(image.width));
        put32(out, static_cast<std::uint32_t>(image.height));
        put32(out, static_cast<std::uint32_t>(image.channels));
        out.append(reinterpret_cast<const char*>(image.pixels.data()), image.pixels.size());
    }
    return out;
}

/// The images of `payload` when it holds exactly `shapes`; empty otherwise.
std::vector<Image> unpack(std::string_view payload,
                          const std::vector<TextureCache::Shape>& shapes) {
    std::size_t at = 0;
    const auto get32 = [&](std::uint32_t& v) {
        if (payload.size() - at < sizeof v) {
            return false;
        }
        std::memcpy(&v, payload.data() + at, sizeof v);
        at += sizeof v;
        return true;
    };
    std::uint32_t count = 0;
    if (!get32(count) || count != shapes.size()) {
        return {};
    }
    std::vector<Image> images;
    images.reserve(shapes.size());
    for (const TextureCache::Shape& shape : shapes) {
        std::uint32_t w = 0;
        std::uint32_t h = 0;
        std::uint32_t c = 0;
        if (!get32(w) || !get32(h) || !get32(c) ||
            TextureCache::Shape{static_cast<int>(w), static_cast<int>(h), static_cast<int>(c)} !=
                shape) {
            return {};
        }
        Image image(shape.width, shape.height, shape.channels);
        if (payload.size() - at < image.pixels.size()) {
            return {};
        }
        std::memcpy(image.pixels.data(), payload.data() + at, image.pixels.size());
        at += image.pixels.size();
        images.push_back(std::move(image));
    }
    return at == payload.size() ? images : std::vector<Image>{};
}

} // namespace

TextureCache::TextureCache(std::filesystem::path dir, std::uint64_t build)
    : FileCache(std::move(dir), {'P', 'A', 'R', 'K', 'F', 'X', 'T', 'X'},
                "parkfx build " + std::to_string(build),
                {"made", "of another build", "of the wrong shape"}) {}

std::vector<Image> TextureCache::get(std::string_view key, const std::vector<Shape>& shapes,
                                     const std::function<std::vector<Image>()>& make) {
    if (const std::optional<Entry> entry = load(key, 0)) {
        std::vector<Image> images = unpack(entry->payload, shapes);
        if (!images.empty()) {
            return images;
        }
        refused();
    }
    std::vector<Image> images = make();
    store(key, 0, 0, pack(images));
    return images;
}

std::uint64_t programBuild(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        return 0;
    }
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return in.bad() || bytes.empty() ? 0 : checksum64(bytes);
}

} // namespace pfx
