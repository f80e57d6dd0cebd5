#include "gl/ShaderLibrary.h"

#include "gl/ShaderError.h"

namespace pfx::gl {

ShaderLibrary::ShaderLibrary(std::shared_ptr<const ShaderFiles> files, const ShaderTarget& target,
                             std::shared_ptr<ProgramCache> cache)
    : m_files(std::move(files)), m_target(target), m_cache(std::move(cache)) {}

const Program& ShaderLibrary::get(const ProgramDesc& desc) {
    const std::string key = desc.key();
    auto it = m_programs.find(key);
    if (it == m_programs.end()) {
        auto program = std::make_unique<Program>(
            m_batch ? Program::start(desc, *m_files, m_blocks, m_target, m_cache.get())
                    : Program::build(desc, *m_files, m_blocks, m_target, m_cache.get()));
        program->setGeneration(++m_builds);
        it = m_programs.emplace(key, std::move(program)).first;
    }
    return *it->second;
}

void ShaderLibrary::beginBatch() {
    // Let the driver use as many compiler threads as it likes (its default may be one).
    allowParallelCompile();
    m_batch = true;
}

void ShaderLibrary::endBatch() {
    m_batch = false;
    std::string firstError;
    for (auto it = m_programs.begin(); it != m_programs.end();) {
        if (it->second->finished()) {
            ++it;
            continue;
        }
        try {
            it->second->finish();
            ++it;
        } catch (const ShaderError& e) {
            if (firstError.empty()) {
                firstError = e.what();
            }
            it = m_programs.erase(it);
        }
    }
    if (!firstError.empty()) {
        throw ShaderError(firstError);
    }
}

int ShaderLibrary::storeAgainIfChanged() {
    int stored = 0;
    for (auto& [key, program] : m_programs) {
        stored += program->storeAgainIfChanged() ? 1 : 0;
    }
    return stored;
}

ShaderLibrary::ReloadResult ShaderLibrary::reload(std::shared_ptr<const ShaderFiles> files) {
    if (files) {
        m_files = std::move(files);
    }
    ReloadResult result;
    for (auto& [key, program] : m_programs) {
        try {
            *program = Program::build(program->desc(), *m_files, m_blocks, m_target, m_cache.get());
            program->setGeneration(++m_builds);
            ++result.rebuilt;
        } catch (const ShaderError& e) {
            result.errors.emplace_back(e.what());
        }
    }
    m_lastErrors = result.errors;
    return result;
}

} // namespace pfx::gl
