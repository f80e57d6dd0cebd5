// common/System.h on Linux (and in the browser, which has only the cache path's getenv).

#include "common/System.h"

#include <cstdlib>
#include <fstream>
#include <system_error>
#include <unistd.h>

namespace pfx::app {

void startProcess(bool) {}

std::filesystem::path userCacheDir() {
    if (const char* dir = std::getenv("XDG_CACHE_HOME"); dir != nullptr && *dir != '\0') {
        return std::filesystem::path(dir) / "parkfx";
    }
    if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
        return std::filesystem::path(home) / ".cache" / "parkfx";
    }
    return {};
}

std::filesystem::path programFile() {
#if defined(__EMSCRIPTEN__)
    return {};
#else
    std::error_code ec;
    std::filesystem::path file = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::filesystem::path() : file;
#endif
}

std::filesystem::path screenshotDir() {
    return "screenshots";
}

std::string missingDisplay() {
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((display == nullptr || *display == '\0') && (wayland == nullptr || *wayland == '\0')) {
        return "no display (DISPLAY is not set)";
    }
    return {};
}

std::string uiFontFile() {
    return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
}

double residentMiB() {
    std::ifstream in("/proc/self/statm");
    long long pages = 0;
    long long resident = 0;
    if (!(in >> pages >> resident)) {
        return 0.0;
    }
    return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) /
           (1024.0 * 1024.0);
}

bool stderrIsTerminal() {
    return ::isatty(STDERR_FILENO) == 1;
}

} // namespace pfx::app
