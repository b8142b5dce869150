// SPDX-License-Identifier: MIT
// julia_fractal's maths, written from the formulas of POV-Ray 3.7's fractal, quaternion and
// hypercomplex modules (their constants, their order of operations and their quirks, so that
// hits and normals agree with povray's to its bisection tolerance).
#include "JuliaFractal.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace osgPov::scene
{

namespace
{

using Quad = glm::dvec4; // (x, y, z, w)

/// fractal.cpp: where the march's bisection stops, and the bounding radius' margin.
constexpr double tolerance = 1e-7;
/// hcmplx.cpp's own tolerance on the slope of its step estimate.
constexpr double hypercomplexTolerance = 1e-8;

struct Complex
{
    double x = 0.0;
    double y = 0.0;
};

Complex mul(const Complex& a, const Complex& b)
{
    return {a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x};
}

Complex div(const Complex& a, const Complex& b)
{
    const double mod = b.x * b.x + b.y * b.y;
    if (mod == 0.0)
    {
        return {};
    }
    const double bx = b.x / mod;
    const double by = -b.y / mod;
    return {a.x * bx - a.y * by, a.x * by + a.y * bx};
}

Complex ln(const Complex& a)
{
    return {std::log(std::sqrt(a.x * a.x + a.y * a.y)), std::atan2(a.y, a.x)};
}

Complex squareRoot(const Complex& a)
{
    if (a.x == 0.0 && a.y == 0.0)
    {
        return {};
    }
    const double mag = std::sqrt(std::sqrt(a.x * a.x + a.y * a.y));
    const double theta = std::atan2(a.y, a.x) / 2.0;
    return {mag * std::cos(theta), mag * std::sin(theta)};
}

Complex atanhOf(const Complex& a)
{
    if (a.x == 0.0)
    {
        return {0.0, std::atan(a.y)};
    }
    if (std::abs(a.x) == 1.0 && a.y == 0.0)
    {
        return {}; // POV-Ray leaves its result unset here
    }
    if (std::abs(a.x) < 1.0 && a.y == 0.0)
    {
        return {std::log((1.0 + a.x) / (1.0 - a.x)) / 2.0, 0.0};
    }
    const Complex l = ln(div({1.0 + a.x, a.y}, {1.0 - a.x, -a.y}));
    return {0.5 * l.x, 0.5 * l.y};
}

/// POV-Ray's complex functions (hcmplx.cpp's formulas, not std::complex's branch cuts).
Complex apply(JuliaFunction f, const Complex& a, const glm::dvec2& exponent)
{
    switch (f)
    {
    case JuliaFunction::Exp:
    {
        const double e = std::exp(a.x);
        return {e * std::cos(a.y), e * std::sin(a.y)};
    }
    case JuliaFunction::Ln:
        return ln(a);
    case JuliaFunction::Sin:
        return {std::sin(a.x) * std::cosh(a.y), std::cos(a.x) * std::sinh(a.y)};
    case JuliaFunction::Sinh:
        return {std::sinh(a.x) * std::cos(a.y), std::cosh(a.x) * std::sin(a.y)};
    case JuliaFunction::Cos:
        return {std::cos(a.x) * std::cosh(a.y), -std::sin(a.x) * std::sinh(a.y)};
    case JuliaFunction::Cosh:
        return {std::cosh(a.x) * std::cos(a.y), std::sinh(a.x) * std::sin(a.y)};
    case JuliaFunction::Asin:
    {
        // -i·ln(i·z + sqrt(1 − z²))
        Complex t = mul(a, a);
        t = squareRoot({1.0 - t.x, -t.y});
        t = ln({t.x - a.y, t.y + a.x});
        return {t.y, -t.x};
    }
    case JuliaFunction::Acos:
    {
        Complex t = mul(a, a);
        t = squareRoot({t.x - 1.0, t.y});
        t = ln({t.x + a.x, t.y + a.y});
        return {t.y, -t.x};
    }
    case JuliaFunction::Asinh:
    {
        Complex t = mul(a, a);
        t = squareRoot({t.x + 1.0, t.y});
        return ln({t.x + a.x, t.y + a.y});
    }
    case JuliaFunction::Acosh:
    {
        Complex t = mul(a, a);
        t = squareRoot({t.x - 1.0, t.y});
        return ln({a.x + t.x, a.y + t.y});
    }
    case JuliaFunction::Atanh:
        return atanhOf(a);
    case JuliaFunction::Atan:
    {
        if (a.x == 0.0 && a.y == 0.0)
        {
            return {};
        }
        if (a.y == 0.0)
        {
            return {std::atan(a.x), 0.0};
        }
        if (a.x == 0.0)
        {
            const Complex t = atanhOf({a.y, 0.0});
            return {-t.y, t.x};
        }
        const Complex iz{-a.y, a.x};
        const Complex l = ln(div({1.0 - iz.x, -iz.y}, {1.0 + iz.x, iz.y}));
        return {-l.y * 0.5, 0.5 * l.x};
    }
    case JuliaFunction::Tan:
    {
        const double denom = std::cos(2.0 * a.x) + std::cosh(2.0 * a.y);
        if (denom == 0.0)
        {
            return {};
        }
        return {std::sin(2.0 * a.x) / denom, std::sinh(2.0 * a.y) / denom};
    }
    case JuliaFunction::Tanh:
    {
        const double denom = std::cosh(2.0 * a.x) + std::cos(2.0 * a.y);
        if (denom == 0.0)
        {
            return {};
        }
        return {std::sinh(2.0 * a.x) / denom, std::sin(2.0 * a.y) / denom};
    }
    case JuliaFunction::Pwr:
    {
        if (a.x == 0.0 && a.y == 0.0)
        {
            return {};
        }
        const Complex t = mul(ln(a), {exponent.x, exponent.y});
        const double e = t.x < -690.0 ? 0.0 : std::exp(t.x);
        return {e * std::cos(t.y), e * std::sin(t.y)};
    }
    default:
        return a;
    }
}

/// Hypercomplex product (commutative).
Quad hmul(const Quad& a, const Quad& b)
{
    return {a.x * b.x - a.y * b.y - a.z * b.z + a.w * b.w,
            a.y * b.x + a.x * b.y - a.w * b.z - a.z * b.w,
            a.z * b.x - a.w * b.y + a.x * b.z - a.y * b.w,
            a.w * b.x + a.z * b.y + a.y * b.z + a.x * b.w};
}

Quad hsqr(const Quad& a)
{
    return {a.x * a.x - a.y * a.y - a.z * a.z + a.w * a.w, 2.0 * (a.x * a.y - a.z * a.w),
            2.0 * (a.z * a.x - a.w * a.y), 2.0 * (a.w * a.x + a.z * a.y)};
}

Quad hreciprocal(const Quad& a)
{
    const double det = ((a.x - a.w) * (a.x - a.w) + (a.y + a.z) * (a.y + a.z)) *
                       ((a.x + a.w) * (a.x + a.w) + (a.y - a.z) * (a.y - a.z));
    if (det == 0.0)
    {
        return Quad(0.0); // POV-Ray leaves it unset
    }
    const double mod = a.x * a.x + a.y * a.y + a.z * a.z + a.w * a.w;
    const double xw = a.x * a.w - a.y * a.z;
    return {(a.x * mod - 2.0 * a.w * xw) / det, (-a.y * mod - 2.0 * a.z * xw) / det,
            (-a.z * mod - 2.0 * a.y * xw) / det, (a.w * mod - 2.0 * a.x * xw) / det};
}

/// A complex function of a hypercomplex number: applied to its two "duplex" complex parts.
Quad hfunction(const JuliaFractal& f, const Quad& a)
{
    const Complex ra = apply(f.function, {a.x - a.w, a.y + a.z}, f.exponent);
    const Complex rb = apply(f.function, {a.x + a.w, a.y - a.z}, f.exponent);
    return {0.5 * (ra.x + rb.x), 0.5 * (ra.y + rb.y), 0.5 * (ra.y - rb.y), 0.5 * (rb.x - ra.x)};
}

bool isComplexFunction(JuliaFunction f)
{
    return f != JuliaFunction::Sqr && f != JuliaFunction::Cube && f != JuliaFunction::Reciprocal;
}

/// The orbit of one point, POV-Ray's "iteration stack".
class Orbit
{
public:
    explicit Orbit(const JuliaFractal& f) : _f(f)
    {
        if (f.hypercomplex)
        {
            _exit = 16.0;
        }
        else
        {
            const glm::dvec4& c = f.parameter;
            double r = 1.0 + std::sqrt(c.x * c.x + c.y * c.y + c.z * c.z + c.w * c.w) + tolerance;
            r = std::min(r, 2.0);
            _exit = r * r + tolerance;
        }
        _z.resize(static_cast<std::size_t>(std::max(1, f.maxIteration)) + 1);
    }

    int iterations() const { return std::max(1, _f.maxIteration); }
    const Quad& operator[](int i) const { return _z[static_cast<std::size_t>(i)]; }

    /// The orbit's first point. POV-Ray's plain inside test of a complex-function fractal reads
    /// z from y (its Iterate has that slip; its distance-estimating one does not).
    Quad start(const glm::dvec3& p, bool plainTest) const
    {
        const glm::dvec4& s = _f.slice;
        const double w = (_f.sliceDistance - s.x * p.x - s.y * p.y - s.z * p.z) / s.w;
        const bool slip = plainTest && _f.hypercomplex && isComplexFunction(_f.function);
        return {p.x, p.y, slip ? p.y : p.z, w};
    }

    /// The squared norm as each of POV-Ray's iterations sums it.
    double norm(const Quad& z) const
    {
        if (!_f.hypercomplex)
        {
            return (z.y * z.y + z.z * z.z + z.w * z.w) + z.x * z.x;
        }
        if (_f.function == JuliaFunction::Sqr)
        {
            return (z.x * z.x + z.w * z.w) + (z.y * z.y + z.z * z.z);
        }
        return z.x * z.x + z.y * z.y + z.z * z.z + z.w * z.w;
    }

    /// z → f(z) + c.
    Quad next(const Quad& z) const
    {
        const glm::dvec4& c = _f.parameter;
        if (!_f.hypercomplex)
        {
            const double d = z.y * z.y + z.z * z.z + z.w * z.w;
            const double x2 = z.x * z.x;
            if (_f.function == JuliaFunction::Cube)
            {
                const double t = 3.0 * x2 - d;
                return {z.x * (x2 - 3.0 * d) + c.x, z.y * t + c.y, z.z * t + c.z, z.w * t + c.w};
            }
            const double x = 2.0 * z.x;
            return {x2 - d + c.x, x * z.y + c.y, x * z.z + c.z, x * z.w + c.w};
        }
        switch (_f.function)
        {
        case JuliaFunction::Sqr:
        {
            const double yz = z.y * z.y + z.z * z.z;
            const double xw = z.x * z.x + z.w * z.w;
            return {xw - yz + c.x, 2.0 * (z.x * z.y - z.z * z.w) + c.y,
                    2.0 * (z.x * z.z - z.w * z.y) + c.z, 2.0 * (z.x * z.w + z.y * z.z) + c.w};
        }
        case JuliaFunction::Cube:
            return hsqr(z) + c; // POV-Ray 3.7's hypercomplex "cube" iterates z² (its slip)
        case JuliaFunction::Reciprocal:
            return hreciprocal(z) + c;
        default:
            return hfunction(_f, z) + c;
        }
    }

    /// POV-Ray's Iterate: true when the orbit stays within the bailout.
    bool iterate(const glm::dvec3& p)
    {
        Quad z = _z[0] = start(p, true);
        const int n = iterations();
        for (int i = 1; i <= n; ++i)
        {
            if (norm(z) > _exit)
            {
                return false;
            }
            z = _z[static_cast<std::size_t>(i)] = next(z);
        }
        return true;
    }

    /// POV-Ray's distance-estimating Iterate: also a step the march may take safely.
    bool iterate(const glm::dvec3& p, const glm::dvec3& direction, double& distance)
    {
        Quad z = _z[0] = start(p, false);
        const int n = iterations();
        for (int i = 1; i <= n; ++i)
        {
            const double f = norm(z);
            if (f > _exit)
            {
                distance =
                    _f.hypercomplex ? hypercomplexStep(f, i, direction) : quaternionStep(f, i);
                return false;
            }
            z = _z[static_cast<std::size_t>(i)] = next(z);
        }
        distance = _f.step;
        return true;
    }

    /// The orbit to its end without the bailout (the normal near the surface from outside);
    /// stops where it overflows. Returns the last step filled.
    int iterateAll(const glm::dvec3& p)
    {
        Quad z = _z[0] = start(p, false);
        const int n = iterations();
        for (int i = 1; i <= n; ++i)
        {
            if (!(norm(z) < 1e100))
            {
                return i - 1;
            }
            z = _z[static_cast<std::size_t>(i)] = next(z);
        }
        return n;
    }

    /// The orbit's largest squared norm over the bailout's, up to its escape (log). Without
    /// the slip: POV-Ray's march finds the true set's surface (to within a step) and only
    /// bisects with the slipped test.
    double field(const glm::dvec3& p) const
    {
        Quad z = start(p, false);
        double largest = 0.0;
        const int n = iterations();
        for (int i = 1; i <= n; ++i)
        {
            const double f = norm(z);
            largest = std::max(largest, f);
            if (f > _exit)
            {
                break;
            }
            z = next(z);
        }
        return std::log(std::max(largest, 1e-300) / _exit);
    }

    /// POV-Ray's normal from the orbit's first `last` steps.
    glm::dvec3 normal(int last) const
    {
        return _f.hypercomplex ? hypercomplexNormal(last) : quaternionNormal(last);
    }

private:
    /// The quaternion distance estimate |z| log|z|² / (k^i |z'|), z' from the orbit's product.
    double quaternionStep(double f, int i) const
    {
        const double k = _f.function == JuliaFunction::Cube ? 3.0 : 2.0;
        Quad q = _z[0];
        double power = 1.0 / k;
        for (int j = 1; j < i; ++j)
        {
            const Quad& s = _z[static_cast<std::size_t>(j)];
            q = {q.x * s.x - q.y * s.y - q.z * s.z - q.w * s.w,
                 q.x * s.y + q.y * s.x + q.w * s.z - q.z * s.w,
                 q.x * s.z + q.z * s.x + q.y * s.w - q.w * s.y,
                 q.x * s.w + q.w * s.x + q.z * s.y - q.y * s.z};
            power /= k;
        }
        return power * std::sqrt(f / glm::dot(q, q)) * std::log(f);
    }

    /// The hypercomplex step: the norm over twice its slope along the ray, where that is in a
    /// sensible range, else the precision step.
    double hypercomplexStep(double f, int i, const glm::dvec3& direction) const
    {
        double slope = glm::dot(hypercomplexNormal(i - 1), direction);
        if (slope < -hypercomplexTolerance)
        {
            slope = -2.0 * slope;
            if (f > _f.step * slope && f < 30.0 * _f.step * slope)
            {
                return f / slope;
            }
        }
        return _f.step;
    }

    glm::dvec3 quaternionNormal(int last) const
    {
        // The first three rows of the orbit's Jacobian (w is taken as fixed), applied to z_last.
        double n[3][4] = {{1.0, 0.0, 0.0, 0.0}, {0.0, 1.0, 0.0, 0.0}, {0.0, 0.0, 1.0, 0.0}};
        const bool cube = _f.function == JuliaFunction::Cube;
        for (int i = 1; i <= last; ++i)
        {
            const Quad& z = _z[static_cast<std::size_t>(i - 1)];
            const double d = z.y * z.y + z.z * z.z + z.w * z.w;
            const double x2 = z.x * z.x;
            for (auto& row : n)
            {
                if (cube)
                {
                    const double dt = 2.0 * (row[1] * z.y + row[2] * z.z + row[3] * z.w);
                    const double dt2 = 6.0 * z.x * row[0] - dt;
                    row[0] = (row[0] * (x2 - d) - z.x * dt) * 3.0;
                    row[1] = row[1] * (3.0 * x2 - d) + z.y * dt2;
                    row[2] = row[2] * (3.0 * x2 - d) + z.z * dt2;
                    row[3] = row[3] * (3.0 * x2 - d) + z.w * dt2;
                }
                else
                {
                    const double t = row[0] * z.x - row[1] * z.y - row[2] * z.z - row[3] * z.w;
                    row[1] = row[0] * z.y + z.x * row[1];
                    row[2] = row[0] * z.z + z.x * row[2];
                    row[3] = row[0] * z.w + z.x * row[3];
                    row[0] = t;
                }
            }
        }
        const Quad& z = _z[static_cast<std::size_t>(last)];
        glm::dvec3 out;
        for (int r = 0; r < 3; ++r)
        {
            out[r] = n[r][0] * z.x + n[r][1] * z.y + n[r][2] * z.z + n[r][3] * z.w;
        }
        return out;
    }

    glm::dvec3 hypercomplexNormal(int last) const
    {
        // The product of the derivatives along the orbit (up to a constant), then its
        // "conjugate" applied to z_last.
        Quad q = _z[0];
        double power = 2.0;
        for (int i = 1; i < last; ++i)
        {
            const Quad& z = _z[static_cast<std::size_t>(i)];
            switch (_f.function)
            {
            case JuliaFunction::Sqr:
                q = hmul(z, q);
                power *= 2.0;
                break;
            case JuliaFunction::Cube:
                q = hmul(z, q);
                break;
            case JuliaFunction::Reciprocal:
                q = hmul(q, -hsqr(hreciprocal(z)));
                break;
            default:
                q = hmul(hfunction(_f, z), q); // f itself stands for f' (POV-Ray's choice)
                break;
            }
        }
        Quad n = _z[static_cast<std::size_t>(std::max(last, 0))];
        if (_f.function == JuliaFunction::Sqr)
        {
            n *= power;
        }
        return {q.x * n.x + q.y * n.y + q.z * n.z + q.w * n.w,
                -q.y * n.x + q.x * n.y - q.w * n.z + q.z * n.w,
                -q.z * n.x - q.w * n.y + q.x * n.z + q.y * n.w};
    }

    const JuliaFractal& _f;
    double _exit = 4.0;
    std::vector<Quad> _z;
};

} // namespace

double juliaBoundRadius(const JuliaFractal& julia)
{
    if (julia.hypercomplex)
    {
        return 4.0;
    }
    const glm::dvec4& c = julia.parameter;
    return std::min(2.0,
                    1.0 + std::sqrt(c.x * c.x + c.y * c.y + c.z * c.z + c.w * c.w) + tolerance);
}

bool insideJulia(const JuliaFractal& julia, const glm::dvec3& p)
{
    Orbit orbit(julia);
    return orbit.iterate(p);
}

double juliaField(const JuliaFractal& julia, const glm::dvec3& p)
{
    return Orbit(julia).field(p);
}

glm::dvec3 juliaNormal(const JuliaFractal& julia, const glm::dvec3& p)
{
    Orbit orbit(julia);
    const int last = orbit.iterateAll(p);
    return orbit.normal(last);
}

std::vector<JuliaHit> juliaHits(const JuliaFractal& julia, const glm::dvec3& o, const glm::dvec3& d)
{
    std::vector<JuliaHit> hits;
    const double length = glm::length(d);
    if (!(length > 0.0))
    {
        return hits;
    }
    const glm::dvec3 dir = d / length;
    // The bounding sphere, as POV-Ray's sphere test has it.
    const double radius = juliaBoundRadius(julia);
    const double oc2 = glm::dot(o, o);
    const double closest = -glm::dot(o, dir);
    constexpr double epsilon = 1e-10;
    if (oc2 >= radius * radius && closest < epsilon)
    {
        return hits;
    }
    const double halfChord2 = radius * radius - oc2 + closest * closest;
    if (!(halfChord2 > epsilon))
    {
        return hits;
    }
    double depth = closest - std::sqrt(halfChord2);
    const double depthMax = closest + std::sqrt(halfChord2);
    if (depthMax < tolerance)
    {
        return hits;
    }
    depth = std::max(depth, tolerance);

    // POV-Ray's march: steps of the distance estimate (at least `step`) until the inside
    // state changes, then bisection to the tolerance; its bookkeeping of `depth` kept as is.
    Orbit orbit(julia);
    glm::dvec3 nextPoint = o + depth * dir;
    double dist = 0.0;
    double distNext = 0.0;
    bool current = orbit.iterate(nextPoint, dir, dist);
    if (current)
    {
        nextPoint += 2.0 * tolerance * dir;
        depth += 2.0 * tolerance;
        if (depth > depthMax)
        {
            return hits;
        }
        current = orbit.iterate(nextPoint, dir, dist);
    }
    bool last = false;
    glm::dvec3 point = nextPoint;
    while (depth < depthMax)
    {
        bool next = current;
        for (;;)
        {
            dist = std::max(dist, julia.step);
            depth += dist;
            if (depth > depthMax)
            {
                return hits;
            }
            point = nextPoint;
            nextPoint += dist * dir;
            next = orbit.iterate(nextPoint, dir, distNext);
            if (next != current)
            {
                depth -= dist;
                break;
            }
            dist = distNext;
        }
        while (dist > tolerance)
        {
            dist *= 0.5;
            const glm::dvec3 mid = point + dist * dir;
            last = orbit.iterate(mid);
            if (last == current)
            {
                point = mid;
                depth += dist;
                if (depth > depthMax)
                {
                    return hits;
                }
            }
        }
        if (!current)
        {
            point += dist * dir;
            depth += dist;
            orbit.iterate(point);
        }
        else if (last != current)
        {
            orbit.iterate(point);
        }
        hits.push_back({depth / length, orbit.normal(orbit.iterations())});
        point = nextPoint;
        dist = distNext;
        current = next;
    }
    return hits;
}

} // namespace osgPov::scene
