#pragma once
/// The programs of one shader, one per scene-shading variant: the park's lit
/// shader, the relief walls', the paint wall's and the scene-lit hatching each
/// take the defines the enabled effects add for a view (SceneShading), and are
/// built once per combination.

#include "gl/ShaderLibrary.h"
#include "render/Effect.h"

#include <cstddef>
#include <string>
#include <unordered_map>
#include <vector>

namespace pfx {

class ShadingVariants {
public:
    /// The variant for `shading` (null: none of the effects' defines), plus `extra`
    /// (a define every variant of this set has; null: none), built on first use by
    /// `make(defines)`, which returns the program's gl::ProgramDesc.
    template <typename Make>
    const gl::Program& get(gl::ShaderLibrary& shaders, const SceneShading* shading, Make make,
                           const char* extra = nullptr) {
        const std::size_t key = shading != nullptr ? shading->key() : SceneShading{}.key();
        const auto it = m_programs.find(key);
        if (it != m_programs.end()) {
            return *it->second;
        }
        std::vector<std::string> defines;
        for (std::size_t i = 0; shading != nullptr && i < shading->count(); ++i) {
            defines.emplace_back(shading->at(i));
        }
        if (extra != nullptr) {
            defines.emplace_back(extra);
        }
        const gl::Program* p = &shaders.get(make(std::move(defines)));
        m_programs.emplace(key, p);
        return *p;
    }

private:
    std::unordered_map<std::size_t, const gl::Program*> m_programs;
};

} // namespace pfx
