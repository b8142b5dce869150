// SPDX-License-Identifier: MIT
#pragma once

// Shapes as triangle meshes, in plain GLM: what both the drawn geometry (MeshGeometry) and the
// CSG booleans (CsgMesh) start from.

#include "scene/Object.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace osgPov::builder
{

/// How finely curved shapes are tessellated.
struct Tessellation
{
    /// Segments around a sphere's equator (half as many rings pole to pole), and around
    /// cylinders, cones, discs and both circles of a torus (the tube gets half as many). 96
    /// keeps a silhouette within r·5.4e-4 of the true circle.
    int sphereSegments = 96;
    /// Grid cells along the longest side of an implicit surface's box (polynomials). Their
    /// vertices lie on the surface, so a cell of two pixels keeps the silhouette well within a
    /// pixel; the builder lowers it for surfaces small on screen.
    int implicitCells = 64;
};

/// Triangles with a normal per vertex, counter-clockwise seen from outside. Vertices are split
/// where the surface has an edge (a cylinder's rim, a box's corners), so each carries the
/// normal of its own face; `solid` meshes still close up exactly when the vertices with equal
/// positions are welded, which is what CSG needs.
struct TriangleMesh
{
    std::vector<glm::dvec3> positions;
    std::vector<glm::dvec3> normals; // unit length, one per position
    /// POV-Ray's uv coordinates (what uv_mapping reads), one per position; empty where the
    /// shape gives none.
    std::vector<glm::dvec2> uvs;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    /// The mesh bounds a volume (a sphere, a closed cylinder ...), not only a surface (a disc, a
    /// triangle, an open cylinder).
    bool solid = false;
};

/// The finite shapes in their own coordinates. Returns an empty mesh for a plane, CSG and an
/// unrendered shape, which are not a single triangle mesh.
TriangleMesh tessellate(const scene::Shape& shape, const Tessellation& tessellation);

/// The faces of a mesh that wear one texture.
struct MeshPart
{
    /// Into MeshData::textures; -1 for the object's own texture.
    int texture = -1;
    TriangleMesh mesh;
};

/// A mesh split by the texture of its faces, in the order each texture first appears. A mesh2
/// face with a texture per corner goes with its first corner's (`perCornerTextures` is then
/// set, when given). Degenerate faces are left out.
std::vector<MeshPart> tessellateMeshParts(const scene::MeshData& mesh,
                                          bool* perCornerTextures = nullptr);

/// Moves `mesh` by `matrix`: positions, normals (by the inverse transpose, unit length again)
/// and, for a mirroring matrix, the winding.
void transformMesh(TriangleMesh& mesh, const glm::dmat4& matrix);

/// Two unit vectors that make a right-handed frame (u, v, axis) with the unit `axis`.
void frameAround(const glm::dvec3& axis, glm::dvec3& u, glm::dvec3& v);

/// A box with the given corners (any order), as `box {}` tessellates.
TriangleMesh tessellateBox(const glm::dvec3& corner1, const glm::dvec3& corner2);

} // namespace osgPov::builder
