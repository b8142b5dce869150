// SPDX-License-Identifier: MIT
// POV-Ray 3.7's crackle pattern (docs/noise-patterns.md §2), learned from its pattern.cpp: one
// point per unit cell, at the cell's corner plus three entries of POV-Ray's pattern random
// table picked by the cell's hash; the value blends the distances to the three nearest points.
// POV-Ray caches each cell's neighbour points by the cell's coordinates, which only saves time:
// the values are the same as computed afresh. Agrees with povray to 1e-9
// (tests/scene/PatternTest.cpp).
#include "Math.h"
#include "Pattern.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>

namespace osgPov::scene
{

namespace
{

/// The cells POV-Ray searches around the point's own: offsets in −2..2 with at most one ±2, in
/// its order (x outermost). A point's nearest cell point can lie two cells over, never two over
/// on two axes.
const std::array<glm::ivec3, 81>& neighbourCells()
{
    static const std::array<glm::ivec3, 81> cells = []
    {
        std::array<glm::ivec3, 81> out{};
        std::size_t n = 0;
        for (int x = -2; x <= 2; ++x)
        {
            for (int y = -2; y <= 2; ++y)
            {
                for (int z = -2; z <= 2; ++z)
                {
                    if ((std::abs(x) == 2) + (std::abs(y) == 2) + (std::abs(z) == 2) <= 1)
                    {
                        out[n++] = {x, y, z};
                    }
                }
            }
        }
        return out;
    }();
    return cells;
}

/// The point of cell `c` (POV-Ray's IntPickInCube).
glm::dvec3 cellPoint(const glm::ivec3& c)
{
    const std::array<double, 4098>& random = patternRandomTable();
    const int seed = cellHash(c.x, c.y, c.z);
    return glm::dvec3(c) + glm::dvec3(random[seed], random[seed + 1], random[seed + 2]);
}

/// The distance in `metric`, without its root: squared for 2, Manhattan for 1.
double metricSum(const glm::dvec3& d, double metric)
{
    if (metric == 2.0)
    {
        return d.x * d.x + d.y * d.y + d.z * d.z;
    }
    if (metric == 1.0)
    {
        return std::abs(d.x) + std::abs(d.y) + std::abs(d.z);
    }
    return std::pow(std::abs(d.x), metric) + std::pow(std::abs(d.y), metric) +
           std::pow(std::abs(d.z), metric);
}

double metricRoot(double sum, double metric)
{
    return metric == 2.0 ? std::sqrt(sum) : metric == 1.0 ? sum : std::pow(sum, 1.0 / metric);
}

} // namespace

double cracklePatternValue(const Pattern& pattern, const glm::dvec3& p, NoiseGenerator generator)
{
    const double metric = pattern.crackleMetric;
    // floor, not truncation, so the cells do not mirror about 0; 1e-10 below, as POV-Ray.
    // Cells past ±10^9 (and NaN) are held there, so that the neighbours' indices cannot
    // overflow an int; the pattern has no meaning that far out anyway.
    const glm::dvec3 corner = glm::floor(p - glm::dvec3(1e-10));
    const auto index = [](double v)
    { return std::isnan(v) ? 0 : x86Int(std::clamp(v, -1e9, 1e9)); };
    const glm::ivec3 cell(index(corner.x), index(corner.y), index(corner.z));
    // The three smallest distance sums, in order, and the first cell that has the smallest.
    double d[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL};
    glm::dvec3 nearest(0.0);
    for (const glm::ivec3& offset : neighbourCells())
    {
        const glm::dvec3 point = cellPoint(cell + offset);
        const double sum = metricSum(point - p, metric);
        if (sum < d[0])
        {
            d[2] = d[1];
            d[1] = d[0];
            d[0] = sum;
            nearest = point;
        }
        else if (sum < d[1])
        {
            d[2] = d[1];
            d[1] = sum;
        }
        else if (sum < d[2])
        {
            d[2] = sum;
        }
    }
    const double offset = pattern.crackleOffset;
    if (offset != 0.0)
    {
        // The offset in the same metric, so that it reads as a distance.
        const double add = metric == 2.0   ? offset * offset
                           : metric == 1.0 ? offset
                                           : std::pow(offset, metric);
        for (double& v : d)
        {
            v += add;
        }
    }
    double value = 0.0;
    if (pattern.crackleSolid)
    {
        value = noise(nearest, generator); // one value per cell: its point's noise
    }
    else
    {
        for (int i = 0; i < 3; ++i)
        {
            value += pattern.crackleForm[i] * metricRoot(d[i], metric);
        }
    }
    return std::min(std::max(value, 0.0), 1.0);
}

} // namespace osgPov::scene
