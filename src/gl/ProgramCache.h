#pragma once
/// parkfx's own cache of linked programs (glGetProgramBinary), so that a start after the
/// first skips the driver's compiler even where the driver keeps no cache of its own.
///
/// A FileCache (core/FileCache.h): one file per program variant, keyed by the variant
/// (its ProgramDesc and dialect), made by the driver (vendor, renderer and version strings)
/// from the two expanded stages (their hash is the version), the binary's format its tag.
/// A stale (other source), foreign (other driver) or corrupt entry is compiled from source
/// and stored again, and so is a binary the driver refuses to load. The cache never changes
/// what is drawn: it only skips the compile.
///
/// The file I/O lives in core/FileCache.cpp; the GL calls (glProgramBinary,
/// glGetProgramBinary) are in gl/Platform.cpp and gl/Program.cpp.

#include "core/FileCache.h"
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

/// The hash of a program's expanded stages, in order (what an entry is checked against).
std::uint64_t hashSources(const std::vector<std::string_view>& stages);

/// "vendor | renderer | version": what a binary is valid for.
std::string driverIdentity(const GlInfo& info);

class ProgramCache : public FileCache {
public:
    /// `dir` is made on the first store; `driver` is driverIdentity() of the context.
    ProgramCache(std::filesystem::path dir, std::string driver);

    /// The binary stored for variant `key` when it was linked by this driver from sources
    /// hashing to `sourceHash`; nullopt (and the reason counted) otherwise.
    std::optional<ProgramBinary> load(std::string_view key, std::uint64_t sourceHash);
    void store(std::string_view key, std::uint64_t sourceHash, const ProgramBinary& binary);
    /// store() of a binary read again after the program's first draws, counted apart.
    void storeAgain(std::string_view key, std::uint64_t sourceHash, const ProgramBinary& binary);
    /// How many binaries storeAgain() wrote.
    int storedAgain() const { return m_storedAgain; }
    /// FileCache's summary, with ", N stored again after their first draws" where N > 0.
    std::string summary() const;

private:
    int m_storedAgain = 0;
};

} // namespace pfx::gl
