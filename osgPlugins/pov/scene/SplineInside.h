// SPDX-License-Identifier: MIT
#pragma once

#include "Object.h"

#include <glm/vec3.hpp>

namespace osgPov::scene
{

/// POV-Ray's inside tests of the spline shapes, in their own coordinates. A lathe holds the
/// points whose (radius, height) lies inside its curve by the even-odd rule (a ray outwards
/// crosses the curve an odd number of times); a prism the points between its heights whose
/// (x, z), for a conic sweep (x/y, z/y), its closed curves hold by the same rule; a sor the
/// points within its heights whose squared radius is below its curve's.
bool insideLathe(const Lathe& lathe, const glm::dvec3& p);
bool insidePrism(const Prism& prism, const glm::dvec3& p);
/// Inside the prism's curves (even-odd) at q = (x, z) of its section (a conic prism's at
/// height 1).
bool insidePrismSection(const Prism& prism, const glm::dvec2& q);
bool insideSor(const Sor& sor, const glm::dvec3& p);

} // namespace osgPov::scene
