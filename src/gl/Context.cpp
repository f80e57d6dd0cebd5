#include "gl/Context.h"

#include "core/Error.h"

#include <algorithm>
#include <charconv>
#include <cstdlib>

namespace pfx::gl {
namespace {

constexpr const char* kEmulationAllowed =
    "allowed: no-debug, no-timer, no-anisotropy, no-polygon-mode, no-clip-distance, "
    "no-float-linear, no-readback, no-program-binary, no-base-instance, max-size=N (1..65536), "
    "memory=N (MiB, "
    "1..16777216)";

long long emulationNumber(std::string_view item, std::string_view value, long long max) {
    long long n = 0;
    const auto* end = value.data() + value.size();
    const auto [ptr, ec] = std::from_chars(value.data(), end, n);
    if (ec != std::errc() || ptr != end || n < 1 || n > max) {
        throw UsageError("PARKFX_GL_EMULATE: '" + std::string(item) +
                         "' needs a whole number in [1, " + std::to_string(max) + "]; " +
                         kEmulationAllowed);
    }
    return n;
}

} // namespace

DriverEmulation parseDriverEmulation(std::string_view text) {
    DriverEmulation e;
    while (!text.empty()) {
        const auto comma = text.find(',');
        const std::string_view item = text.substr(0, comma);
        text = comma == std::string_view::npos ? std::string_view() : text.substr(comma + 1);
        const auto eq = item.find('=');
        const std::string_view name = item.substr(0, eq);
        const std::string_view value =
            eq == std::string_view::npos ? std::string_view() : item.substr(eq + 1);
        if (item.empty()) {
            continue;
        } else if (item == "no-debug") {
            e.noDebugOutput = true;
        } else if (item == "no-timer") {
            e.noTimerQuery = true;
        } else if (item == "no-anisotropy") {
            e.noAnisotropy = true;
        } else if (item == "no-polygon-mode") {
            e.noPolygonMode = true;
        } else if (item == "no-clip-distance") {
            e.noClipDistance = true;
        } else if (item == "no-float-linear") {
            e.noFloatLinear = true;
        } else if (item == "no-readback") {
            e.noTextureReadback = true;
        } else if (item == "no-program-binary") {
            e.noProgramBinary = true;
        } else if (item == "no-base-instance") {
            e.noBaseInstance = true;
        } else if (name == "max-size" && eq != std::string_view::npos) {
            e.maxTargetSize = static_cast<int>(emulationNumber(item, value, 65536));
        } else if (name == "memory" && eq != std::string_view::npos) {
            e.memoryMiB = emulationNumber(item, value, 16777216);
        } else {
            throw UsageError("PARKFX_GL_EMULATE: unknown item '" + std::string(item) + "'; " +
                             kEmulationAllowed);
        }
    }
    return e;
}

void applyEmulation(GlInfo& info, const DriverEmulation& e) {
    info.hasDebugOutput = info.hasDebugOutput && !e.noDebugOutput;
    info.hasTimerQuery = info.hasTimerQuery && !e.noTimerQuery;
    info.hasAnisotropy = info.hasAnisotropy && !e.noAnisotropy;
    info.hasPolygonMode = info.hasPolygonMode && !e.noPolygonMode;
    info.hasClipDistance = info.hasClipDistance && !e.noClipDistance;
    info.hasFloatLinear = info.hasFloatLinear && !e.noFloatLinear;
    info.hasTextureReadback = info.hasTextureReadback && !e.noTextureReadback;
    info.hasProgramBinary = info.hasProgramBinary && !e.noProgramBinary;
    info.hasBaseInstance = info.hasBaseInstance && !e.noBaseInstance;
    if (e.maxTargetSize > 0) {
        info.maxTextureSize = std::min(info.maxTextureSize, e.maxTargetSize);
        info.maxRenderbufferSize = std::min(info.maxRenderbufferSize, e.maxTargetSize);
    }
    if (e.memoryMiB > 0 && (info.memoryMiB == 0 || e.memoryMiB < info.memoryMiB)) {
        info.memoryMiB = e.memoryMiB;
        info.memorySource = "PARKFX_GL_EMULATE";
    }
}

void Context::initialiseGl(std::string kind, const ContextOptions& options) {
    m_kind = std::move(kind);
    m_info = queryGlInfo();
    requireGl33(m_info, m_kind);
    if (options.readEnvironment) {
        if (const char* text = std::getenv("PARKFX_GL_EMULATE")) {
            applyEmulation(m_info, parseDriverEmulation(text));
        }
    }
    if (options.debug) {
        m_debug.install(m_info);
    }
    if (!options.programCache.empty() && m_info.hasProgramBinary) {
        m_programCache =
            std::make_shared<ProgramCache>(options.programCache, driverIdentity(m_info));
    }
    if (!options.textureCache.empty() && options.build != 0) {
        m_textureCache = std::make_shared<TextureCache>(options.textureCache, options.build);
    }
}

} // namespace pfx::gl
