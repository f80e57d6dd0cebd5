#pragma once
/// CPU work started early and waited for later (the start's textures and maps): on a
/// thread of its own where the platform has threads, else run when its result is first
/// asked for. The browser's build has no threads, and its library's std::async waits
/// forever for one.

#include <future>
#include <utility>

namespace pfx {

template <class F, class... Args> auto startTask(F&& f, Args&&... args) {
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
    constexpr auto policy = std::launch::deferred;
#else
    constexpr auto policy = std::launch::async | std::launch::deferred;
#endif
    return std::async(policy, std::forward<F>(f), std::forward<Args>(args)...);
}

} // namespace pfx
