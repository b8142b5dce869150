// SPDX-License-Identifier: MIT
#pragma once

// A parametric surface as a triangle mesh: its three functions sampled on a grid over the
// u, v rectangle, the normals from their partial derivatives, cut to the container.

#include "Tessellate.h"

namespace osgPov::builder
{

/// Two cells per `tessellation.implicitCells` along u and along v. Points where a function
/// is not finite leave their cells out; nothing is drawn if a function is missing.
TriangleMesh tessellateParametric(const scene::Parametric& parametric,
                                  const Tessellation& tessellation);

} // namespace osgPov::builder
