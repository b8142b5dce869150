// SPDX-License-Identifier: MIT
#pragma once

// A sphere sweep as a triangle mesh: along each segment the envelope of its moving sphere (a
// tube whose rings are the circles where each sphere touches its neighbours), and whole
// spheres where the envelope ends or turns a corner. Every vertex lies on one of the sweep's
// spheres, so the nearest surface drawn is the union's surface.

#include "Tessellate.h"

namespace osgPov::builder
{

/// `tessellation.sphereSegments` around each ring; rings as many as the spine turns by a
/// segment's angle (at least 16 per cubic segment); the end spheres tessellated as spheres are.
TriangleMesh tessellateSphereSweep(const scene::SphereSweep& sweep,
                                   const Tessellation& tessellation);

} // namespace osgPov::builder
