#pragma once
/// Moving pictures through ffmpeg, run as a child process that reads raw RGBA frames on
/// its standard input: an animated WebP (.webp), a GIF (.gif) or an H.264 video (.mp4),
/// chosen by the file name. Nothing is written under the name until ffmpeg has finished
/// without an error: it writes to a new "NAME.part-XXXXXX", renamed at the end, removed
/// on a failure (and by the destructor, which also stops ffmpeg).

#include "core/Image.h"
#include "core/Params.h"

#include <filesystem>
#include <string>
#include <vector>

namespace pfx::cli {

/// The formats by extension, for messages: ".webp (animated WebP), .gif, .mp4 (H.264)".
std::string videoFormats();
/// Throws UsageError (exit 2) unless `path` names one of them; for .mp4 the size must be
/// even in both sides (H.264's 4:2:0 colour).
void checkVideoName(const std::filesystem::path& path, Size2 size, const std::string& what);

/// A GIF's palette is made from the whole clip, so ffmpeg holds every frame until the end:
/// throws UsageError for a .gif whose frames take more than 512 MiB.
void checkVideoLength(const std::filesystem::path& path, Size2 size, int frames);

/// What ffmpeg is told after its input for `path`'s format (codec, filters, muxer); null
/// for a name checkVideoName refuses.
const std::vector<std::string>* ffmpegOutputArguments(const std::filesystem::path& path);

/// ffmpeg's path on PATH; throws RuntimeError (exit 1) saying how to install it.
std::string findFfmpeg();

class VideoEncoder {
public:
    /// Starts ffmpeg for `path` (checked by checkVideoName) at `size` and `fps`.
    VideoEncoder(const std::filesystem::path& path, Size2 size, int fps);
    ~VideoEncoder();
    VideoEncoder(const VideoEncoder&) = delete;
    VideoEncoder& operator=(const VideoEncoder&) = delete;

    /// One frame: RGBA, `size`, top row first (as Renderer::readOutput gives it).
    void write(const Image& frame);
    /// Ends the input, waits for ffmpeg, and puts the file under its name; throws
    /// RuntimeError with ffmpeg's own message when it failed.
    void finish();

private:
    /// ffmpeg's messages so far (its standard error went to a temporary file).
    std::string messages() const;
    void stop();

    std::filesystem::path m_path;
    std::filesystem::path m_part;
    std::filesystem::path m_log;
    Size2 m_size;
    int m_pid = -1;
    int m_input = -1;
    bool m_finished = false;
};

} // namespace pfx::cli
