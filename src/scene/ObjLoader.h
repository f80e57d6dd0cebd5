#pragma once
/// Wavefront OBJ loading (tinyobjloader) into a MeshData: triangulated,
/// missing normals computed (area-weighted), missing UVs generated (spherical
/// projection around the bounding box centre), tangents computed, degenerate
/// triangles dropped.

#include "scene/Mesh.h"

#include <filesystem>
#include <string>

namespace pfx {

/// Limit on triangles accepted from a file (larger files are refused, not truncated).
inline constexpr std::size_t kMaxObjTriangles = 4'000'000;

/// Throws UsageError naming the file and the problem: missing, empty,
/// unparsable, no triangles, too many triangles.
MeshData loadObj(const std::filesystem::path& path);

/// Scales and centres a mesh so its bounding box is centred on the origin
/// with its largest side equal to `size`.
void normalizeToSize(MeshData& mesh, float size);

} // namespace pfx
