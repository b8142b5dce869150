// SPDX-License-Identifier: MIT
#pragma once

#include "Tessellate.h"

#include "scene/Object.h"

namespace osgPov::builder
{

/// A julia_fractal's surface by marching tetrahedra (ImplicitSurface.h) over the cells its set
/// reaches within POV-Ray's bounding box: vertices on the boundary of POV-Ray's inside test,
/// normals POV-Ray's (scene/JuliaFractal.h).
TriangleMesh tessellateJuliaFractal(const scene::JuliaFractal& julia, const Tessellation& t);

} // namespace osgPov::builder
