// SPDX-License-Identifier: MIT
#pragma once

#include "scene/Object.h"

#include <osgPovMaterial/MaterialLibrary>

#include <osg/Geometry>
#include <osg/ref_ptr>

namespace osgPov::builder
{

/// How finely curved shapes are tessellated.
struct Tessellation
{
    /// Segments around a sphere's equator; half as many rings pole to pole. 96 keeps the
    /// silhouette within r·5.4e-4 of the true sphere.
    int sphereSegments = 96;
};

/// Triangles with per-vertex normals, in the shape's own (object) coordinates.
osg::ref_ptr<osg::Geometry> createSphereGeometry(const scene::Sphere& sphere,
                                                 const Tessellation& tessellation);
osg::ref_ptr<osg::Geometry> createBoxGeometry(const scene::Box& box);
/// An infinite plane: a fan around one point of the plane with four vertices at infinity
/// (w = 0), so it reaches the horizon exactly. The w values are vertex attribute
/// `vertexWAttribute`; draw it under a StateSet with the define POV_VERTEX_W. Its bound is a
/// small box at that point, and it is drawn with culling off, since no finite bound contains it.
osg::ref_ptr<osg::Geometry> createPlaneGeometry(const scene::Plane& plane);

/// The attribute index createPlaneGeometry puts w in: where osgPovMaterial binds povVertexW.
inline constexpr unsigned vertexWAttribute = osgPovMaterial::MaterialLibrary::vertexWAttribute;

/// True when the geometry carries per-vertex w (needs POV_VERTEX_W).
bool hasVertexW(const osg::Geometry& geometry);

/// The number of triangles a geometry draws.
unsigned countTriangles(const osg::Geometry& geometry);

} // namespace osgPov::builder
