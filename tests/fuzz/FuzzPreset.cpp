// Fuzz target: the preset and parameter parsers. The input is a preset file's text; it is
// parsed and applied to a GL-free copy of every parameter, then each of its lines is tried
// as a `--set key=value` argument. Bad input must end in UsageError; anything else (another
// exception, a crash, undefined behaviour) is a finding.

#include "core/Error.h"
#include "render/Presets.h"
#include "render/Settings.h"

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    pfx::Settings settings;
    try {
        settings.applyPreset(pfx::parsePreset(text, "fuzz input"));
    } catch (const pfx::UsageError&) {
    }
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) {
        try {
            settings.params().assign(line);
        } catch (const pfx::UsageError&) {
        }
    }
    // What was set must read back and apply again unchanged.
    const nlohmann::json state = settings.params().toJson();
    settings.params().apply(state, "fuzz round trip");
    if (settings.params().toJson() != state) {
        __builtin_trap();
    }
    return 0;
}
