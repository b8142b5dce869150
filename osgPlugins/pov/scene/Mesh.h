// SPDX-License-Identifier: MIT
#pragma once

#include "Texture.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace osgPov::scene
{

/// One face of a mesh: indices into its MeshData's arrays.
struct MeshTriangle
{
    std::array<std::uint32_t, 3> vertices{};
    /// Into MeshData::normals; meaningful only when `smooth`.
    std::array<std::uint32_t, 3> normals{};
    /// Into MeshData::uvs; meaningful only when `hasUv`.
    std::array<std::uint32_t, 3> uvs{};
    bool smooth = false;
    bool hasUv = false;
    /// Into MeshData::textures per corner, -1 for the object's own texture. The three differ
    /// only for a mesh2 face with three texture indices, which POV-Ray interpolates.
    std::array<std::int32_t, 3> textures{-1, -1, -1};
};

/// The immutable data of `mesh {}` and `mesh2 {}`, shared by every copy of a declared mesh.
struct MeshData
{
    std::vector<glm::dvec3> vertices;
    std::vector<glm::dvec3> normals; // unit length, or zero when written as zero
    std::vector<glm::dvec2> uvs;     // kept for uv_mapping (not used yet)
    /// mesh drops its degenerate triangles; mesh2 keeps them (they count in its bounds, as in
    /// POV-Ray), and they are never drawn nor hit.
    std::vector<MeshTriangle> triangles;
    /// Per-triangle textures (mesh: `texture { T }` in a triangle; mesh2: texture_list).
    std::vector<Texture> textures;
    /// `inside_vector`: the mesh has an inside, found by counting crossings along it. Without
    /// it a mesh is only a surface (POV-Ray's inside() refuses it, CSG sees no inside).
    std::optional<glm::dvec3> insideVector;
    /// Written as mesh2 (the keyword the writer gives it back).
    bool mesh2 = false;
};

/// `mesh { triangle {...} ... }` and `mesh2 { vertex_vectors ... face_indices ... }`.
struct Mesh
{
    std::shared_ptr<const MeshData> data;
};

} // namespace osgPov::scene
