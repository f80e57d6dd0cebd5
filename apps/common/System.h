#pragma once
/// What the program asks of the operating system, one file per platform, chosen when it
/// is linked: common/SystemPosix.cpp on Linux (and in the browser), common/SystemWindows.cpp
/// on Windows. Nothing else in apps/ or src/ knows which system it runs on.

#include <filesystem>
#include <string>

namespace pfx::app {

/// Called first in main(): on Windows the console's output becomes UTF-8, and a console
/// window that only this program uses (a double-click on parkfx.exe opened it) is closed
/// when `viewer` starts the viewer; nothing on Linux.
void startProcess(bool viewer);

/// parkfx's folder in the user's cache: $XDG_CACHE_HOME/parkfx, else ~/.cache/parkfx on
/// Linux; %LOCALAPPDATA%\parkfx on Windows. Empty where none can be found.
std::filesystem::path userCacheDir();

/// The file of the running program (its checksum tells one build's cached textures from
/// another's); empty where it cannot be found, and in the browser, which keeps no cache.
std::filesystem::path programFile();

/// Where the viewer's screenshot key saves: screenshots/ under the working directory on
/// Linux; %LOCALAPPDATA%\parkfx\screenshots on Windows (a double-clicked program's working
/// directory may not be writable).
std::filesystem::path screenshotDir();

/// Why no window can open, known before trying: on Linux when neither DISPLAY nor
/// WAYLAND_DISPLAY is set; empty where a window may open.
std::string missingDisplay();

/// The TrueType font the viewer's panel uses: DejaVu Sans on Linux, Segoe UI on Windows
/// (UTF-8; a missing file gives ImGui's own font).
std::string uiFontFile();

/// Resident memory of this process in MiB, 0 where the system does not say.
double residentMiB();

/// Whether standard error is a terminal (progress bars are drawn only there).
bool stderrIsTerminal();

} // namespace pfx::app
