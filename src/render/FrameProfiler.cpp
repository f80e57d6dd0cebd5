// The frame's timings (render/FrameProfiler.h).

#include "render/FrameProfiler.h"

namespace pfx {

void FrameProfiler::insertPass(std::size_t index, std::string name, Stage stage) {
    auto timer = std::make_unique<gl::GpuTimer>(gl::GpuTimer::Kind::Pass, m_timers);
    timer->keepSamples(m_kept);
    m_passTimers.insert(m_passTimers.begin() + static_cast<std::ptrdiff_t>(index),
                        std::move(timer));
    m_stats.insert(m_stats.begin() + static_cast<std::ptrdiff_t>(index),
                   PassStats{std::move(name), stage, false, std::nullopt});
}

gl::GpuTimer& FrameProfiler::addPart(std::string name, int owner) {
    auto timer = std::make_unique<gl::GpuTimer>(gl::GpuTimer::Kind::Part, m_timers);
    timer->keepSamples(m_kept);
    m_parts.push_back({std::move(name), owner, std::move(timer)});
    return *m_parts.back().timer;
}

void FrameProfiler::beginPass(std::size_t index, bool runs) {
    gl::GpuTimer& timer = *m_passTimers[index];
    PassStats& stats = m_stats[index];
    timer.poll();
    stats.gpuMs = timer.lastMs();
    stats.ranLastFrame = runs;
    if (runs) {
        timer.begin();
    }
}

void FrameProfiler::endPass(std::size_t index) {
    m_passTimers[index]->end();
}

void FrameProfiler::endFrame(std::uint32_t enabled, const DrawCount& draws, double cpuMs) {
    for (Part& part : m_parts) {
        if ((enabled >> part.owner & 1u) != 0) {
            part.timer->poll();
        }
    }
    m_frame.drawCalls = draws.calls;
    m_frame.instancesDrawn = draws.instances;
    m_frame.instancesCulled = draws.culled;
    m_frame.triangles = draws.triangles;
    m_frame.cpuMs = cpuMs;
    ++m_frame.frameIndex;
}

std::vector<PassStats> FrameProfiler::partStats(std::uint32_t enabled) const {
    std::vector<PassStats> out;
    for (const Part& part : m_parts) {
        if ((enabled >> part.owner & 1u) != 0) {
            out.push_back({part.name, Stage::Main, true, part.timer->lastMs()});
        }
    }
    return out;
}

void FrameProfiler::keepSamples(std::size_t count) {
    m_kept = count;
    for (auto& timer : m_passTimers) {
        timer->keepSamples(count);
    }
    for (Part& part : m_parts) {
        part.timer->keepSamples(count);
    }
}

std::vector<std::pair<std::string, std::vector<double>>> FrameProfiler::takePassSamples() {
    std::vector<std::pair<std::string, std::vector<double>>> out;
    for (std::size_t i = 0; i < m_passTimers.size(); ++i) {
        m_passTimers[i]->poll();
        out.emplace_back(m_stats[i].name, m_passTimers[i]->takeSamples());
    }
    return out;
}

std::vector<std::pair<std::string, std::vector<double>>> FrameProfiler::takePartSamples() {
    std::vector<std::pair<std::string, std::vector<double>>> out;
    for (Part& part : m_parts) {
        part.timer->poll();
        out.emplace_back(part.name, part.timer->takeSamples());
    }
    return out;
}

void FrameProfiler::finish() {
    glFinish();
    for (auto& timer : m_passTimers) {
        timer->finish();
    }
    for (Part& part : m_parts) {
        part.timer->finish();
    }
}

} // namespace pfx
