// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

namespace osgPov::scene
{

/// The real roots of a t² + b t + c in `roots`, ascending, and their number; `a` may be 0.
int solveQuadratic(double a, double b, double c, double roots[2]);

/// The real roots in [lo, hi] of the polynomial c[0] + c[1] x + c[2] x² + ..., ascending; a
/// double root is found only where the polynomial is exactly zero at it.
std::vector<double> realRootsIn(const std::vector<double>& c, double lo, double hi);

} // namespace osgPov::scene
