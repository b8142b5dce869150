// SPDX-License-Identifier: MIT
#pragma once

#include <glm/vec3.hpp>

#include <vector>

namespace osgPov::scene
{

/// The real roots of a t² + b t + c in `roots`, ascending, and their number; `a` may be 0.
int solveQuadratic(double a, double b, double c, double roots[2]);

/// The real roots in [lo, hi] of the polynomial c[0] + c[1] x + c[2] x² + ..., ascending; a
/// double root is found only where the polynomial is exactly zero at it.
std::vector<double> realRootsIn(const std::vector<double>& c, double lo, double hi);

/// The parameters t, ascending, where the line o + t·d (d ≠ 0) crosses the torus about the y
/// axis through the origin, (|x|² + R² − r²)² = 4 R² (x² + z²): a ring torus, or, with the
/// minor radius above the major one, a spindle torus's apple and lemon alike.
std::vector<double> torusCrossings(double major, double minor, const glm::dvec3& o,
                                   const glm::dvec3& d);

} // namespace osgPov::scene
