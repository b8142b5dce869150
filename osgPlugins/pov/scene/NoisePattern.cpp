// SPDX-License-Identifier: MIT
// The raw values of POV-Ray 3.7's noise patterns (docs/noise-patterns.md has each formula and
// how it was checked against povray). The point has already been moved by the turbulence warp,
// except for marble and wood, which use the turbulence amount inside the pattern instead. Each
// value agrees with povray's `function { pattern { ... } }` to 1e-9 (tests/scene/NoiseTest.cpp).
#include "Pattern.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace osgPov::scene
{

namespace
{

constexpr double kTwoPi = 6.28318530717958647692;

/// POV-Ray's cycloidal(): sin(2πv), taken on the fractional part so that large v keep their
/// precision.
double cycloidal(double v)
{
    return std::sin((v - std::floor(v)) * kTwoPi);
}

double granite(const glm::dvec3& p, NoiseGenerator generator)
{
    double sum = 0.0;
    double f = 1.0;
    for (int i = 0; i < 6; ++i, f *= 2.0)
    {
        const double n = noise(4.0 * f * p, generator);
        const double term = generator == NoiseGenerator::Original
                                ? std::abs(0.5 - n)
                                : std::min(std::abs(1.0 - 2.0 * n), 0.5);
        sum += term / f;
    }
    return sum;
}

double wrinkles(const glm::dvec3& p, NoiseGenerator generator)
{
    const auto octave = [generator](const glm::dvec3& q)
    {
        const double n = noise(q, generator);
        return generator == NoiseGenerator::Original ? n : std::clamp(2.0 * n - 0.5, 0.0, 1.0);
    };
    double value = octave(p);
    double weight = 1.0, scale = 1.0;
    for (int i = 1; i < 10; ++i)
    {
        weight *= 0.5;
        scale *= 2.0;
        value += weight * octave(scale * p);
    }
    return value / 2.0;
}

double wood(const Pattern& pattern, const glm::dvec3& p)
{
    double a = p.x, b = p.y;
    if (pattern.turbulence != glm::dvec3(0.0))
    {
        const glm::dvec3 d = dturbulence(p, storedTurbulence(pattern.turbulenceParams));
        a += cycloidal((p.x + d.x) * pattern.turbulence.x);
        b += cycloidal((p.y + d.y) * pattern.turbulence.y);
    }
    return std::sqrt(a * a + b * b);
}

double agate(const Pattern& pattern, const glm::dvec3& p, NoiseGenerator generator)
{
    const double t = asStoredFloat(pattern.agateTurb) *
                     turbulence(p, storedTurbulence(pattern.turbulenceParams), generator);
    const double n = 0.5 * (cycloidal(1.3 * t + 1.1 * p.z) + 1.0);
    return n < 0.0 ? 0.0 : std::pow(std::min(n, 1.0), 0.77);
}

} // namespace

double noisePatternValue(const Pattern& pattern, const glm::dvec3& p, NoiseGenerator generator)
{
    switch (pattern.kind)
    {
    case PatternKind::Bozo:
    case PatternKind::Spotted:
    case PatternKind::Bumps:
        return noise(p, generator);
    case PatternKind::Dents:
    {
        const double n = noise(p, generator);
        return n * n * n;
    }
    case PatternKind::Granite:
        return granite(p, generator);
    case PatternKind::Leopard:
    {
        const double s = (std::sin(p.x) + std::sin(p.y) + std::sin(p.z)) / 3.0;
        return s * s;
    }
    case PatternKind::Marble:
        // Only the x amount counts; without turbulence, no noise is read at all.
        return pattern.turbulence.x == 0.0
                   ? p.x
                   : p.x + pattern.turbulence.x *
                               turbulence(p, storedTurbulence(pattern.turbulenceParams), generator);
    case PatternKind::Wood:
        return wood(pattern, p);
    case PatternKind::Agate:
        return agate(pattern, p, generator);
    case PatternKind::Wrinkles:
        return wrinkles(p, generator);
    default:
        return 0.0;
    }
}

} // namespace osgPov::scene
