#pragma once
/// parkfx's own cache of linked programs (glGetProgramBinary), so that a start after the
/// first skips the driver's compiler even where the driver keeps no cache of its own.
///
/// One file per program variant in the cache folder, named by a hash of the variant's key
/// (its ProgramDesc and dialect). Each file holds the driver it was made by (vendor,
/// renderer and version strings), the hash of the two expanded stages it was linked from,
/// the binary's format and its bytes with their checksum. An entry is used only when all
/// of that matches; a stale (other source), foreign (other driver) or corrupt (short,
/// garbled, bad checksum) one is reported as such and the program is compiled from source
/// and stored again. A binary the driver refuses to load is compiled from source too. The
/// cache never changes what is drawn: it only skips the compile.
///
/// The file I/O lives here; the GL calls (glProgramBinary, glGetProgramBinary) are in
/// gl/Platform.cpp and gl/Program.cpp.

#include "gl/Gl.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pfx::gl {

struct GlInfo;

/// A linked program as the driver hands it out.
struct ProgramBinary {
    GLenum format = 0;
    std::vector<std::uint8_t> bytes;
};

/// 64-bit FNV-1a of `text` continuing from `seed` (the cache's keys and source hashes).
std::uint64_t hash64(std::string_view text, std::uint64_t seed = 0xcbf29ce484222325ull);

/// The hash of a program's expanded stages, in order (what an entry is checked against).
std::uint64_t hashSources(const std::vector<std::string_view>& stages);

/// "vendor | renderer | version": what a binary is valid for.
std::string driverIdentity(const GlInfo& info);

class ProgramCache {
public:
    /// `dir` is made on the first store; `driver` is driverIdentity() of the context.
    ProgramCache(std::filesystem::path dir, std::string driver);

    /// What became of each lookup and store since the cache was made.
    struct Counts {
        int loaded = 0;      ///< entries used
        int missing = 0;     ///< no entry for the variant
        int stale = 0;       ///< made from another source
        int otherDriver = 0; ///< made by another driver (or driver version)
        int corrupt = 0;     ///< unreadable, short, garbled or a bad checksum
        int refused = 0;     ///< the driver would not load the binary
        int stored = 0;      ///< entries written
        int storeFailed = 0; ///< entries that could not be written
    };

    /// The binary stored for variant `key` when it was linked by this driver from sources
    /// hashing to `sourceHash`; nullopt (and the reason counted) otherwise.
    std::optional<ProgramBinary> load(std::string_view key, std::uint64_t sourceHash);
    /// Writes (or replaces) the entry of `key`, atomically: a reader sees the old entry or
    /// the new one. A failure is counted and kept in problem(), never thrown.
    void store(std::string_view key, std::uint64_t sourceHash, const ProgramBinary& binary);
    /// The driver refused the binary load() returned (glProgramBinary did not link).
    void refused() {
        --m_counts.loaded;
        ++m_counts.refused;
    }

    const Counts& counts() const { return m_counts; }
    /// The first problem met writing the cache ("" when none), for a note to the user.
    const std::string& problem() const { return m_problem; }
    const std::filesystem::path& dir() const { return m_dir; }
    /// The file that holds variant `key`.
    std::filesystem::path fileOf(std::string_view key) const;
    /// "12 loaded, 3 compiled (2 missing, 1 stale)", for the start-up reports.
    std::string summary() const;

private:
    std::filesystem::path m_dir;
    std::string m_driver;
    Counts m_counts;
    std::string m_problem;
};

} // namespace pfx::gl
