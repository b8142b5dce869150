// SPDX-License-Identifier: MIT
#pragma once

// The 2D splines of lathe and prism: each segment a cubic in t from 0 to 1, built from the
// points as POV-Ray 3.7 builds it (linear: two points; quadratic: the first point steers the
// curve from the second to the third; cubic: Catmull–Rom through the middle two of four;
// bezier: four control points per segment).

#include <glm/common.hpp>
#include <glm/vec2.hpp>

#include <vector>

namespace osgPov::scene
{

enum class SplineType
{
    Linear,
    Quadratic,
    Cubic,
    Bezier
};

/// a·t³ + b·t² + c·t + d for t in [0, 1].
struct SplineSegment
{
    glm::dvec2 a{0.0};
    glm::dvec2 b{0.0};
    glm::dvec2 c{0.0};
    glm::dvec2 d{0.0};

    glm::dvec2 at(double t) const { return ((a * t + b) * t + c) * t + d; }
    glm::dvec2 tangent(double t) const { return (3.0 * a * t + 2.0 * b) * t + c; }
};

/// The segment of `type` that starts at points[i] (the control points it takes after it).
SplineSegment splineSegment(SplineType type, const std::vector<glm::dvec2>& points, std::size_t i);

/// How many points after the first a segment reads (1 linear, 2 quadratic, 3 cubic and bezier).
int splineReach(SplineType type);

/// The fewest points a lathe of this type needs, as POV-Ray checks them.
int latheMinimumPoints(SplineType type);

/// The lathe's segments: one per point after the first (linear), the second (quadratic) or
/// the third (cubic), one per four points (bezier).
std::vector<SplineSegment> latheSegments(SplineType type, const std::vector<glm::dvec2>& points);

/// The smallest and largest x and y over the segments, as POV-Ray bounds a lathe: the ends and
/// the extremes within each quadratic or cubic segment, a Bézier segment's control points.
void splineExtent(SplineType type, const std::vector<SplineSegment>& segments, glm::dvec2& lo,
                  glm::dvec2& hi);

/// The closed curves of a prism, each a run of segments, split where POV-Ray 3.7 splits them:
/// a linear curve closes on a point equal to its first, a quadratic or cubic one on a point
/// equal to its second (the first steers it; a cubic reads one more after), a Bézier one at a
/// segment that ends on its first point. `closed` says whether the last curve closed; a linear
/// one that does not is closed by a last segment back to its start, as POV-Ray does.
std::vector<std::vector<SplineSegment>>
prismCurves(SplineType type, const std::vector<glm::dvec2>& points, bool& closed);

/// The fewest points a prism of this type needs, as POV-Ray checks them.
int prismMinimumPoints(SplineType type);

/// A segment of a surface of revolution: the squared radius a cubic of the height,
/// r² = a·y³ + b·y² + c·y + d for y from y1 to y2.
struct SorSegment
{
    double a = 0.0;
    double b = 0.0;
    double c = 0.0;
    double d = 0.0;
    double y1 = 0.0;
    double y2 = 0.0;

    double radiusSquared(double y) const { return ((a * y + b) * y + c) * y + d; }
    double slopeOfSquare(double y) const { return (3.0 * a * y + 2.0 * b) * y + c; }
};

/// The segments of `sor { N, <r, y> ... }`, as POV-Ray 3.7 fits them: segment i runs from
/// point i + 1 to point i + 2 with those squared radii, and slopes 2r·Δr/Δy taken over the
/// neighbouring points. Empty when a segment has no height to fit over (POV-Ray's "incorrect
/// point" error, which the parser reports).
std::vector<SorSegment> sorSegments(const std::vector<glm::dvec2>& points);

/// The largest radius over the segments (POV-Ray's bounding cylinder): the ends and the
/// extremes within each segment.
double sorMaxRadius(const std::vector<SorSegment>& segments);

} // namespace osgPov::scene
