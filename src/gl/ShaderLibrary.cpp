#include "gl/ShaderLibrary.h"

#include "gl/ShaderError.h"

namespace pfx::gl {

ShaderLibrary::ShaderLibrary(std::shared_ptr<const ShaderFiles> files) : m_files(std::move(files)) {}

const Program& ShaderLibrary::get(const ProgramDesc& desc) {
    const std::string key = desc.key();
    auto it = m_programs.find(key);
    if (it == m_programs.end()) {
        auto program = std::make_unique<Program>(Program::build(desc, *m_files));
        program->setGeneration(++m_builds);
        it = m_programs.emplace(key, std::move(program)).first;
    }
    return *it->second;
}

ShaderLibrary::ReloadResult ShaderLibrary::reload(std::shared_ptr<const ShaderFiles> files) {
    if (files) {
        m_files = std::move(files);
    }
    ReloadResult result;
    for (auto& [key, program] : m_programs) {
        try {
            *program = Program::build(program->desc(), *m_files);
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
