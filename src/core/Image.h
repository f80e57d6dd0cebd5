#pragma once
/// 8-bit and float images on the CPU, PNG/JPEG reading (stb_image), PNG and
/// PFM writing. Rows are stored top row first (image order); GL read-backs
/// are bottom row first and are flipped with flipRows().

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace pfx {

struct Image {
    int width = 0;
    int height = 0;
    int channels = 4;
    std::vector<std::uint8_t> pixels;

    Image() = default;
    Image(int w, int h, int c) : width(w), height(h), channels(c), pixels(std::size_t(w) * h * c) {}

    std::uint8_t* at(int x, int y) { return &pixels[(std::size_t(y) * width + x) * channels]; }
    const std::uint8_t* at(int x, int y) const {
        return &pixels[(std::size_t(y) * width + x) * channels];
    }
    bool empty() const { return pixels.empty(); }
};

struct ImageF {
    int width = 0;
    int height = 0;
    int channels = 1;
    std::vector<float> pixels;

    ImageF() = default;
    ImageF(int w, int h, int c)
        : width(w), height(h), channels(c), pixels(std::size_t(w) * h * c) {}
    float* at(int x, int y) { return &pixels[(std::size_t(y) * width + x) * channels]; }
    const float* at(int x, int y) const { return &pixels[(std::size_t(y) * width + x) * channels]; }
};

/// Largest side accepted when loading an image file.
inline constexpr int kMaxImageSide = 16384;
/// Most pixels accepted when loading an image file (8192 x 8192): the decoder's buffer and
/// the image of a larger one take gigabytes, which a file of a few bytes can ask for.
inline constexpr long long kMaxImagePixels = 8192LL * 8192LL;

/// Reads a PNG/JPEG/BMP/TGA file as `channels` channels (1..4). Throws
/// UsageError naming the file and the reason for missing, unreadable, empty,
/// truncated or oversized files. `what` names the role ("paint image").
Image loadImage(const std::filesystem::path& path, int channels, const std::string& what);

/// Decodes an image built into the program (bytes of a PNG); RuntimeError if it is broken.
Image decodeImage(const std::string& bytes, int channels, const std::string& what);

/// Writes a PNG (writeFile: UsageError when the path cannot be opened, RuntimeError when
/// the write fails part way).
void savePng(const std::filesystem::path& path, const Image& image);
/// Writes a PFM (portable float map, 1 or 3 channels, bottom row first as the format says).
void savePfm(const std::filesystem::path& path, const ImageF& image);
/// Writes `bytes` to `path` to their end: UsageError naming `what` when the file cannot be
/// opened (a bad path), RuntimeError when a write or the close fails (a full disk), in which
/// case no partial file is left behind.
void writeFile(const std::filesystem::path& path, std::string_view bytes, const std::string& what);
/// Refuses (UsageError) an output name that does not end in .png: parkfx writes PNG only.
void checkPngName(const std::filesystem::path& path, const std::string& what);

void flipRows(Image& image);
void flipRows(ImageF& image);

/// Creates the parent directories of `path`; throws UsageError if impossible.
void ensureParentDirectory(const std::filesystem::path& path);

/// Checks, before any work is done, that `path` can be written (creating its
/// directories); throws UsageError naming the path. Leaves no file behind.
void checkWritable(const std::filesystem::path& path, const std::string& what);

} // namespace pfx
