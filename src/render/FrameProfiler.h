#pragma once
/// The frame's timings: one GPU timer per pass, the techniques' part timers
/// (spans inside a pass), the samples the benchmark collects, and the frame's
/// CPU time and draw counts.

#include "gl/GpuTimer.h"
#include "render/GpuScene.h"
#include "render/Pass.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace pfx {

struct PassStats {
    std::string name;
    Stage stage = Stage::Main;
    bool ranLastFrame = false;
    std::optional<double> gpuMs; ///< most recent timer result
};

struct FrameStats {
    double cpuMs = 0.0;
    int drawCalls = 0;
    int instancesDrawn = 0;  ///< scene instances drawn, every view of the frame
    int instancesCulled = 0; ///< left out by culling
    long long triangles = 0; ///< scene triangles drawn, every view of the frame
    std::uint64_t frameIndex = 0;
};

class FrameProfiler {
public:
    /// `timers`: the driver has timer queries (else no result ever arrives).
    explicit FrameProfiler(bool timers) : m_timers(timers) {}

    /// A pass's timer and stats at `index` of the pass list.
    void insertPass(std::size_t index, std::string name, Stage stage);
    /// A part timer of technique `owner` (its results count while it is on).
    gl::GpuTimer& addPart(std::string name, int owner);

    /// The start of pass `index`'s turn: its last result, and whether it runs.
    void beginPass(std::size_t index, bool runs);
    void endPass(std::size_t index);
    /// After the last pass: polls the part timers of the techniques of `enabled`.
    void endFrame(std::uint32_t enabled, const DrawCount& draws, double cpuMs);

    const std::vector<PassStats>& passStats() const { return m_stats; }
    std::vector<PassStats> partStats(std::uint32_t enabled) const;
    const FrameStats& frameStats() const { return m_frame; }
    std::uint64_t frameIndex() const { return m_frame.frameIndex; }

    void keepSamples(std::size_t count);
    std::vector<std::pair<std::string, std::vector<double>>> takePassSamples();
    std::vector<std::pair<std::string, std::vector<double>>> takePartSamples();
    /// Waits for the GPU and every outstanding result.
    void finish();

private:
    struct Part {
        std::string name;
        int owner;
        std::unique_ptr<gl::GpuTimer> timer;
    };
    bool m_timers;
    std::size_t m_kept = 0;
    std::vector<std::unique_ptr<gl::GpuTimer>> m_passTimers; ///< in pass-list order
    std::vector<PassStats> m_stats;
    std::vector<Part> m_parts;
    FrameStats m_frame;
};

} // namespace pfx
