// SPDX-License-Identifier: MIT
#pragma once

// Intersection and difference by classifying surfaces instead of intersecting meshes: each
// leaf's tessellated surface is kept where the CSG's rules keep it (inside or outside its
// siblings, by POV-Ray's own inside tests of the shapes) and cut where that changes. It needs
// no closed, non-self-intersecting meshes, so it serves where corefinement cannot: sphere
// sweeps, shapes that only touch, meshes with an inside_vector that are not closed.

#include "CsgMesh.h"

#include <optional>

namespace osgPov::builder
{

/// The CSG `object` (in its own coordinates, as evaluateCsg gives it) as the kept parts of its
/// leaves' surfaces; planes and polynomials within the box the CSG closes (builder/CsgExtent.h)
/// or else within its finite leaves' box. nullopt when a leaf has no surface mesh here (a
/// shape with no typed form) or nothing finite bounds it: the caller keeps what it has.
std::optional<std::vector<CsgPart>> classifyCsg(const scene::Object& object,
                                                const scene::Texture& texture,
                                                const Tessellation& tessellation);

} // namespace osgPov::builder
