#include "gl/GpuTimer.h"

#include "core/Error.h"

namespace pfx::gl {

Query Query::create() {
    GLuint id = 0;
    glGenQueries(1, &id);
    return Query(id);
}

GpuTimer::GpuTimer() {
    for (Query& q : m_queries) {
        q = Query::create();
    }
}

void GpuTimer::begin() {
    if (m_open) {
        throw RuntimeError("internal error: GpuTimer::begin() twice without end()");
    }
    if (m_pending[static_cast<std::size_t>(m_next)]) {
        // The ring is full of unfinished queries: skip timing this span rather than wait.
        return;
    }
    glBeginQuery(GL_TIME_ELAPSED, m_queries[static_cast<std::size_t>(m_next)].id());
    m_open = true;
}

void GpuTimer::end() {
    if (!m_open) {
        return;
    }
    glEndQuery(GL_TIME_ELAPSED);
    m_pending[static_cast<std::size_t>(m_next)] = true;
    m_next = (m_next + 1) % kRing;
    m_open = false;
}

void GpuTimer::collect(int index) {
    GLuint64 ns = 0;
    glGetQueryObjectui64v(m_queries[static_cast<std::size_t>(index)].id(), GL_QUERY_RESULT, &ns);
    m_pending[static_cast<std::size_t>(index)] = false;
    m_last = static_cast<double>(ns) * 1e-6;
    m_samples.push_back(*m_last);
}

int GpuTimer::poll() {
    int arrived = 0;
    // Oldest first: m_next is the oldest slot in the ring.
    for (int k = 0; k < kRing; ++k) {
        const int i = (m_next + k) % kRing;
        if (!m_pending[static_cast<std::size_t>(i)]) {
            continue;
        }
        GLint available = 0;
        glGetQueryObjectiv(m_queries[static_cast<std::size_t>(i)].id(),
                           GL_QUERY_RESULT_AVAILABLE, &available);
        if (available == 0) {
            break; // later ones cannot be done before earlier ones
        }
        collect(i);
        ++arrived;
    }
    return arrived;
}

void GpuTimer::finish() {
    for (int k = 0; k < kRing; ++k) {
        const int i = (m_next + k) % kRing;
        if (m_pending[static_cast<std::size_t>(i)]) {
            collect(i);
        }
    }
}

std::vector<double> GpuTimer::takeSamples() {
    std::vector<double> out;
    out.swap(m_samples);
    return out;
}

} // namespace pfx::gl
