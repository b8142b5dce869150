// SPDX-License-Identifier: MIT
#include <osgPovMaterial/MaterialParams>

#include <algorithm>
#include <tuple>

namespace osgPovMaterial
{

namespace
{
auto tie(const MaterialParams& p)
{
    return std::tie(
        p.pigment, p.filter, p.transmit, p.ambient, p.emission, p.diffuse, p.backDiffuse,
        p.brilliance, p.phong, p.phongSize, p.specular, p.specularExponent, p.metallic, p.crand,
        p.irid, p.iridThickness, p.iridTurbulence, p.iridWavelength, p.iridNoiseGenerator,
        p.doubleIlluminate, p.drawSide, p.pattern, p.normal, p.reflectionMin, p.reflectionMax,
        p.reflectionFalloff, p.reflectionPower, p.reflectionMetallic, p.reflectionFresnelIor,
        p.conserveEnergy, p.mirror, p.mirrorCube, p.mirrorCubeCentre, p.ior, p.insideCube,
        p.fadeColor, p.fadeDistance, p.fadePower, p.layer, p.belowSeeThrough, p.selectCell,
        p.selectMatrix, p.selectMap, p.selectGate, p.selectWeight);
}

auto tie(const PatternParams& p)
{
    return std::tie(
        p.kind, p.uvMapping, p.vector, p.mortar, p.wave, p.waveExponent, p.frequency, p.phase,
        p.turbulence, p.octaves, p.lambda, p.omega, p.agateTurb, p.noiseGenerator, p.crackleMetric,
        p.crackleOffset, p.crackleSolid, p.fractalIterations, p.fractalExponent, p.fractalMagnet,
        p.interiorType, p.interiorFactor, p.exteriorType, p.exteriorFactor, p.slopeLow,
        p.slopeRange, p.slopeWeight, p.slopePointAt, p.altitude, p.altitudeLow, p.altitudeRange,
        p.altitudeWeight, p.waveCount, p.colors, p.transmits, p.values, p.pigmentMap, p.function,
        p.functionPatterns, p.warps, p.image, p.imageMapping, p.imageOnce, p.imageInterpolate,
        p.imageFilter, p.imageTransmit, p.imageSeeThrough, p.imageIndexHeights, p.imageFilterRows);
}
} // namespace

bool MaterialParams::seeThrough() const
{
    return filter != 0.0f || transmit != 0.0f || pattern.seeThrough();
}

bool PatternParams::seeThrough() const
{
    return (kind == Kind::Image && imageSeeThrough) ||
           std::any_of(colors.begin(), colors.end(),
                       [](const osg::Vec4& c) { return c.a() != 0.0f; }) ||
           std::any_of(transmits.begin(), transmits.end(), [](float t) { return t != 0.0f; }) ||
           std::any_of(pigmentMap.begin(), pigmentMap.end(),
                       [](const PatternParams& entry) { return entry.seeThrough(); });
}

bool WarpParams::operator<(const WarpParams& o) const
{
    const auto t = [](const WarpParams& w)
    { return std::tie(w.kind, w.vector, w.axis, w.width, w.flip, w.octaves, w.lambda, w.omega); };
    if (t(*this) != t(o))
    {
        return t(*this) < t(o);
    }
    return toBefore.compare(o.toBefore) < 0;
}

bool PatternParams::warpsReadNoise() const
{
    return std::any_of(warps.begin(), warps.end(),
                       [](const WarpParams& w) { return w.kind == WarpParams::Kind::Turbulence; });
}

bool PatternParams::operator<(const PatternParams& o) const
{
    if (tie(*this) != tie(o))
    {
        return tie(*this) < tie(o);
    }
    return toPattern.compare(o.toPattern) < 0;
}

bool NormalParams::operator<(const NormalParams& o) const
{
    return std::tie(pattern, amount, accuracy, slopeMap, map, mapValues) <
           std::tie(o.pattern, o.amount, o.accuracy, o.slopeMap, o.map, o.mapValues);
}

bool MaterialParams::operator<(const MaterialParams& o) const
{
    return tie(*this) < tie(o);
}

} // namespace osgPovMaterial
