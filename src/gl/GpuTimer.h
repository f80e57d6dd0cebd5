#pragma once
/// GPU time of a span of commands, from GL_TIME_ELAPSED queries.
///
/// A ring of queries is cycled so reading a result never waits: poll() takes
/// whichever earlier queries have finished (GL_QUERY_RESULT_AVAILABLE) and
/// never blocks the pipeline. Results arrive a few frames late; that is fine
/// for timings shown in the UI and collected by the benchmark.

#include "gl/Object.h"

#include <array>
#include <optional>
#include <vector>

namespace pfx::gl {

class Query : public Object<ObjectType::Query> {
public:
    Query() = default;
    static Query create();

private:
    explicit Query(GLuint id) : Object(id) {}
};

class GpuTimer {
public:
    static constexpr int kRing = 4;

    GpuTimer();

    /// Only one GpuTimer may be between begin() and end() at a time (GL rule).
    void begin();
    void end();
    /// Collects finished results without waiting; returns how many arrived.
    int poll();
    /// Waits for every outstanding result (the benchmark's end, not per frame).
    void finish();

    /// Most recent result in milliseconds, if any has arrived.
    std::optional<double> lastMs() const { return m_last; }
    /// Every result collected since the last takeSamples().
    std::vector<double> takeSamples();

private:
    std::array<Query, kRing> m_queries;
    std::array<bool, kRing> m_pending{};
    int m_next = 0;
    bool m_open = false;
    std::optional<double> m_last;
    std::vector<double> m_samples;

    void collect(int index);
};

} // namespace pfx::gl
