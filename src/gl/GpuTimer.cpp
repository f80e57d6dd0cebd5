#include "gl/GpuTimer.h"

#include "core/Error.h"

#include <string>

namespace pfx::gl {

Query Query::create() {
    GLuint id = 0;
    glGenQueries(1, &id);
    return Query(id);
}

QueryRing::QueryRing(GLenum target) : m_target(target) {
    for (Query& q : m_queries) {
        q = Query::create();
    }
    if (m_target == GL_TIMESTAMP) {
        for (Query& q : m_ends) {
            q = Query::create();
        }
    }
}

void QueryRing::begin() {
    if (m_open) {
        throw RuntimeError("internal error: query begun twice without end()");
    }
    if (m_pending[static_cast<std::size_t>(m_next)]) {
        // The ring is full of unfinished queries: skip this span rather than wait.
        return;
    }
    const GLuint id = m_queries[static_cast<std::size_t>(m_next)].id();
    if (m_target == GL_TIMESTAMP) {
        glQueryCounter(id, GL_TIMESTAMP);
    } else {
        glBeginQuery(m_target, id);
    }
    m_open = true;
}

void QueryRing::end() {
    if (!m_open) {
        return;
    }
    if (m_target == GL_TIMESTAMP) {
        glQueryCounter(m_ends[static_cast<std::size_t>(m_next)].id(), GL_TIMESTAMP);
    } else {
        glEndQuery(m_target);
    }
    m_pending[static_cast<std::size_t>(m_next)] = true;
    m_next = (m_next + 1) % kRing;
    m_open = false;
}

void QueryRing::collect(int index) {
    const auto i = static_cast<std::size_t>(index);
    GLuint64 value = 0;
    glGetQueryObjectui64v(m_queries[i].id(), GL_QUERY_RESULT, &value);
    if (m_target == GL_TIMESTAMP) {
        GLuint64 endStamp = 0;
        glGetQueryObjectui64v(m_ends[i].id(), GL_QUERY_RESULT, &endStamp);
        value = endStamp > value ? endStamp - value : 0;
    }
    m_pending[static_cast<std::size_t>(index)] = false;
    m_last = value;
    if (m_keep == 0) {
        return;
    }
    if (m_results.size() >= m_keep) {
        // Nobody took them in time: keep the newest half (in the room made by keep()).
        m_results.erase(m_results.begin(),
                        m_results.begin() + static_cast<std::ptrdiff_t>((m_keep + 1) / 2));
    }
    m_results.push_back(value);
}

void QueryRing::keep(std::size_t count) {
    m_keep = count;
    if (m_results.size() > count) {
        m_results.erase(m_results.begin(),
                        m_results.begin() + static_cast<std::ptrdiff_t>(m_results.size() - count));
    }
    m_results.reserve(count);
}

int QueryRing::poll() {
    int arrived = 0;
    // Oldest first: m_next is the oldest slot in the ring.
    for (int k = 0; k < kRing; ++k) {
        const int i = (m_next + k) % kRing;
        if (!m_pending[static_cast<std::size_t>(i)]) {
            continue;
        }
        GLuint available = 0;
        const auto slot = static_cast<std::size_t>(i);
        const Query& last = m_target == GL_TIMESTAMP ? m_ends[slot] : m_queries[slot];
        glGetQueryObjectuiv(last.id(), GL_QUERY_RESULT_AVAILABLE, &available);
        if (available == 0) {
            break; // later ones cannot be done before earlier ones
        }
        collect(i);
        ++arrived;
    }
    return arrived;
}

void QueryRing::finish() {
    for (int k = 0; k < kRing; ++k) {
        const int i = (m_next + k) % kRing;
        if (m_pending[static_cast<std::size_t>(i)]) {
            collect(i);
        }
    }
}

std::vector<GLuint64> QueryRing::take() {
    std::vector<GLuint64> out;
    out.swap(m_results);
    m_results.reserve(m_keep);
    return out;
}

GpuTimer::GpuTimer(Kind kind, bool available) {
    if (available) {
        m_ring.emplace(kind == Kind::Pass ? GL_TIME_ELAPSED : GL_TIMESTAMP);
    }
}

void GpuTimer::begin() {
    if (m_ring) {
        m_ring->begin();
    }
}
void GpuTimer::end() {
    if (m_ring) {
        m_ring->end();
    }
}
int GpuTimer::poll() {
    return m_ring ? m_ring->poll() : 0;
}
void GpuTimer::finish() {
    if (m_ring) {
        m_ring->finish();
    }
}

void GpuTimer::keepSamples(std::size_t count) {
    if (m_ring) {
        m_ring->keep(count);
    }
}

std::optional<double> GpuTimer::lastMs() const {
    const auto ns = m_ring ? m_ring->last() : std::nullopt;
    return ns ? std::optional<double>(static_cast<double>(*ns) * 1e-6) : std::nullopt;
}

std::vector<double> GpuTimer::takeSamples() {
    std::vector<double> out;
    if (!m_ring) {
        return out;
    }
    for (GLuint64 ns : m_ring->take()) {
        out.push_back(static_cast<double>(ns) * 1e-6);
    }
    return out;
}

FramePacer::FramePacer(int limit) : m_limit(limit) {
    if (limit < 1 || limit > kMaxLimit) {
        throw UsageError("frames in flight: " + std::to_string(limit) + ", allowed 1.." +
                         std::to_string(kMaxLimit));
    }
}

FramePacer::~FramePacer() {
    for (int k = 0; k < m_count; ++k) {
        glDeleteSync(m_fences[static_cast<std::size_t>((m_first + k) % (kMaxLimit + 1))]);
    }
}

void FramePacer::frameSubmitted() {
    constexpr int kSlots = kMaxLimit + 1;
    m_fences[static_cast<std::size_t>((m_first + m_count) % kSlots)] =
        glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    ++m_count;
    while (m_count > m_limit) {
        GLsync& oldest = m_fences[static_cast<std::size_t>(m_first)];
        // Flushed, so the wait ends; a second at a time, as long as the GPU takes.
        while (glClientWaitSync(oldest, GL_SYNC_FLUSH_COMMANDS_BIT, 1'000'000'000u) ==
               GL_TIMEOUT_EXPIRED) {
        }
        glDeleteSync(oldest);
        oldest = nullptr;
        m_first = (m_first + 1) % kSlots;
        --m_count;
    }
}

} // namespace pfx::gl
