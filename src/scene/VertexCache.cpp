#include "scene/VertexCache.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <deque>

namespace pfx {

std::vector<std::uint32_t> vertexCacheOrder(const MeshData& mesh) {
    const bool valid = mesh.indices.size() % 3 == 0 &&
                       std::all_of(mesh.indices.begin(), mesh.indices.end(),
                                   [&](std::uint32_t i) { return i < mesh.vertices.size(); });
    if (!valid) { // not a triangle list of its vertices: left as it is
        return mesh.indices;
    }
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
