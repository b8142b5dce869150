// SPDX-License-Identifier: MIT
#include "JuliaFractalMesh.h"

#include "ImplicitSurface.h"

#include "scene/JuliaFractal.h"

#include <algorithm>

namespace osgPov::builder
{

TriangleMesh tessellateJuliaFractal(const scene::JuliaFractal& julia, const Tessellation& t)
{
    const int cells = std::max(1, t.implicitCells);
    const double r = scene::juliaBoundRadius(julia);
    const double margin = 2.0 * r / cells;
    const ImplicitFunction f{[&](const glm::dvec3& p) { return scene::juliaField(julia, p); },
                             [&](const glm::dvec3& p) { return scene::juliaNormal(julia, p); }};
    // The set is often much smaller than its bounding sphere: a first grid finds where it is,
    // the second spends all its cells there.
    GridBox extent;
    if (!surfaceExtent(f, {glm::dvec3(-r - margin), glm::dvec3(r + margin)}, cells, extent))
    {
        return {};
    }
    TriangleMesh mesh = meshImplicit(f, extent, cells, true);
    mesh.solid = true;
    return mesh;
}

} // namespace osgPov::builder
