#pragma once
/// GPU time of a span of commands, from GL_TIME_ELAPSED queries.
///
/// A ring of queries is cycled so reading a result never waits: poll() takes
/// whichever earlier queries have finished (GL_QUERY_RESULT_AVAILABLE) and
/// never blocks the pipeline. Results arrive a few frames late; that is fine
/// for timings shown in the UI and collected by the benchmark.

#include "gl/Object.h"

#include <array>
#include <cstddef>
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

/// A ring of queries of one target (GL_TIME_ELAPSED, GL_SAMPLES_PASSED) read
/// without waiting: results arrive a few frames late. GL_TIMESTAMP makes each
/// span a pair of time stamps and its result their difference in ns: such a
/// span may lie inside an open GL_TIME_ELAPSED query (a part of a pass).
class QueryRing {
public:
    static constexpr int kRing = 4;

    explicit QueryRing(GLenum target);
    /// Only one query of a target may be open at a time (GL rule).
    void begin();
    void end();
    /// Collects finished results without waiting; returns how many arrived.
    int poll();
    /// Waits for every outstanding result.
    void finish();
    std::optional<GLuint64> last() const { return m_last; }
    /// Keeps up to `count` results for take() (0, the default: only the last one), with the
    /// room made now, so collecting them allocates nothing in the frame. Beyond `count` the
    /// oldest half is dropped.
    void keep(std::size_t count);
    /// Every result kept since the last take, oldest first.
    std::vector<GLuint64> take();

private:
    void collect(int index);

    GLenum m_target;
    std::array<Query, kRing> m_queries;
    std::array<Query, kRing> m_ends; ///< GL_TIMESTAMP only: each span's end stamp
    std::array<bool, kRing> m_pending{};
    int m_next = 0;
    bool m_open = false;
    std::optional<GLuint64> m_last;
    std::size_t m_keep = 0;
    std::vector<GLuint64> m_results;
};

class GpuTimer {
public:
    static constexpr int kRing = QueryRing::kRing;

    enum class Kind {
        Pass, ///< GL_TIME_ELAPSED: one open at a time
        Part, ///< time stamps: may run inside a Pass timer's span
    };

    /// `available` false (the driver has no timer queries): no queries are made, every
    /// call does nothing and no result ever arrives.
    explicit GpuTimer(Kind kind = Kind::Pass, bool available = true);
    bool available() const { return m_ring.has_value(); }

    /// Only one Pass timer may be between begin() and end() at a time (GL rule).
    void begin();
    void end();
    /// Collects finished results without waiting; returns how many arrived.
    int poll();
    /// Waits for every outstanding result (the benchmark's end, not per frame).
    void finish();

    /// Most recent result in milliseconds, if any has arrived.
    std::optional<double> lastMs() const;
    /// Keeps up to `count` results for takeSamples() (QueryRing::keep; 0: none, the default).
    void keepSamples(std::size_t count);
    /// Every result kept since the last takeSamples().
    std::vector<double> takeSamples();

private:
    std::optional<QueryRing> m_ring;
};

/// Keeps at most `limit` frames on the GPU at once, as a swap chain does: after
/// each frame is submitted, waits (on a fence) until the one `limit` frames back has
/// finished. Without it a program that never swaps (headless) runs many frames ahead
/// of the GPU, every QueryRing fills, and most frames go untimed; with a limit under
/// QueryRing::kRing none does. The wait is between frames, not inside one.
class FramePacer {
public:
    static constexpr int kMaxLimit = QueryRing::kRing - 1;

    /// `limit` in 1..kMaxLimit (a UsageError otherwise).
    explicit FramePacer(int limit = 2);
    ~FramePacer();
    FramePacer(const FramePacer&) = delete;
    FramePacer& operator=(const FramePacer&) = delete;

    /// After a frame's last command: fences it, then waits for the oldest frame while
    /// more than the limit are unfinished.
    void frameSubmitted();
    /// Frames submitted whose fences have not been seen signalled.
    int inFlight() const { return m_count; }

private:
    int m_limit;
    std::array<GLsync, kMaxLimit + 1> m_fences{};
    int m_first = 0; ///< the oldest fence's slot
    int m_count = 0;
};

} // namespace pfx::gl
