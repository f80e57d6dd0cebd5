#include "core/FileCache.h"

#include "core/Paths.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <system_error>

namespace pfx {
namespace {

// The file: magic, layout, then length-prefixed fields, the payload last.
constexpr std::uint32_t kLayout = 2;
/// Nothing parkfx caches comes near this; a larger length field is garbage.
constexpr std::uint64_t kMaxPayloadBytes = 512ull << 20;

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
    std::size_t at() const { return m_at; }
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

std::uint64_t checksum64(std::string_view bytes) {
    // Four independent lanes of 8 bytes (multiply-xorshift), folded with the tail: about
    // ten times FNV-1a's speed, which waits on one multiply a byte.
    constexpr std::uint64_t kMul = 0x9e3779b97f4a7c15ull;
    std::array<std::uint64_t, 4> lane = {1, 2, 3, 4};
    std::size_t i = 0;
    for (; i + 32 <= bytes.size(); i += 32) {
        for (std::size_t k = 0; k < 4; ++k) {
            std::uint64_t v;
            std::memcpy(&v, bytes.data() + i + 8 * k, sizeof v);
            lane[k] = (lane[k] ^ v) * kMul;
            lane[k] ^= lane[k] >> 29;
        }
    }
    std::uint64_t h = hash64(bytes.substr(i), bytes.size());
    for (const std::uint64_t l : lane) {
        h = (h ^ l) * kMul;
        h ^= h >> 32;
    }
    return h;
}

FileCache::FileCache(std::filesystem::path dir, std::array<char, 8> magic, std::string identity,
                     Words words)
    : m_dir(std::move(dir)), m_magic(magic), m_identity(std::move(identity)), m_words(words) {}

std::filesystem::path FileCache::fileOf(std::string_view key) const {
    return m_dir / (hex(hash64(key)) + ".bin");
}

void FileCache::count(int Counts::*which) {
    const std::lock_guard lock(m_mutex);
    ++(m_counts.*which);
}

void FileCache::refused() {
    const std::lock_guard lock(m_mutex);
    --m_counts.loaded;
    ++m_counts.refused;
}

FileCache::Counts FileCache::counts() const {
    const std::lock_guard lock(m_mutex);
    return m_counts;
}

std::string FileCache::problem() const {
    const std::lock_guard lock(m_mutex);
    return m_problem;
}

std::optional<FileCache::Entry> FileCache::load(std::string_view key, std::uint64_t version) {
    std::ifstream in(fileOf(key), std::ios::binary);
    if (!in) {
        count(&Counts::missing);
        return std::nullopt;
    }
    const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) {
        count(&Counts::corrupt);
        return std::nullopt;
    }
    Reader r(data);
    const std::string_view magic = r.bytes(m_magic.size());
    const auto layout = r.number<std::uint32_t>();
    if (!r.ok() || std::memcmp(magic.data(), m_magic.data(), m_magic.size()) != 0 ||
        layout != kLayout) {
        count(&Counts::corrupt);
        return std::nullopt;
    }
    const std::string_view identity = r.text();
    const std::string_view storedKey = r.text();
    const auto storedVersion = r.number<std::uint64_t>();
    const auto tag = r.number<std::uint32_t>();
    const auto length = r.number<std::uint64_t>();
    const auto checksum = r.number<std::uint64_t>();
    if (!r.ok() || length > kMaxPayloadBytes || length != r.left()) {
        count(&Counts::corrupt);
        return std::nullopt;
    }
    if (storedKey != key) { // another key that hashes alike: as good as none
        count(&Counts::missing);
        return std::nullopt;
    }
    if (identity != m_identity) {
        count(&Counts::otherIdentity);
        return std::nullopt;
    }
    if (storedVersion != version) {
        count(&Counts::stale);
        return std::nullopt;
    }
    const std::size_t start = r.at();
    const std::string_view payload = r.bytes(static_cast<std::size_t>(length));
    if (!r.ok() || checksum64(payload) != checksum) {
        count(&Counts::corrupt);
        return std::nullopt;
    }
    count(&Counts::loaded);
    Entry entry{tag, std::move(data)};
    entry.payload.erase(0, start); // the payload runs to the file's end
    return entry;
}

void FileCache::store(std::string_view key, std::uint64_t version, std::uint32_t tag,
                      std::string_view payload) {
    std::string out(m_magic.data(), m_magic.size());
    put32(out, kLayout);
    putText(out, m_identity);
    putText(out, key);
    put64(out, version);
    put32(out, tag);
    put64(out, payload.size());
    put64(out, checksum64(payload));
    out.append(payload);

    const auto fail = [&](const std::string& what) {
        const std::lock_guard lock(m_mutex);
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
    count(&Counts::stored);
}

std::string FileCache::summary() const {
    const Counts c = counts();
    const int made = c.missing + c.stale + c.otherIdentity + c.corrupt + c.refused;
    std::string s =
        std::to_string(c.loaded) + " loaded, " + std::to_string(made) + " " + m_words.made;
    std::string why;
    const auto add = [&](int n, const char* what) {
        if (n > 0) {
            why += (why.empty() ? "" : ", ") + std::to_string(n) + " " + what;
        }
    };
    add(c.missing, "new");
    add(c.stale, "stale");
    add(c.otherIdentity, m_words.otherIdentity);
    add(c.corrupt, "corrupt");
    add(c.refused, m_words.refused);
    if (!why.empty()) {
        s += " (" + why + ")";
    }
    if (c.storeFailed > 0) {
        s += ", " + std::to_string(c.storeFailed) + " not written: " + problem();
    }
    return s;
}

} // namespace pfx
