// The vertex-cache order (scene/VertexCache.h) on the park's meshes: every
// mesh keeps exactly its triangles, each with its winding (the image cannot
// change); the vertex shader runs per triangle through a 32-entry FIFO cache
// fall from about one to about two thirds over the park; the FIFO count itself
// on cases worked by hand.

#include "scene/VertexCache.h"
#include "scene/Park.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

namespace pfx {
namespace {

using Triangle = std::array<std::uint32_t, 3>;

/// The mesh's triangles, each rotated to start at its least index (winding kept), sorted.
std::vector<Triangle> triangles(const std::vector<std::uint32_t>& indices) {
    std::vector<Triangle> out;
    for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
        Triangle t{indices[i], indices[i + 1], indices[i + 2]};
        const auto least = std::min_element(t.begin(), t.end());
        std::rotate(t.begin(), least, t.end());
        out.push_back(t);
    }
    std::sort(out.begin(), out.end());
    return out;
}

TEST(VertexCacheTest, EveryMeshKeepsItsTrianglesAndTheirWinding) {
    const Scene park = buildPark(ParkOptions{});
    for (std::size_t m = 0; m < park.meshes.size(); ++m) {
        SCOPED_TRACE(park.meshNames[m]);
        const MeshData& mesh = park.meshes[m];
        const std::vector<std::uint32_t> ordered = vertexCacheOrder(mesh);
        ASSERT_EQ(ordered.size(), mesh.indices.size());
        EXPECT_EQ(triangles(ordered), triangles(mesh.indices));
    }
}

TEST(VertexCacheTest, TheParksVertexShaderRunsFallByAThird) {
    const Scene park = buildPark(ParkOptions{});
    double before = 0.0;
    double after = 0.0;
    double count = 0.0;
    for (const Instance& instance : park.instances) { // weighted by use, as drawn
        const MeshData& mesh = park.meshes[static_cast<std::size_t>(instance.mesh)];
        const double n = static_cast<double>(mesh.triangleCount());
        before += fifoMissesPerTriangle(mesh.indices, 32) * n;
        after += fifoMissesPerTriangle(vertexCacheOrder(mesh), 32) * n;
        count += n;
    }
    ASSERT_GT(count, 100000.0);
    before /= count;
    after /= count;
    EXPECT_GT(before, 0.95); // as built: rows of a grid, the row before already evicted
    EXPECT_LT(after, 0.75) << "before " << before;
    EXPECT_LT(after, before * 0.7);
}

TEST(VertexCacheTest, FifoMissesCountedByHand) {
    // Two triangles sharing an edge: 4 vertices for 2 triangles.
    const std::vector<std::uint32_t> quad = {0, 1, 2, 2, 1, 3};
    EXPECT_DOUBLE_EQ(fifoMissesPerTriangle(quad, 32), 2.0);
    // With one entry only the last vertex is kept: 0 1 2 | 2 hit, 1 miss, 3 miss.
    EXPECT_DOUBLE_EQ(fifoMissesPerTriangle(quad, 1), 2.5);
    EXPECT_DOUBLE_EQ(fifoMissesPerTriangle({}, 32), 0.0);
    MeshData empty;
    EXPECT_TRUE(vertexCacheOrder(empty).empty());
    // Not a triangle list of its vertices: left as it is, not read out of range.
    MeshData bad;
    bad.vertices.resize(3);
    bad.indices = {0, 1, 2, 2, 1, 7};
    EXPECT_EQ(vertexCacheOrder(bad), bad.indices);
    bad.indices = {0, 1, 2, 2};
    EXPECT_EQ(vertexCacheOrder(bad), bad.indices);
}

} // namespace
} // namespace pfx
