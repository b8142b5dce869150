// SPDX-License-Identifier: MIT
#include "PolynomialShape.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cmath>

namespace osgPov::scene
{

namespace
{

/// base^0 .. base^order (order <= maxPolynomialOrder): on the stack, since meshing a surface
/// evaluates the polynomial a million times.
struct Powers
{
    Powers(double base, int order)
    {
        p[0] = 1.0;
        for (int e = 1; e <= order; ++e)
        {
            p[e] = p[e - 1] * base;
        }
    }
    double operator[](int e) const { return p[e]; }
    double p[maxPolynomialOrder + 1];
};

/// (a + b·t)^e as coefficients of t, lowest first, for e = 0 .. order.
std::vector<std::vector<double>> binomialPowers(double a, double b, int order)
{
    std::vector<std::vector<double>> result{{1.0}};
    for (int e = 1; e <= order; ++e)
    {
        const std::vector<double>& previous = result.back();
        std::vector<double> next(previous.size() + 1, 0.0);
        for (std::size_t i = 0; i < previous.size(); ++i)
        {
            next[i] += previous[i] * a;
            next[i + 1] += previous[i] * b;
        }
        result.push_back(std::move(next));
    }
    return result;
}

std::vector<double> multiply(const std::vector<double>& a, const std::vector<double>& b)
{
    std::vector<double> product(a.size() + b.size() - 1, 0.0);
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        for (std::size_t j = 0; j < b.size(); ++j)
        {
            product[i + j] += a[i] * b[j];
        }
    }
    return product;
}

/// Calls visit(i, j, k, coefficient) for each non-zero term x^i·y^j·z^k, in POV-Ray's order.
template <class Visit> void forEachTerm(const Polynomial& polynomial, Visit visit)
{
    const int n = polynomial.order;
    std::size_t c = 0;
    for (int i = n; i >= 0; --i)
    {
        for (int j = n - i; j >= 0; --j)
        {
            for (int k = n - i - j; k >= 0; --k, ++c)
            {
                if (polynomial.coefficients[c] != 0.0)
                {
                    visit(i, j, k, polynomial.coefficients[c]);
                }
            }
        }
    }
}

} // namespace

int polynomialTermCount(int order)
{
    return (order + 1) * (order + 2) * (order + 3) / 6;
}

std::vector<std::array<int, 3>> polynomialTerms(int order)
{
    std::vector<std::array<int, 3>> terms;
    terms.reserve(static_cast<std::size_t>(polynomialTermCount(order)));
    for (int i = order; i >= 0; --i)
    {
        for (int j = order - i; j >= 0; --j)
        {
            for (int k = order - i - j; k >= 0; --k)
            {
                terms.push_back({i, j, k});
            }
        }
    }
    return terms;
}

int polynomialTermIndex(int order, int i, int j, int k)
{
    if (i < 0 || j < 0 || k < 0 || i + j + k > order)
    {
        return -1;
    }
    int index = 0;
    // The terms whose x power is above i come first, then within i those whose y power is
    // above j, then those with a higher z power.
    for (int xi = order; xi > i; --xi)
    {
        const int rest = order - xi; // j + k <= rest: (rest + 1)(rest + 2) / 2 terms
        index += (rest + 1) * (rest + 2) / 2;
    }
    for (int yj = order - i; yj > j; --yj)
    {
        index += order - i - yj + 1;
    }
    return index + (order - i - j - k);
}

double evaluate(const Polynomial& polynomial, const glm::dvec3& p)
{
    const Powers px(p.x, polynomial.order);
    const Powers py(p.y, polynomial.order);
    const Powers pz(p.z, polynomial.order);
    double sum = 0.0;
    forEachTerm(polynomial, [&](int i, int j, int k, double coefficient)
                { sum += coefficient * px[i] * py[j] * pz[k]; });
    return sum;
}

glm::dvec3 gradient(const Polynomial& polynomial, const glm::dvec3& p)
{
    const Powers px(p.x, polynomial.order);
    const Powers py(p.y, polynomial.order);
    const Powers pz(p.z, polynomial.order);
    glm::dvec3 g(0.0);
    forEachTerm(polynomial,
                [&](int i, int j, int k, double coefficient)
                {
                    if (i > 0)
                    {
                        g.x += coefficient * i * px[i - 1] * py[j] * pz[k];
                    }
                    if (j > 0)
                    {
                        g.y += coefficient * j * px[i] * py[j - 1] * pz[k];
                    }
                    if (k > 0)
                    {
                        g.z += coefficient * k * px[i] * py[j] * pz[k - 1];
                    }
                });
    return g;
}

std::vector<double> alongRay(const Polynomial& polynomial, const glm::dvec3& origin,
                             const glm::dvec3& direction)
{
    const int n = polynomial.order;
    const auto xs = binomialPowers(origin.x, direction.x, n);
    const auto ys = binomialPowers(origin.y, direction.y, n);
    const auto zs = binomialPowers(origin.z, direction.z, n);
    std::vector<double> result(static_cast<std::size_t>(n) + 1, 0.0);
    forEachTerm(polynomial,
                [&](int i, int j, int k, double coefficient)
                {
                    const std::vector<double> term = multiply(multiply(xs[i], ys[j]), zs[k]);
                    for (std::size_t e = 0; e < term.size(); ++e)
                    {
                        result[e] += coefficient * term[e];
                    }
                });
    return result;
}

namespace
{

/// The component's point nearest `q` (both in the component's space): its centre, or the
/// nearest point of its segment.
glm::dvec3 nearestOf(const Blob::Component& c, const glm::dvec3& q)
{
    if (!c.cylinder)
    {
        return c.a;
    }
    const glm::dvec3 axis = c.b - c.a;
    const double length2 = glm::dot(axis, axis);
    const double t = length2 > 0.0 ? std::clamp(glm::dot(q - c.a, axis) / length2, 0.0, 1.0) : 0.0;
    return c.a + t * axis;
}

} // namespace

double evaluate(const Blob& blob, const glm::dvec3& p)
{
    double field = 0.0;
    for (const Blob::Component& c : blob.components)
    {
        const glm::dvec3 q =
            c.transform.isIdentity() ? p : glm::dvec3(c.transform.inverse * glm::dvec4(p, 1.0));
        const glm::dvec3 d = q - nearestOf(c, q);
        const double u = glm::dot(d, d) / (c.radius * c.radius);
        if (u < 1.0)
        {
            field += c.strength * (1.0 - u) * (1.0 - u);
        }
    }
    return blob.threshold - field;
}

glm::dvec3 gradient(const Blob& blob, const glm::dvec3& p)
{
    glm::dvec3 g(0.0);
    for (const Blob::Component& c : blob.components)
    {
        const glm::dvec3 q =
            c.transform.isIdentity() ? p : glm::dvec3(c.transform.inverse * glm::dvec4(p, 1.0));
        const glm::dvec3 d = q - nearestOf(c, q);
        const double r2 = c.radius * c.radius;
        const double u = glm::dot(d, d) / r2;
        if (u < 1.0)
        {
            // −d/dq of S(1 − u)², u = |d|²/R²; back to the blob's space by the inverse transpose.
            const glm::dvec3 local = c.strength * 4.0 * (1.0 - u) / r2 * d;
            g += glm::dvec3(glm::transpose(glm::dmat3(c.transform.inverse)) * local);
        }
    }
    return g;
}

bool blobBounds(const Blob& blob, glm::dvec3& lo, glm::dvec3& hi, bool asPovRay)
{
    lo = glm::dvec3(HUGE_VAL);
    hi = glm::dvec3(-HUGE_VAL);
    for (const Blob::Component& c : blob.components)
    {
        if (!(c.strength > 0.0))
        {
            continue;
        }
        if (asPovRay && !c.cylinder)
        {
            const glm::dmat3 m(c.transform.matrix);
            const double scale =
                std::max({glm::length(m[0]), glm::length(m[1]), glm::length(m[2])});
            const glm::dvec3 centre = c.transform.point(c.a);
            lo = glm::min(lo, centre - std::abs(c.radius) * scale);
            hi = glm::max(hi, centre + std::abs(c.radius) * scale);
            continue;
        }
        const glm::dvec3 r(std::abs(c.radius));
        const glm::dvec3 clo = glm::min(c.a, c.cylinder ? c.b : c.a) - r;
        const glm::dvec3 chi = glm::max(c.a, c.cylinder ? c.b : c.a) + r;
        for (int corner = 0; corner < 8; ++corner)
        {
            const glm::dvec3 k(corner & 1 ? chi.x : clo.x, corner & 2 ? chi.y : clo.y,
                               corner & 4 ? chi.z : clo.z);
            const glm::dvec3 w = c.transform.point(k);
            lo = glm::min(lo, w);
            hi = glm::max(hi, w);
        }
    }
    return lo.x <= hi.x;
}

double evaluate(const Superellipsoid& shape, const glm::dvec3& p)
{
    const double e = std::max(shape.e, 1e-4);
    const double n = std::max(shape.n, 1e-4);
    const double xy = std::pow(std::abs(p.x), 2.0 / e) + std::pow(std::abs(p.y), 2.0 / e);
    return std::pow(xy, e / n) + std::pow(std::abs(p.z), 2.0 / n) - 1.0;
}

bool polygonPlane(const Polygon& polygon, PolygonPlane& plane)
{
    const std::vector<glm::dvec3>& p = polygon.points;
    if (p.size() < 3)
    {
        return false;
    }
    // Newell's normal of all points (their turn), and their centroid.
    glm::dvec3 normal(0.0);
    glm::dvec3 centre(0.0);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const glm::dvec3& a = p[i];
        const glm::dvec3& b = p[(i + 1) % p.size()];
        normal += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x),
                             (a.x - b.x) * (a.y + b.y));
        centre += a / double(p.size());
    }
    const double length = glm::length(normal);
    if (!(length > 0.0))
    {
        return false;
    }
    plane.normal = normal / length;
    plane.origin = centre;
    const glm::dvec3 helper =
        std::abs(plane.normal.x) < 0.9 ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 1.0, 0.0);
    plane.u = glm::normalize(glm::cross(helper, plane.normal));
    plane.v = glm::cross(plane.normal, plane.u);
    const auto flat = [&](const glm::dvec3& q)
    { return glm::dvec2(glm::dot(q - centre, plane.u), glm::dot(q - centre, plane.v)); };
    // Loops close on a point equal to their first.
    plane.loops.clear();
    std::size_t start = 0;
    for (std::size_t i = 1; i < p.size(); ++i)
    {
        if (p[i] == p[start] && i > start)
        {
            std::vector<glm::dvec2> loop;
            for (std::size_t k = start; k < i; ++k)
            {
                loop.push_back(flat(p[k]));
            }
            plane.loops.push_back(std::move(loop));
            start = i + 1;
            ++i;
        }
    }
    plane.closedByUs = start < p.size();
    if (plane.closedByUs)
    {
        std::vector<glm::dvec2> loop;
        for (std::size_t k = start; k < p.size(); ++k)
        {
            loop.push_back(flat(p[k]));
        }
        plane.loops.push_back(std::move(loop));
    }
    return true;
}

} // namespace osgPov::scene
