#include "scene/VertexCache.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <deque>

namespace pfx {

std::vector<std::uint32_t> vertexCacheOrder(const MeshData& mesh) {
    std::vector<std::uint32_t> out(mesh.indices.size());
    if (!out.empty()) {
        meshopt_optimizeVertexCache(out.data(), mesh.indices.data(), mesh.indices.size(),
                                    mesh.vertices.size());
    }
    return out;
}

double fifoMissesPerTriangle(std::span<const std::uint32_t> indices, int entries) {
    if (indices.size() < 3 || entries < 1) {
        return 0.0;
    }
    std::deque<std::uint32_t> cache;
    std::size_t misses = 0;
    for (const std::uint32_t i : indices) {
        if (std::find(cache.begin(), cache.end(), i) == cache.end()) {
            ++misses;
            cache.push_back(i);
            if (cache.size() > static_cast<std::size_t>(entries)) {
                cache.pop_front();
            }
        }
    }
    return static_cast<double>(misses) / static_cast<double>(indices.size() / 3);
}

} // namespace pfx
