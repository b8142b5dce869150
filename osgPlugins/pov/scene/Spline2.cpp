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

void splineExtent(SplineType type, const std::vector<SplineSegment>& segments, glm::dvec2& lo,
                  glm::dvec2& hi)
{
    lo = glm::dvec2(HUGE_VAL);
    hi = glm::dvec2(-HUGE_VAL);
    for (std::size_t k = 0; k < segments.size(); ++k)
    {
        const SplineSegment& s = segments[k];
        if (type == SplineType::Bezier)
        {
            // The control points, back from the coefficients.
            const glm::dvec2 control[4] = {s.d, s.d + s.c / 3.0, s.d + 2.0 * s.c / 3.0 + s.b / 3.0,
                                           s.a + s.b + s.c + s.d};
            for (const glm::dvec2& q : control)
            {
                lo = glm::min(lo, q);
                hi = glm::max(hi, q);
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

int prismMinimumPoints(SplineType type)
{
    switch (type)
    {
    case SplineType::Linear:
        return 3;
    case SplineType::Quadratic:
        return 5;
    case SplineType::Cubic:
        return 6;
    default:
        return 4;
    }
}

namespace
{

bool samePoint(const glm::dvec2& a, const glm::dvec2& b)
{
    return std::abs(a.x - b.x) < 1e-10 && std::abs(a.y - b.y) < 1e-10; // POV-Ray's EPSILON
}

} // namespace

std::vector<std::vector<SplineSegment>>
prismCurves(SplineType type, const std::vector<glm::dvec2>& points, bool& closed)
{
    std::vector<std::vector<SplineSegment>> curves;
    const std::size_t n = points.size();
    closed = false;
    if (static_cast<int>(n) < prismMinimumPoints(type))
    {
        return curves;
    }
    if (type == SplineType::Bezier)
    {
        std::size_t start = 0;
        std::vector<SplineSegment> curve;
        for (std::size_t g = 0; g + 3 < n; g += 4)
        {
            curve.push_back(splineSegment(type, points, g));
            closed = samePoint(points[g + 3], points[start]);
            if (closed)
            {
                curves.push_back(std::move(curve));
                curve.clear();
                start = g + 4;
            }
        }
        return curves;
    }
    // The curve's first point on it (`start`), and the first point it reads (`first`: a
    // control point before `start` for quadratic and cubic splines).
    const std::size_t lead = type == SplineType::Linear ? 0 : 1;
    const std::size_t trail = type == SplineType::Cubic ? 1 : 0;
    std::size_t first = 0;
    std::size_t start = lead;
    for (std::size_t i = start + 1; i < n; ++i)
    {
        closed = false;
        if (!samePoint(points[i], points[start]) || i + trail >= n)
        {
            continue;
        }
        std::vector<SplineSegment> curve;
        for (std::size_t k = first; k + lead < i; ++k)
        {
            curve.push_back(splineSegment(type, points, k));
        }
        curves.push_back(std::move(curve));
        closed = true;
        first = i + 1 + trail;
        start = first + lead;
        i = start;
    }
    if (!closed && type == SplineType::Linear && first < n)
    {
        // "Linear prism not closed. Closing it."
        std::vector<glm::dvec2> rest(points.begin() + static_cast<std::ptrdiff_t>(first),
                                     points.end());
        rest.push_back(points[first]);
        std::vector<SplineSegment> curve;
        for (std::size_t k = 0; k + 1 < rest.size(); ++k)
        {
            curve.push_back(splineSegment(type, rest, k));
        }
        curves.push_back(std::move(curve));
    }
    return curves;
}

std::vector<SorSegment> sorSegments(const std::vector<glm::dvec2>& points)
{
    std::vector<SorSegment> segments;
    for (std::size_t i = 0; i + 3 < points.size(); ++i)
    {
        const glm::dvec2& p0 = points[i];
        const glm::dvec2& p1 = points[i + 1];
        const glm::dvec2& p2 = points[i + 2];
        const glm::dvec2& p3 = points[i + 3];
        if (std::abs(p2.y - p0.y) < 1e-10 || std::abs(p3.y - p1.y) < 1e-10 ||
            std::abs(p2.y - p1.y) < 1e-10)
        {
            return {};
        }
        // r²(y1) = x1², r²(y2) = x2², and the slopes of r² at both ends: solve for a, b, c, d
        // by eliminating d and c (the 4×4 system POV-Ray inverts, done by hand).
        const double y1 = p1.y;
        const double y2 = p2.y;
        const double k0 = p1.x * p1.x;
        const double k1 = p2.x * p2.x;
        const double k2 = (p2.x - p0.x) / (p2.y - p0.y) * 2.0 * p1.x;
        const double k3 = (p3.x - p1.x) / (p3.y - p1.y) * 2.0 * p2.x;
        // In t = y − y1 over h = y2 − y1: the Hermite cubic, then back to powers of y.
        const double h = y2 - y1;
        const double c3 = (2.0 * (k0 - k1) + h * (k2 + k3)) / (h * h * h);
        const double c2 = (3.0 * (k1 - k0) - h * (2.0 * k2 + k3)) / (h * h);
        const double c1 = k2;
        const double c0 = k0;
        SorSegment s;
        s.a = c3;
        s.b = c2 - 3.0 * c3 * y1;
        s.c = c1 - 2.0 * c2 * y1 + 3.0 * c3 * y1 * y1;
        s.d = c0 - c1 * y1 + c2 * y1 * y1 - c3 * y1 * y1 * y1;
        s.y1 = y1;
        s.y2 = y2;
        segments.push_back(s);
    }
    return segments;
}

double sorMaxRadius(const std::vector<SorSegment>& segments)
{
    double r2 = 0.0;
    for (const SorSegment& s : segments)
    {
        r2 = std::max({r2, s.radiusSquared(s.y1), s.radiusSquared(s.y2)});
        double roots[2];
        const int n = solveQuadratic(3.0 * s.a, 2.0 * s.b, s.c, roots);
        for (int k = 0; k < n; ++k)
        {
            if (roots[k] >= s.y1 && roots[k] <= s.y2)
            {
                r2 = std::max(r2, s.radiusSquared(roots[k]));
            }
        }
    }
    return std::sqrt(r2);
}

} // namespace osgPov::scene
