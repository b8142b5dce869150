// SPDX-License-Identifier: MIT
#pragma once

#include "Tessellate.h"

#include "scene/Object.h"

#include <osgPovMaterial/MaterialLibrary>

#include <osg/Geometry>
#include <osg/ref_ptr>

namespace osgPov::builder
{

/// A tessellated shape as drawable geometry (float positions and normals, indexed triangles).
osg::ref_ptr<osg::Geometry> createMeshGeometry(const TriangleMesh& mesh);
/// An infinite plane: a fan around one point of the plane with four vertices at infinity
/// (w = 0), so it reaches the horizon exactly. The w values are vertex attribute
/// `vertexWAttribute`; draw it under a StateSet with the define POV_VERTEX_W. Its bound is a
/// small box at that point, and it is drawn with culling off, since no finite bound contains it.
osg::ref_ptr<osg::Geometry> createPlaneGeometry(const scene::Plane& plane);

/// The attribute index createPlaneGeometry puts w in: where osgPovMaterial binds povVertexW.
inline constexpr unsigned vertexWAttribute = osgPovMaterial::MaterialLibrary::vertexWAttribute;

/// True when the geometry carries per-vertex w (needs POV_VERTEX_W).
bool hasVertexW(const osg::Geometry& geometry);

/// A sphere drawn as the box around it, whose fragments cast rays at the true sphere: exact
/// silhouette, depth and normals from 12 triangles (shaders/pov_impostor.glsl). Its centre and
/// radius travel in every vertex, attribute `sphereAttribute`; draw it under a StateSet with
/// the define POV_IMPOSTOR_SPHERE (MaterialLibrary::impostorStateSet). Null for a radius of 0
/// or a point that is not finite (the tessellated path warns of those).
osg::ref_ptr<osg::Geometry> createSphereImpostorGeometry(const scene::Sphere& sphere);

/// The attribute index of a sphere's centre and radius: where osgPovMaterial binds povSphere.
inline constexpr unsigned sphereAttribute = osgPovMaterial::MaterialLibrary::sphereAttribute;

/// True when the geometry is a sphere's box (needs POV_IMPOSTOR_SPHERE).
bool isSphereImpostor(const osg::Geometry& geometry);

/// The number of triangles a geometry draws.
unsigned countTriangles(const osg::Geometry& geometry);

} // namespace osgPov::builder
