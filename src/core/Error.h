#pragma once
/// Error types that carry the process exit code the command line reports.
///
/// UsageError: the user asked for something invalid (bad flag, unknown preset,
/// out-of-range parameter, unreadable input file); exit code 2.
/// RuntimeError: the request was valid but could not be carried out (no GL
/// context, shader compile failure, GPU error); exit code 1.

#include <stdexcept>
#include <string>

namespace pfx {

class UsageError : public std::runtime_error {
public:
    explicit UsageError(const std::string& what) : std::runtime_error(what) {}
};

class RuntimeError : public std::runtime_error {
public:
    explicit RuntimeError(const std::string& what) : std::runtime_error(what) {}
};

inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntime = 1;
inline constexpr int kExitUsage = 2;

} // namespace pfx
