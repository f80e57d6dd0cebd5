// Fuzz target: the image loader (paint.image, relief.maps, hatching.tones), through a file
// as the program reads it. Bad input must end in UsageError; an image that loads must have
// the size it says and no more than the accepted side.

#include "core/Error.h"
#include "core/Image.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                       ("parkfx-fuzz-" + std::to_string(getpid()) + ".img");
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    for (const int channels : {1, 4}) {
        try {
            const pfx::Image img = pfx::loadImage(file, channels, "fuzz image");
            if (img.width <= 0 || img.height <= 0 || img.width > pfx::kMaxImageSide ||
                img.height > pfx::kMaxImageSide ||
                static_cast<long long>(img.width) * img.height > pfx::kMaxImagePixels ||
                img.pixels.size() != std::size_t(img.width) * img.height * channels) {
                __builtin_trap();
            }
        } catch (const pfx::UsageError&) {
        }
    }
    std::error_code ec;
    std::filesystem::remove(file, ec); // nothing left behind in the temporary directory
    return 0;
}
