#pragma once
/// Triangle order for a GPU's post-transform vertex cache: a vertex shared by
/// several triangles is shaded once if they come close together in the index
/// buffer. The order changes nothing that is drawn (the same triangles, each
/// with its winding), only how often the vertex shader runs.

#include "scene/Mesh.h"

#include <cstdint>
#include <span>
#include <vector>

namespace pfx {

/// The indices of `mesh` reordered for the vertex cache (meshoptimizer's
/// vertex-cache optimisation); as they are if they are not a triangle list
/// of the mesh's vertices.
std::vector<std::uint32_t> vertexCacheOrder(const MeshData& mesh);

/// Vertex shader runs per triangle through a first-in first-out cache of
/// `entries` vertices (the average cache miss ratio, ACMR): 3 with no reuse,
/// about 0.5 at best on a regular grid.
double fifoMissesPerTriangle(std::span<const std::uint32_t> indices, int entries);

} // namespace pfx
