#include "gl/ProgramCache.h"

#include "gl/Debug.h"

namespace pfx::gl {

std::uint64_t hashSources(const std::vector<std::string_view>& stages) {
    std::uint64_t h = hash64("");
    for (const std::string_view text : stages) {
        h = hash64(std::string_view("\0", 1), hash64(text, h));
    }
    return h;
}

std::string driverIdentity(const GlInfo& info) {
    return info.vendor + " | " + info.renderer + " | " + info.version;
}

ProgramCache::ProgramCache(std::filesystem::path dir, std::string driver)
    : FileCache(std::move(dir), {'P', 'A', 'R', 'K', 'F', 'X', 'P', 'B'}, std::move(driver),
                {"compiled", "of another driver", "refused by the driver"}) {}

std::optional<ProgramBinary> ProgramCache::load(std::string_view key, std::uint64_t sourceHash) {
    std::optional<Entry> entry = FileCache::load(key, sourceHash);
    if (!entry) {
        return std::nullopt;
    }
    return ProgramBinary{static_cast<GLenum>(entry->tag),
                         std::vector<std::uint8_t>(entry->payload.begin(), entry->payload.end())};
}

void ProgramCache::store(std::string_view key, std::uint64_t sourceHash,
                         const ProgramBinary& binary) {
    FileCache::store(
        key, sourceHash, static_cast<std::uint32_t>(binary.format),
        std::string_view(reinterpret_cast<const char*>(binary.bytes.data()), binary.bytes.size()));
}

void ProgramCache::storeAgain(std::string_view key, std::uint64_t sourceHash,
                              const ProgramBinary& binary) {
    store(key, sourceHash, binary);
    ++m_storedAgain;
}

std::string ProgramCache::summary() const {
    std::string s = FileCache::summary();
    if (m_storedAgain > 0) {
        s += ", " + std::to_string(m_storedAgain) + " stored again after their first draws";
    }
    return s;
}

} // namespace pfx::gl
