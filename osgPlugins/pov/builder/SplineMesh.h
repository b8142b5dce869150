// SPDX-License-Identifier: MIT
#pragma once

// Shapes made from 2D splines (scene/Spline2.h) as triangle meshes: lathe (the spline turned
// about y) and prism (closed splines swept along y).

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

/// A polygon: its loops triangulated in its plane (even-odd), one flat normal.
TriangleMesh tessellatePolygon(const scene::Polygon& polygon);

} // namespace osgPov::builder
