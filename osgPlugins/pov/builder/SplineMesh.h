// SPDX-License-Identifier: MIT
#pragma once

// Shapes made from 2D splines (scene/Spline2.h) as triangle meshes: lathe (the spline turned
// about y).

#include "Tessellate.h"

#include "scene/Object.h"

namespace osgPov::builder
{

/// A lathe: `tessellation.sphereSegments` steps around y; a curved segment is sampled a sixth
/// as many times (at least 8), a linear one only at its ends. Normals are the profile's: smooth
/// along a curved spline, each linear segment flat, as POV-Ray shades them. The mesh is `solid`
/// when the profile closes (its ends meet, or both lie on the axis).
TriangleMesh tessellateLathe(const scene::Lathe& lathe, const Tessellation& tessellation);

} // namespace osgPov::builder
