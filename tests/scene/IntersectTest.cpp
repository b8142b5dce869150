// SPDX-License-Identifier: MIT
// Ray hits, inside tests and bounding boxes of scene/Intersect.h. Values marked "povray" are
// what POV-Ray 3.7.0.10 printed for the same object through trace(), inside(), min_extent()
// and max_extent() (`#debug concat(vstr(3, V, " ", 0, 9), "\n")`, `povray +W1 +H1 -D -F`);
// the others follow from the geometry, as the comments show.
#include "scene/Intersect.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

using namespace osgPov;
using scene::Object;

namespace
{

/// POV-Ray prints 9 decimals; bounds are single precision values, matched to the last digit.
constexpr double povEps = 2e-9;
constexpr double eps = 1e-9;

void expectVecNear(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance = eps)
{
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

Object object(scene::Shape shape, scene::Transform transform = {}, bool inverse = false)
{
    Object o;
    o.shape = std::move(shape);
    o.transform = transform;
    o.inverse = inverse;
    return o;
}

scene::Transform then(scene::Transform first, const scene::Transform& second)
{
    first.append(second);
    return first;
}

Object csg(scene::CsgKind kind, std::vector<Object> children, scene::Transform transform = {},
           bool inverse = false)
{
    scene::Csg c;
    c.kind = kind;
    c.children = std::make_shared<const std::vector<Object>>(std::move(children));
    return object(c, transform, inverse);
}

scene::Sphere sphere(const glm::dvec3& c, double r)
{
    return scene::Sphere{c, r};
}

scene::Box box(const glm::dvec3& a, const glm::dvec3& b)
{
    return scene::Box{a, b};
}

scene::Triangle triangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c)
{
    scene::Triangle t;
    t.points = {a, b, c};
    return t;
}

scene::Triangle smoothTriangle(const glm::dvec3& a, const glm::dvec3& na, const glm::dvec3& b,
                               const glm::dvec3& nb, const glm::dvec3& c, const glm::dvec3& nc)
{
    scene::Triangle t = triangle(a, b, c);
    t.smooth = true;
    t.normals = {glm::normalize(na), glm::normalize(nb), glm::normalize(nc)};
    return t;
}

/// The hit of `o` along the ray; fails the test on a miss.
scene::Hit hitOf(const Object& o, const glm::dvec3& origin, const glm::dvec3& direction)
{
    const std::optional<scene::Hit> h = scene::intersect(o, {origin, direction});
    EXPECT_TRUE(h) << "the ray missed";
    return h.value_or(scene::Hit{});
}

void expectHit(const Object& o, const glm::dvec3& origin, const glm::dvec3& direction,
               const glm::dvec3& point, const glm::dvec3& normal, double tolerance = eps)
{
    const scene::Hit h = hitOf(o, origin, direction);
    expectVecNear(h.point, point, tolerance);
    expectVecNear(h.normal, normal, tolerance);
    EXPECT_NEAR(h.distance, glm::length(point - origin), tolerance);
}

void expectMiss(const Object& o, const glm::dvec3& origin, const glm::dvec3& direction)
{
    const std::optional<scene::Hit> h = scene::intersect(o, {origin, direction});
    EXPECT_FALSE(h) << "hit at " << h->point.x << " " << h->point.y << " " << h->point.z;
}

void expectBounds(const Object& o, const glm::dvec3& min, const glm::dvec3& max)
{
    const scene::Bounds b = scene::worldBounds(o);
    expectVecNear(b.min, min, povEps);
    expectVecNear(b.max, max, povEps);
}

const glm::dvec3 X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1);
const glm::dvec3 zero(0.0);

} // namespace

TEST(Intersect, SphereFromOutsideInsideAndMissing)
{
    const Object s = object(sphere({1, 2, 3}, 2));
    expectHit(s, {1, 10, 3}, -Y, {1, 4, 3}, Y);
    expectHit(s, {1, 2, 3}, X, {3, 2, 3}, X); // from the centre: the far side, normal outward
    expectMiss(s, {10, 10, 10}, X);
    expectMiss(s, {1, 10, 3}, Y); // the sphere is behind the ray
    expectMiss(s, {1, 10, 3}, zero);
}

TEST(Intersect, InverseFlipsASolidsNormalAndInside)
{
    // povray: sphere { <1,2,3>, 2 inverse }: trace from <1,10,3> down gives normal <0,-1,0>.
    const Object s = object(sphere({1, 2, 3}, 2), {}, true);
    expectHit(s, {1, 10, 3}, -Y, {1, 4, 3}, -Y);
    EXPECT_FALSE(scene::inside(s, {1, 2, 3}));
    EXPECT_TRUE(scene::inside(s, {10, 2, 3}));
}

TEST(Intersect, TransformedSphereHitsTheEllipsoid)
{
    // povray: sphere { 0, 1 scale <1,2,3> rotate <10,20,30> translate <0.1,0.2,0.3> }
    const scene::Transform t = then(then(scene::scaling({1, 2, 3}), scene::rotation({10, 20, 30})),
                                    scene::translation({0.1, 0.2, 0.3}));
    const Object s = object(sphere(zero, 1), t);
    expectHit(s, {0.3, 10, 0.1}, -Y, {0.3, 1.521432135, 0.1},
              {0.644626916, 0.707773823, -0.288985043}, povEps);
    expectHit(s, {5, 0.2, 0.3}, {-1, 0.1, 0.05}, {1.162641667, 0.583735833, 0.491867917},
              {0.847946626, 0.447699614, -0.283816094}, povEps);
    EXPECT_FALSE(scene::inside(s, {0.1, 2.1, 0.3})); // povray: 0
    expectBounds(s, {-2.731303930, -2.089059591, -3.144621611},
                 {2.931303740, 2.489059210, 3.744621992}); // povray
}

TEST(Intersect, BoxFacesAndRotatedBox)
{
    const Object b = object(box({-1, -2, -3}, {1, 2, 3}));
    expectHit(b, {0, 10, 0}, -Y, {0, 2, 0}, Y);
    expectHit(b, zero, X, {1, 0, 0}, X);
    EXPECT_TRUE(scene::inside(b, {1, 0, 0})); // povray: on a face is inside
    EXPECT_FALSE(scene::inside(b, {1.0000005, 0, 0}));
    // povray: box { -1, 1 rotate 45*y } bounds ±1.414213538 (sqrt 2 in single precision)
    const Object r = object(box({-1, -1, -1}, {1, 1, 1}), scene::rotation({0, 45, 0}));
    expectBounds(r, {-1.414213538, -1, -1.414213538}, {1.414213538, 1, 1.414213538});
    expectHit(r, {5, 0, 0.5}, -X, {std::sqrt(2.0) - 0.5, 0, 0.5},
              {std::sqrt(0.5), 0, std::sqrt(0.5)});
}

TEST(Intersect, BoundsAreSinglePrecisionAsPovRayKeepsThem)
{
    // povray: box { <0.1,0.1,0.1>, <0.3,0.7,1.3> }: the corner and the size are floats, and
    // max_extent adds them in single precision (0.7 comes back as 0.700000048).
    expectBounds(object(box({0.1, 0.1, 0.1}, {0.3, 0.7, 1.3})),
                 {0.100000001, 0.100000001, 0.100000001}, {0.300000012, 0.700000048, 1.300000072});
    // povray: ... rotate 10*y (this one caught GCC 12's vectorizer dropping the rounding)
    expectBounds(object(box({0.1, 0.1, 0.1}, {0.3, 0.7, 1.3}), scene::rotation({0, 10, 0})),
                 {0.115845598, 0.100000001, 0.046386324}, {0.521184981, 0.700000048, 1.262885332});
}

TEST(Intersect, PlaneNormalIsItsOwnFromEitherSide)
{
    const Object p = object(scene::Plane{Y, 1});
    expectHit(p, {0, 10, 0}, -Y, {0, 1, 0}, Y);
    expectHit(p, {0, -10, 0}, Y, {0, 1, 0}, Y); // povray: <0,1,0> from below too
    EXPECT_TRUE(scene::inside(p, zero));
    EXPECT_TRUE(scene::inside(p, {0, 1, 0})); // povray: on the plane is inside
    EXPECT_FALSE(scene::inside(p, {0, 1.0000001, 0}));
    expectBounds(p, glm::dvec3(-1e10), glm::dvec3(1e10)); // povray
    expectBounds(object(scene::Plane{Y, 1}, scene::rotation({0, 0, 90})), glm::dvec3(-1e10),
                 glm::dvec3(1e10));
}

TEST(Intersect, CylinderCapsSideAndOpenEnds)
{
    const Object c = object(scene::Cylinder{zero, {0, 2, 0}, 1, false});
    expectHit(c, {0, 10, 0}, -Y, {0, 2, 0}, Y);
    expectHit(c, {5, 1, 0}, -X, {1, 1, 0}, X);
    expectHit(c, {0, 1, 0}, Y, {0, 2, 0}, Y);
    EXPECT_TRUE(scene::inside(c, {0, 1, 0}));
    EXPECT_FALSE(scene::inside(c, {1, 0.5, 0})); // povray: on the side is outside
    EXPECT_FALSE(scene::inside(c, {0, 3, 0}));
    const Object open = object(scene::Cylinder{zero, {0, 2, 0}, 1, true});
    expectMiss(open, {0, 10, 0}, -Y); // down the axis, through both open ends
    expectHit(open, {0, 1, 0}, X, {1, 1, 0}, X);
    EXPECT_TRUE(scene::inside(open, {0, 1, 0})); // povray: an open cylinder is still solid
    expectBounds(open, {-1, 0, -1}, {1, 2, 1});
}

TEST(Intersect, ObliqueCylinderIsBoundedByItsCanonicalBox)
{
    // povray: cylinder { <1,1,1>, <3,4,5>, 0.5 }: not the tight box (x from 0.536), but the
    // box of POV-Ray's canonical cylinder, which runs from the cap back to the base.
    const Object c = object(scene::Cylinder{{1, 1, 1}, {3, 4, 5}, 0.5, false});
    expectBounds(c, {0.365939885, 0.494549215, 0.535761654},
                 {3.634060144, 4.505450726, 5.464238644});
    expectHit(c, {7, 2.5, 3}, -X, {2.538516481, 2.5, 3}, {0.928476691, -0.222834406, -0.297112541},
              povEps);
    // povray: a cone with equal radii is bounded like the cylinder.
    expectBounds(object(scene::Cone{zero, 1, {2, 3, 4}, 1, false}),
                 {-1.268120170, -1.010901570, -0.928476691},
                 {3.268120289, 4.010901451, 4.928476334});
}

TEST(Intersect, ConeSideCapsAndBounds)
{
    const Object k = object(scene::Cone{zero, 2, {0, 2, 0}, 1, false});
    expectHit(k, {0, 10, 0}, -Y, {0, 2, 0}, Y);
    expectHit(k, {5, 1, 0}, -X, {1.5, 1, 0}, {0.894427191, 0.447213595, 0}, povEps); // povray
    expectHit(k, {0, -10, 0}, Y, zero, -Y);
    EXPECT_TRUE(scene::inside(k, {0, 1, 0}));
    EXPECT_FALSE(scene::inside(k, {1.6, 1, 0}));
    const Object pointed = object(scene::Cone{zero, 1, {0, 2, 0}, 0, false});
    expectHit(pointed, {5, 0.5, 0}, -X, {0.75, 0.5, 0}, {0.894427191, 0.447213595, 0}, povEps);
    EXPECT_TRUE(scene::inside(pointed, {0.5, 0.5, 0}));
    // povray: cone { 0, 1, y, 0 }: on the surface is outside
    EXPECT_FALSE(scene::inside(object(scene::Cone{zero, 1, Y, 0, false}), {0.5, 0.5, 0}));
    expectMiss(object(scene::Cone{zero, 2, {0, 2, 0}, 1, true}), {0, 10, 0}, -Y);
    // povray: cone { <1,1,1>, 0.5, <3,4,5>, 1 }
    expectBounds(object(scene::Cone{{1, 1, 1}, 0.5, {3, 4, 5}, 1, false}),
                 {-0.039572101, 0.059358150, 0.071523309}, {4.039571762, 4.940641880, 5.928476334});
    // povray: cone { 0, 1, <2,3,4>, 0.9 }: the narrow end's place is a single precision value
    expectBounds(object(scene::Cone{zero, 1, {2, 3, 4}, 0.9, false}),
                 {-1.268119812, -1.010900855, -0.928475797},
                 {3.268120766, 4.010902405, 4.928477764});
}

TEST(Intersect, TorusHitsFromOutsideAndFromTheHole)
{
    const Object t = object(scene::Torus{2, 0.5});
    expectHit(t, {2, 10, 0}, -Y, {2, 0.5, 0}, Y);
    expectHit(t, {10, 0, 0}, -X, {2.5, 0, 0}, X);
    expectHit(t, zero, X, {1.5, 0, 0}, -X); // povray: from the centre, the inner wall
    expectMiss(t, zero, Y);
    // povray: a ray just under the top, nearly tangent (two close roots)
    expectHit(t, {-10, 0.4999, 0}, X, {-2.0099995, 0.4999, 0}, {-0.019999, 0.9998, 0}, 1e-7);
    EXPECT_TRUE(scene::inside(t, {2, 0, 0}));
    EXPECT_TRUE(scene::inside(t, {2.5, 0, 0})); // povray: on the surface is inside
    EXPECT_FALSE(scene::inside(t, zero));
    expectBounds(t, {-2.5, -0.5, -2.5}, {2.5, 0.5, 2.5});
    // povray: torus { 2, 0.5 rotate 90*x translate <1,2,3> }
    const Object r = object(scene::Torus{2, 0.5},
                            then(scene::rotation({90, 0, 0}), scene::translation({1, 2, 3})));
    expectBounds(r, {-1.5, -0.5, 2.5}, {3.5, 4.5, 3.5});
    expectHit(r, {1, 12, 3}, -Y, {1, 4.5, 3}, Y);
    EXPECT_TRUE(scene::inside(r, {1, 4, 3}));
}

TEST(Intersect, DiscHitsItsAnnulusAndIsInsideLikeAPlane)
{
    const Object d = object(scene::Disc{{0, 1, 0}, Y, 2, 0.5});
    expectHit(d, {1, 10, 0}, -Y, {1, 1, 0}, Y);
    expectHit(d, {1, -10, 0}, Y, {1, 1, 0}, Y); // povray: its own normal from below
    expectMiss(d, {0.2, 10, 0}, -Y);            // through the hole
    expectMiss(d, {3, 10, 0}, -Y);
    // povray: the side behind the normal is inside, the disc's own plane is not
    EXPECT_TRUE(scene::inside(d, {5, 0, 0}));
    EXPECT_FALSE(scene::inside(d, {1, 1, 0}));
    EXPECT_FALSE(scene::inside(d, {0, 2, 0}));
    // povray: disc { <0,1,0>, y, 2, 0.5 }: 1e-3 thick in POV-Ray's box
    expectBounds(d, {-2, 0.999000013, -2}, {2, 1.001000047, 2});
    // povray: disc { <1,2,3>, <1,1,1>, 2 }
    expectBounds(object(scene::Disc{{1, 2, 3}, glm::normalize(glm::dvec3(1, 1, 1)), 2, 0}),
                 {-1.000577331, -0.000577350, 0.690021574},
                 {3.000577450, 4.000577450, 5.309978485});
}

TEST(Intersect, TriangleNormalFollowsPovRaysWinding)
{
    // povray: triangle { <0,0,0>, <2,0,0>, <0,0,2> }: normal +y from above and below
    const Object t = object(triangle(zero, {2, 0, 0}, {0, 0, 2}));
    expectHit(t, {0.5, 10, 0.5}, -Y, {0.5, 0, 0.5}, Y);
    expectHit(t, {0.5, -10, 0.5}, Y, {0.5, 0, 0.5}, Y);
    expectHit(object(triangle(zero, {2, 0, 0}, {0, 2, 0})), {0.5, 0.5, 10}, -Z, {0.5, 0.5, 0}, -Z);
    expectMiss(t, {1.5, 10, 1.5}, -Y);
    // povray: `inverse` leaves a triangle's normal as it is
    expectHit(object(triangle(zero, {2, 0, 0}, {0, 0, 2}), {}, true), {0.5, 10, 0.5}, -Y,
              {0.5, 0, 0.5}, Y);
    // povray: the box is the points' own, 1e-10 wider
    expectBounds(t, {-1e-10, -1e-10, -1e-10}, {2, 1e-10, 2});
    // povray: a triangle without area is dropped and unbounded
    const Object flat = object(triangle(zero, {2, 0, 0}, {4, 0, 0}));
    expectMiss(flat, {0.5, 10, 0}, -Y);
    expectBounds(flat, glm::dvec3(-1e10), glm::dvec3(1e10));
}

TEST(Intersect, SmoothTriangleBlendsItsNormalsWhereTheyArePlaced)
{
    const Object s =
        object(smoothTriangle(zero, {0, 1, 0}, {2, 0, 0}, {1, 1, 0}, {0, 0, 2}, {0, 1, 1}));
    expectHit(s, {0.5, 10, 0.5}, -Y, {0.5, 0, 0.5}, {0.198756853, 0.959682982, 0.198756853},
              povEps); // povray
    // povray: after scale <1,3,1> each normal is moved and made unit length, then blended
    const Object scaled =
        object(smoothTriangle(zero, {0, 1, 0}, {2, 0, 0}, {1, 1, 0}, {0, 0, 2}, {0, 1, 1}),
               scene::scaling({1, 3, 1}));
    expectHit(scaled, {0.5, 10, 0.5}, -Y, {0.5, 0, 0.5}, {0.321083921, 0.890960286, 0.321083921},
              povEps);
    // povray: normals on both sides of it make it degenerate: never hit ("Degenerate
    // triangle"), bounded by its points as written
    const Object degenerate =
        object(smoothTriangle(zero, Y, {2, 0, 0}, Y, {0, 0, 2}, -Y), scene::translation({5, 0, 0}));
    expectMiss(degenerate, {5.5, 10, 0.5}, -Y);
    expectBounds(degenerate, {-1e-10, -1e-10, -1e-10}, {2, 1e-10, 2});
    // povray: rotate 30*z scale <1,3,1> turns the moved normals apart: dropped
    const Object turned =
        object(smoothTriangle(zero, {0, 1, 0}, {2, 0, 0}, {1, 1, 0}, {0, 0, 2}, {0, 1, 1}),
               then(scene::rotation({0, 0, 30}), scene::scaling({1, 3, 1})));
    expectMiss(turned, {0.4, 10, 0.5}, -Y);
}

TEST(Intersect, UnionKeepsInnerSurfacesMergeDropsThem)
{
    const Object s = object(sphere(zero, 1));
    const Object b = object(box(zero, {3, 0.5, 0.5}));
    const Object u = csg(scene::CsgKind::Union, {s, b});
    const Object m = csg(scene::CsgKind::Merge, {s, b});
    expectHit(u, {10, 0.25, 0.25}, -X, {3, 0.25, 0.25}, X);
    // povray: from inside both, union stops at the sphere's wall inside the box ...
    expectHit(u, {0, 0.25, 0.25}, X, {0.935414347, 0.25, 0.25}, {0.935414347, 0.25, 0.25}, povEps);
    // ... merge goes on to the box's end
    expectHit(m, {0, 0.25, 0.25}, X, {3, 0.25, 0.25}, X);
    EXPECT_TRUE(scene::inside(u, {2, 0.25, 0.25}));
    expectBounds(u, {-1, -1, -1}, {3, 1, 1});
}

TEST(Intersect, IntersectionAndDifference)
{
    const Object s = object(sphere(zero, 1));
    const Object b = object(box(zero, {3, 0.5, 0.5}));
    const Object x = csg(scene::CsgKind::Intersection, {s, b});
    expectHit(x, {10, 0.25, 0.25}, -X, {0.935414347, 0.25, 0.25}, {0.935414347, 0.25, 0.25},
              povEps);
    expectHit(x, {0.25, 10, 0.25}, -Y, {0.25, 0.5, 0.25}, Y);
    EXPECT_TRUE(scene::inside(x, {0.25, 0.25, 0.25}));
    EXPECT_FALSE(scene::inside(x, {2, 0.25, 0.25}));
    expectBounds(x, zero, {1, 0.5, 0.5});
    // povray: difference { sphere box }: the cut face's normal points into the hole
    const Object d = csg(scene::CsgKind::Difference, {s, b});
    expectHit(d, {10, 0.25, 0.25}, -X, {0, 0.25, 0.25}, X);
    expectHit(d, {0.25, 10, 0.25}, -Y, {0.25, 0.935414347, 0.25}, {0.25, 0.935414347, 0.25},
              povEps);
    EXPECT_FALSE(scene::inside(d, {0.25, 0.25, 0.25}));
    EXPECT_TRUE(scene::inside(d, {-0.5, 0, 0}));
    expectBounds(d, {-1, -1, -1}, {1, 1, 1}); // the first child's
    // povray: difference { box sphere }: the sphere's surface, reversed
    expectHit(csg(scene::CsgKind::Difference, {b, s}), {-10, 0.25, 0.25}, X,
              {0.935414347, 0.25, 0.25}, {-0.935414347, -0.25, -0.25}, povEps);
}

TEST(Intersect, InvertedCsgFollowsDeMorgan)
{
    const Object a = object(sphere(zero, 1));
    const Object b = object(sphere({1, 0, 0}, 1));
    // povray: union { A B inverse } drops its inner surfaces like a merge, normals reversed
    expectHit(csg(scene::CsgKind::Union, {a, b}, {}, true), zero, X, {2, 0, 0}, -X);
    expectHit(csg(scene::CsgKind::Union, {a, b}), zero, X, {1, 0, 0}, X);
    // povray: intersection { A B inverse } from the left: A's near side is not B's
    expectHit(csg(scene::CsgKind::Intersection, {a, b}, {}, true), {-10, 0, 0}, X, zero, X);
    // povray: difference { A B inverse }
    const Object di = csg(scene::CsgKind::Difference, {a, b}, {}, true);
    expectHit(di, {-10, 0, 0}, X, {-1, 0, 0}, X);
    expectHit(di, {10, 0, 0}, -X, zero, -X);
    EXPECT_TRUE(scene::inside(di, {0.5, 0, 0}));
    EXPECT_FALSE(scene::inside(di, {-0.5, 0, 0}));
}

TEST(Intersect, TrianglesInCsgKeepNoInside)
{
    const Object s = object(sphere(zero, 1));
    const Object t = object(triangle({-2, 0, -2}, {2, 0, -2}, {0, 0, 2}));
    const glm::dvec3 from(0.2, 10, 0.2);
    // povray: intersection { sphere triangle }: the triangle inside the sphere
    expectHit(csg(scene::CsgKind::Intersection, {s, t}), from, -Y, {0.2, 0, 0.2}, Y);
    // povray: ... inverse: a merge of the inverted children, the sphere's top, reversed
    expectHit(csg(scene::CsgKind::Intersection, {s, t}, {}, true), from, -Y,
              {0.2, 0.959166305, 0.2}, {-0.2, -0.959166305, -0.2}, povEps);
    // povray: difference { sphere triangle }: the triangle is not inverted, so this is the
    // intersection again, normal unreversed
    expectHit(csg(scene::CsgKind::Difference, {s, t}), from, -Y, {0.2, 0, 0.2}, Y);
    // povray: union { sphere triangle inverse }: an intersection of the inverted children,
    // which nothing is inside
    expectMiss(csg(scene::CsgKind::Union, {s, t}, {}, true), from, -Y);
}

TEST(Intersect, IntersectionBoundsClipAtAxisPlanes)
{
    const Object s = object(sphere(zero, 1));
    // povray: intersection { plane { y, 0 } sphere }: y up to 0
    expectBounds(csg(scene::CsgKind::Intersection, {object(scene::Plane{Y, 0}), s}), {-1, -1, -1},
                 {1, 0, 1});
    // povray: plane { -y, 0.5 } keeps y above -0.5; an inverted plane the other side
    expectBounds(csg(scene::CsgKind::Intersection, {object(scene::Plane{-Y, 0.5}), s}),
                 {-1, -0.5, -1}, {1, 1, 1});
    expectBounds(csg(scene::CsgKind::Intersection, {object(scene::Plane{Y, 0.5}, {}, true), s}),
                 {-1, 0.5, -1}, {1, 1, 1});
    // povray: a tilted plane does not clip
    expectBounds(csg(scene::CsgKind::Intersection,
                     {object(scene::Plane{glm::normalize(glm::dvec3(1, 1, 0)), 0}), s}),
                 {-1, -1, -1}, {1, 1, 1});
    // povray: difference { sphere plane { y, 0.5 } } keeps y above 0.5
    expectBounds(csg(scene::CsgKind::Difference, {s, object(scene::Plane{Y, 0.5})}), {-1, 0.5, -1},
                 {1, 1, 1});
    // povray: inverted children are left out
    expectBounds(csg(scene::CsgKind::Intersection,
                     {object(sphere(zero, 2)), object(sphere(zero, 1), {}, true)}),
                 {-2, -2, -2}, {2, 2, 2});
}

TEST(Intersect, EmptyOrHugeCsgBoundsAreInfinite)
{
    const glm::dvec3 lo(-1e10), hi(1e10);
    // povray: disjoint children, only planes, a union with a plane, no children at all
    expectBounds(
        csg(scene::CsgKind::Intersection, {object(sphere(zero, 1)), object(sphere({5, 0, 0}, 1))}),
        lo, hi);
    expectBounds(csg(scene::CsgKind::Intersection,
                     {object(scene::Plane{Y, 0.5}), object(scene::Plane{-Y, -0.25})}),
                 lo, hi);
    expectBounds(csg(scene::CsgKind::Union, {object(scene::Plane{Y, 0}), object(sphere(zero, 1))},
                     scene::translation({5, 0, 0})),
                 lo, hi);
    expectBounds(csg(scene::CsgKind::Union, {}), lo, hi);
    // povray: a CSG box longer than 1e6 is infinite; 1e6 itself is kept
    expectBounds(csg(scene::CsgKind::Union, {object(box(glm::dvec3(-5e5), glm::dvec3(5e5)))}),
                 glm::dvec3(-5e5), glm::dvec3(5e5));
    expectBounds(csg(scene::CsgKind::Union, {object(box(glm::dvec3(-5e5), glm::dvec3(500001)))}),
                 lo, hi);
    // ... a primitive's is not
    expectBounds(object(box(glm::dvec3(-1e6), glm::dvec3(1e6))), glm::dvec3(-1e6), glm::dvec3(1e6));
}

TEST(Intersect, TransformedCsgMovesItsBoxAsABox)
{
    // povray: union { sphere { 0, 1 } box { 0, <3,0.5,0.5> } rotate 45*y translate x }: the
    // union's box [-1,3]×[-1,1]×[-1,1] rotated, not the children's boxes rotated
    const Object u =
        csg(scene::CsgKind::Union, {object(sphere(zero, 1)), object(box(zero, {3, 0.5, 0.5}))},
            then(scene::rotation({0, 45, 0}), scene::translation(X)));
    const scene::Bounds b = scene::worldBounds(u);
    // POV-Ray rounds after each step (-0.414213538); one matrix rounds once (-0.414213568)
    expectVecNear(b.min, {-0.414213538, -1, -2.828427076}, 5e-8);
    expectVecNear(b.max, {3.828426838, 1, 1.414213419}, 5e-7);
}

TEST(Intersect, RayMissingACsgsBoxMissesIt)
{
    // povray: intersection { box { -10, 10 } union { sphere { 0, 1 inverse } sphere { <3,0,0>,
    // 1 } } }: inside the union is outside the unit sphere, yet POV-Ray skips the CSG when the
    // ray misses its box ([-1,4]×[-1,1]²)
    const Object u = csg(scene::CsgKind::Union,
                         {object(sphere(zero, 1), {}, true), object(sphere({3, 0, 0}, 1))});
    const Object x =
        csg(scene::CsgKind::Intersection, {object(box(glm::dvec3(-10), glm::dvec3(10))), u});
    expectMiss(x, {5, 5, 5}, X);
    expectHit(x, {15, 0.5, 0.5}, -X, {10, 0.5, 0.5}, X); // this ray crosses the box
    EXPECT_TRUE(scene::inside(x, {5, 5, 5}));            // inside() has no such test
}

TEST(Intersect, UnsupportedAndPatchPartsAreFound)
{
    auto item = std::make_shared<scene::GenericItem>();
    item->keyword = "isosurface";
    const Object iso = object(scene::UnrenderedShape{item});
    const Object u = csg(scene::CsgKind::Union, {object(sphere(zero, 1)), iso});
    const Object* part = scene::unsupportedPart(u);
    ASSERT_NE(part, nullptr);
    EXPECT_TRUE(std::holds_alternative<scene::UnrenderedShape>(part->shape));
    EXPECT_EQ(scene::unsupportedPart(object(sphere(zero, 1))), nullptr);

    const Object t =
        csg(scene::CsgKind::Union, {object(sphere(zero, 1)), object(triangle(zero, X, Y))});
    const Object* patch = scene::patchPart(t);
    ASSERT_NE(patch, nullptr);
    EXPECT_TRUE(std::holds_alternative<scene::Triangle>(patch->shape));
    EXPECT_EQ(scene::patchPart(u), nullptr);
}
