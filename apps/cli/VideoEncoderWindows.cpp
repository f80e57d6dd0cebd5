// record on Windows: not there yet (docs/windows.md). findFfmpeg, which record calls
// before any work, says so with exit 1; the encoder itself is never made.

#include "cli/VideoEncoder.h"

#include "core/Error.h"

namespace pfx::cli {

std::string findFfmpeg() {
    throw RuntimeError("record is not available in the Windows build of parkfx (it has no "
                       "ffmpeg pipe yet): record on Linux, or render stills with 'parkfx "
                       "render'");
}

VideoEncoder::VideoEncoder(const std::filesystem::path& path, Size2 size, int)
    : m_path(path), m_size(size) {
    (void)findFfmpeg();
}

VideoEncoder::~VideoEncoder() = default;

void VideoEncoder::write(const Image&) {}

void VideoEncoder::finish() {}

} // namespace pfx::cli
