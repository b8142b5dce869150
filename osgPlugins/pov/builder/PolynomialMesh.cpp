// SPDX-License-Identifier: MIT
#include "PolynomialMesh.h"

#include "scene/Intersect.h"
#include "scene/PolynomialShape.h"

#include <algorithm>
#include <cmath>

namespace osgPov::builder
{

namespace
{

/// The coarse grid that finds where the surface is before it is meshed finely.
constexpr int searchCells = 48;

} // namespace

void limitRegion(SearchRegion& region, const GridBox& box)
{
    for (int a = 0; a < 3; ++a)
    {
        region.box.lo[a] = region.bounded[a] ? std::max(region.box.lo[a], box.lo[a]) : box.lo[a];
        region.box.hi[a] = region.bounded[a] ? std::min(region.box.hi[a], box.hi[a]) : box.hi[a];
        region.bounded[a] = true;
    }
}

SearchRegion regionOf(const scene::Object& object)
{
    SearchRegion region;
    const auto cut = [&](const scene::Bounds& b)
    {
        for (int a = 0; a < 3; ++a)
        {
            if (!scene::isFiniteAxis(b, a))
            {
                continue;
            }
            if (region.bounded[a])
            {
                region.box.lo[a] = std::max(region.box.lo[a], b.min[a]);
                region.box.hi[a] = std::min(region.box.hi[a], b.max[a]);
            }
            else
            {
                region.box.lo[a] = b.min[a];
                region.box.hi[a] = b.max[a];
                region.bounded[a] = true;
            }
        }
    };
    const auto unionBounds = [](const std::vector<scene::Object>& objects)
    {
        scene::Bounds all{glm::dvec3(HUGE_VAL), glm::dvec3(-HUGE_VAL)};
        for (const scene::Object& o : objects)
        {
            const scene::Bounds b = scene::worldBounds(o); // in the object's coordinates
            all.min = glm::min(all.min, b.min);
            all.max = glm::max(all.max, b.max);
        }
        return all;
    };
    if (object.clippedBy)
    {
        for (const scene::Object& clip : *object.clippedBy)
        {
            if (!clip.inverse) // an inverted object's inside reaches to infinity
            {
                cut(scene::worldBounds(clip));
            }
        }
    }
    if (object.boundedBy && !object.boundedBy->empty())
    {
        cut(unionBounds(*object.boundedBy));
    }
    return region;
}

std::function<bool(const glm::dvec3&)> clipTest(const scene::Object& object)
{
    if (!object.clippedBy)
    {
        return nullptr;
    }
    return [&object](const glm::dvec3& p) { return scene::insideClip(object, p); };
}

PolynomialMesh tessellatePolynomial(const scene::Polynomial& polynomial, const SearchRegion& region,
                                    int cells, bool closed,
                                    const std::function<bool(const glm::dvec3&)>& keep)
{
    const ImplicitFunction f{[&](const glm::dvec3& p) { return scene::evaluate(polynomial, p); },
                             [&](const glm::dvec3& p) { return scene::gradient(polynomial, p); }};
    PolynomialMesh result;
    GridBox box = region.box;
    double reach = 1.0;
    for (int a = 0; a < 3; ++a)
    {
        if (!region.bounded[a])
        {
            box.lo[a] = -reach;
            box.hi[a] = reach;
        }
    }
    GridBox extent;
    for (;;)
    {
        bool touches[6] = {};
        const bool found = surfaceExtent(f, box, searchCells, extent, &touches, keep);
        bool grow = !found;
        for (int a = 0; a < 3 && found; ++a)
        {
            grow = grow || (!region.bounded[a] && (touches[2 * a] || touches[2 * a + 1]));
        }
        const bool open = !(region.bounded[0] && region.bounded[1] && region.bounded[2]);
        if (!grow || !open)
        {
            if (!found)
            {
                return result;
            }
            break;
        }
        if (reach >= polynomialSearchLimit)
        {
            if (!found)
            {
                return result; // no surface anywhere near
            }
            result.cutAtLimit = true;
            break;
        }
        reach *= 2.0;
        for (int a = 0; a < 3; ++a)
        {
            if (!region.bounded[a])
            {
                box.lo[a] = -reach;
                box.hi[a] = reach;
            }
        }
    }
    // A closed mesh is cut by the whole region, whose faces lie outside the other solids of a
    // CSG: the inside may reach past the surface's extent (a paraboloid's does).
    result.mesh = meshImplicit(f, closed ? box : extent, cells, closed);
    return result;
}

} // namespace osgPov::builder
