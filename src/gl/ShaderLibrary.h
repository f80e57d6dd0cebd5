#pragma once
/// Owns every program of the renderer and rebuilds them on hot reload.
///
/// get() builds a program the first time its desc (name + defines) is asked
/// for and returns a reference that stays valid for the library's lifetime.
/// reload() recompiles all of them from the current source: a program that
/// fails keeps its last good version, and the errors are kept for the UI.

#include "gl/Program.h"
#include "gl/ProgramCache.h"
#include "gl/ShaderSource.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace pfx::gl {

class ShaderLibrary {
public:
    /// With a `cache` (gl/ProgramCache.h), programs are loaded from it where it holds
    /// them and stored in it when compiled, first builds and reloads alike.
    explicit ShaderLibrary(std::shared_ptr<const ShaderFiles> files,
                           const ShaderTarget& target = {},
                           std::shared_ptr<ProgramCache> cache = nullptr);

    /// Builds on first use; throws ShaderError when that first build fails.
    const Program& get(const ProgramDesc& desc);

    /// Between beginBatch() and endBatch(), get() only starts a new program's build
    /// (Program::start) and returns it unfinished, not to be used yet; endBatch()
    /// finishes them all and throws the first failure (the failed ones are dropped).
    /// Drivers with KHR_parallel_shader_compile then compile the batch on their
    /// threads instead of one program after another.
    void beginBatch();
    void endBatch();
    /// Program::storeAgainIfChanged() of every program (called once, after the first
    /// frame); how many were stored again.
    int storeAgainIfChanged();

    struct ReloadResult {
        int rebuilt = 0;
        std::vector<std::string> errors; ///< one message per program that failed
    };
    /// Rebuilds every program from `files` (or the current source); failures keep the old program.
    ReloadResult reload(std::shared_ptr<const ShaderFiles> files = nullptr);

    const ShaderFiles& files() const { return *m_files; }
    /// The uniform blocks' binding points every program of the library links with; blocks
    /// are claimed here before the first program that uses them is asked for.
    BlockBindings& blocks() { return m_blocks; }
    const BlockBindings& blocks() const { return m_blocks; }
    const std::vector<std::string>& lastErrors() const { return m_lastErrors; }
    std::size_t size() const { return m_programs.size(); }
    /// Null when the library has no cache.
    const ProgramCache* cache() const { return m_cache.get(); }

private:
    std::shared_ptr<const ShaderFiles> m_files;
    ShaderTarget m_target;
    std::shared_ptr<ProgramCache> m_cache;
    BlockBindings m_blocks;
    std::map<std::string, std::unique_ptr<Program>> m_programs;
    std::uint64_t m_builds = 0; ///< numbers each build (Program::generation)
    std::vector<std::string> m_lastErrors;
    bool m_batch = false;
};

} // namespace pfx::gl
