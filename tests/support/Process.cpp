#include "Process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

extern char** environ;

namespace pfx::test {
namespace {

/// An open, already unlinked file holding `text`, positioned at its start; -1 on failure.
int temporaryInput(const std::string& text, std::string& error) {
    std::string tmpl = (std::filesystem::temp_directory_path() / "parkfx-input-XXXXXX").string();
    const int fd = mkstemp(tmpl.data());
    if (fd < 0) {
        error = std::string("cannot create a temporary file: ") + std::strerror(errno);
        return -1;
    }
    unlink(tmpl.c_str());
    for (std::size_t done = 0; done < text.size();) {
        const ssize_t n = write(fd, text.data() + done, text.size() - done);
        if (n <= 0) {
            error = std::string("cannot write a temporary file: ") + std::strerror(errno);
            close(fd);
            return -1;
        }
        done += static_cast<std::size_t>(n);
    }
    lseek(fd, 0, SEEK_SET);
    return fd;
}

} // namespace

ProcessResult runProcess(const std::vector<std::string>& args,
                         const std::optional<std::string>& input) {
    ProcessResult r;
    for (const std::string& a : args) {
        r.command += (r.command.empty() ? "" : " ") + a;
    }
    int in = -1;
    if (input) {
        in = temporaryInput(*input, r.output);
        if (in < 0) {
            return r;
        }
    }
    int out[2];
    if (pipe(out) != 0) {
        r.output = std::string("pipe failed: ") + std::strerror(errno);
        if (in >= 0) {
            close(in);
        }
        return r;
    }
    std::vector<std::string> copy = args;
    std::vector<char*> argv;
    for (std::string& a : copy) {
        argv.push_back(a.data());
    }
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    if (in >= 0) {
        posix_spawn_file_actions_adddup2(&actions, in, 0);
    }
    posix_spawn_file_actions_adddup2(&actions, out[1], 1);
    posix_spawn_file_actions_adddup2(&actions, out[1], 2);
    posix_spawn_file_actions_addclose(&actions, out[0]);
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(out[1]);
    if (in >= 0) {
        close(in);
    }
    if (spawned != 0) {
        close(out[0]);
        r.output = "cannot run '" + args[0] + "': " + std::strerror(spawned);
        return r;
    }
    char buf[4096];
    for (ssize_t n; (n = read(out[0], buf, sizeof(buf))) != 0;) {
        if (n < 0) {
            if (errno == EINTR) {
                continue;
            }
            break;
        }
        r.output.append(buf, static_cast<std::size_t>(n));
    }
    close(out[0]);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (WIFSIGNALED(status)) {
        r.signaled = true;
        r.exitCode = 128 + WTERMSIG(status);
    } else {
        r.exitCode = WEXITSTATUS(status);
    }
    return r;
}

std::ostream& operator<<(std::ostream& os, const ProcessResult& r) {
    os << "$ " << r.command << "\n" << r.output;
    if (r.signaled) {
        os << "[killed by signal " << r.exitCode - 128 << "]\n";
    } else {
        os << "[exit " << r.exitCode << "]\n";
    }
    return os;
}

} // namespace pfx::test
