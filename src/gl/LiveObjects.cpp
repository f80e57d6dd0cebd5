#include "gl/LiveObjects.h"

#include <atomic>

namespace pfx::gl {
namespace {

std::array<std::atomic<long>, kObjectTypeCount>& counters() {
    static std::array<std::atomic<long>, kObjectTypeCount> c{};
    return c;
}

} // namespace

std::string_view objectTypeName(ObjectType type) {
    switch (type) {
    case ObjectType::Buffer:
        return "buffer";
    case ObjectType::VertexArray:
        return "vertex array";
    case ObjectType::Texture:
        return "texture";
    case ObjectType::Sampler:
        return "sampler";
    case ObjectType::Framebuffer:
        return "framebuffer";
    case ObjectType::Renderbuffer:
        return "renderbuffer";
    case ObjectType::Shader:
        return "shader";
    case ObjectType::Program:
        return "program";
    case ObjectType::Query:
        return "query";
    case ObjectType::Count:
        break;
    }
    return "?";
}

long LiveCounts::total() const {
    long sum = 0;
    for (long c : counts) {
        sum += c;
    }
    return sum;
}

LiveCounts liveObjects() {
    LiveCounts out;
    for (std::size_t i = 0; i < kObjectTypeCount; ++i) {
        out.counts[i] = counters()[i].load(std::memory_order_relaxed);
    }
    return out;
}

namespace detail {
void countCreated(ObjectType type) {
    counters()[static_cast<std::size_t>(type)].fetch_add(1, std::memory_order_relaxed);
}
void countDestroyed(ObjectType type) {
    counters()[static_cast<std::size_t>(type)].fetch_sub(1, std::memory_order_relaxed);
}
} // namespace detail

} // namespace pfx::gl
