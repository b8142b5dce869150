// SPDX-License-Identifier: MIT
// POV-Ray 3.7's fractal patterns, learned from its pattern.cpp: mandel and julia iterate
// z → z^n + c (n = 2 to 33), magnet types 1 and 2 iterate POV-Ray's two rational maps, in the
// pattern's x, y plane. An orbit that escapes (|z|² > 4; magnet: |z|² > 10000 or z within 0.01
// of 1) gives the exterior value of its last z and iteration; one that stays for every
// iteration gives the interior value of its last z and the least |z|² it reached. Agrees with
// povray to its six printed decimals (tests/sdl/PatternParseTest.cpp).
#include "Pattern.h"

#include <algorithm>
#include <cmath>
#include <complex>

namespace osgPov::scene
{

namespace
{

using Complex = std::complex<double>;

/// z^n by repeated products (POV-Ray expands the binomial for n > 4; the same number up to
/// rounding).
Complex power(const Complex& z, int n)
{
    Complex r = z;
    for (int i = 1; i < n; ++i)
    {
        r *= z;
    }
    return r;
}

/// Magnet type 1: ((z² + c − 1) / (2z + c − 2))².
Complex magnet1(const Complex& z, const Complex& c)
{
    const Complex q = (z * z + c - 1.0) / (2.0 * z + c - 2.0);
    return q * q;
}

/// Magnet type 2: ((z³ + 3(c − 1)z + (c − 1)(c − 2)) / (3z² + 3(c − 2)z + (c − 1)(c − 2) + 1))².
Complex magnet2(const Complex& z, const Complex& c)
{
    const Complex c1c2 = (c - 1.0) * (c - 2.0);
    const Complex q =
        (z * z * z + 3.0 * (c - 1.0) * z + c1c2) / (3.0 * z * z + 3.0 * (c - 2.0) * z + c1c2 + 1.0);
    return q * q;
}

/// Types 2 to 5, the same outside and inside: the last z's real or imaginary part, or its
/// square, times the factor.
double partOfZ(int type, double factor, const Complex& z)
{
    const double a = z.real(), b = z.imag();
    switch (type)
    {
    case 2:
        return a * factor;
    case 3:
        return b * factor;
    case 4:
        return a * a * factor;
    case 5:
        return b * b * factor;
    default:
        return 0.0;
    }
}

double exteriorValue(const FractalParams& f, int iteration, const Complex& z)
{
    switch (f.exteriorType)
    {
    case 0:
        return f.exteriorFactor;
    case 1:
        // The share of the iterations, without the factor (POV-Ray's).
        return static_cast<double>(iteration) / static_cast<double>(f.iterations);
    case 6:
        return std::abs(z) * f.exteriorFactor;
    case 7: // bands of `factor` iterations, in 0 to (n − 1) / n
        return static_cast<double>(iteration % static_cast<int>(f.exteriorFactor)) /
               f.exteriorFactor;
    case 8: // bands of 1 + `factor` iterations, in 0 to 1
        return static_cast<double>(iteration % static_cast<int>(1.0 + f.exteriorFactor)) /
               f.exteriorFactor;
    default:
        return partOfZ(f.exteriorType, f.exteriorFactor, z);
    }
}

double interiorValue(const FractalParams& f, const Complex& z, double leastNorm)
{
    switch (f.interiorType)
    {
    case 0:
        return f.interiorFactor;
    case 1:
        return std::sqrt(leastNorm) * f.interiorFactor;
    case 6:
        // POV-Ray scales only b² here (a² + b²·factor): povray 3.7 gives that, not (a² + b²)·f.
        return z.real() * z.real() + z.imag() * z.imag() * f.interiorFactor;
    default:
        return partOfZ(f.interiorType, f.interiorFactor, z);
    }
}

} // namespace

double fractalPatternValue(const FractalParams& f, bool julia, double x, double y)
{
    const Complex point(x, y);
    // mandel starts at z = c = the point (magnet: at z = 0), julia at z = the point.
    Complex z = julia || f.magnet == 0 ? point : Complex(0.0);
    const Complex c = julia ? Complex(f.juliaPoint.x, f.juliaPoint.y) : point;
    double leastNorm = julia || f.magnet == 0 ? std::norm(z) : 10000.0;
    for (int i = 0; i < f.iterations; ++i)
    {
        z = f.magnet == 1   ? magnet1(z, c)
            : f.magnet == 2 ? magnet2(z, c)
                            : power(z, f.exponent) + c;
        const double norm = std::norm(z);
        leastNorm = std::min(leastNorm, norm);
        const bool escaped =
            f.magnet == 0 ? norm > 4.0 : norm > 10000.0 || std::norm(z - 1.0) < 1.0 / 10000.0;
        if (escaped)
        {
            return exteriorValue(f, i, z);
        }
    }
    return interiorValue(f, z, leastNorm);
}

} // namespace osgPov::scene
