// No allocation per frame (docs/performance.md): once a preset's programs, targets and scene
// are built, Renderer::render makes no heap allocation on the calling thread, with the camera
// moving (culling changes what is drawn) and the clock running (animations, paint drops).
//
// This executable replaces the global operator new to count. The count is the calling
// thread's, and only while a Counting scope is open: the GL driver's worker threads and
// the test framework are not counted. The driver's own allocations on the calling thread
// are mostly not seen (Mesa is C: malloc, not operator new); what is seen is C++: parkfx's,
// and LLVM's if llvmpipe compiled a shader variant first needed in a counted frame, which
// the warm-up frames are there to prevent (a trace into LLVM would say so).

#include "../gl/GlTestSupport.h"

#include "render/Presets.h"
#include "render/Renderer.h"

#include <gtest/gtest.h>

#include <cxxabi.h>
#include <execinfo.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <new>
#include <sstream>
#include <string>
#include <vector>

namespace {

constexpr int kTraceDepth = 24;
constexpr int kTracesKept = 4;

/// The calling thread's count; armed only inside a Counting scope. The call stacks of the
/// first few allocations are kept to say where they were.
struct AllocationCount {
    bool armed = false;
    long count = 0;
    std::size_t largest = 0;
    std::array<std::array<void*, kTraceDepth>, kTracesKept> traces{};
    std::array<int, kTracesKept> depths{};
};

AllocationCount& allocationCount() {
    thread_local AllocationCount c;
    return c;
}

/// Counts (when armed) and allocates; nullptr when out of memory.
[[gnu::noinline]] void* countedAllocation(std::size_t size, std::size_t alignment) {
    AllocationCount& c = allocationCount();
    if (c.armed) {
        if (c.count < kTracesKept) {
            const auto i = static_cast<std::size_t>(c.count);
            c.armed = false; // backtrace() may allocate the first time
            c.depths[i] = backtrace(c.traces[i].data(), kTraceDepth);
            c.armed = true;
        }
        ++c.count;
        c.largest = std::max(c.largest, size);
    }
    const std::size_t n = size == 0 ? 1 : size;
    if (alignment <= alignof(std::max_align_t)) {
        return std::malloc(n);
    }
    if (n > std::numeric_limits<std::size_t>::max() - alignment) {
        return nullptr;
    }
    return std::aligned_alloc(alignment, (n + alignment - 1) / alignment * alignment);
}

/// The throwing forms: the new-handler is called until it frees memory or gives up.
void* allocateOrThrow(std::size_t size, std::size_t alignment) {
    for (;;) {
        if (void* p = countedAllocation(size, alignment)) {
            return p;
        }
        const std::new_handler handler = std::get_new_handler();
        if (handler == nullptr) {
            throw std::bad_alloc();
        }
        handler();
    }
}

void* allocateOrNull(std::size_t size, std::size_t alignment) noexcept {
    try {
        return allocateOrThrow(size, alignment);
    } catch (...) {
        return nullptr;
    }
}

/// Out of line, as is countedAllocation: inlined into the operators, the compiler would match
/// their malloc and free and warn about the sized forms.
[[gnu::noinline]] void release(void* p) noexcept {
    std::free(p);
}

std::size_t alignmentOf(std::align_val_t a) {
    return static_cast<std::size_t>(a);
}

} // namespace

// Every replaceable form, so none falls through to the library's uncounted one.
void* operator new(std::size_t size) {
    return allocateOrThrow(size, 0);
}
void* operator new[](std::size_t size) {
    return allocateOrThrow(size, 0);
}
void* operator new(std::size_t size, std::align_val_t a) {
    return allocateOrThrow(size, alignmentOf(a));
}
void* operator new[](std::size_t size, std::align_val_t a) {
    return allocateOrThrow(size, alignmentOf(a));
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
    return allocateOrNull(size, 0);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
    return allocateOrNull(size, 0);
}
void* operator new(std::size_t size, std::align_val_t a, const std::nothrow_t&) noexcept {
    return allocateOrNull(size, alignmentOf(a));
}
void* operator new[](std::size_t size, std::align_val_t a, const std::nothrow_t&) noexcept {
    return allocateOrNull(size, alignmentOf(a));
}
void operator delete(void* p) noexcept {
    release(p);
}
void operator delete[](void* p) noexcept {
    release(p);
}
void operator delete(void* p, std::size_t) noexcept {
    release(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    release(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
    release(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
    release(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
    release(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
    release(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
    release(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
    release(p);
}
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
    release(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
    release(p);
}

namespace pfx::test {
namespace {

/// Counts this thread's allocations from construction to destruction.
class Counting {
public:
    Counting() {
        allocationCount() = AllocationCount{};
        allocationCount().armed = true;
    }
    ~Counting() { stop(); }
    /// Stops counting (before the results are looked at, which allocates).
    void stop() { allocationCount().armed = false; }
    Counting(const Counting&) = delete;
    Counting& operator=(const Counting&) = delete;
    long count() const { return allocationCount().count; }
    std::size_t largest() const { return allocationCount().largest; }
    /// The call stacks of the first allocations, demangled where the symbols allow.
    std::string where() const {
        const AllocationCount c = allocationCount();
        std::ostringstream out;
        for (long t = 0; t < std::min<long>(c.count, kTracesKept); ++t) {
            out << "allocation " << t + 1 << ":\n";
            const auto i = static_cast<std::size_t>(t);
            char** symbols = backtrace_symbols(c.traces[i].data(), c.depths[i]);
            for (int f = 1; symbols != nullptr && f < c.depths[i]; ++f) {
                std::string line = symbols[f];
                const auto open = line.find('(');
                const auto plus = line.find('+', open);
                if (open != std::string::npos && plus != std::string::npos && plus > open + 1) {
                    int status = 0;
                    char* name = abi::__cxa_demangle(line.substr(open + 1, plus - open - 1).c_str(),
                                                     nullptr, nullptr, &status);
                    if (status == 0 && name != nullptr) {
                        line = name;
                    }
                    std::free(name);
                }
                out << "  " << line << "\n";
            }
            std::free(static_cast<void*>(symbols));
        }
        return out.str();
    }
};

constexpr glm::ivec2 kSize{96, 72};
/// Frames before counting: timer rings fill, update-every counters wrap, lazily made
/// framebuffers and driver variants exist.
constexpr int kWarmupFrames = 6;
constexpr int kCountedFrames = 4;

using FrameAllocationTest = GlTest;

/// Keeps the compiler from dropping an allocation whose pointer it can see go unused.
void escape(const void* p) {
    asm volatile("" : : "g"(p) : "memory");
}

TEST_F(FrameAllocationTest, TheCounterSeesEveryFormOfAllocation) {
    // The test below means something only if the replacement counts.
    Counting counting;
    void* plain = ::operator new(100);
    void* array = ::operator new[](100);
    void* aligned = ::operator new (100, std::align_val_t{64});
    void* nothrow = ::operator new(100, std::nothrow);
    std::vector<int> v(100); // through the standard allocator
    escape(v.data());
    counting.stop();
    EXPECT_EQ(counting.count(), 5);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(aligned) % 64, 0u);
    for (void* p : {plain, nothrow}) {
        escape(p);
        ::operator delete(p);
    }
    ::operator delete[](array);
    ::operator delete (aligned, std::align_val_t{64});
}

TEST_F(FrameAllocationTest, AFrameOfEveryPresetAllocatesNothing) {
    // Every preset, and the modes that change which passes run (the depth of
    // field's distance from the G-buffer).
    std::vector<std::pair<Preset, std::string>> runs;
    for (const Preset& preset : builtinPresets()) {
        runs.emplace_back(preset, "");
    }
    runs.emplace_back(findPreset("dof"), "dof.precision=gbuffer");
    for (const auto& [preset, extra] : runs) {
        SCOPED_TRACE(preset.name + " " + extra);
        auto r = makeRenderer();
        r->applyPreset(preset);
        r->params().set("scene.texture_size", "128");
        if (!extra.empty()) {
            const std::size_t eq = extra.find('=');
            r->params().set(extra.substr(0, eq), extra.substr(eq + 1));
        }
        FrameInput in;
        in.size = kSize;
        in.camera = presetCamera(preset);
        for (int i = 0; i < kWarmupFrames; ++i) {
            in.time = static_cast<double>(i) * in.dt;
            in.camera.yaw += 7.0f; // culling's visible runs change from frame to frame
            r->render(in);
        }
        long allocations = 0;
        std::size_t largest = 0;
        std::string where;
        {
            Counting counting;
            for (int i = 0; i < kCountedFrames; ++i) {
                in.time = static_cast<double>(kWarmupFrames + i) * in.dt;
                in.camera.yaw += 7.0f;
                r->render(in);
            }
            counting.stop();
            allocations = counting.count();
            largest = counting.largest();
            where = counting.where();
        }
        EXPECT_EQ(allocations, 0) << "in " << kCountedFrames << " frames; the largest was "
                                  << largest << " bytes\n"
                                  << where;
    }
}

} // namespace
} // namespace pfx::test
