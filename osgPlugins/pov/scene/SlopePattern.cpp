// SPDX-License-Identifier: MIT
// POV-Ray 3.7's slope pattern, learned from its pattern.cpp and checked with povray renders
// (tests/image/patterns/slope.pov): the angle between the surface's normal and the slope
// vector (or the direction to point_at) as asin(cos)·2/π mapped to [0, 1], each part through
// its low value and range, the slope and the altitude (the point along the altitude vector)
// weighted by the lengths they were written with, the sum wrapped into [0, 1).
#include "Pattern.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace osgPov::scene
{

namespace
{

constexpr double kPi = 3.14159265358979323846;

/// The slope pattern's own wrap into [0, 1): fractions, negatives lifted by one (unlike
/// brick's wrap in Pattern.cpp, an exact −1 gives 1 here, as povray's fmod does).
double wrapUnit(double v)
{
    return v < 0.0 ? 1.0 + std::fmod(v, 1.0) : std::fmod(v, 1.0);
}

} // namespace

double slopePatternValue(const SlopeParams& slope, const glm::dvec3& point,
                         const glm::dvec3& worldPoint, const glm::dvec3& normal)
{
    const glm::dvec3 towards =
        slope.pointAt ? glm::normalize(slope.vector - worldPoint) : slope.vector;
    const double cosine = std::clamp(glm::dot(normal, towards), -1.0, 1.0);
    double value = (std::asin(cosine) / kPi * 2.0 + 1.0) * 0.5;
    if (slope.range != 0.0)
    {
        value = (value - slope.low) / slope.range;
    }
    if (slope.altitudeWeight == 0.0)
    {
        // A slope alone keeps its top value just below 1, where the last map entry lies.
        return value == 1.0 ? 1.0 - 1e-10 : wrapUnit(value);
    }
    double altitude = glm::dot(point, slope.altitude);
    if (slope.altitudeRange != 0.0)
    {
        altitude = (altitude - slope.altitudeLow) / slope.altitudeRange;
    }
    return wrapUnit(slope.slopeWeight * value + slope.altitudeWeight * altitude);
}

} // namespace osgPov::scene
