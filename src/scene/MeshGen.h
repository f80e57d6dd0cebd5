#pragma once
/// Mesh generators. All produce unit normals pointing outward, tangents
/// orthogonal to the normals (w = handedness), and UVs; triangles are
/// counter-clockwise seen from outside. Surfaces are tessellated finely
/// (edge length about `maxEdge`) because the fisheye lens projects per
/// vertex and straight edges would stay straight otherwise.

#include "scene/Mesh.h"

namespace pfx::meshgen {

/// How box faces map texture coordinates.
enum class BoxUv {
    PerFace, ///< each face spans [0,1]^2 (the paint wall's front face)
    Metric,  ///< u, v in metres along the face (textures tile at world scale)
};

/// A grid in the XZ plane centred on the origin, normal +Y, `cells` quads,
/// UV = position in metres * uvScale (u along +X, v along -Z).
MeshData grid(glm::vec2 size, glm::ivec2 cells, float uvScale = 1.0f);

/// A box centred on the origin, each face subdivided so no edge exceeds maxEdge.
/// Face order: +X, -X, +Y, -Y, +Z, -Z. PerFace UVs: u to the right, v up when the
/// face is seen from outside (+Y and -Y faces: v towards -Z / +Z).
MeshData box(glm::vec3 size, float maxEdge = 0.5f, BoxUv uv = BoxUv::Metric);

/// A UV sphere centred on the origin; u around +Y (0 at +X), v from south to north pole.
MeshData sphere(float radius, int slices = 32, int stacks = 16);
/// How far inside the true sphere sphere(1, slices, stacks)'s faces reach at most (at
/// the middle of an equatorial cell's diagonal), as a fraction of the radius: also a
/// bound of how far its outline lies inside the sphere's.
float sphereDepthError(int slices, int stacks);

/// A cylinder from y = 0 to y = height; `caps` adds the top and bottom discs.
MeshData cylinder(float radius, float height, int slices = 24, int stacks = 4, bool caps = true);

/// A cone with its base disc at y = 0 and apex at y = height (with a base cap).
MeshData cone(float radius, float height, int slices = 24, int stacks = 4);
/// How far inside the true cone cone(1, h, slices, stacks)'s faces reach at most (at
/// the middle of a base edge), as a fraction of the base radius (whatever the stacks:
/// the side's rows lie in the same planes).
float coneDepthError(int slices);

/// A torus around +Y centred on the origin: ring radius R, tube radius r.
MeshData torus(float ringRadius, float tubeRadius, int segments = 48, int sides = 16);

/// A (p, q) torus knot: the curve winds p times around the axis and q times
/// through the hole; a tube of radius `tubeRadius` follows it.
MeshData torusKnot(int p, int q, float radius, float tubeRadius, int segments = 256,
                   int sides = 24);

/// Recomputes tangents from positions and UVs (per-triangle dP/du, dP/dv
/// accumulated per vertex, Gram-Schmidt against the normal). Vertices whose
/// UVs are degenerate get any unit tangent orthogonal to the normal.
void computeTangents(MeshData& mesh);

/// Transforms positions by `m`, normals by its inverse transpose (re-normalised),
/// tangents by `m` then re-orthogonalised against the new normal (so they stay in
/// the surface under shear); flips triangle winding when det(m) < 0.
void transform(MeshData& mesh, const glm::mat4& m);

/// Appends `other` to `mesh` (indices offset).
void append(MeshData& mesh, const MeshData& other);

} // namespace pfx::meshgen
