#include "render/Effect.h"

#include "core/Error.h"

#include <functional>

namespace pfx {

void SceneShading::define(std::string_view literal) {
    if (m_count == kMaxDefines) {
        throw RuntimeError("internal error: more than 8 scene shading defines");
    }
    m_defines[m_count++] = literal;
}

std::size_t SceneShading::key() const {
    std::size_t k = 0x9e3779b97f4a7c15ull;
    for (std::size_t i = 0; i < m_count; ++i) {
        k ^= std::hash<std::string_view>{}(m_defines[i]) + 0x9e3779b97f4a7c15ull + (k << 6) +
             (k >> 2);
    }
    return k;
}

} // namespace pfx
