#pragma once
/// Counts of live GL objects created through the wrappers of src/gl.
///
/// This is instrumentation, not state the renderer depends on: tests and the
/// soak run compare the counts before and after resizing or re-creating the
/// renderer to prove nothing leaks. The counters are process-wide atomics
/// because an object may outlive the context object that made it by a few
/// statements during teardown; they are the only mutable static state in parkfx.

#include <array>
#include <cstddef>
#include <string_view>

namespace pfx::gl {

enum class ObjectType : std::size_t {
    Buffer,
    VertexArray,
    Texture,
    Sampler,
    Framebuffer,
    Renderbuffer,
    Shader,
    Program,
    Query,
    Count
};

constexpr std::size_t kObjectTypeCount = static_cast<std::size_t>(ObjectType::Count);

std::string_view objectTypeName(ObjectType type);

/// A snapshot of live counts, one per object type.
struct LiveCounts {
    std::array<long, kObjectTypeCount> counts{};

    long operator[](ObjectType t) const { return counts[static_cast<std::size_t>(t)]; }
    long total() const;
    bool operator==(const LiveCounts&) const = default;
};

LiveCounts liveObjects();

namespace detail {
void countCreated(ObjectType type);
void countDestroyed(ObjectType type);
} // namespace detail

} // namespace pfx::gl
