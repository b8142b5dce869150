// SPDX-License-Identifier: MIT
#include "CsgExtent.h"

#include "PolynomialMesh.h"

#include "scene/Intersect.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace osgPov::builder
{

namespace
{

/// The points x with n·x ≤ d.
struct HalfSpace
{
    glm::dvec3 n{0.0};
    double d = 0.0;
};

/// A convex region, as the half-spaces that all hold in it; none: the whole space.
using Region = std::vector<HalfSpace>;

void addBox(Region& region, const glm::dvec3& lo, const glm::dvec3& hi)
{
    for (int a = 0; a < 3; ++a)
    {
        glm::dvec3 axis(0.0);
        axis[a] = 1.0;
        region.push_back({axis, hi[a]});
        region.push_back({-axis, -lo[a]});
    }
}

/// The box of `lo..hi` moved by `m`, as a region.
void addMovedBox(Region& region, const glm::dvec3& lo, const glm::dvec3& hi, const glm::dmat4& m)
{
    const GridBox moved = movedBox(lo, hi, m);
    addBox(region, moved.lo, moved.hi);
}

/// The box of a region within ±limit, by its vertices (every three planes that meet in a
/// point all the others keep). nullopt when the region is empty or reaches the limit.
std::optional<GridBox> boxOf(Region region, double limit)
{
    addBox(region, glm::dvec3(-limit), glm::dvec3(limit));
    GridBox box{glm::dvec3(HUGE_VAL), glm::dvec3(-HUGE_VAL)};
    const std::size_t n = region.size();
    for (std::size_t i = 0; i < n; ++i)
    {
        for (std::size_t j = i + 1; j < n; ++j)
        {
            for (std::size_t k = j + 1; k < n; ++k)
            {
                const glm::dmat3 rows =
                    glm::transpose(glm::dmat3(region[i].n, region[j].n, region[k].n));
                const double det = glm::determinant(rows);
                if (std::abs(det) < 1e-12)
                {
                    continue;
                }
                const glm::dvec3 p =
                    glm::inverse(rows) * glm::dvec3(region[i].d, region[j].d, region[k].d);
                const bool kept = std::all_of(region.begin(), region.end(),
                                              [&](const HalfSpace& h)
                                              {
                                                  // Rounding, relative to the sizes at hand.
                                                  const double slack =
                                                      1e-9 * (std::abs(h.d) + glm::length(p));
                                                  return glm::dot(h.n, p) <= h.d + slack;
                                              });
                if (kept)
                {
                    box.lo = glm::min(box.lo, p);
                    box.hi = glm::max(box.hi, p);
                }
            }
        }
    }
    if (!(box.lo.x <= box.hi.x))
    {
        return std::nullopt;
    }
    for (int a = 0; a < 3; ++a)
    {
        if (box.lo[a] <= -limit * (1.0 - 1e-9) || box.hi[a] >= limit * (1.0 - 1e-9))
        {
            return std::nullopt;
        }
    }
    return box;
}

class Extent
{
public:
    explicit Extent(double limit) : _limit(limit) {}

    /// The half-spaces that hold all of `object`'s inside, in root coordinates.
    Region of(const scene::Object& object, const glm::dmat4& parentToRoot, bool flip) const
    {
        const glm::dmat4 toRoot = parentToRoot * object.transform.matrix;
        Region region;
        // Its bounded_by and clipped_by objects hold all that is drawn of it.
        for (const scene::ObjectList& list : {object.boundedBy, object.clippedBy})
        {
            if (!list)
            {
                continue;
            }
            for (const scene::Object& bound : *list)
            {
                const scene::Bounds b = scene::worldBounds(bound); // in the object's space
                if (!bound.inverse && scene::isFinite(b))
                {
                    addMovedBox(region, b.min, b.max, toRoot);
                }
            }
        }
        const bool inverted = object.inverse != flip;
        if (const auto* csg = std::get_if<scene::Csg>(&object.shape))
        {
            const Region inner = inverted ? Region{} : csgRegion(*csg, toRoot);
            region.insert(region.end(), inner.begin(), inner.end());
            return region;
        }
        if (const auto* plane = std::get_if<scene::Plane>(&object.shape))
        {
            // n·x ≤ d in its own space (n·x ≥ d inverted), x = A y + b for the root's y.
            const glm::dmat4 toOwn = glm::inverse(toRoot);
            const glm::dvec3 n = glm::transpose(glm::dmat3(toOwn)) * plane->normal;
            const double d = plane->distance - glm::dot(plane->normal, glm::dvec3(toOwn[3]));
            region.push_back(inverted ? HalfSpace{-n, -d} : HalfSpace{n, d});
            return region;
        }
        if (inverted)
        {
            return region; // its inside reaches infinity
        }
        if (const auto* polynomial = std::get_if<scene::Polynomial>(&object.shape))
        {
            polynomialRegion(object, *polynomial, toRoot, region);
            return region;
        }
        const scene::Bounds b = scene::worldBounds(object); // in its parent's space
        if (scene::isFinite(b))
        {
            addMovedBox(region, b.min, b.max, parentToRoot);
        }
        return region;
    }

private:
    Region csgRegion(const scene::Csg& csg, const glm::dmat4& toRoot) const
    {
        Region region;
        if (!csg.children || csg.children->empty())
        {
            return region;
        }
        const std::vector<scene::Object>& children = *csg.children;
        switch (csg.kind)
        {
        case scene::CsgKind::Intersection:
            for (const scene::Object& child : children)
            {
                const Region r = of(child, toRoot, false);
                region.insert(region.end(), r.begin(), r.end());
            }
            return region;
        case scene::CsgKind::Difference:
            return of(children.front(), toRoot, false);
        default:
        {
            // A union reaches as far as its farthest child.
            GridBox all{glm::dvec3(HUGE_VAL), glm::dvec3(-HUGE_VAL)};
            for (const scene::Object& child : children)
            {
                const std::optional<GridBox> b = boxOf(of(child, toRoot, false), _limit);
                if (!b)
                {
                    return {};
                }
                all.lo = glm::min(all.lo, b->lo);
                all.hi = glm::max(all.hi, b->hi);
            }
            addBox(region, all.lo, all.hi);
            return region;
        }
        }
    }

    /// A polynomial's inside is held by the box of its surface along each axis where the
    /// point just past that box is outside it (a cylinder's inside runs on along its axis).
    void polynomialRegion(const scene::Object& object, const scene::Polynomial& polynomial,
                          const glm::dmat4& toRoot, Region& region) const
    {
        const PolynomialMesh surface =
            tessellatePolynomial(polynomial, regionOf(object), 16, false);
        if (surface.mesh.positions.empty())
        {
            return;
        }
        glm::dvec3 lo(HUGE_VAL);
        glm::dvec3 hi(-HUGE_VAL);
        for (const glm::dvec3& p : surface.mesh.positions)
        {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        const glm::dvec3 centre = 0.5 * (lo + hi);
        const glm::dvec3 size = hi - lo + glm::dvec3(1e-9);
        scene::Object own = object;
        own.transform = scene::Transform{};
        own.clippedBy.reset();
        glm::dvec3 blo(-HUGE_VAL);
        glm::dvec3 bhi(HUGE_VAL);
        bool any = false;
        for (int a = 0; a < 3; ++a)
        {
            bool bounded = true;
            for (double side : {-1.0, 1.0})
            {
                glm::dvec3 past = centre;
                past[a] += side * 0.75 * size[a];
                bounded = bounded && !scene::inside(own, past);
            }
            if (bounded)
            {
                blo[a] = lo[a];
                bhi[a] = hi[a];
                any = true;
            }
        }
        if (!any)
        {
            return;
        }
        // The box's axes that stay open are clamped to the limit, in the polynomial's space.
        const double far = _limit;
        for (int a = 0; a < 3; ++a)
        {
            blo[a] = std::max(blo[a], -far);
            bhi[a] = std::min(bhi[a], far);
        }
        addMovedBox(region, blo, bhi, toRoot);
    }

    double _limit;
};

} // namespace

std::optional<GridBox> csgExtent(const scene::Object& object, const glm::dmat4& toRoot,
                                 double limit)
{
    return boxOf(Extent(limit).of(object, toRoot, false), limit);
}

} // namespace osgPov::builder
