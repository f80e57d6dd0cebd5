#pragma once
/// Numbers as text, alike on every standard library: the shortest text that reads
/// back as the same float, and strict parsing (the whole text, no leading space or
/// '+', no hexadecimal, no locale). std::to_chars and std::from_chars do both where
/// the library has them for floating point; the browser's does not yet, and gets a
/// strtod-based reading and a %g search instead.

#include <optional>
#include <string>
#include <string_view>

namespace pfx {

std::string formatShortest(float v);
/// The number `text` is, all of it, or nullopt ("inf" and "nan" read as such).
std::optional<double> parseNumber(std::string_view text);

} // namespace pfx
