#pragma once
/// Paths and UTF-8 text. parkfx's text (the command line, presets, JSON, messages) is
/// UTF-8 on every platform; std::filesystem::path made from a plain std::string converts
/// it with the system's narrow encoding, which on Windows is not UTF-8 for paths. Paths
/// from the user's text are made with pathFromUtf8 and shown with utf8, which give the
/// same result on Linux as the plain conversions.

#include <filesystem>
#include <string>
#include <string_view>

namespace pfx {

/// The path named by UTF-8 `text`.
std::filesystem::path pathFromUtf8(std::string_view text);
/// `path` as UTF-8 text.
std::string utf8(const std::filesystem::path& path);

} // namespace pfx
