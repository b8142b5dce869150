// SPDX-License-Identifier: MIT
#include "HeightFieldShape.h"

#include "Math.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace osgPov::scene
{

namespace
{

/// POV-Ray keeps heights in units of 1/65536 and the grid's cells one unit wide: "grid space"
/// below is (x · (W − 1), y · 65536, z · (D − 1)) of the field's own space.
constexpr double heightUnits = 65536.0;

glm::dvec3 toGrid(const HeightGrid& g, const glm::dvec3& p)
{
    return {p.x * (g.width - 1), p.y * heightUnits, p.z * (g.depth - 1)};
}

/// A grid-space normal in the field's own space (the inverse transpose of the grid scaling).
glm::dvec3 normalFromGrid(const HeightGrid& g, const glm::dvec3& n)
{
    return {n.x * (g.width - 1), n.y * heightUnits, n.z * (g.depth - 1)};
}

double heightAt(const HeightGrid& g, int x, int z)
{
    return g.at(std::clamp(x, 0, g.width - 1), std::clamp(z, 0, g.depth - 1));
}

/// One of the four triangles around a sample: its unit normal in grid space, turned upwards,
/// added to `sum`, when all three corners lie in the grid.
void addTriangleNormal(const HeightGrid& g, int x0, int z0, int x1, int z1, int x2, int z2,
                       glm::dvec3& sum)
{
    const auto inside = [&](int x, int z)
    { return x >= 0 && z >= 0 && x < g.width && z < g.depth; };
    if (!inside(x0, z0) || !inside(x1, z1) || !inside(x2, z2))
    {
        return;
    }
    const glm::dvec3 v0(x0, g.at(x0, z0), z0);
    const glm::dvec3 v1(x1, g.at(x1, z1), z1);
    const glm::dvec3 v2(x2, g.at(x2, z2), z2);
    glm::dvec3 n = glm::cross(v2 - v0, v1 - v0);
    const double length = glm::length(n);
    n = length > 1e-10 ? n / length : glm::dvec3(0.0, 1.0, 0.0);
    sum += n.y < 0.0 ? -n : n;
}

} // namespace

glm::dvec3 heightFieldPoint(const HeightGrid& grid, int x, int z)
{
    return {static_cast<double>(x) / (grid.width - 1), grid.at(x, z) / heightUnits,
            static_cast<double>(z) / (grid.depth - 1)};
}

glm::dvec3 heightFieldVertexNormal(const HeightGrid& grid, int x, int z)
{
    glm::dvec3 sum(0.0);
    addTriangleNormal(grid, x, z, x + 1, z, x, z + 1, sum);
    addTriangleNormal(grid, x, z, x, z + 1, x - 1, z, sum);
    addTriangleNormal(grid, x, z, x - 1, z, x, z - 1, sum);
    addTriangleNormal(grid, x, z, x, z - 1, x + 1, z, sum);
    const double length = glm::length(sum);
    glm::dvec3 n = length > 1e-10 ? sum / length : glm::dvec3(0.0, 1.0, 0.0);
    // POV-Ray stores each component as a 16-bit integer (× 32767, truncated).
    n = glm::trunc(n * 32767.0) / 32767.0;
    return glm::normalize(normalFromGrid(grid, n));
}

void heightFieldRange(const HeightField& field, double& lo, double& hi)
{
    lo = std::max(field.grid->lowest / heightUnits, field.waterLevel);
    hi = field.grid->highest / heightUnits;
}

std::vector<HeightFieldHit> heightFieldHits(const HeightField& field, const glm::dvec3& o,
                                            const glm::dvec3& d)
{
    std::vector<HeightFieldHit> hits;
    if (!field.grid)
    {
        return hits;
    }
    const HeightGrid& g = *field.grid;
    double lo = 0.0;
    double hi = 0.0;
    heightFieldRange(field, lo, hi);
    const glm::dvec3 O = toGrid(g, o);
    const glm::dvec3 D = toGrid(g, d);
    const glm::dvec3 boxLo(0.0, lo * heightUnits - 1e-3, 0.0);
    const glm::dvec3 boxHi(g.width - 1, hi * heightUnits + 1e-3, g.depth - 1);
    double t0 = 0.0;
    double t1 = 0.0;
    if (!rayBoxSpan(O, D, boxLo, boxHi, t0, t1) || t1 < 0.0)
    {
        return hits;
    }
    t0 = std::max(t0, 0.0);
    const double water = field.waterLevel * heightUnits;
    const auto testCell = [&](int i, int k)
    {
        const double y1 = heightAt(g, i, k);
        const double y2 = heightAt(g, i + 1, k);
        const double y3 = heightAt(g, i, k + 1);
        const double y4 = heightAt(g, i + 1, k + 1);
        // The lower triangle (i, k), (i + 1, k), (i, k + 1), then the upper one.
        for (int upper = 0; upper < 2; ++upper)
        {
            const glm::dvec3 p0 = upper ? glm::dvec3(i + 1, y4, k + 1) : glm::dvec3(i, y1, k);
            const glm::dvec3 n =
                upper ? glm::dvec3(y3 - y4, 1.0, y2 - y4) : glm::dvec3(y1 - y2, 1.0, y1 - y3);
            const double along = glm::dot(n, D);
            if (std::abs(along) < 1e-10)
            {
                continue;
            }
            const double t = glm::dot(n, p0 - O) / along;
            if (t < t0 - 1e-9 || t > t1 + 1e-9)
            {
                continue;
            }
            const glm::dvec3 q = O + t * D;
            const double s = q.x - i;
            const double u = q.z - k;
            // POV-Ray's tolerances, which close the seams between triangles.
            const bool in = upper ? s <= 1.0001 && u <= 1.0001 && s + u >= 0.9999
                                  : s >= -0.0001 && u >= -0.0001 && s + u <= 1.0001;
            if (!in || q.y < water)
            {
                continue;
            }
            glm::dvec3 normal;
            if (field.smooth)
            {
                const double a = std::clamp(s, 0.0, 1.0);
                const double b = std::clamp(u, 0.0, 1.0);
                normal = (1.0 - b) * ((1.0 - a) * heightFieldVertexNormal(g, i, k) +
                                      a * heightFieldVertexNormal(g, i + 1, k)) +
                         b * ((1.0 - a) * heightFieldVertexNormal(g, i, k + 1) +
                              a * heightFieldVertexNormal(g, i + 1, k + 1));
            }
            else
            {
                normal = normalFromGrid(g, n);
            }
            hits.push_back({t, normal});
        }
    };
    // Walk the cells under the ray's path from t0 to t1 (Amanatides and Woo's traversal).
    const glm::dvec3 start = O + t0 * D;
    int i = std::clamp(static_cast<int>(std::floor(start.x)), 0, g.width - 2);
    int k = std::clamp(static_cast<int>(std::floor(start.z)), 0, g.depth - 2);
    const int stepX = D.x > 0.0 ? 1 : -1;
    const int stepZ = D.z > 0.0 ? 1 : -1;
    const auto nextBoundary = [&](double origin, double dir, int cell, int step)
    {
        if (dir == 0.0)
        {
            return HUGE_VAL;
        }
        return ((cell + (step > 0 ? 1 : 0)) - origin) / dir;
    };
    double tx = nextBoundary(O.x, D.x, i, stepX);
    double tz = nextBoundary(O.z, D.z, k, stepZ);
    const double dtx = D.x != 0.0 ? std::abs(1.0 / D.x) : HUGE_VAL;
    const double dtz = D.z != 0.0 ? std::abs(1.0 / D.z) : HUGE_VAL;
    const int maxSteps = g.width + g.depth + 4;
    for (int step = 0; step < maxSteps; ++step)
    {
        testCell(i, k);
        if (std::min(tx, tz) > t1)
        {
            break;
        }
        if (tx < tz)
        {
            i += stepX;
            tx += dtx;
        }
        else
        {
            k += stepZ;
            tz += dtz;
        }
        if (i < 0 || k < 0 || i > g.width - 2 || k > g.depth - 2)
        {
            break;
        }
    }
    std::sort(hits.begin(), hits.end(),
              [](const HeightFieldHit& a, const HeightFieldHit& b) { return a.t < b.t; });
    // A ray through a shared edge meets both triangles there: keep one.
    hits.erase(std::unique(hits.begin(), hits.end(),
                           [](const HeightFieldHit& a, const HeightFieldHit& b)
                           { return std::abs(a.t - b.t) < 1e-9; }),
               hits.end());
    return hits;
}

bool insideHeightField(const HeightField& field, const glm::dvec3& p)
{
    if (!field.grid)
    {
        return false;
    }
    const HeightGrid& g = *field.grid;
    const glm::dvec3 q = toGrid(g, p);
    double lo = 0.0;
    double hi = 0.0;
    heightFieldRange(field, lo, hi);
    if (q.x < 0.0 || q.x >= g.width - 1 || q.z < 0.0 || q.z >= g.depth - 1 ||
        q.y >= hi * heightUnits + 1e-3)
    {
        return false;
    }
    const double water = field.waterLevel * heightUnits;
    if (q.y < water)
    {
        return true;
    }
    const int px = static_cast<int>(q.x);
    const int pz = static_cast<int>(q.z);
    const double x = q.x - px;
    const double z = q.z - pz;
    // Below the plane of the triangle over the point (heights raised to the water level).
    const auto h = [&](int a, int b) { return std::max(heightAt(g, a, b), water); };
    glm::dvec3 origin;
    glm::dvec3 n;
    if (x + z < 1.0)
    {
        const double y1 = h(px, pz);
        origin = glm::dvec3(px, y1, pz);
        n = glm::dvec3(y1 - h(px + 1, pz), 1.0, y1 - h(px, pz + 1));
    }
    else
    {
        const int cx = static_cast<int>(std::ceil(q.x));
        const int cz = static_cast<int>(std::ceil(q.z));
        const double y1 = h(cx, cz);
        origin = glm::dvec3(cx, y1, cz);
        n = glm::dvec3(h(cx - 1, cz) - y1, 1.0, h(cx, cz - 1) - y1);
    }
    return glm::dot(q, n) < glm::dot(origin, n);
}

} // namespace osgPov::scene
