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

/// The normal `n` (unit, in the pattern's space) tilted at `p` (the point the pattern reads,
/// warped), unnormalised: by the pattern's own tilt, or by its normal map's entries.
glm::dvec3 tiltedInPatternSpace(const NormalPattern& pattern, const glm::dvec3& n,
                                const glm::dvec3& p, NoiseGenerator sceneGenerator, int waveCount);

/// A normal map entry's tilted normal at the map pattern's point p, its normal n taken into
/// the entry's space and back (unnormalised, as POV-Ray blends them).
glm::dvec3 entryTilted(const NormalMapEntry& entry, const glm::dvec3& n, const glm::dvec3& p,
                       NoiseGenerator sceneGenerator, int waveCount)
{
    if (!entry.normal)
    {
        return n; // no pattern: the normal as it came
    }
    const NormalPattern& e = *entry.normal;
    const glm::dmat3 toParent(e.pattern.transform.matrix);
    const glm::dvec3 inEntry = glm::normalize(glm::transpose(toParent) * n);
    return glm::inverse(glm::transpose(toParent)) *
           tiltedInPatternSpace(e, inEntry, e.pattern.warpedPoint(p), sceneGenerator, waveCount);
}

glm::dvec3 tiltedInPatternSpace(const NormalPattern& pattern, const glm::dvec3& n,
                                const glm::dvec3& p, NoiseGenerator sceneGenerator, int waveCount)
{
    const std::vector<NormalMapEntry>& map = pattern.normalMap;
    if (map.empty())
    {
        return n + tiltAt(pattern, p, sceneGenerator, waveCount);
    }
    const auto tilted = [&](std::size_t i)
    { return entryTilted(map[i], n, p, sceneGenerator, waveCount); };
    const Pattern& shape = pattern.pattern.pattern;
    if (shape.kind == PatternKind::Average)
    {
        glm::dvec3 sum(0.0);
        double total = 0.0;
        for (std::size_t i = 0; i < map.size(); ++i)
        {
            sum += map[i].value * tilted(i);
            total += map[i].value;
        }
        return total != 0.0 ? sum / total : n;
    }
    const double value = mapValueAtWarped(shape, p, sceneGenerator);
    if (listSize(shape.kind) > 0)
    {
        const auto index = static_cast<std::size_t>(std::max(0.0, std::floor(value + 0.5)));
        return tilted(std::min(index, map.size() - 1));
    }
    const MapBlend blend = mapBlendAt(
        map.size(), [&](std::size_t i) { return asStoredFloat(map[i].value); }, value);
    const glm::dvec3 next = tilted(blend.next);
    if (blend.previous == blend.next)
    {
        return next;
    }
    return blend.weightPrevious * tilted(blend.previous) + (1.0 - blend.weightPrevious) * next;
}

} // namespace

glm::dvec3 perturbedNormal(const NormalPattern& pattern, const glm::dvec3& normal,
                           const glm::dvec3& point, NoiseGenerator sceneGenerator, int waveCount)
{
    // The pattern's space maps to the parent's by `transform`: normals go by its transpose.
    const glm::dmat3 toParent(pattern.pattern.transform.matrix);
    const glm::dvec3 n =
        tiltedInPatternSpace(pattern, glm::normalize(glm::transpose(toParent) * normal),
                             pattern.pattern.warpedPoint(point), sceneGenerator, waveCount);
    const glm::dvec3 back = glm::inverse(glm::transpose(toParent)) * n;
    const double length = glm::length(back);
    return length > 0.0 ? back / length : normal;
}

} // namespace osgPov::scene
