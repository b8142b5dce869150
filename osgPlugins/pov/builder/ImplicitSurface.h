// SPDX-License-Identifier: MIT
#pragma once

// Implicit surfaces f(p) = 0 as triangle meshes, by marching tetrahedra: every cell of a
// regular grid is cut into six tetrahedra around its diagonal, the same way in every cell, so
// neighbouring cells agree on their shared faces and the mesh has no cracks. Each vertex is
// found on its grid edge by root finding on f itself (not by linear interpolation), and its
// normal is f's gradient, so the mesh lies on the surface up to the root finder's tolerance
// and shades as the analytic surface.

#include "Tessellate.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <functional>

namespace osgPov::builder
{

/// A scalar field, negative inside, and its gradient (pointing outwards).
struct ImplicitFunction
{
    std::function<double(const glm::dvec3&)> value;
    std::function<glm::dvec3(const glm::dvec3&)> gradient;
};

/// An axis-aligned box of the field's space.
struct GridBox
{
    glm::dvec3 lo{-1.0};
    glm::dvec3 hi{1.0};
};

/// The axis-aligned box around the eight corners of lo..hi mapped by `m`.
GridBox movedBox(const glm::dvec3& lo, const glm::dvec3& hi, const glm::dmat4& m);

/// The surface f = 0 inside `box`, with `cells` grid cells along the box's longest side (the
/// cells about cubes, but at least four across every side). `closed`: everything outside the box
/// counts as outside, so the mesh is the boundary of {f < 0} ∩ box — closed, with caps on the box's
/// faces where f < 0 reaches them (what CSG needs); otherwise it is left open where it leaves the
/// box.
TriangleMesh meshImplicit(const ImplicitFunction& f, const GridBox& box, int cells, bool closed);
/// The same on a grid of `cells` cells along each axis.
TriangleMesh meshImplicit(const ImplicitFunction& f, const GridBox& box, const glm::ivec3& cells,
                          bool closed);

/// How many cells a `cells` grid over `box` has along each axis: about cubes, `cells` along the
/// longest side, but at least `fewestAcross` across every side (abyss.pov's cable is 0.06 by 100
/// units: a grid one cell thick would see nothing in it).
glm::ivec3 gridCells(const GridBox& box, int cells, int fewestAcross = 4);

/// The smallest box, made of whole cells of a `cells` grid over `box`, that holds every cell
/// the surface crosses (sign changes at its corners), grown by one cell on each side and kept
/// within `box`; false when no cell is crossed. Where `keep` is given, only the cells with a
/// corner it holds at count (the part a clipped_by keeps). `touches` (optional) gets, per side
/// of each axis (index 2·axis for the low side, 2·axis + 1 for the high), whether a crossed
/// cell lies on it.
bool surfaceExtent(const ImplicitFunction& f, const GridBox& box, int cells, GridBox& extent,
                   bool (*touches)[6] = nullptr,
                   const std::function<bool(const glm::dvec3&)>& keep = nullptr);

} // namespace osgPov::builder
