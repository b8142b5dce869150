// SPDX-License-Identifier: MIT
#include "Spline2.h"

#include "Polynomial.h"

#include <algorithm>
#include <cmath>

namespace osgPov::scene
{

int splineReach(SplineType type)
{
    switch (type)
    {
    case SplineType::Linear:
        return 1;
    case SplineType::Quadratic:
        return 2;
    default:
        return 3;
    }
}

int latheMinimumPoints(SplineType type)
{
    return type == SplineType::Bezier ? 4 : splineReach(type) + 1;
}

SplineSegment splineSegment(SplineType type, const std::vector<glm::dvec2>& points, std::size_t i)
{
    const glm::dvec2& p0 = points[i];
    const glm::dvec2& p1 = points[i + 1];
    SplineSegment s;
    switch (type)
    {
    case SplineType::Linear:
        s.c = p1 - p0;
        s.d = p0;
        break;
    case SplineType::Quadratic:
    {
        const glm::dvec2& p2 = points[i + 2];
        s.b = 0.5 * p0 - p1 + 0.5 * p2;
        s.c = -0.5 * p0 + 0.5 * p2;
        s.d = p1;
        break;
    }
    case SplineType::Cubic:
    {
        const glm::dvec2& p2 = points[i + 2];
        const glm::dvec2& p3 = points[i + 3];
        s.a = -0.5 * p0 + 1.5 * p1 - 1.5 * p2 + 0.5 * p3;
        s.b = p0 - 2.5 * p1 + 2.0 * p2 - 0.5 * p3;
        s.c = -0.5 * p0 + 0.5 * p2;
        s.d = p1;
        break;
    }
    case SplineType::Bezier:
    {
        const glm::dvec2& p2 = points[i + 2];
        const glm::dvec2& p3 = points[i + 3];
        s.a = p3 - 3.0 * p2 + 3.0 * p1 - p0;
        s.b = 3.0 * p2 - 6.0 * p1 + 3.0 * p0;
        s.c = 3.0 * p1 - 3.0 * p0;
        s.d = p0;
        break;
    }
    }
    return s;
}

std::vector<SplineSegment> latheSegments(SplineType type, const std::vector<glm::dvec2>& points)
{
    std::vector<SplineSegment> segments;
    if (static_cast<int>(points.size()) < latheMinimumPoints(type))
    {
        return segments;
    }
    const std::size_t step = type == SplineType::Bezier ? 4 : 1;
    for (std::size_t i = 0; i + static_cast<std::size_t>(splineReach(type)) < points.size();
         i += step)
    {
        segments.push_back(splineSegment(type, points, i));
    }
    return segments;
}

void splineExtent(SplineType type, const std::vector<SplineSegment>& segments,
                  const std::vector<glm::dvec2>& points, glm::dvec2& lo, glm::dvec2& hi)
{
    lo = glm::dvec2(HUGE_VAL);
    hi = glm::dvec2(-HUGE_VAL);
    for (std::size_t k = 0; k < segments.size(); ++k)
    {
        const SplineSegment& s = segments[k];
        if (type == SplineType::Bezier)
        {
            for (std::size_t j = 4 * k; j < 4 * k + 4; ++j)
            {
                lo = glm::min(lo, points[j]);
                hi = glm::max(hi, points[j]);
            }
            continue;
        }
        lo = glm::min(lo, glm::min(s.at(0.0), s.at(1.0)));
        hi = glm::max(hi, glm::max(s.at(0.0), s.at(1.0)));
        for (int axis = 0; axis < 2; ++axis)
        {
            double roots[2];
            const int n = solveQuadratic(3.0 * s.a[axis], 2.0 * s.b[axis], s.c[axis], roots);
            for (int r = 0; r < n; ++r)
            {
                if (roots[r] >= 0.0 && roots[r] <= 1.0)
                {
                    const double v = s.at(roots[r])[axis];
                    lo[axis] = std::min(lo[axis], v);
                    hi[axis] = std::max(hi[axis], v);
                }
            }
        }
    }
}

} // namespace osgPov::scene
