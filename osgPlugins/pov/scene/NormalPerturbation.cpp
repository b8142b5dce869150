// SPDX-License-Identifier: MIT
#include "NormalPerturbation.h"

#include "Math.h"
#include "Pattern.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>

namespace osgPov::scene
{

namespace
{

constexpr double pi = 3.141592653589793;

/// A sampled value through the slope map, as POV-Ray's: below the first entry or at and above
/// the last, that entry's height; between two, the cubic through their heights and slopes.
double slopeMapped(const std::vector<SlopeMapEntry>& map, double v)
{
    const MapBlend blend = mapBlendAt(
        map.size(), [&](std::size_t i) { return asStoredFloat(map[i].value); }, v);
    const SlopeMapEntry& a = map[blend.previous];
    const SlopeMapEntry& b = map[blend.next];
    if (blend.previous == blend.next)
    {
        return b.height;
    }
    const double t = 1.0 - blend.weightPrevious;
    const double t2 = t * t;
    return t2 * t * (a.slope + b.slope + 2.0 * (a.height - b.height)) -
           t2 * (2.0 * a.slope + b.slope + 3.0 * (a.height - b.height)) + t * a.slope + a.height;
}

/// ripples' and waves' tilt: the mean over the sources of each wave along its unit offset.
glm::dvec3 wavesTilt(const Pattern& pattern, const glm::dvec3& p, int waveCount)
{
    const std::vector<WaveSource> sources = waveSources(waveCount);
    const bool waves = pattern.kind == PatternKind::Waves;
    glm::dvec3 tilt(0.0);
    for (const WaveSource& s : sources)
    {
        const glm::dvec3 offset = p - s.center;
        double d = glm::length(offset);
        if (d == 0.0)
        {
            d = 1.0;
        }
        const double f = waves ? s.frequency : 1.0;
        const double v = d * pattern.frequency * f + pattern.phase;
        const double wave = std::sin((v - std::floor(v)) * 2.0 * pi) / f;
        tilt += (wave / d) * offset;
    }
    return sources.empty() ? tilt : tilt / static_cast<double>(sources.size());
}

glm::dvec3 tiltAt(const NormalPattern& n, const glm::dvec3& p, NoiseGenerator sceneGenerator,
                  int waveCount)
{
    const Pattern& pattern = n.pattern.pattern;
    const double amount = n.amount;
    switch (pattern.kind)
    {
    case PatternKind::Bumps:
        return amount * dnoise(p);
    case PatternKind::Dents:
    {
        const double v = noise(p, pattern.generator(sceneGenerator));
        return amount * v * v * v * dnoise(p);
    }
    case PatternKind::Wrinkles:
    {
        glm::dvec3 sum(0.0);
        double scale = 1.0;
        for (int i = 0; i < 10; ++i)
        {
            sum += glm::abs(dnoise(scale * p)) / scale;
            scale *= 2.0;
        }
        return amount * sum;
    }
    case PatternKind::Quilted:
        return amount * quiltedTilt(pattern, p);
    case PatternKind::Ripples:
    case PatternKind::Waves:
        return amount * wavesTilt(pattern, p, waveCount);
    default:
        break;
    }
    // Any other pattern: its value at the corners of a tetrahedron around p; the constant part
    // cancels, the slope is left, scaled to be independent of the accuracy.
    static const glm::dvec3 corners[4] = {{0.942809041, -0.333333333, 0.0},
                                          {-0.471404521, -0.333333333, 0.816496581},
                                          {-0.471404521, -0.333333333, -0.816496581},
                                          {0.0, 1.0, 0.0}};
    const double accuracy = n.accuracy > 0.0 ? n.accuracy : 0.02;
    const double k = -5.0 * amount * (0.02 / accuracy);
    glm::dvec3 tilt(0.0);
    for (const glm::dvec3& corner : corners)
    {
        double v = mapValueAtWarped(pattern, p + accuracy * corner, sceneGenerator);
        if (!n.slopeMap.empty())
        {
            v = slopeMapped(n.slopeMap, v);
        }
        tilt += k * v * corner;
    }
    return tilt;
}

} // namespace

glm::dvec3 perturbedNormal(const NormalPattern& pattern, const glm::dvec3& normal,
                           const glm::dvec3& point, NoiseGenerator sceneGenerator, int waveCount)
{
    // The pattern's space maps to the parent's by `transform`: normals go by its transpose.
    const glm::dmat3 toParent(pattern.pattern.transform.matrix);
    glm::dvec3 n = glm::normalize(glm::transpose(toParent) * normal);
    n += tiltAt(pattern, pattern.pattern.warpedPoint(point), sceneGenerator, waveCount);
    const glm::dvec3 back = glm::inverse(glm::transpose(toParent)) * n;
    const double length = glm::length(back);
    return length > 0.0 ? back / length : normal;
}

} // namespace osgPov::scene
