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
bool insideSor(const Sor& sor, const glm::dvec3& p);

} // namespace osgPov::scene
