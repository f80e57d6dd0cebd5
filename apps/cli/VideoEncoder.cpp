// The formats record writes and the checks of their names (the child process that runs
// ffmpeg is the platform's: cli/VideoEncoderPosix.cpp, cli/VideoEncoderWindows.cpp).

#include "cli/VideoEncoder.h"

#include "core/Error.h"
#include "core/Paths.h"

#include <cctype>

namespace pfx::cli {
namespace {

struct Format {
    const char* extension;
    std::vector<std::string> args; ///< after the input: codec, filters, muxer
};

const std::vector<Format>& formats() {
    static const std::vector<Format> f = {
        {".webp",
         {"-c:v", "libwebp_anim", "-pix_fmt", "yuv420p", "-lossless", "0", "-quality", "70",
          "-compression_level", "5", "-loop", "0", "-f", "webp"}},
        {".gif",
         {"-vf", "split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse=dither=bayer",
          "-loop", "0", "-f", "gif"}},
        {".mp4",
         {"-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "23", "-movflags", "+faststart", "-f",
          "mp4"}},
    };
    return f;
}

const Format* formatOf(const std::filesystem::path& path) {
    std::string ext = utf8(path.extension());
    for (char& c : ext) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    for (const Format& f : formats()) {
        if (ext == f.extension) {
            return &f;
        }
    }
    return nullptr;
}

} // namespace

std::string videoFormats() {
    return ".webp (animated WebP), .gif, .mp4 (H.264)";
}

void checkVideoName(const std::filesystem::path& path, Size2 size, const std::string& what) {
    const Format* f = formatOf(path);
    if (f == nullptr) {
        throw UsageError(what + " '" + utf8(path) + "' does not end in a format record writes; " +
                         "allowed: " + videoFormats());
    }
    if (std::string(f->extension) == ".mp4" && (size.width % 2 != 0 || size.height % 2 != 0)) {
        throw UsageError(what + " '" + utf8(path) + "': an .mp4 needs an even width and height, " +
                         "got " + std::to_string(size.width) + "x" + std::to_string(size.height));
    }
}

void checkVideoLength(const std::filesystem::path& path, Size2 size, int frames) {
    constexpr double kMaxGifBytes = 512.0 * 1024.0 * 1024.0;
    const Format* f = formatOf(path);
    const double bytes = 4.0 * size.width * size.height * frames;
    if (f != nullptr && std::string(f->extension) == ".gif" && bytes > kMaxGifBytes) {
        throw UsageError("a .gif's palette is made from the whole clip, so ffmpeg holds every "
                         "frame until the end: " +
                         std::to_string(frames) + " frames of " + std::to_string(size.width) + "x" +
                         std::to_string(size.height) + " take " +
                         std::to_string(static_cast<long long>(bytes / (1024.0 * 1024.0))) +
                         " MiB, more than 512 MiB; record fewer or smaller frames, or write "
                         ".webp or .mp4");
    }
}

const std::vector<std::string>* ffmpegOutputArguments(const std::filesystem::path& path) {
    const Format* f = formatOf(path);
    return f != nullptr ? &f->args : nullptr;
}

} // namespace pfx::cli
