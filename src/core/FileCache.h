#pragma once
/// A folder of cache files, one an entry, each whole or not there: what parkfx keeps between
/// starts so that it need not make it again (gl/ProgramCache.h: linked programs;
/// core/TextureCache.h: the textures and maps it makes on the CPU).
///
/// An entry's file is named by a hash of its key and holds the file's kind (its magic), the
/// identity of what made it (a driver, a build of parkfx), its key, the version of its
/// inputs (a hash of its sources), a tag and the payload with its checksum. It is used only
/// when all of that matches; a stale (other version), foreign (other identity) or corrupt
/// (short, garbled, bad checksum) entry is reported as such and never trusted: its maker
/// makes it again and stores it over the old file. Safe to use from several threads.

#include <array>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

namespace pfx {

/// 64-bit FNV-1a of `text` continuing from `seed` (keys and source hashes).
std::uint64_t hash64(std::string_view text, std::uint64_t seed = 0xcbf29ce484222325ull);
/// A 64-bit checksum of `bytes`, several bytes a step (payloads of megabytes).
std::uint64_t checksum64(std::string_view bytes);

class FileCache {
public:
    /// How a summary names things: "compiled" or "made" for what was not loaded, what an
    /// entry of another identity is ("of another driver") and one refused() ("refused by
    /// the driver").
    struct Words {
        const char* made;
        const char* otherIdentity;
        const char* refused;
    };
    /// `dir` is made on the first store; `magic` says which kind of cache a file is of.
    FileCache(std::filesystem::path dir, std::array<char, 8> magic, std::string identity,
              Words words);

    /// What became of each lookup and store since the cache was made.
    struct Counts {
        int loaded = 0;        ///< entries used
        int missing = 0;       ///< no entry for the key
        int stale = 0;         ///< made from another version of its inputs
        int otherIdentity = 0; ///< made by another driver or build
        int corrupt = 0;       ///< unreadable, short, garbled or a bad checksum
        int refused = 0;       ///< loaded, then found unusable by its user
        int stored = 0;        ///< entries written
        int storeFailed = 0;   ///< entries that could not be written
    };

    struct Entry {
        std::uint32_t tag = 0;
        std::string payload;
    };
    /// The entry of `key` when it was made by this identity from inputs of `version`;
    /// nullopt (and the reason counted) otherwise.
    std::optional<Entry> load(std::string_view key, std::uint64_t version);
    /// Writes (or replaces) the entry of `key`, atomically: a reader sees the old entry or
    /// the new one. A failure is counted and kept in problem(), never thrown.
    void store(std::string_view key, std::uint64_t version, std::uint32_t tag,
               std::string_view payload);
    /// What load() returned could not be used after all (a driver refused a binary, a
    /// payload did not have the shape asked for): counted so.
    void refused();

    Counts counts() const;
    /// The first problem met writing the cache ("" when none), for a note to the user.
    std::string problem() const;
    const std::filesystem::path& dir() const { return m_dir; }
    /// The file that holds `key`.
    std::filesystem::path fileOf(std::string_view key) const;
    /// "12 loaded, 3 compiled (2 new, 1 stale)", for the start-up reports.
    std::string summary() const;

private:
    void count(int Counts::*which);

    std::filesystem::path m_dir;
    std::array<char, 8> m_magic;
    std::string m_identity;
    Words m_words;
    mutable std::mutex m_mutex;
    Counts m_counts;
    std::string m_problem;
};

} // namespace pfx
