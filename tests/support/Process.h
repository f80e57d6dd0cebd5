#pragma once
/// Runs a program and captures what it prints (the CLI tests run parkfx, the
/// shader lint runs glslangValidator).

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace pfx::test {

struct ProcessResult {
    int exitCode = -1; ///< the exit status, or 128 + signal
    bool signaled = false;
    std::string output;  ///< stdout and stderr together
    std::string command; ///< the command line, for messages
};

/// Runs argv[0] (a path) with its arguments; `input` becomes its stdin
/// (through an unlinked temporary file, so nothing is left behind).
/// A program that cannot be started gives exitCode -1 and the reason in output.
ProcessResult runProcess(const std::vector<std::string>& argv,
                         const std::optional<std::string>& input = std::nullopt);

/// The command, its output and how it ended (for test failure messages).
std::ostream& operator<<(std::ostream& os, const ProcessResult& r);

} // namespace pfx::test
