// SPDX-License-Identifier: MIT
#pragma once
// A sphere sweep's spline as POV-Ray builds it: one cubic (or linear) segment per run of
// spheres, the centre and the radius interpolated alike, and the single spheres that close
// the segments' ends. The union of the spheres along all segments is the shape.

#include "Object.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <vector>

namespace osgPov::scene
{

/// One piece of the sweep for u in [0, 1]: centre (x, y, z) and radius (w) are
/// Σ coefficients[k] · u^k.
struct SweepSegment
{
    std::array<glm::dvec4, 4> coefficients{};

    glm::dvec4 at(double u) const;
    glm::dvec4 derivative(double u) const;
};

/// The fewest spheres each spline takes (POV-Ray's parse error below it): 2 linear, 4 cubic.
int sphereSweepMinimumSpheres(SweepSpline spline);

/// The segments: N − 1 for a linear sweep (sphere i to i + 1), N − 3 for the cubic ones
/// (spheres i .. i + 3, POV-Ray's Catmull-Rom and uniform B-spline matrices).
std::vector<SweepSegment> sphereSweepSegments(const SphereSweep& sweep);

/// The spheres POV-Ray adds where segments begin and where the last one ends: the shape's
/// round ends and the joints between linear segments.
std::vector<glm::dvec4> sphereSweepJoints(const std::vector<SweepSegment>& segments);

/// Whether p lies inside some sphere of the sweep.
bool insideSphereSweep(const SphereSweep& sweep, const glm::dvec3& p);

struct SweepHit
{
    double t = 0.0;
    glm::dvec3 normal{0.0}; ///< away from the centre of the sphere the point lies on
};

/// The crossings of the line o + t·d (own space) with the union's surface, ascending, where the
/// line meets its box; each to about 1e-15 of the box (bisection), found by sphere tracing.
std::vector<SweepHit> sphereSweepHits(const SphereSweep& sweep, const glm::dvec3& o,
                                      const glm::dvec3& d);

/// The extent of all the sweep's spheres (sampled densely along each segment); false when
/// it has no segment.
bool sphereSweepBounds(const SphereSweep& sweep, glm::dvec3& lo, glm::dvec3& hi);

} // namespace osgPov::scene
