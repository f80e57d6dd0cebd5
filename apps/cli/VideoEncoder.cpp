// ffmpeg as a child process: raw RGBA frames in on a pipe, the file out under a ".part"
// name, renamed once ffmpeg exits 0.

#include "cli/VideoEncoder.h"

#include "core/Error.h"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <spawn.h>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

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
    std::string ext = path.extension().string();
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
        throw UsageError(what + " '" + path.string() +
                         "' does not end in a format record writes; " +
                         "allowed: " + videoFormats());
    }
    if (std::string(f->extension) == ".mp4" && (size.width % 2 != 0 || size.height % 2 != 0)) {
        throw UsageError(what + " '" + path.string() +
                         "': an .mp4 needs an even width and height, " + "got " +
                         std::to_string(size.width) + "x" + std::to_string(size.height));
    }
}

std::string findFfmpeg() {
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path != nullptr ? path : "");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/ffmpeg";
        if (::access(candidate.c_str(), X_OK) == 0) {
            return candidate;
        }
    }
    throw RuntimeError("record needs ffmpeg to encode " + videoFormats() +
                       ", and there is no ffmpeg on PATH; install it (Debian: apt-get install "
                       "ffmpeg) or render stills with 'parkfx render'");
}

VideoEncoder::VideoEncoder(const std::filesystem::path& path, Size2 size, int fps)
    : m_path(path), m_part(path.string() + ".part"), m_log(path.string() + ".log"), m_size(size) {
    const Format* format = formatOf(path);
    if (format == nullptr) {
        throw RuntimeError("internal error: no video format for '" + path.string() + "'");
    }
    const std::string ffmpeg = findFfmpeg();
    std::vector<std::string> args = {
        ffmpeg,      "-hide_banner",
        "-loglevel", "error",
        "-nostdin",  "-y",
        "-f",        "rawvideo",
        "-pix_fmt",  "rgba",
        "-s",        std::to_string(size.width) + "x" + std::to_string(size.height),
        "-r",        std::to_string(fps),
        "-i",        "pipe:0"};
    args.insert(args.end(), format->args.begin(), format->args.end());
    args.push_back(m_part.string());

    int fds[2];
    if (::pipe(fds) != 0) {
        throw RuntimeError(std::string("cannot make a pipe to ffmpeg: ") + std::strerror(errno));
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[0], 0);
    posix_spawn_file_actions_addclose(&actions, fds[1]);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, m_log.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    std::vector<char*> argv;
    for (std::string& a : args) {
        argv.push_back(a.data());
    }
    argv.push_back(nullptr);
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[0]);
    if (rc != 0) {
        ::close(fds[1]);
        throw RuntimeError("cannot start '" + ffmpeg + "': " + std::strerror(rc));
    }
    m_pid = pid;
    m_input = fds[1];
    // A write to an ffmpeg that has exited must fail with EPIPE, not end parkfx.
    std::signal(SIGPIPE, SIG_IGN);
}

VideoEncoder::~VideoEncoder() {
    if (m_pid > 0) {
        ::kill(m_pid, SIGTERM);
        stop();
        int status = 0;
        ::waitpid(m_pid, &status, 0);
        std::error_code ec;
        std::filesystem::remove(m_part, ec);
        std::filesystem::remove(m_log, ec);
    }
}

void VideoEncoder::stop() {
    if (m_input >= 0) {
        ::close(m_input);
        m_input = -1;
    }
}

std::string VideoEncoder::messages() const {
    std::ifstream in(m_log);
    std::ostringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) {
        s.pop_back();
    }
    return s.empty() ? "(no message)" : s;
}

void VideoEncoder::write(const Image& frame) {
    if (frame.width != m_size.width || frame.height != m_size.height || frame.channels != 4) {
        throw RuntimeError("internal error: a " + std::to_string(frame.width) + "x" +
                           std::to_string(frame.height) + " frame for a " +
                           std::to_string(m_size.width) + "x" + std::to_string(m_size.height) +
                           " video");
    }
    const auto* bytes = reinterpret_cast<const char*>(frame.pixels.data());
    std::size_t left = frame.pixels.size();
    while (left > 0) {
        const ssize_t n = ::write(m_input, bytes, left);
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n <= 0) {
            stop();
            int status = 0;
            ::waitpid(m_pid, &status, 0);
            m_pid = -1;
            const std::string why = messages();
            std::error_code ec;
            std::filesystem::remove(m_part, ec);
            std::filesystem::remove(m_log, ec);
            throw RuntimeError("ffmpeg stopped reading frames for '" + m_path.string() +
                               "': " + why);
        }
        bytes += n;
        left -= static_cast<std::size_t>(n);
    }
}

void VideoEncoder::finish() {
    stop();
    int status = 0;
    while (::waitpid(m_pid, &status, 0) < 0 && errno == EINTR) {
    }
    m_pid = -1;
    const std::string why = messages();
    std::error_code ec;
    std::filesystem::remove(m_log, ec);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        std::filesystem::remove(m_part, ec);
        throw RuntimeError("ffmpeg could not write '" + m_path.string() + "': " + why);
    }
    std::filesystem::rename(m_part, m_path, ec);
    if (ec) {
        std::filesystem::remove(m_part, ec);
        throw RuntimeError("cannot move the finished video to '" + m_path.string() +
                           "': " + ec.message());
    }
}

} // namespace pfx::cli
