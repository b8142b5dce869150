// SPDX-License-Identifier: MIT
#pragma once

// Where a CSG object can draw anything: the box of the convex region its planes, its finite
// children's boxes, its polynomials' surfaces and its bounded_by and clipped_by objects leave.
// POV-Ray bounds an intersection of planes by infinity; the mesh of its planes and polynomials
// needs the finite box they close.

#include "ImplicitSurface.h"

#include "scene/Object.h"

#include <optional>

namespace osgPov::builder
{

/// The box (in the coordinates `toRoot` maps `object`'s parent's to) that holds all of
/// `object`'s inside; nullopt when that reaches `limit` units from the origin along an axis.
std::optional<GridBox> csgExtent(const scene::Object& object, const glm::dmat4& toRoot,
                                 double limit);

} // namespace osgPov::builder
