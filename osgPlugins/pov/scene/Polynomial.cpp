// SPDX-License-Identifier: MIT
#include "Polynomial.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <utility>

namespace osgPov::scene
{

namespace
{

/// The polynomial with coefficients c[0] + c[1] x + ... at x.
double evaluate(const std::vector<double>& c, double x)
{
    double v = 0.0;
    for (auto it = c.rbegin(); it != c.rend(); ++it)
    {
        v = v * x + *it;
    }
    return v;
}

} // namespace

// Written to avoid the cancellation of the textbook formula.
int solveQuadratic(double a, double b, double c, double roots[2])
{
    if (a == 0.0)
    {
        if (b == 0.0)
        {
            return 0;
        }
        roots[0] = -c / b;
        return 1;
    }
    const double disc = b * b - 4.0 * a * c;
    if (disc < 0.0)
    {
        return 0;
    }
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    if (q == 0.0)
    {
        roots[0] = roots[1] = 0.0; // b = c = 0: a double root at 0
        return 2;
    }
    roots[0] = q / a;
    roots[1] = c / q;
    if (roots[0] > roots[1])
    {
        std::swap(roots[0], roots[1]);
    }
    return 2;
}

// The roots of the derivative split the interval into pieces where the polynomial is
// monotone, so each piece holds at most one root, found by bisection to full precision: slower
// than a closed-form quartic, but it never loses a root to cancellation.
std::vector<double> realRootsIn(const std::vector<double>& c, double lo, double hi)
{
    std::vector<double> roots;
    if (c.size() < 2)
    {
        return roots;
    }
    std::vector<double> bounds{lo};
    if (c.size() > 2)
    {
        std::vector<double> derivative(c.size() - 1);
        for (std::size_t i = 1; i < c.size(); ++i)
        {
            derivative[i - 1] = c[i] * static_cast<double>(i);
        }
        for (double r : realRootsIn(derivative, lo, hi))
        {
            bounds.push_back(r);
        }
    }
    bounds.push_back(hi);
    for (std::size_t i = 0; i + 1 < bounds.size(); ++i)
    {
        double a = bounds[i];
        double b = bounds[i + 1];
        double fa = evaluate(c, a);
        const double fb = evaluate(c, b);
        if (fa == 0.0)
        {
            if (roots.empty() || roots.back() != a)
            {
                roots.push_back(a);
            }
            continue;
        }
        if ((fa < 0.0) == (fb < 0.0) || fb == 0.0)
        {
            continue; // a root at b is found as the next piece's start
        }
        for (int step = 0; step < 200; ++step)
        {
            const double m = 0.5 * (a + b);
            if (m <= a || m >= b)
            {
                break;
            }
            const double fm = evaluate(c, m);
            if ((fm < 0.0) == (fa < 0.0))
            {
                a = m;
                fa = fm;
            }
            else
            {
                b = m;
            }
        }
        roots.push_back(0.5 * (a + b));
    }
    if (evaluate(c, hi) == 0.0 && (roots.empty() || roots.back() != hi))
    {
        roots.push_back(hi);
    }
    return roots;
}

std::vector<double> torusCrossings(double major, double minor, const glm::dvec3& o,
                                   const glm::dvec3& d)
{
    // Solved along the unit direction from the point of the line nearest the centre, which
    // keeps the quartic's coefficients small wherever the line starts.
    const double scale = glm::length(d);
    const glm::dvec3 u = d / scale;
    const double tc = -glm::dot(o, u);
    const glm::dvec3 p = o + tc * u;
    const double outer = std::abs(major) + std::abs(minor);
    const double reach2 = outer * outer - glm::dot(p, p);
    if (reach2 < 0.0)
    {
        return {};
    }
    const double reach = std::sqrt(reach2) * (1.0 + 1e-9) + 1e-12;
    // At x = p + s u, with p·u = 0 and |u| = 1.
    const double R2 = major * major;
    const double k = glm::dot(p, p) + R2 - minor * minor;
    const double uxz = u.x * u.x + u.z * u.z;
    const double puxz = p.x * u.x + p.z * u.z;
    const double pxz = p.x * p.x + p.z * p.z;
    const std::vector<double> c{k * k - 4.0 * R2 * pxz, -8.0 * R2 * puxz, 2.0 * k - 4.0 * R2 * uxz,
                                0.0, 1.0};
    std::vector<double> t = realRootsIn(c, -reach, reach);
    for (double& s : t)
    {
        s = (tc + s) / scale;
    }
    return t;
}

} // namespace osgPov::scene
