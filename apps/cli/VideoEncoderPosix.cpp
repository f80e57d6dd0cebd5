// ffmpeg as a child process (POSIX): raw RGBA frames in on a pipe, the file out under a
// ".part" name, renamed once ffmpeg exits 0.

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
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace pfx::cli {

std::string findFfmpeg() {
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path != nullptr ? path : "");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/ffmpeg";
        std::error_code ec;
        if (std::filesystem::is_regular_file(candidate, ec) &&
            ::access(candidate.c_str(), X_OK) == 0) {
            return candidate;
        }
    }
    throw RuntimeError("record needs ffmpeg to encode " + videoFormats() +
                       ", and there is no ffmpeg on PATH; install it (Debian: apt-get install "
                       "ffmpeg) or render stills with 'parkfx render'");
}

namespace {

/// `fd` moved above the standard descriptors (a parent started with one of them closed
/// gets it back from mkstemp or pipe), close-on-exec; -1 stays -1.
int aboveStandard(int fd) {
    if (fd < 0 || fd > 2) {
        return fd;
    }
    const int moved = ::fcntl(fd, F_DUPFD_CLOEXEC, 3);
    ::close(fd);
    return moved;
}

void waitFor(int pid, int& status) {
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
}

} // namespace

VideoEncoder::VideoEncoder(const std::filesystem::path& path, Size2 size, int fps)
    : m_path(path), m_size(size) {
    const std::vector<std::string>* outputArgs = ffmpegOutputArguments(path);
    if (outputArgs == nullptr) {
        throw RuntimeError("internal error: no video format for '" + path.string() + "'");
    }
    const std::string ffmpeg = findFfmpeg();
    // The clip goes to a new file beside its name (renamed at the end), ffmpeg's messages to
    // a file in the temporary directory: no file of the user's is touched on the way.
    std::string part = path.string() + ".part-XXXXXX";
    const int partFd = ::mkstemp(part.data());
    if (partFd < 0) {
        throw RuntimeError("cannot make a file beside '" + path.string() +
                           "': " + std::strerror(errno));
    }
    // mkstemp makes it 0600; the finished clip gets the usual 0666 less the umask.
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(partFd, 0666 & ~mask);
    ::close(partFd);
    m_part = part;
    std::string log = (std::filesystem::temp_directory_path() / "parkfx-ffmpeg-XXXXXX").string();
    const int logFd = aboveStandard(::mkstemp(log.data()));
    int fds[2] = {-1, -1};
    const bool piped = ::pipe(fds) == 0;
    fds[0] = aboveStandard(fds[0]);
    fds[1] = aboveStandard(fds[1]);
    if (logFd < 0 || !piped || fds[0] < 0 || fds[1] < 0) {
        const int error = errno;
        for (int fd : {logFd, fds[0], fds[1]}) {
            if (fd >= 0) {
                ::close(fd);
            }
        }
        std::error_code ec;
        std::filesystem::remove(m_part, ec);
        if (logFd >= 0) {
            std::filesystem::remove(log, ec);
        }
        throw RuntimeError(std::string("cannot set up ffmpeg's input and messages: ") +
                           std::strerror(error));
    }
    m_log = log;
    std::vector<std::string> args = {
        ffmpeg,      "-hide_banner",
        "-loglevel", "error",
        "-nostdin",  "-y",
        "-f",        "rawvideo",
        "-pix_fmt",  "rgba",
        "-s",        std::to_string(size.width) + "x" + std::to_string(size.height),
        "-r",        std::to_string(fps),
        "-i",        "pipe:0"};
    args.insert(args.end(), outputArgs->begin(), outputArgs->end());
    // "file:" so that a colon in the name is not read as a protocol, a '-' not as an option.
    args.push_back("file:" + m_part.string());

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[0], 0);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, logFd, 2);
    for (int fd : {fds[0], fds[1], logFd}) {
        posix_spawn_file_actions_addclose(&actions, fd);
    }
    // A process group of its own: Ctrl-C reaches parkfx, which stops ffmpeg and cleans up,
    // rather than ffmpeg finishing a file nobody asked for.
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attributes, 0);
    std::vector<char*> argv;
    for (std::string& a : args) {
        argv.push_back(a.data());
    }
    argv.push_back(nullptr);
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, ffmpeg.c_str(), &actions, &attributes, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
    ::close(fds[0]);
    ::close(logFd);
    if (rc != 0) {
        ::close(fds[1]);
        std::error_code ec;
        std::filesystem::remove(m_log, ec);
        std::filesystem::remove(m_part, ec);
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
        waitFor(m_pid, status);
    }
    std::error_code ec;
    if (!m_finished) {
        std::filesystem::remove(m_part, ec);
    }
    if (!m_log.empty()) {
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
            waitFor(m_pid, status);
            m_pid = -1;
            throw RuntimeError("ffmpeg stopped reading frames for '" + m_path.string() +
                               "': " + messages());
        }
        bytes += n;
        left -= static_cast<std::size_t>(n);
    }
}

void VideoEncoder::finish() {
    stop();
    int status = 0;
    waitFor(m_pid, status);
    m_pid = -1;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        throw RuntimeError("ffmpeg could not write '" + m_path.string() + "': " + messages());
    }
    std::error_code ec;
    std::filesystem::rename(m_part, m_path, ec);
    if (ec) {
        throw RuntimeError("cannot move the finished video to '" + m_path.string() +
                           "': " + ec.message());
    }
    m_finished = true;
}

} // namespace pfx::cli
