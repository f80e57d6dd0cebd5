#include "core/Image.h"

#include "core/Error.h"
#include "core/Paths.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <utility>

namespace pfx {
namespace {

/// The width and height a PNG's IHDR declares, read from its first 24 bytes; {0, 0} if
/// `f` is not a PNG. stb refuses images over 2^30 bytes with "too large" but reports the
/// last format it tried ("unknown image type"), so huge PNGs are named by their size here.
std::pair<long long, long long> pngSize(std::FILE* f) {
    unsigned char head[24] = {};
    const std::size_t got = std::fread(head, 1, sizeof(head), f);
    std::rewind(f);
    static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (got < sizeof(head) || std::memcmp(head, kSignature, 8) != 0 ||
        std::memcmp(head + 12, "IHDR", 4) != 0) {
        return {0, 0};
    }
    const auto big = [&](int at) {
        return (static_cast<long long>(head[at]) << 24) | (head[at + 1] << 16) |
               (head[at + 2] << 8) | head[at + 3];
    };
    return {big(16), big(20)};
}

void checkImageSize(long long w, long long h, const std::string& what, const std::string& name) {
    if (w <= 0 || h <= 0 || w > kMaxImageSide || h > kMaxImageSide) {
        throw UsageError(what + " '" + name + "' is " + std::to_string(w) + "x" +
                         std::to_string(h) + "; images up to " + std::to_string(kMaxImageSide) +
                         "x" + std::to_string(kMaxImageSide) + " are accepted");
    }
    if (w * h > kMaxImagePixels) { // the decoder would hold gigabytes before it failed
        throw UsageError(what + " '" + name + "' is " + std::to_string(w) + "x" +
                         std::to_string(h) + " (" + std::to_string(w * h) +
                         " pixels); images of up to " + std::to_string(kMaxImagePixels) +
                         " pixels (8192x8192) are accepted");
    }
}

} // namespace

Image loadImage(const std::filesystem::path& path, int channels, const std::string& what) {
    const std::string name = utf8(path);
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
        throw UsageError(what + " '" + name + "' does not exist");
    }
    if (std::filesystem::is_directory(path, ec)) {
        throw UsageError(what + " '" + name + "' is a directory, not an image file");
    }
    const auto bytes = std::filesystem::file_size(path, ec);
    if (ec) {
        throw UsageError(what + " '" + name + "' cannot be read: " + ec.message());
    }
    if (bytes == 0) {
        throw UsageError(what + " '" + name + "' is empty");
    }
    std::FILE* f = std::fopen(name.c_str(), "rb");
    if (f == nullptr) {
        throw UsageError(what + " '" + name + "' cannot be opened: " + std::strerror(errno));
    }
    int w = 0;
    int h = 0;
    int n = 0;
    try {
        const auto [pw, ph] = pngSize(f);
        if (pw != 0 || ph != 0) {
            checkImageSize(pw, ph, what, name);
        }
        if (stbi_info_from_file(f, &w, &h, &n) == 0) {
            throw UsageError(
                what + " '" + name +
                "' is not a readable image (PNG, JPEG, BMP or TGA): " + stbi_failure_reason());
        }
        checkImageSize(w, h, what, name);
    } catch (const UsageError&) {
        std::fclose(f);
        throw;
    }
    std::unique_ptr<stbi_uc, void (*)(void*)> data(stbi_load_from_file(f, &w, &h, &n, channels),
                                                   stbi_image_free);
    std::fclose(f);
    if (!data) {
        throw UsageError(what + " '" + name + "' could not be decoded (truncated or corrupt?): " +
                         stbi_failure_reason());
    }
    Image img(w, h, channels);
    std::memcpy(img.pixels.data(), data.get(), img.pixels.size());
    return img;
}

Image decodeImage(const std::string& bytes, int channels, const std::string& what) {
    const auto* begin = reinterpret_cast<const stbi_uc*>(bytes.data());
    const int length = static_cast<int>(bytes.size());
    int w = 0;
    int h = 0;
    int n = 0;
    if (bytes.empty() || stbi_info_from_memory(begin, length, &w, &h, &n) == 0 || w <= 0 ||
        h <= 0 || w > kMaxImageSide || h > kMaxImageSide) {
        throw RuntimeError("internal error: the built-in " + what + " is not a readable image");
    }
    std::unique_ptr<stbi_uc, void (*)(void*)> data(
        stbi_load_from_memory(begin, length, &w, &h, &n, channels), stbi_image_free);
    if (!data) {
        throw RuntimeError("internal error: the built-in " + what + " could not be decoded");
    }
    Image img(w, h, channels);
    std::memcpy(img.pixels.data(), data.get(), img.pixels.size());
    return img;
}

void ensureParentDirectory(const std::filesystem::path& path) {
    const auto parent = path.parent_path();
    if (parent.empty()) {
        return;
    }
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    if (ec || !std::filesystem::is_directory(parent)) {
        throw UsageError("cannot create directory '" + utf8(parent) + "' for '" + utf8(path) +
                         "': " + (ec ? ec.message() : "not a directory"));
    }
}

void checkWritable(const std::filesystem::path& path, const std::string& what) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        throw UsageError(what + " '" + utf8(path) + "' is a directory");
    }
    ensureParentDirectory(path);
    const bool existed = std::filesystem::exists(path, ec);
    {
        std::ofstream probe(path, std::ios::app | std::ios::binary);
        if (!probe) {
            throw UsageError(what + " '" + utf8(path) +
                             "' cannot be written: " + std::strerror(errno));
        }
    }
    if (!existed) {
        std::filesystem::remove(path, ec);
    }
}

void writeFile(const std::filesystem::path& path, std::string_view bytes, const std::string& what) {
    ensureParentDirectory(path);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) {
        throw UsageError(what + " '" + utf8(path) + "' cannot be written: " + std::strerror(errno));
    }
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close(); // the last of the data reaches the disk here, or fails
    if (out.fail()) {
        const std::string reason = std::strerror(errno);
        std::error_code ec;
        if (std::filesystem::is_regular_file(path, ec)) {
            std::filesystem::remove(path, ec); // no file that looks complete
        }
        throw RuntimeError("writing " + what + " '" + utf8(path) + "' failed: " + reason + " (" +
                           std::to_string(bytes.size()) +
                           " bytes; is the disk full?); no file was left");
    }
}

void checkPngName(const std::filesystem::path& path, const std::string& what) {
    std::string ext = utf8(path.extension());
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext != ".png") {
        throw UsageError(what + " '" + utf8(path) +
                         "': parkfx writes PNG images only; give the name the .png extension");
    }
}

void savePng(const std::filesystem::path& path, const Image& image) {
    std::string bytes;
    const auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                                   static_cast<std::size_t>(size));
    };
    if (stbi_write_png_to_func(append, &bytes, image.width, image.height, image.channels,
                               image.pixels.data(), image.width * image.channels) == 0) {
        throw RuntimeError("cannot encode the PNG for '" + utf8(path) + "'");
    }
    writeFile(path, bytes, "PNG");
}

void savePfm(const std::filesystem::path& path, const ImageF& image) {
    if (image.channels != 1 && image.channels != 3) {
        throw RuntimeError("internal error: PFM needs 1 or 3 channels");
    }
    // Negative scale: little endian. PFM stores the bottom row first.
    std::string bytes = std::string(image.channels == 3 ? "PF" : "Pf") + "\n" +
                        std::to_string(image.width) + " " + std::to_string(image.height) +
                        "\n-1.0\n";
    const std::size_t row = std::size_t(image.width) * image.channels;
    for (int y = image.height - 1; y >= 0; --y) {
        bytes.append(reinterpret_cast<const char*>(&image.pixels[std::size_t(y) * row]),
                     row * sizeof(float));
    }
    writeFile(path, bytes, "PFM");
}

namespace {
template <class Img> void flip(Img& image) {
    const std::size_t row = std::size_t(image.width) * image.channels;
    for (int y = 0; y < image.height / 2; ++y) {
        std::swap_ranges(image.pixels.begin() + std::ptrdiff_t(y * row),
                         image.pixels.begin() + std::ptrdiff_t((y + 1) * row),
                         image.pixels.begin() + std::ptrdiff_t((image.height - 1 - y) * row));
    }
}
} // namespace

void flipRows(Image& image) {
    flip(image);
}
void flipRows(ImageF& image) {
    flip(image);
}

} // namespace pfx
