// SPDX-License-Identifier: MIT
#pragma once

// Shapes made from 2D profiles as triangle meshes: lathe and sor (splines turned about y, see
// scene/Spline2.h), prism (closed splines swept along y), ovus (three arcs turned about y).

#include "Tessellate.h"

#include "scene/Object.h"

namespace osgPov::builder
{

/// A lathe: `tessellation.sphereSegments` steps around y; a curved segment is sampled a sixth
/// as many times (at least 8), a linear one only at its ends. Normals are the profile's: smooth
/// along a curved spline, each linear segment flat, as POV-Ray shades them. The mesh is `solid`
/// when the profile closes (its ends meet, or both lie on the axis).
TriangleMesh tessellateLathe(const scene::Lathe& lathe, const Tessellation& tessellation);

/// A prism: each curve sampled as a lathe's profile, its walls from h1 to h2 with the curve's
/// normals, its two faces (unless `open`) the even-odd inside of all curves, triangulated by
/// CGAL. A conic prism scales each height's section by that height.
TriangleMesh tessellatePrism(const scene::Prism& prism, const Tessellation& tessellation);

/// A surface of revolution: its cubic segments sampled in height, turned about y, closed by
/// its base and cap discs unless `open`.
TriangleMesh tessellateSor(const scene::Sor& sor, const Tessellation& tessellation);

/// An ovus: its three arcs (scene/Ovus.h) turned about y, `tessellation.sphereSegments` steps
/// around and as many along a half circle of the larger sphere.
TriangleMesh tessellateOvus(const scene::Ovus& ovus, const Tessellation& tessellation);

/// A polygon: its loops triangulated in its plane (even-odd), one flat normal.
TriangleMesh tessellatePolygon(const scene::Polygon& polygon);

} // namespace osgPov::builder
