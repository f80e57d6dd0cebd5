#include "gl/Context.h"

namespace pfx::gl {

void Context::initialiseGl(std::string kind, const ContextOptions& options) {
    m_kind = std::move(kind);
    m_info = queryGlInfo();
    requireGl33(m_info, m_kind);
    if (options.debug) {
        m_debug.install(m_info);
    }
}

} // namespace pfx::gl
