// SPDX-License-Identifier: MIT
#include "SphereSweep.h"

#include "Math.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace osgPov::scene
{

namespace
{

/// Row k gives the weights of the four spheres in the coefficient of u^k.
using Basis = std::array<std::array<double, 4>, 4>;

// Catmull-Rom: passes through the middle two spheres with tangents (P2 − P0) / 2, (P3 − P1) / 2.
constexpr Basis catmullRom = {
    {{0.0, 1.0, 0.0, 0.0}, {-0.5, 0.0, 0.5, 0.0}, {1.0, -2.5, 2.0, -0.5}, {-0.5, 1.5, -1.5, 0.5}}};

// The uniform cubic B-spline.
constexpr Basis bSpline = {{{1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0, 0.0},
                            {-0.5, 0.0, 0.5, 0.0},
                            {0.5, -1.0, 0.5, 0.0},
                            {-1.0 / 6.0, 0.5, -0.5, 1.0 / 6.0}}};

/// Samples per segment for the inside test and the bounds: a cubic's radius and centre vary
/// smoothly, and the closest sample is then refined.
constexpr int samplesPerSegment = 64;

/// |p − c(u)|² − r(u)²: negative inside the sphere at u.
double excess(const SweepSegment& s, double u, const glm::dvec3& p)
{
    const glm::dvec4 c = s.at(u);
    const glm::dvec3 d = p - glm::dvec3(c);
    return glm::dot(d, d) - c.w * c.w;
}

/// |p − c(u)| − |r(u)|: how far p lies outside the sphere at u (negative inside it).
double gap(const SweepSegment& s, double u, const glm::dvec3& p)
{
    const glm::dvec4 c = s.at(u);
    return glm::length(p - glm::dvec3(c)) - std::abs(c.w);
}

/// The u in [0, 1] where f is least: the best sample, refined by a golden-section search
/// around it (f is smooth in u; between two samples it has one minimum at this density).
template <class F> double leastAt(const F& f)
{
    int best = 0;
    double bestValue = HUGE_VAL;
    for (int i = 0; i <= samplesPerSegment; ++i)
    {
        const double value = f(double(i) / samplesPerSegment);
        if (value < bestValue)
        {
            bestValue = value;
            best = i;
        }
    }
    double a = std::max(0.0, double(best - 1) / samplesPerSegment);
    double b = std::min(1.0, double(best + 1) / samplesPerSegment);
    constexpr double ratio = 0.6180339887498949;
    for (int step = 0; step < 40; ++step)
    {
        const double c = b - ratio * (b - a);
        const double d = a + ratio * (b - a);
        if (f(c) < f(d))
        {
            b = d;
        }
        else
        {
            a = c;
        }
    }
    const double u = 0.5 * (a + b);
    return f(u) <= bestValue ? u : double(best) / samplesPerSegment;
}

/// The extent of the spheres along the segments (sampled densely); false when there are none.
bool segmentsBounds(const std::vector<SweepSegment>& segments, glm::dvec3& lo, glm::dvec3& hi)
{
    lo = glm::dvec3(HUGE_VAL);
    hi = glm::dvec3(-HUGE_VAL);
    for (const SweepSegment& s : segments)
    {
        const int samples =
            s.coefficients[2] == glm::dvec4(0.0) && s.coefficients[3] == glm::dvec4(0.0)
                ? 1
                : 4 * samplesPerSegment;
        for (int i = 0; i <= samples; ++i)
        {
            const glm::dvec4 c = s.at(double(i) / samples);
            lo = glm::min(lo, glm::dvec3(c) - std::abs(c.w));
            hi = glm::max(hi, glm::dvec3(c) + std::abs(c.w));
        }
    }
    return !segments.empty();
}

/// The least gap over all segments, and the sphere it is to.
double nearestGap(const std::vector<SweepSegment>& segments, const glm::dvec3& p,
                  glm::dvec4* sphere)
{
    double least = HUGE_VAL;
    for (const SweepSegment& s : segments)
    {
        const double u = leastAt([&](double v) { return gap(s, v, p); });
        const double value = gap(s, u, p);
        if (value < least)
        {
            least = value;
            if (sphere)
            {
                *sphere = s.at(u);
            }
        }
    }
    return least;
}

} // namespace

glm::dvec4 SweepSegment::at(double u) const
{
    return coefficients[0] + u * (coefficients[1] + u * (coefficients[2] + u * coefficients[3]));
}

glm::dvec4 SweepSegment::derivative(double u) const
{
    return coefficients[1] + u * (2.0 * coefficients[2] + u * 3.0 * coefficients[3]);
}

int sphereSweepMinimumSpheres(SweepSpline spline)
{
    return spline == SweepSpline::Linear ? 2 : 4;
}

std::vector<SweepSegment> sphereSweepSegments(const SphereSweep& sweep)
{
    std::vector<SweepSegment> segments;
    const std::vector<glm::dvec4>& p = sweep.spheres;
    if (static_cast<int>(p.size()) < sphereSweepMinimumSpheres(sweep.spline))
    {
        return segments;
    }
    if (sweep.spline == SweepSpline::Linear)
    {
        for (std::size_t i = 0; i + 1 < p.size(); ++i)
        {
            SweepSegment s;
            s.coefficients[0] = p[i];
            s.coefficients[1] = p[i + 1] - p[i];
            segments.push_back(s);
        }
        return segments;
    }
    const Basis& basis = sweep.spline == SweepSpline::BSpline ? bSpline : catmullRom;
    for (std::size_t i = 0; i + 3 < p.size(); ++i)
    {
        SweepSegment s;
        for (int k = 0; k < 4; ++k)
        {
            for (int m = 0; m < 4; ++m)
            {
                s.coefficients[k] += basis[k][m] * p[i + m];
            }
        }
        segments.push_back(s);
    }
    return segments;
}

std::vector<glm::dvec4> sphereSweepJoints(const std::vector<SweepSegment>& segments)
{
    std::vector<glm::dvec4> joints;
    for (const SweepSegment& s : segments)
    {
        joints.push_back(s.at(0.0));
    }
    if (!segments.empty())
    {
        joints.push_back(segments.back().at(1.0));
    }
    return joints;
}

bool insideSphereSweep(const SphereSweep& sweep, const glm::dvec3& p)
{
    for (const SweepSegment& s : sphereSweepSegments(sweep))
    {
        if (excess(s, leastAt([&](double u) { return excess(s, u, p); }), p) < 0.0)
        {
            return true;
        }
    }
    return false;
}

std::vector<SweepHit> sphereSweepHits(const SphereSweep& sweep, const glm::dvec3& o,
                                      const glm::dvec3& d)
{
    std::vector<SweepHit> hits;
    const std::vector<SweepSegment> segments = sphereSweepSegments(sweep);
    glm::dvec3 lo;
    glm::dvec3 hi;
    double t0 = 0.0;
    double t1 = 0.0;
    if (!segmentsBounds(segments, lo, hi))
    {
        return hits;
    }
    const glm::dvec3 margin = 1e-6 * (hi - lo) + 1e-12;
    if (!rayBoxSpan(o, d, lo - margin, hi + margin, t0, t1))
    {
        return hits;
    }
    // Sphere tracing: outside, the least gap is the distance to the union of the spheres;
    // inside, the depth in the deepest sphere is no more than the distance out. Each step is
    // that far (at least a millionth of the box), a sign change is a crossing, found by
    // bisection.
    const double length = glm::length(d);
    const double minimumStep = 1e-6 * glm::length(hi - lo) / length;
    const auto gapAt = [&](double t) { return nearestGap(segments, o + t * d, nullptr); };
    double t = t0;
    double g = gapAt(t);
    for (int step = 0; step < 100000 && t < t1; ++step)
    {
        const double next = std::min(t1, t + std::max(std::abs(g) / length, minimumStep));
        const double h = gapAt(next);
        if ((g < 0.0) != (h < 0.0))
        {
            const double hit = bisectSignChange(gapAt, t, next, g < 0.0);
            glm::dvec4 sphere;
            const glm::dvec3 p = o + hit * d;
            nearestGap(segments, p, &sphere);
            const glm::dvec3 out = p - glm::dvec3(sphere);
            const double r = glm::length(out);
            hits.push_back({hit, r > 0.0 ? out / r : -glm::normalize(d)});
        }
        t = next;
        g = h;
    }
    return hits;
}

bool sphereSweepBounds(const SphereSweep& sweep, glm::dvec3& lo, glm::dvec3& hi)
{
    return segmentsBounds(sphereSweepSegments(sweep), lo, hi);
}

} // namespace osgPov::scene
