// common/System.h on Windows. The program's manifest (apps/parkfx/parkfx.manifest) makes
// UTF-8 its code page: its arguments arrive as UTF-8 and the C library's file names are
// UTF-8, as on Linux.

#include "common/System.h"

#include <windows.h>

#include <io.h>
#include <psapi.h>

#include <cstdio>
#include <cstdlib>
#include <cwchar>
#include <string>

namespace pfx::app {

void startProcess(bool viewer) {
    SetConsoleOutputCP(CP_UTF8);
    // A double-click gives a console program a console of its own: the viewer needs none.
    DWORD processes[2];
    if (viewer && GetConsoleProcessList(processes, 2) == 1) {
        FreeConsole();
    }
}

std::filesystem::path userCacheDir() {
    const wchar_t* dir = _wgetenv(L"LOCALAPPDATA");
    if (dir == nullptr || *dir == L'\0') {
        return {};
    }
    return std::filesystem::path(dir) / L"parkfx";
}

std::filesystem::path programFile() {
    std::wstring name(MAX_PATH, L'\0');
    for (;;) {
        const DWORD n = GetModuleFileNameW(nullptr, name.data(), static_cast<DWORD>(name.size()));
        if (n == 0) {
            return {};
        }
        if (n < name.size()) {
            name.resize(n);
            return std::filesystem::path(name);
        }
        name.resize(name.size() * 2); // cut short: a longer path
    }
}

std::filesystem::path screenshotDir() {
    const std::filesystem::path cache = userCacheDir();
    return cache.empty() ? std::filesystem::path(L"screenshots") : cache / L"screenshots";
}

std::string missingDisplay() {
    return {};
}

std::string uiFontFile() {
    const char* windows = std::getenv("SystemRoot");
    return std::string(windows != nullptr ? windows : "C:\\Windows") + "\\Fonts\\segoeui.ttf";
}

double residentMiB() {
    PROCESS_MEMORY_COUNTERS counters{};
    if (GetProcessMemoryInfo(GetCurrentProcess(), &counters, sizeof(counters)) == 0) {
        return 0.0;
    }
    return static_cast<double>(counters.WorkingSetSize) / (1024.0 * 1024.0);
}

bool stderrIsTerminal() {
    return _isatty(_fileno(stderr)) != 0;
}

} // namespace pfx::app
