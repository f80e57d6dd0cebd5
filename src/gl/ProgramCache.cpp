#include "gl/ProgramCache.h"

#include "core/Paths.h"

#include "gl/Debug.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <system_error>

namespace pfx::gl {
namespace {

// The file: magic, layout, then length-prefixed fields, the binary last.
constexpr char kMagic[8] = {'P', 'A', 'R', 'K', 'F', 'X', 'P', 'B'};
constexpr std::uint32_t kLayout = 1;
/// No program of parkfx comes near this; a larger length field is garbage.
constexpr std::uint64_t kMaxBinaryBytes = 64ull << 20;

void put32(std::string& out, std::uint32_t v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
}
void put64(std::string& out, std::uint64_t v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
}
void putText(std::string& out, std::string_view text) {
    put32(out, static_cast<std::uint32_t>(text.size()));
    out.append(text);
}

/// Reads the fields in order; any read past the end makes it fail for good.
class Reader {
public:
    explicit Reader(std::string_view data) : m_data(data) {}
    bool ok() const { return m_ok; }
    std::size_t left() const { return m_ok ? m_data.size() - m_at : 0; }
    std::string_view bytes(std::size_t n) {
        if (!m_ok || n > m_data.size() - m_at) {
            m_ok = false;
            return {};
        }
        const std::string_view s = m_data.substr(m_at, n);
        m_at += n;
        return s;
    }
    template <class T> T number() {
        T v{};
        const std::string_view s = bytes(sizeof(T));
        if (m_ok) {
            std::memcpy(&v, s.data(), sizeof(T));
        }
        return v;
    }
    std::string_view text() {
        const auto n = number<std::uint32_t>();
        return n > (1u << 16) ? (m_ok = false, std::string_view{}) : bytes(n);
    }

private:
    std::string_view m_data;
    std::size_t m_at = 0;
    bool m_ok = true;
};

std::string hex(std::uint64_t v) {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
    return buf;
}

} // namespace

std::uint64_t hash64(std::string_view text, std::uint64_t seed) {
    std::uint64_t h = seed;
    for (const char c : text) {
        h ^= static_cast<unsigned char>(c);
        h *= 0x100000001b3ull;
    }
    return h;
}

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
    : m_dir(std::move(dir)), m_driver(std::move(driver)) {}

std::filesystem::path ProgramCache::fileOf(std::string_view key) const {
    return m_dir / (hex(hash64(key)) + ".bin");
}

std::optional<ProgramBinary> ProgramCache::load(std::string_view key, std::uint64_t sourceHash) {
    std::ifstream in(fileOf(key), std::ios::binary);
    if (!in) {
        ++m_counts.missing;
        return std::nullopt;
    }
    const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) {
        ++m_counts.corrupt;
        return std::nullopt;
    }
    Reader r(data);
    const std::string_view magic = r.bytes(sizeof kMagic);
    const auto layout = r.number<std::uint32_t>();
    if (!r.ok() || std::memcmp(magic.data(), kMagic, sizeof kMagic) != 0 || layout != kLayout) {
        ++m_counts.corrupt;
        return std::nullopt;
    }
    const std::string_view driver = r.text();
    const std::string_view storedKey = r.text();
    const auto storedSource = r.number<std::uint64_t>();
    const auto format = r.number<std::uint32_t>();
    const auto length = r.number<std::uint64_t>();
    const auto checksum = r.number<std::uint64_t>();
    if (!r.ok() || length > kMaxBinaryBytes || length != r.left()) {
        ++m_counts.corrupt;
        return std::nullopt;
    }
    if (storedKey != key) { // another variant whose key hashes alike: as good as none
        ++m_counts.missing;
        return std::nullopt;
    }
    if (driver != m_driver) {
        ++m_counts.otherDriver;
        return std::nullopt;
    }
    if (storedSource != sourceHash) {
        ++m_counts.stale;
        return std::nullopt;
    }
    const std::string_view payload = r.bytes(static_cast<std::size_t>(length));
    if (!r.ok() || hash64(payload) != checksum) {
        ++m_counts.corrupt;
        return std::nullopt;
    }
    ++m_counts.loaded;
    return ProgramBinary{static_cast<GLenum>(format),
                         std::vector<std::uint8_t>(payload.begin(), payload.end())};
}

void ProgramCache::store(std::string_view key, std::uint64_t sourceHash,
                         const ProgramBinary& binary) {
    const std::string_view payload(reinterpret_cast<const char*>(binary.bytes.data()),
                                   binary.bytes.size());
    std::string out(kMagic, sizeof kMagic);
    put32(out, kLayout);
    putText(out, m_driver);
    putText(out, key);
    put64(out, sourceHash);
    put32(out, static_cast<std::uint32_t>(binary.format));
    put64(out, payload.size());
    put64(out, hash64(payload));
    out.append(payload);

    const auto fail = [&](const std::string& what) {
        ++m_counts.storeFailed;
        if (m_problem.empty()) {
            m_problem = what;
        }
    };
    std::error_code ec;
    std::filesystem::create_directories(m_dir, ec);
    if (ec) {
        fail("cannot make the folder " + utf8(m_dir) + ": " + ec.message());
        return;
    }
    // A name of its own per writer, renamed over the entry: two parkfx processes starting
    // at once each write whole files, and a reader never sees half of one.
    const std::filesystem::path file = fileOf(key);
    std::filesystem::path temp = file;
    temp += ".tmp-" + hex(std::random_device{}());
    {
        std::ofstream f(temp, std::ios::binary | std::ios::trunc);
        f.write(out.data(), static_cast<std::streamsize>(out.size()));
        f.close();
        if (!f) {
            std::filesystem::remove(temp, ec);
            fail("cannot write " + utf8(temp));
            return;
        }
    }
    std::filesystem::rename(temp, file, ec);
    if (ec) {
        std::error_code ignored;
        std::filesystem::remove(temp, ignored);
        fail("cannot write " + utf8(file) + ": " + ec.message());
        return;
    }
    ++m_counts.stored;
}

std::string ProgramCache::summary() const {
    const Counts& c = m_counts;
    const int compiled = c.missing + c.stale + c.otherDriver + c.corrupt + c.refused;
    std::string s = std::to_string(c.loaded) + " loaded, " + std::to_string(compiled) + " compiled";
    std::string why;
    const auto add = [&](int n, const char* what) {
        if (n > 0) {
            why += (why.empty() ? "" : ", ") + std::to_string(n) + " " + what;
        }
    };
    add(c.missing, "new");
    add(c.stale, "stale");
    add(c.otherDriver, "of another driver");
    add(c.corrupt, "corrupt");
    add(c.refused, "refused by the driver");
    if (!why.empty()) {
        s += " (" + why + ")";
    }
    if (c.storeFailed > 0) {
        s += ", " + std::to_string(c.storeFailed) + " not written: " + m_problem;
    }
    return s;
}

} // namespace pfx::gl
