// SPDX-License-Identifier: MIT
#include "SplineInside.h"

#include "Polynomial.h"
#include "Spline2.h"

#include <cmath>

namespace osgPov::scene
{

namespace
{

/// How often the curve crosses the line v = p.y at u > p.x, each segment over t in [0, 1]: a
/// crossing at a joint counts twice, as in POV-Ray (a point level with a joint is outside).
int crossingsBeyond(const std::vector<SplineSegment>& segments, const glm::dvec2& p)
{
    int count = 0;
    for (const SplineSegment& s : segments)
    {
        for (double t : realRootsIn({s.d.y - p.y, s.c.y, s.b.y, s.a.y}, 0.0, 1.0))
        {
            if (s.at(t).x > p.x)
            {
                ++count;
            }
        }
    }
    return count;
}

} // namespace

bool insideLathe(const Lathe& lathe, const glm::dvec3& p)
{
    const std::vector<SplineSegment> segments = latheSegments(lathe.spline, lathe.points);
    return crossingsBeyond(segments, {std::sqrt(p.x * p.x + p.z * p.z), p.y}) % 2 == 1;
}

bool insidePrism(const Prism& prism, const glm::dvec3& p)
{
    const double low = std::min(prism.height1, prism.height2);
    const double high = std::max(prism.height1, prism.height2);
    if (!(p.y >= low && p.y < high))
    {
        return false;
    }
    glm::dvec2 q(p.x, p.z);
    if (prism.conic)
    {
        if (p.y == 0.0)
        {
            return false; // the apex
        }
        q /= p.y;
    }
    return insidePrismSection(prism, q);
}

bool insidePrismSection(const Prism& prism, const glm::dvec2& q)
{
    bool closed = false;
    int count = 0;
    for (const std::vector<SplineSegment>& curve : prismCurves(prism.spline, prism.points, closed))
    {
        count += crossingsBeyond(curve, q);
    }
    return count % 2 == 1;
}

bool insideSor(const Sor& sor, const glm::dvec3& p)
{
    const double r2 = p.x * p.x + p.z * p.z;
    for (const SorSegment& s : sorSegments(sor.points))
    {
        if (p.y >= s.y1 && p.y < s.y2)
        {
            return r2 < s.radiusSquared(p.y);
        }
    }
    return false;
}

} // namespace osgPov::scene
