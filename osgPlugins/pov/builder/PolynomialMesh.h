// SPDX-License-Identifier: MIT
#pragma once

// POV-Ray's polynomial shapes (quadric, cubic, quartic, poly, polynomial) as triangle meshes.
// Most of them are infinite, so where to draw one comes from its clipped_by and bounded_by
// objects, from the CSG around it, or, failing those, from a search for where its surface is.

#include "ImplicitSurface.h"

#include "scene/Object.h"

namespace osgPov::builder
{

/// Where to look for a polynomial's surface, in its own coordinates: each axis either bounded
/// (lo..hi) or open.
struct SearchRegion
{
    GridBox box;
    bool bounded[3] = {false, false, false};
};

/// Bounds every axis of `region` by `box` as well.
void limitRegion(SearchRegion& region, const GridBox& box);

/// The region its clipped_by and bounded_by objects give an object (POV-Ray's boxes of them,
/// in the object's coordinates); axes they leave infinite stay open.
SearchRegion regionOf(const scene::Object& object);

/// The surface finds no end within this many units of the origin along an open axis: it is
/// drawn that far (the builder says so).
constexpr double polynomialSearchLimit = 1024.0;

struct PolynomialMesh
{
    TriangleMesh mesh;
    /// The surface still reached the search limit: an infinite surface, cut there.
    bool cutAtLimit = false;
};

/// The surface within `region` (open axes searched outwards from ±1 to the limit), meshed at
/// `cells` along the longest side of the box it turns out to need. `closed` as meshImplicit.
/// `keep` (optional): only the surface where it holds is looked for (the clipped_by objects'
/// inside test), so an infinite surface clipped to a small part is meshed in that part.
PolynomialMesh tessellatePolynomial(const scene::Polynomial& polynomial, const SearchRegion& region,
                                    int cells, bool closed,
                                    const std::function<bool(const glm::dvec3&)>& keep = nullptr);

/// The inside test of an object's clipped_by objects (all of them), in its own coordinates;
/// empty when it has none.
std::function<bool(const glm::dvec3&)> clipTest(const scene::Object& object);

} // namespace osgPov::builder
