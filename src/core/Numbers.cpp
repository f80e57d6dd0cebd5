// Floating-point numbers as text (core/Numbers.h).

#include "core/Numbers.h"

#include <charconv>
#include <cstdio>
#include <cstdlib>

namespace pfx {

#if defined(__cpp_lib_to_chars)

std::string formatShortest(float v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof(buf), v);
    return std::string(buf, r.ptr);
}

std::optional<double> parseNumber(std::string_view text) {
    double v = 0.0;
    const char* last = text.data() + text.size();
    const auto r = std::from_chars(text.data(), last, v);
    if (text.empty() || r.ec != std::errc() || r.ptr != last) {
        return std::nullopt;
    }
    return v;
}

#else

std::string formatShortest(float v) {
    char buf[32];
    for (int digits = 1; digits <= 9; ++digits) {
        std::snprintf(buf, sizeof(buf), "%.*g", digits, static_cast<double>(v));
        if (static_cast<float>(std::strtod(buf, nullptr)) == v) {
            break;
        }
    }
    return buf;
}

std::optional<double> parseNumber(std::string_view text) {
    // As from_chars's general format: an optional '-', digits, point, exponent; no '+',
    // no space, no hexadecimal.
    if (text.empty() || text.front() == '+' || text.front() == ' ' ||
        text.find_first_of("xX") != std::string_view::npos) {
        return std::nullopt;
    }
    const std::string copy(text);
    char* end = nullptr;
    const double v = std::strtod(copy.c_str(), &end);
    if (end != copy.c_str() + copy.size()) {
        return std::nullopt;
    }
    return v;
}

#endif

} // namespace pfx
