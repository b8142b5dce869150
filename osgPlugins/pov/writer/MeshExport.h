// SPDX-License-Identifier: MIT
#pragma once
// One osg::Geometry as a POV-Ray mesh2: every triangle-making primitive set of every draw
// kind, the vertex attributes it has and no others.

#include <osg/Geometry>

#include <array>
#include <string>
#include <vector>

namespace osgPov::writer
{

/// The triangles of a geometry as vertex indices, in the winding OSG draws them.
struct GeometryTriangles
{
    std::vector<std::array<unsigned, 3>> triangles;
    /// Primitive sets that make no triangles (points, lines), by their GL mode's name.
    std::vector<std::string> skippedModes;
    /// Triangles left out because an index lies past the vertex array.
    unsigned outOfRange = 0;
    /// Triangles left out because two of their corners are the same vertex.
    unsigned degenerate = 0;
    /// Triangles left out because a corner is not a finite point (NaN or infinite).
    unsigned nonFinite = 0;
};

/// Triangles, triangle strips and fans, quads, quad strips and polygons of DrawArrays,
/// DrawArrayLengths and DrawElements of every index type.
GeometryTriangles triangulate(const osg::Geometry& geometry);

/// What a mesh2 needs besides its geometry: the texture text of each vertex colour
/// (per-vertex colours become a texture_list that POV-Ray interpolates), or empty.
struct VertexColourTextures
{
    /// texture { … } text for a colour (rgb, alpha), supplied by the caller's material rule.
    std::vector<std::string> textures;
    /// For each vertex, its index in `textures`.
    std::vector<unsigned> ofVertex;
};

/// The mesh2 text (without a closing transform or texture) of `geometry`'s triangles. Normals
/// are written only where the geometry has one per vertex, uv vectors only where it has
/// texture coordinates on unit 0. Returns "" when no triangle is left.
std::string mesh2Text(const osg::Geometry& geometry, const GeometryTriangles& triangles,
                      const VertexColourTextures* colours);

/// The node kit's infinite plane (one finite vertex, the rest at infinity along the plane,
/// one normal): `plane { normal, distance }` text, or "" for any other geometry.
std::string infinitePlaneText(const osg::Geometry& geometry);

/// The node kit's ray-cast sphere (a box whose vertices all carry one centre and radius in
/// MaterialLibrary::sphereAttribute): `sphere { centre, radius }` text, or "" for any other
/// geometry.
std::string impostorSphereText(const osg::Geometry& geometry);

/// How far from its centre a plane drawn to infinity reaches in the mesh written for it.
constexpr double farReach = 1e6;

/// The vertices of `geometry` as doubles (Vec3Array, Vec3dArray, Vec4Array with w ≠ 0,
/// Vec2Array), points at infinity `farReach` away; empty when it has none of those.
std::vector<osg::Vec3d> vertexPositions(const osg::Geometry& geometry);

} // namespace osgPov::writer
