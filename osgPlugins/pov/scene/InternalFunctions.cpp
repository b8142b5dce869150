// SPDX-License-Identifier: MIT
// POV-Ray 3.7's internal functions (functions.inc's `function { internal(N) }`), written from
// their mathematical descriptions and checked value by value against povray 3.7.0.10
// (tests/scene/InternalFunctionsTest.cpp). Each one takes x, y, z and then its own parameters
// P0, P1, ...; the quirks of POV-Ray's versions (clamps, nudges off the axis, integer
// divisions) are kept, since scenes are tuned to them.
#include "InternalFunctions.h"

#include "Math.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>

namespace osgPov::scene
{
namespace
{

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kDegree = kPi / 180.0;
const double kSqrt2 = std::sqrt(2.0);
const double kSqrt3 = std::sqrt(3.0);

/// The noise generator that POV-Ray picks from a parameter: int(p) & 3, 0 acting as 1.
NoiseGenerator generatorOf(double p)
{
    const int g = x86Int(p) & 3;
    return g == 0 ? NoiseGenerator::Original : static_cast<NoiseGenerator>(g);
}

double noiseAt(double x, double y, double z, NoiseGenerator g)
{
    return noise(glm::dvec3(x, y, z), g);
}

/// Noise rescaled to about [-1, 1].
double signedNoise(const glm::dvec3& p, NoiseGenerator g)
{
    return noise(p, g) * 2.0 - 1.0;
}

/// The fractals' octave loops stop here whatever their parameter asks (POV-Ray has no limit,
/// and runs for ever or runs out of memory on absurd octave counts).
constexpr int kMaxOctaves = 1024;

/// The algebraic surfaces' field: strength times the polynomial, held to [-10, 10] (NaN
/// becomes 10, as with POV-Ray's std::min / std::max).
double field(double strength, double r)
{
    return std::min(10.0, std::max(strength * r, -10.0));
}

/// The 2d curves' plane point (x, y) and its squares. With `sorSwitch` > 0 the curve is
/// revolved about the y axis: x becomes the distance from that axis less `sorOffset`, and the
/// plane point turns by `sorAngle` degrees.
struct CurvePoint
{
    double x, y, x2, y2;
};

CurvePoint curvePoint(const double* a, double sorSwitch, double sorOffset, double sorAngle)
{
    CurvePoint c{a[0], a[1], a[0] * a[0], a[1] * a[1]};
    if (sorSwitch > 0)
    {
        const double radial = std::sqrt(c.x2 + a[2] * a[2]) - sorOffset;
        const double t = sorAngle * kDegree;
        if (t != 0)
        {
            c.x = radial * std::cos(t) - a[1] * std::sin(t);
            c.y = radial * std::sin(t) + a[1] * std::cos(t);
        }
        else
        {
            c.x = radial;
        }
        c.x2 = c.x * c.x;
        c.y2 = c.y * c.y;
    }
    return c;
}

/// The helices' and spiral's cross sections: the "2 / shape"-norm of (u, v), shape 1 being
/// the circle, 0 the square, 2 the diamond.
double sectionNorm(double u, double v, double shape)
{
    if (shape != 0)
    {
        const double e = 2.0 / shape;
        return std::pow(std::pow(std::fabs(u), e) + std::pow(std::fabs(v), e), shape * 0.5);
    }
    return std::max(std::fabs(u), std::fabs(v));
}

/// exp(-k (a x² + b y² + c z²)): the Gaussian blobs of the ellipsoid families.
double gauss(double x2, double y2, double z2, double a, double b, double c, double k)
{
    return std::exp(-(x2 * a + y2 * b + z2 * c) * k);
}

// 0..3: algebraic cylinders (2d curves, optionally revolved).
double algbrCyl1(const double* a)
{
    const double* p = a + 3;
    const CurvePoint c = curvePoint(a, p[2], p[3], p[4]);
    const double ax = std::fabs(c.x);
    const double r = -(c.x2 * ax - c.x2 + c.y2);
    return -std::min(p[1], std::max(p[0] * r, -p[1]));
}

double algbrCyl2(const double* a)
{
    const double* p = a + 3;
    const CurvePoint c = curvePoint(a, p[2], p[3], p[4]);
    const double r = -(2 * c.x2 * c.x2 - 3 * c.x2 * c.y + c.y2 - 2 * c.y2 * c.y + c.y2 * c.y2);
    return std::min(p[1], std::max(p[0] * r, -p[1]));
}

double algbrCyl3(const double* a)
{
    const double* p = a + 3;
    const CurvePoint c = curvePoint(a, p[2], p[3], p[4]);
    const double r = -(c.x2 * c.x2 + c.x2 * c.y2 - 2 * c.x2 * c.y - c.x * c.y2 + c.y2);
    return std::min(p[1], std::max(p[0] * r, -p[1]));
}

double algbrCyl4(const double* a)
{
    const double* p = a + 3;
    const CurvePoint c = curvePoint(a, p[2], p[3], p[4]);
    const double r = -(c.x2 * c.x2 + c.y2 * c.y2 + 2 * c.x2 * c.y2 + 3 * c.x2 * c.y - c.y2 * c.y);
    return std::min(p[1], std::max(p[0] * r, -p[1]));
}

// 4: bicorn, y²(s² - x² - z²) = (x² + z² + 2sy - s²)².
double bicorn(const double* a)
{
    const double *p = a + 3, x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    const double s2 = p[1] * p[1];
    const double q = x2 + z2 + 2 * p[1] * a[1] - s2;
    return field(p[0], y2 * (s2 - (x2 + z2)) - q * q);
}

// 5: bifolia, (x² + y² + z²)² = s (x² + z²) y.
double bifolia(const double* a)
{
    const double *p = a + 3, x2 = a[0] * a[0], z2 = a[2] * a[2];
    const double r2 = x2 + a[1] * a[1] + z2;
    return field(p[0], -(r2 * r2 - p[1] * (x2 + z2) * a[1]));
}

// 6: two blob components on the x axis, P0 apart, of strengths P1, P3, inverse radii P2, P4.
double blob(const double* a)
{
    const double *p = a + 3, y2 = a[1] * a[1], z2 = a[2] * a[2], h = p[0] * 0.5;
    const double d1 = std::min(((a[0] + h) * (a[0] + h) + y2 + z2) * p[2] * p[2], 1.0);
    const double d2 = std::min(((a[0] - h) * (a[0] - h) + y2 + z2) * p[4] * p[4], 1.0);
    return -(p[1] * (1 - d1) * (1 - d1) + p[3] * (1 - d2) * (1 - d2));
}

// 7: two Gaussian blobs, at the origin and at (P0, 0, 0).
double blob2(const double* a)
{
    const double *p = a + 3, x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    const double dx = a[0] - p[0];
    const double r = std::exp(-(x2 + y2 + z2) * p[1]) + std::exp(-(dx * dx + y2 + z2) * p[1]);
    return p[3] - r * p[2];
}

// 8: Boy's surface (an immersion of the projective plane), as a polynomial.
double boySurface(const double* a)
{
    const double *p = a + 3, x = a[0], y = a[1], z = a[2];
    const double x2 = x * x, y2 = y * y, z2 = z * z;
    const double w = 1 - z, h = x2 + y2;
    const double r =
        p[1] * (64 * w * w * w * z2 * z - 48 * w * w * z2 * (3 * x2 + 3 * y2 + 2 * z2) +
                12 * w * z *
                    (27 * h * h - 24 * z2 * h + 36 * kSqrt2 * y * z * (y2 - 3 * x2) + 4 * z2 * z2) +
                (9 * x2 + 9 * y2 - 2 * z2) * (-81 * h * h - 72 * z2 * h +
                                              108 * kSqrt2 * x * z * (x2 - 3 * y2) + 4 * z2 * z2));
    return field(p[0], r);
}

// 9: a comma: a half-twisted tube and a ball, of size P0.
double comma(const double* a)
{
    const double *p = a + 3, y = a[1], z = a[2];
    double x = a[0];
    if (x == 0 && z == 0)
    {
        x = 0.0001;
    }
    const double t = std::atan2(z, x);
    const double r = std::sqrt((x + p[0] * 0.25) * (x + p[0] * 0.25) + z * z);
    double tube =
        std::cos(t * 0.5) * p[0] * 0.5 - std::sqrt((r - p[0] * 0.75) * (r - p[0] * 0.75) + y * y);
    tube = std::min(z, tube);
    const double ball = p[0] * 0.5 - std::sqrt((x - p[0] * 0.5) * (x - p[0] * 0.5) + z * z + y * y);
    return -std::max(tube, ball);
}

/// Three Gaussian ellipsoids crossed along the axes, combined by `pick` (max: their union,
/// min: their intersection).
double crossedEllipsoids(const double* a, const double& (*pick)(const double&, const double&))
{
    const double *p = a + 3, x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    double r = pick(gauss(x2, y2, z2, p[0], p[0], 1, p[1]), gauss(x2, y2, z2, p[0], 1, p[0], p[1]));
    r = pick(r, gauss(x2, y2, z2, 1, p[0], p[0], p[1]));
    return p[3] - r * p[2];
}

// 10: the union (max) of three crossed Gaussian ellipsoids.
double crossEllipsoids(const double* a)
{
    return crossedEllipsoids(a, std::max<double>);
}

// 11: crossed trough, x² z² = y.
double crossedTrough(const double* a)
{
    return field(a[3], a[0] * a[0] * a[2] * a[2] - a[1]);
}

// 12: cubic saddle, x³ - y³ = z.
double cubicSaddle(const double* a)
{
    return field(a[3], -(a[0] * a[0] * a[0] - a[1] * a[1] * a[1] - a[2]));
}

// 13 and 43: the cushion (f_odd is the same polynomial).
double cushion(const double* a)
{
    const double x2 = a[0] * a[0], y2 = a[1] * a[1], z = a[2], z2 = z * z;
    const double r = z2 * x2 - z2 * z2 - 2 * z * x2 + 2 * z2 * z + x2 - z2 - (x2 - z) * (x2 - z) -
                     y2 * y2 - 2 * x2 * y2 - y2 * z2 + 2 * y2 * z + y2;
    return field(a[3], r);
}

// 14: the devil's curve, revolved.
double devilsCurve(const double* a)
{
    const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    return field(a[3], -(x2 * x2 + 2 * x2 * z2 - 0.36 * x2 - y2 * y2 + 0.25 * y2 + z2 * z2));
}

// 15: the devil's curve in the plane, x²(x² - P1²) = y²(y² - P2²).
double devilsCurve2d(const double* a)
{
    const double* p = a + 3;
    const CurvePoint c = curvePoint(a, p[3], p[4], p[5]);
    return field(p[0], -(c.x2 * (c.x2 - p[1] * p[1]) - c.y2 * (c.y2 - p[2] * p[2])));
}

// 16: Dupin cyclide, the inversion of a torus (radii P1, P2, displaced P3, P4) in a sphere of
// radius P5.
double dupinCyclid(const double* a)
{
    const double *p = a + 3, x = a[0], y = a[1];
    const double x2 = x * x, y2 = y * y, z2 = a[2] * a[2];
    const double k2 = p[5] * p[5], minor2 = p[2] * p[2], dy2 = p[4] * p[4];
    const double q1 = minor2 - dy2 - (p[3] + p[1]) * (p[3] + p[1]);
    const double q2 = minor2 - dy2 - (p[3] - p[1]) * (p[3] - p[1]);
    const double dx2 = p[3] * p[3], major2 = p[1] * p[1];
    const double r =
        -(q1 * q2 * (x2 * x2 + y2 * y2 + z2 * z2) + 2 * (q1 * q2 * (x2 * y2 + x2 * z2 + y2 * z2)) +
          2 * k2 *
              ((-dy2 - dx2 + minor2 + major2) * (2 * x * p[3] + 2 * y * p[4] - k2) -
               4 * p[4] * minor2 * y) *
              (x2 + y2 + z2) +
          4 * k2 * k2 * (p[3] * x + p[4] * y) * (-k2 + p[4] * y + p[3] * x) +
          4 * k2 * k2 * major2 * y2 + k2 * k2 * k2 * k2);
    return field(p[0], r);
}

// 17: the distance of (P0 x, P1 y, P2 z) from the origin.
double ellipsoid(const double* a)
{
    const double* p = a + 3;
    return std::sqrt(a[0] * a[0] * p[0] * p[0] + a[1] * a[1] * p[1] * p[1] +
                     a[2] * a[2] * p[2] * p[2]);
}

// 18: Enneper's surface. POV-Ray's constants 2/3, 1/4, 8/9 and 2/9 are integer divisions,
// zero; |z| is held at 0.2 or more in the divisions only.
double enneper(const double* a)
{
    const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    const double z = std::fabs(a[2]) < 0.2 ? 0.2 : a[2];
    const double u = (y2 - x2) / (2 * z) + 2 * z2 / 9 + 0;
    const double v = (y2 - x2) / (4 * z) - 0.0 * (x2 + y2 + 0.0 * z2) + 0;
    return field(a[3], -(u * u * u - 6 * v * v));
}

// 19: the sum of three crossed Gaussian ellipsoids.
double flangeCover(const double* a)
{
    const double *p = a + 3, x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    const double r = gauss(x2, y2, z2, p[0], p[0], 1, p[1]) +
                     gauss(x2, y2, z2, p[0], 1, p[0], p[1]) +
                     gauss(x2, y2, z2, 1, p[0], p[0], p[1]);
    return p[3] - r * p[2];
}

// 20: folium surface (the folium revolved about x).
double foliumSurface(const double* a)
{
    const double *p = a + 3, x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    return field(p[0], (y2 + z2) * (1 + (p[2] - 4 * p[1]) * a[0]) + x2 * (1 + p[2]));
}

// 21: the folium in the plane.
double foliumSurface2d(const double* a)
{
    const double* p = a + 3;
    const CurvePoint c = curvePoint(a, p[3], p[4], p[5]);
    return field(p[0], -(c.y2 * (1 + (p[2] - 4 * p[1]) * c.x) + c.x2 * (1 + p[2])));
}

// 22: glob, y² + z² = x⁴ (x + 1) / 2.
double glob(const double* a)
{
    const double x2 = a[0] * a[0];
    return field(a[3], 0.5 * x2 * x2 * a[0] + 0.5 * x2 * x2 - (a[1] * a[1] + a[2] * a[2]));
}

// 23: heart, (2x² + y² + z² - 1)³ = x² z³ / 10 + y² z³.
double heart(const double* a)
{
    const double x2 = a[0] * a[0], y2 = a[1] * a[1], z = a[2], z2 = z * z;
    const double q = 2 * x2 + y2 + z2 - 1;
    return field(a[3], -(q * q * q - 0.1 * x2 * z2 * z - y2 * z2 * z));
}

// 24: helical torus: a torus of major radius P0 wound with grooves.
double helicalTorus(const double* a)
{
    const double *p = a + 3, y = a[1], z = a[2];
    double x = a[0];
    double radial = std::sqrt(x * x + z * z);
    if (x == 0 && z == 0)
    {
        x = 0.000001;
    }
    const double ph = std::atan2(x, z);
    double t = std::atan2(radial - p[0], y);
    const double r = std::sqrt((radial - p[0]) * (radial - p[0]) + y * y);
    double th = std::fmod(ph * p[1] + t * p[2], kTwoPi);
    if (th < 0)
    {
        th += kTwoPi;
    }
    t = std::atan2((th - kPi) * p[8], r - p[5]);
    t = std::cos(t * p[7] + ph * p[9]) * p[3] + p[4];
    radial = p[4] + p[5] - p[0] - radial;
    th = th - kPi;
    t = t - std::min(std::sqrt((r - p[5]) * (r - p[5]) + th * th * p[6]), r + p[5]);
    return -std::max(radial, t);
}

// 25: P0 helices of period P1, minor radius P2, major radius P3 about the y axis; P4 stretches
// the tube along y, P5 picks the cross section (see sectionNorm), P6 turns it (degrees).
double helix1(const double* a)
{
    const double *p = a + 3, y = a[1];
    double x = a[0], z = a[2];
    const double r = std::sqrt(x * x + z * z);
    if (x == 0 && z == 0)
    {
        x = 0.000001;
    }
    double th = std::fmod(std::atan2(z, x) * p[0] + y * p[1] * p[0], kTwoPi);
    if (th < 0)
    {
        th += kTwoPi;
    }
    z = (th - kPi) / p[4] / (p[1] * p[0]);
    x = r - p[3];
    double section;
    if (p[5] == 1)
    {
        section = std::sqrt(x * x + z * z);
    }
    else
    {
        if (p[6] != 0)
        {
            const double c = std::cos(p[6] * kDegree), s = std::sin(p[6] * kDegree);
            const double u = x * c - z * s;
            z = x * s + z * c;
            x = u;
        }
        section = sectionNorm(x, z, p[5]);
    }
    return -p[2] + std::min(p[3] + r, section);
}

// 26: one helix for a minor radius above the major one: the circle of radius P3 about the y
// axis, turning with y at P1, swept by a cross section (P5) of radius P2.
double helix2(const double* a)
{
    const double* p = a + 3;
    const double c = std::cos(a[1] * p[1]), s = std::sin(a[1] * p[1]);
    const double dx = a[0] - p[3] * c, dz = a[2] - p[3] * s;
    const double x = dx * c + dz * s, z = -dx * s + dz * c;
    if (p[5] == 1)
    {
        return std::sqrt(x * x + z * z) - p[2];
    }
    return sectionNorm(x, z, p[5]) - p[2];
}

/// The hexagonal cell of (x, y) (not z) of f_hex_x and f_hex_y: the offsets from the nearer of
/// the two lattice centres, and whether it lies in the cell's first 30 degrees.
struct HexCell
{
    double u, v;
    bool nearAxis;
};

HexCell hexCell(const double* a)
{
    double u = std::fabs(std::fmod(std::fabs(a[0]), kSqrt3) - kSqrt3 / 2);
    double v = std::fabs(std::fmod(std::fabs(a[1]), 3.0) - 1.5);
    const double u2 = kSqrt3 / 2 - u, v2 = 1.5 - v;
    if (u * u + v * v > u2 * u2 + v2 * v2)
    {
        u = u2;
        v = v2;
    }
    return {u, v, std::atan2(v, u) < kPi / 6};
}

// 27: the distance from the nearest hexagon edge line through x of a hexagonal grid in x, y.
double hexX(const double* a)
{
    const HexCell h = hexCell(a);
    return h.nearAxis ? h.u : std::cos(kPi / 3) * h.u + std::sin(kPi / 3) * h.v;
}

// 28: its companion coordinate along the edge.
double hexY(const double* a)
{
    const HexCell h = hexCell(a);
    return h.nearAxis ? h.v : std::fabs(-std::sin(kPi / 3) * h.u + std::cos(kPi / 3) * h.v);
}

// 29: Musgrave's heterogeneous multifractal: H = P0, lacunarity P1, octaves P2 (its fraction
// adds a part octave), offset P3, P4 the power of the signal that scales each octave, noise
// generator P5.
double heteroMf(const double* a)
{
    const double* p = a + 3;
    const NoiseGenerator g = generatorOf(p[5]);
    glm::dvec3 v(a[0], a[1], a[2]);
    double signal = signedNoise(v, g) + p[3];
    v *= p[1];
    const double step = std::pow(p[1], -p[0]);
    double weight = step;
    const int power = x86Int(p[4]);
    for (int i = 1; i < p[2] && i <= kMaxOctaves; ++i)
    {
        double inc = (signedNoise(v, g) + p[3]) * weight;
        for (int k = power; k > 0; --k)
        {
            inc *= signal;
        }
        signal += inc;
        v *= p[1];
        weight *= step;
    }
    const double rem = p[2] - x86Int(p[2]);
    if (rem != 0.0)
    {
        const double inc = (signedNoise(v, g) + p[3]) * weight;
        signal += rem * inc * signal;
    }
    return signal;
}

// 30: Hunt's surface, 4(r² - 13)³ + 27(3x² + y² - 4z² - 12)² = 0.
double huntSurface(const double* a)
{
    const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    const double q = x2 + y2 + z2 - 13, w = 3 * x2 + y2 - 4 * z2 - 12;
    return field(a[3], -(4 * q * q * q + 27 * w * w));
}

// 31: hyperbolic torus, P1 and P2 its radii at the closest point.
double hyperbolicTorus(const double* a)
{
    const double *p = a + 3, x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    const double m = p[1] * p[1], n = p[2] * p[2];
    const double r =
        -(x2 * x2 + 2 * x2 * y2 - 2 * x2 * z2 - 2 * (m + n) * x2 + y2 * y2 - 2 * y2 * z2 +
          2 * (m - n) * y2 + z2 * z2 + 2 * (m + n) * z2 + (m - n) * (m - n));
    return field(p[0], r);
}

// 32: the intersection (min) of three crossed Gaussian ellipsoids.
double isectEllipsoids(const double* a)
{
    return crossedEllipsoids(a, std::min<double>);
}

// 33: kampyle of Eudoxus revolved about x, y² + z² = c² x⁴ - c² d² x².
double kampyle(const double* a)
{
    const double *p = a + 3, x2 = a[0] * a[0];
    const double c2 = p[2] * p[2];
    return field(p[0], -((a[1] * a[1] + a[2] * a[2]) - c2 * x2 * x2 + c2 * p[1] * p[1] * x2));
}

// 34: the kampyle in the plane (POV-Ray's x² coefficient is P2² P1 P2, not P2² P1²).
double kampyle2d(const double* a)
{
    const double* p = a + 3;
    const CurvePoint c = curvePoint(a, p[3], p[4], p[5]);
    const double c2 = p[2] * p[2];
    return field(p[0], -(c.y2 - c2 * c.x2 * c.x2 + c2 * p[1] * p[2] * c.x2));
}

// 35: Klein bottle (the figure-eight immersion's polynomial).
double kleinBottle(const double* a)
{
    const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    const double s = x2 + y2 + z2, m = s - 2 * a[1] - 1;
    return field(a[3], -((s + 2 * a[1] - 1) * (m * m - 8 * z2) + 16 * a[0] * a[2] * m));
}

// 36: Kummer surface, the fixed-coefficient version.
double kummerV1(const double* a)
{
    const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    return field(a[3],
                 -(x2 * x2 + y2 * y2 + z2 * z2 - x2 - y2 - z2 - x2 * y2 - x2 * z2 - y2 * z2 + 1));
}

// 37: Kummer surface with its coefficients P1, P2, P3.
double kummerV2(const double* a)
{
    const double *p = a + 3, x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    return field(p[0], -(x2 * x2 + y2 * y2 + z2 * z2 + p[1] * (x2 + y2 + z2) +
                         p[2] * (x2 * y2 + x2 * z2 + y2 * z2) + p[3] * a[0] * a[1] * a[2] - 1));
}

// 38: lemniscate of Gerono revolved about x, x⁴ - x² + y² + z² = 0.
double lemniscate(const double* a)
{
    const double x2 = a[0] * a[0];
    return field(a[3], -(x2 * x2 - x2 + a[1] * a[1] + a[2] * a[2]));
}

// 39: the lemniscate in the plane, size P1, width P2.
double lemniscate2d(const double* a)
{
    const double* p = a + 3;
    const CurvePoint c = curvePoint(a, p[3], p[4], p[5]);
    const double w2 = p[2] * p[2];
    return field(p[0], -(c.y2 - w2 * p[1] * p[1] * c.x2 + w2 * c.x2 * c.x2));
}

/// f_mesh1's thread distance: the offset of `s` from the nearest thread, threads `spacing`
/// apart every 2 * spacing starting at `spacing`, times `scale`.
double threadOffset(double s, double spacing, double scale)
{
    double r = std::fmod(s, spacing * 2);
    if (r < 0)
    {
        r += spacing * 2;
    }
    return std::fabs(r - spacing) * scale;
}

// 40: a woven mesh of threads along x and z, P0 and P1 apart, P2 and P4 their thickness
// factors, P3 the weave's amplitude.
double mesh1(const double* a)
{
    const double *p = a + 3, x = a[0], y = a[1], z = a[2];
    const double kx = kPi / p[0], kz = kPi / p[1];
    auto thread = [&](double s, double spacing, double wave)
    {
        const double r = threadOffset(s, spacing, p[2]);
        const double h = (y + wave) * p[4];
        return -std::sqrt(h * h + r * r);
    };
    double t = thread(x, p[0], -std::cos(z * kz) * p[3]);
    t = std::max(thread(x - p[0], p[0], std::cos(z * kz) * p[3]), t);
    t = std::max(thread(z, p[1], std::cos(x * kx) * p[3]), t);
    return -std::max(thread(z - p[1], p[1], -std::cos(x * kx) * p[3]), t);
}

// 41: mitre, 4x²(x² + y² + z²) = y²(1 - y² - z²).
double mitre(const double* a)
{
    const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    return field(a[3], -(4 * x2 * (x2 + y2 + z2) - y2 * (1 - y2 - z2)));
}

// 42: nodal cubic, y³ + z³ = 6yz.
double nodalCubic(const double* a)
{
    const double y = a[1], z = a[2];
    return field(a[3], -(y * y * y + z * z * z - 6 * y * z));
}

// 44: ovals of Cassini revolved, (r² + P1²)² = P3 P1² (x² + z²) + P2².
double ovalsOfCassini(const double* a)
{
    const double *p = a + 3, x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    const double q = x2 + y2 + z2 + p[1] * p[1];
    return field(p[0], -(q * q - p[3] * p[1] * p[1] * (x2 + z2) - p[2] * p[2]));
}

// 45: paraboloid, y = x² + z².
double paraboloid(const double* a)
{
    return field(a[3], -(a[0] * a[0] - a[1] + a[2] * a[2]));
}

// 46: parabolic torus, radii P1, P2.
double parabolicTorus(const double* a)
{
    const double *p = a + 3, x2 = a[0] * a[0], y2 = a[1] * a[1], z = a[2], z2 = z * z;
    const double m = p[1] * p[1], n = p[2] * p[2];
    const double r = -(x2 * x2 + 2 * x2 * y2 - 2 * x2 * z - (m + n) * x2 + y2 * y2 - 2 * y2 * z +
                       (m - n) * y2 + z2 + (m + n) * z + (m - n) * (m - n));
    return field(p[0], r);
}

// 47: the angle from the y axis, atan2(sqrt(x² + z²), y).
double ph(const double* a)
{
    return std::atan2(std::sqrt(a[0] * a[0] + a[2] * a[2]), a[1]);
}

// 48: pillow, x⁴ + y⁴ + z⁴ = x² + y² + z².
double pillow(const double* a)
{
    const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    return field(a[3], x2 * x2 + y2 * y2 + z2 * z2 - (x2 + y2 + z2));
}

// 49: piriform revolved about x, x⁴ - x³ + y² + z² = 0 (POV-Ray negates the clamped field).
double piriform(const double* a)
{
    const double x2 = a[0] * a[0];
    return -field(a[3], -((x2 * x2 - x2 * a[0]) + a[1] * a[1] + a[2] * a[2]));
}

// 50: the piriform in the plane, y² = P1 P3² x³ + P2 P3² x⁴.
double piriform2d(const double* a)
{
    const double* p = a + 3;
    const CurvePoint c = curvePoint(a, p[4], p[5], p[6]);
    const double f2 = p[3] * p[3];
    return field(p[0], -(c.y * c.y - p[1] * f2 * c.x2 * c.x - p[2] * f2 * c.x2 * c.x2));
}

// 51: a surface of revolution about y with radius P0 + P1 y + ... + P4 y⁴ (at least -5).
double poly4(const double* a)
{
    const double *p = a + 3, y = a[1], y2 = y * y;
    const double radius =
        std::max(p[0] + p[1] * y + p[2] * y2 + p[3] * y2 * y + p[4] * y2 * y2, -5.0);
    return -radius + std::sqrt(a[0] * a[0] + a[2] * a[2]);
}

// 52: P0 tubes about the y axis, at the distance P1 + P2 y + ... + P5 y⁴ from it.
double polytubes(const double* a)
{
    const double *p = a + 3, y = a[1], y2 = y * y;
    const double d = p[1] + p[2] * y + p[3] * y2 + p[4] * y2 * y + p[5] * y2 * y2;
    double r = -10000;
    const int n = x86Int(p[0]);
    for (int i = 0; i < n; ++i)
    {
        const double t = 2 * kPi / p[0] * i;
        const double dx = a[0] - d * std::sin(t), dz = a[2] - d * std::cos(t);
        r = std::max(r, -std::sqrt(dx * dx + dz * dz));
    }
    return -r;
}

// 53: a hydrogen-like orbital, r² e^(-r/3) (3 cos²θ - 1) at twice the distance.
double quantum(const double* a)
{
    const double y = a[1], z = a[2];
    double x = a[0];
    if (x == 0 && z == 0)
    {
        x = 1e-6;
    }
    const double rxz = std::sqrt(x * x + z * z);
    const double c = std::cos(std::atan2(rxz, y));
    const double r = std::sqrt(rxz * rxz + y * y) * 2.;
    const double t = r * r * std::exp(-r * 0.33333333) * (3. * c * c - 1);
    return (t * t - 12.0) * (-0.1);
}

// 54: quartic paraboloid, y = x⁴ + z⁴.
double quarticParaboloid(const double* a)
{
    const double x2 = a[0] * a[0], z2 = a[2] * a[2];
    return field(a[3], -(x2 * x2 + z2 * z2 - a[1]));
}

// 55: quartic saddle, y = x⁴ - z⁴.
double quarticSaddle(const double* a)
{
    const double x2 = a[0] * a[0], z2 = a[2] * a[2];
    return field(a[3], -(x2 * x2 - z2 * z2 - a[1]));
}

// 56: quartic cylinder, (x² + z²)(y² + P2²) = P2² P1².
double quarticCylinder(const double* a)
{
    const double *p = a + 3, s = a[0] * a[0] + a[2] * a[2];
    return field(p[0], -(s * a[1] * a[1] + p[2] * p[2] * s - p[2] * p[2] * p[1] * p[1]));
}

// 57: the distance from the origin.
double rFn(const double* a)
{
    return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

// 58: a ridged fractal: octaves (P1, its fraction a part octave) of |noise - P4|, each P0
// times finer and P2 times weaker, offset by P3 and normalised; noise generator P5.
double ridge(const double* a)
{
    const double* p = a + 3;
    const NoiseGenerator g = generatorOf(p[5]);
    const glm::dvec3 point(a[0], a[1], a[2]);
    const double lambda = p[0], omega = p[2], off = p[3], rdg = p[4];
    const int octaves = x86Int(p[1]);
    const double rscale = 1.0 / std::max(rdg, 1.0 - rdg);
    const double scale = 1.0 / std::max(off, 1.0 - off);
    const double resid = p[1] - static_cast<double>(octaves);
    auto octave = [&](const glm::dvec3& q) { return std::fabs(noise(q, g) - rdg) * rscale; };
    double value = octave(point) - off;
    double total = 1.0, l = lambda, o = omega;
    for (int i = 2; i <= octaves && i <= kMaxOctaves; ++i)
    {
        value += o * (octave(point * l) - off);
        total += o;
        l *= lambda;
        o *= omega;
    }
    if (resid != 0.0)
    {
        value += o * (octave(point * l) - off) * resid;
        total += o * resid;
    }
    return value * scale / total;
}

// 59: Musgrave's ridged multifractal: H = P0, lacunarity P1, octaves P2, offset P3, gain P4,
// noise generator P5. POV-Ray computes the octave weights once, with the parameters of the
// first call of each declared function; here each call uses its own (the same when a
// function is always called with one set, as scenes do).
double ridgedMf(const double* a)
{
    const double* p = a + 3;
    const NoiseGenerator g = generatorOf(p[5]);
    glm::dvec3 v(a[0], a[1], a[2]);
    auto octave = [&]()
    {
        const double s = p[3] - std::fabs(signedNoise(v, g));
        return s * s;
    };
    double signal = octave();
    double result = signal;
    double freq = 1.0;
    for (int i = 1; i < p[2] && i <= kMaxOctaves; ++i)
    {
        freq *= p[1];
        v *= p[1];
        const double weight = std::clamp(signal * p[4], 0.0, 1.0);
        signal = octave() * weight;
        result += signal * std::pow(freq, -p[0]);
    }
    return result;
}

// 60: a box of half sizes P1, P2, P3 with edges rounded by P0 (a distance, less 1e-6).
double roundedBox(const double* a)
{
    const double* p = a + 3;
    auto outside = [&](double s, double half)
    {
        const double above = s < half - p[0] ? 0 : s - (half - p[0]);
        const double below = s > p[0] - half ? 0 : (p[0] - half) - s;
        return std::max(below, above);
    };
    const double dx = outside(a[0], p[1]), dy = outside(a[1], p[2]), dz = outside(a[2], p[3]);
    return -p[0] + std::sqrt(dx * dx + dy * dy + dz * dz) - 1e-6;
}

// 61: the distance from the sphere of radius P0.
double sphere(const double* a)
{
    return -a[3] + std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

// 62: spikes: a Gaussian ball less three crossed Gaussian ellipsoids.
double spikes(const double* a)
{
    const double *p = a + 3, x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    const double r =
        std::exp(-(x2 + y2 + z2) * p[3]) * p[4] - gauss(x2, y2, z2, p[0], p[0], 1, p[1]) -
        gauss(x2, y2, z2, p[0], 1, p[0], p[1]) - gauss(x2, y2, z2, 1, p[0], p[0], p[1]);
    return -r * p[2];
}

// 63: a height field y = P0 cos(P1 x) cos(P2 z) e^(-P3 (x² + z²)).
double spikes2d(const double* a)
{
    const double *p = a + 3, x = a[0], z = a[2];
    return -(p[0] * std::cos(p[1] * x) * std::cos(p[2] * z) * std::exp(-p[3] * (x * x + z * z)) -
             a[1]);
}

// 64: a flat spiral about y, windings P0 apart, thickness P1, within the radius P2, cross
// section P5 (see sectionNorm).
double spiral(const double* a)
{
    const double *p = a + 3, y = a[1], z = a[2];
    double x = a[0];
    double r = std::sqrt(x * x + z * z);
    if (x == 0 && z == 0)
    {
        x = 0.000001;
    }
    r = r + p[0] * std::atan2(z, x) / kTwoPi;
    double s = std::fmod(r, p[0]) - p[0] * 0.5;
    if (p[5] == 1)
    {
        s = std::sqrt(s * s + y * y);
    }
    else if (p[5] != 0)
    {
        const double e = 2 / p[5];
        s = std::pow(std::pow(std::fabs(s), e) + std::pow(std::fabs(y), e), 1. / e);
    }
    else
    {
        s = std::max(std::fabs(s), std::fabs(y));
    }
    r = std::sqrt(x * x + y * y + z * z);
    return -std::min(p[2] - r, p[1] - std::min(s, r));
}

// 65: Steiner's Roman surface, x²y² + x²z² + y²z² + xyz = 0.
double steinersRoman(const double* a)
{
    const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    return field(a[3], -(x2 * y2 + x2 * z2 + y2 * z2 + a[0] * a[1] * a[2]));
}

// 66: strophoid revolved about x, (P2 - x)(y² + z²) = P3² (P1 + x) x².
double strophoid(const double* a)
{
    const double *p = a + 3, x = a[0], x2 = x * x;
    const double f2 = p[3] * p[3];
    return field(p[0], -((p[2] - x) * (a[1] * a[1] + a[2] * a[2]) - f2 * p[1] * x2 - f2 * x2 * x));
}

// 67: the strophoid in the plane.
double strophoid2d(const double* a)
{
    const double* p = a + 3;
    const CurvePoint c = curvePoint(a, p[4], p[5], p[6]);
    const double f2 = p[3] * p[3];
    return field(p[0], -((p[2] - c.x) * c.y2 - f2 * p[1] * c.x2 - f2 * c.x2 * c.x));
}

// 68: superellipsoid with east-west exponent P0 and north-south exponent P1 (1 - its norm).
double superellipsoid(const double* a)
{
    const double *p = a + 3, e = 2 / p[0], n = 1 / p[1];
    const double xy = std::pow(std::fabs(a[0]), e) + std::pow(std::fabs(a[1]), e);
    return 1 - std::pow(std::pow(xy, p[0] * n) + std::pow(std::fabs(a[2]), 2 * n), p[1] * .5);
}

// 69: the angle about the y axis, atan2(x, z).
double th(const double* a)
{
    return std::atan2(a[0], a[2]);
}

// 70: the distance from the torus of radii P0, P1 about the y axis.
double torus(const double* a)
{
    const double d = std::sqrt(a[0] * a[0] + a[2] * a[2]) - a[3];
    return -a[4] + std::sqrt(d * d + a[1] * a[1]);
}

// 71: the torus as a quartic, radii P1, P2.
double torus2(const double* a)
{
    const double *p = a + 3, x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    const double m = p[1] * p[1], n = p[2] * p[2];
    const double r = -(x2 * x2 + y2 * y2 + z2 * z2 + 2 * x2 * y2 + 2 * x2 * z2 + 2 * y2 * z2 -
                       2 * (m + n) * x2 + 2 * (m - n) * y2 - 2 * (m + n) * z2 + (m - n) * (m - n));
    return field(p[0], r);
}

// 72: torus gumdrop.
double torusGumdrop(const double* a)
{
    const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    const double s = y2 + z2;
    return field(a[3], -(4 * (x2 * x2 + s * s) + 17 * x2 * s - 20 * (x2 + y2 + z2) + 17));
}

// 73: umbrella (Whitney's), x² = y z².
double umbrella(const double* a)
{
    return field(a[3], -(a[0] * a[0] - a[1] * a[2] * a[2]));
}

// 74: witch of Agnesi revolved about y, y (x² + z² + P1) = P1.
double witchOfAgnesi(const double* a)
{
    const double* p = a + 3;
    return field(p[0], -(p[1] * (a[1] - 1) + (a[0] * a[0] + a[2] * a[2]) * a[1]));
}

// 75: the witch in the plane, y (x² + P1²) = P2.
double witchOfAgnesi2d(const double* a)
{
    const double* p = a + 3;
    const CurvePoint c = curvePoint(a, p[3], p[4], p[5]);
    return field(p[0], -(p[1] * p[1] * c.y + c.x2 * c.y - p[2]));
}

// 76: noise with the scene's generator, taken as POV-Ray's default 2 (see the header).
double noise3d(const double* a)
{
    return noiseAt(a[0], a[1], a[2], NoiseGenerator::RangeCorrected);
}

// 78: noise with the generator P0.
double noiseGenerator(const double* a)
{
    return noiseAt(a[0], a[1], a[2], generatorOf(a[3]));
}

struct Entry
{
    std::string_view name;
    int arity; // -1: not evaluated here
    double (*fn)(const double*);
};

// 77, f_pattern, is no function of functions.inc: POV-Ray uses it for `function { pattern
// {...} }`, whose pattern this table cannot know.
const std::array<Entry, 79> kTable = {{
    {"f_algbr_cyl1", 8, algbrCyl1},
    {"f_algbr_cyl2", 8, algbrCyl2},
    {"f_algbr_cyl3", 8, algbrCyl3},
    {"f_algbr_cyl4", 8, algbrCyl4},
    {"f_bicorn", 5, bicorn},
    {"f_bifolia", 5, bifolia},
    {"f_blob", 8, blob},
    {"f_blob2", 7, blob2},
    {"f_boy_surface", 5, boySurface},
    {"f_comma", 4, comma},
    {"f_cross_ellipsoids", 7, crossEllipsoids},
    {"f_crossed_trough", 4, crossedTrough},
    {"f_cubic_saddle", 4, cubicSaddle},
    {"f_cushion", 4, cushion},
    {"f_devils_curve", 4, devilsCurve},
    {"f_devils_curve_2d", 9, devilsCurve2d},
    {"f_dupin_cyclid", 9, dupinCyclid},
    {"f_ellipsoid", 6, ellipsoid},
    {"f_enneper", 4, enneper},
    {"f_flange_cover", 7, flangeCover},
    {"f_folium_surface", 6, foliumSurface},
    {"f_folium_surface_2d", 9, foliumSurface2d},
    {"f_glob", 4, glob},
    {"f_heart", 4, heart},
    {"f_helical_torus", 13, helicalTorus},
    {"f_helix1", 10, helix1},
    {"f_helix2", 10, helix2},
    {"f_hex_x", 4, hexX},
    {"f_hex_y", 4, hexY},
    {"f_hetero_mf", 9, heteroMf},
    {"f_hunt_surface", 4, huntSurface},
    {"f_hyperbolic_torus", 6, hyperbolicTorus},
    {"f_isect_ellipsoids", 7, isectEllipsoids},
    {"f_kampyle_of_eudoxus", 6, kampyle},
    {"f_kampyle_of_eudoxus_2d", 9, kampyle2d},
    {"f_klein_bottle", 4, kleinBottle},
    {"f_kummer_surface_v1", 4, kummerV1},
    {"f_kummer_surface_v2", 7, kummerV2},
    {"f_lemniscate_of_gerono", 4, lemniscate},
    {"f_lemniscate_of_gerono_2d", 9, lemniscate2d},
    {"f_mesh1", 8, mesh1},
    {"f_mitre", 4, mitre},
    {"f_nodal_cubic", 4, nodalCubic},
    {"f_odd", 4, cushion},
    {"f_ovals_of_cassini", 7, ovalsOfCassini},
    {"f_paraboloid", 4, paraboloid},
    {"f_parabolic_torus", 6, parabolicTorus},
    {"f_ph", 3, ph},
    {"f_pillow", 4, pillow},
    {"f_piriform", 4, piriform},
    {"f_piriform_2d", 10, piriform2d},
    {"f_poly4", 8, poly4},
    {"f_polytubes", 9, polytubes},
    {"f_quantum", 4, quantum},
    {"f_quartic_paraboloid", 4, quarticParaboloid},
    {"f_quartic_saddle", 4, quarticSaddle},
    {"f_quartic_cylinder", 6, quarticCylinder},
    {"f_r", 3, rFn},
    {"f_ridge", 9, ridge},
    {"f_ridged_mf", 9, ridgedMf},
    {"f_rounded_box", 7, roundedBox},
    {"f_sphere", 4, sphere},
    {"f_spikes", 8, spikes},
    {"f_spikes_2d", 7, spikes2d},
    {"f_spiral", 9, spiral},
    {"f_steiners_roman", 4, steinersRoman},
    {"f_strophoid", 7, strophoid},
    {"f_strophoid_2d", 10, strophoid2d},
    {"f_superellipsoid", 5, superellipsoid},
    {"f_th", 3, th},
    {"f_torus", 5, torus},
    {"f_torus2", 6, torus2},
    {"f_torus_gumdrop", 4, torusGumdrop},
    {"f_umbrella", 4, umbrella},
    {"f_witch_of_agnesi", 5, witchOfAgnesi},
    {"f_witch_of_agnesi_2d", 9, witchOfAgnesi2d},
    {"f_noise3d", 3, noise3d},
    {"", -1, nullptr},
    {"f_noise_generator", 4, noiseGenerator},
}};

const Entry* entry(int id)
{
    if (id < 0 || id >= static_cast<int>(kTable.size()))
    {
        return nullptr;
    }
    return &kTable[static_cast<std::size_t>(id)];
}

} // namespace

int internalFunctionArity(int id)
{
    const Entry* e = entry(id);
    return e != nullptr && e->fn != nullptr ? e->arity : -1;
}

std::string_view internalFunctionName(int id)
{
    const Entry* e = entry(id);
    return e != nullptr ? e->name : std::string_view();
}

double internalFunction(int id, const double* args)
{
    const Entry* e = entry(id);
    return e != nullptr && e->fn != nullptr ? e->fn(args) : 0.0;
}

} // namespace osgPov::scene
