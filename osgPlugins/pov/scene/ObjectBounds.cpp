// SPDX-License-Identifier: MIT
// worldBounds() (Intersect.h): the bounding boxes POV-Ray 3.7 computes, which min_extent and
// max_extent report. They are not the tightest boxes: POV-Ray bounds a cylinder, cone, disc or
// torus by its canonical box mapped through the shape's transform, keeps boxes in single
// precision, and has rules of its own for CSG and for very large boxes. Each rule here was
// matched against what POV-Ray 3.7.0.10 printed (tests/scene/IntersectTest.cpp).
#include "HeightFieldShape.h"
#include "JuliaFractal.h"
#include "Intersect.h"

#include "Overloaded.h"
#include "PolynomialShape.h"
#include "Ovus.h"
#include "SphereSweep.h"
#include "TextLayout.h"

#include <glm/exponential.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>

namespace osgPov::scene
{

namespace
{

/// A CSG box longer than this on any axis is made infinite (POV-Ray's "critical length").
constexpr double criticalLength = 1e6;
/// A triangle's box is widened by this on every side.
constexpr double triangleMargin = 1e-10;
/// A disc's box is this thick on each side of its plane.
constexpr double discThickness = 1e-3;
/// How near an axis a normal must be to count as along it (the other components' bound).
constexpr double axisTolerance = 1e-10;

/// A box as POV-Ray stores one: its low corner and its size, each rounded to single
/// precision (see single()).
struct StoredBox
{
    glm::dvec3 lowerLeft{0.0};
    glm::dvec3 size{0.0};

    glm::dvec3 low() const { return lowerLeft; }
    /// The high corner as a transform reads it (in double precision).
    glm::dvec3 high() const { return lowerLeft + size; }
};

/// `v` rounded to single precision (to nearest, ties to even), as a float would hold it. Done
/// on the significand rather than by a cast: GCC 12's vectorizer at -O3 drops the
/// round trip (double)(float)v for pairs of values, and the boxes must round as POV-Ray's do.
double single(double v)
{
    if (v == 0.0 || !std::isfinite(v))
    {
        return v;
    }
    int exponent = 0;
    const double significand = std::frexp(v, &exponent); // 0.5 <= |significand| < 1
    return std::ldexp(std::nearbyint(std::ldexp(significand, 24)), exponent - 24);
}

StoredBox store(const glm::dvec3& min, const glm::dvec3& max)
{
    StoredBox b;
    for (int i = 0; i < 3; ++i)
    {
        b.lowerLeft[i] = single(min[i]);
        b.size[i] = single(max[i] - min[i]);
    }
    return b;
}

StoredBox infinite()
{
    return store(glm::dvec3(-infiniteBound), glm::dvec3(infiniteBound));
}

bool tooLarge(const StoredBox& b)
{
    return b.size[0] > criticalLength || b.size[1] > criticalLength || b.size[2] > criticalLength;
}

/// The axis-aligned box around the eight corners of the box lo..hi mapped by `m`, clipped to
/// the infinite box (so an infinite box stays infinite under any transform).
StoredBox transformed(const glm::dvec3& lo, const glm::dvec3& hi, const glm::dmat4& m)
{
    glm::dvec3 min(HUGE_VAL);
    glm::dvec3 max(-HUGE_VAL);
    for (int i = 0; i < 8; ++i)
    {
        const glm::dvec3 corner(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
        const glm::dvec3 p(m * glm::dvec4(corner, 1.0));
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    return store(glm::max(min, glm::dvec3(-infiniteBound)),
                 glm::min(max, glm::dvec3(infiniteBound)));
}

/// A box already stored (in single precision) moved by `m`.
StoredBox transformed(const StoredBox& b, const glm::dmat4& m)
{
    return transformed(b.low(), b.high(), m);
}

/// The map from a canonical shape along +z to one along the unit vector `up` from `origin`,
/// scaled by `scale` first: the rotation is the one about z × up that takes z to up. POV-Ray
/// bounds cylinders, cones and discs in this frame, so their boxes depend on it.
glm::dmat4 alongAxis(const glm::dvec3& origin, glm::dvec3 up, const glm::dvec3& scale)
{
    glm::dvec3 axis(1.0, 0.0, 0.0);
    if (std::abs(up.z) > 1.0 - 1e-10)
    {
        up.z = up.z < 0.0 ? -1.0 : 1.0;
    }
    else
    {
        axis = glm::dvec3(-up.y, up.x, 0.0);
    }
    const glm::dmat4 rotation = glm::rotate(glm::dmat4(1.0), std::acos(up.z), axis);
    return glm::translate(glm::dmat4(1.0), origin) * rotation * glm::scale(glm::dmat4(1.0), scale);
}

/// True when the 3×3 part of `m` is a rotation (or reflection) times a uniform scale `s`.
bool isSimilarity(const glm::dmat4& m, double& s)
{
    const glm::dmat3 l(m);
    const glm::dmat3 g = glm::transpose(l) * l;
    const double s2 = (g[0][0] + g[1][1] + g[2][2]) / 3.0;
    for (int i = 0; i < 3; ++i)
    {
        for (int j = 0; j < 3; ++j)
        {
            if (std::abs(g[i][j] - (i == j ? s2 : 0.0)) > 1e-9 * s2)
            {
                return false;
            }
        }
    }
    s = std::sqrt(s2);
    return true;
}

bool isDiagonal(const glm::dmat4& m)
{
    for (int i = 0; i < 3; ++i)
    {
        for (int j = 0; j < 3; ++j)
        {
            if (i != j && m[i][j] != 0.0)
            {
                return false;
            }
        }
    }
    return true;
}

/// A sphere moved by rotations, translations and uniform scales stays a sphere in POV-Ray,
/// tightly bounded; any other transform makes it an ellipsoid bounded by its transformed box.
StoredBox sphereBox(const Sphere& s, const glm::dmat4& m)
{
    const double r = std::abs(s.radius);
    double scale = 1.0;
    if (isSimilarity(m, scale))
    {
        const glm::dvec3 c(m * glm::dvec4(s.center, 1.0));
        return store(c - r * scale, c + r * scale);
    }
    return transformed(store(s.center - r, s.center + r), m);
}

/// Scales and translations move a box's corners; anything else bounds its transformed box.
StoredBox boxBox(const Box& b, const glm::dmat4& m)
{
    const glm::dvec3 lo = glm::min(b.corner1, b.corner2);
    const glm::dvec3 hi = glm::max(b.corner1, b.corner2);
    if (isDiagonal(m))
    {
        const glm::dvec3 p(m * glm::dvec4(lo, 1.0));
        const glm::dvec3 q(m * glm::dvec4(hi, 1.0));
        return store(glm::min(p, q), glm::max(p, q));
    }
    return transformed(store(lo, hi), m);
}

/// POV-Ray's canonical cylinder, of radius 1, runs along z from 0 to 1; it maps z = 0 to
/// `from` and z = 1 to `to`. For a cylinder POV-Ray starts at the cap and runs back to the
/// base, which matters to an oblique one's box.
StoredBox cylinderBox(const glm::dvec3& from, const glm::dvec3& to, double radius,
                      const glm::dmat4& m)
{
    const glm::dvec3 axis = to - from;
    const double length = glm::length(axis);
    const glm::dmat4 frame = alongAxis(from, axis / length, glm::dvec3(radius, radius, length));
    return transformed(glm::dvec3(-1.0, -1.0, 0.0), glm::dvec3(1.0), m * frame);
}

/// POV-Ray's canonical cone has its apex at z = 0 and its wide end, of radius 1, at z = 1;
/// its box starts where the narrow end lies, a single precision value. POV-Ray bounds a cone
/// whose radii differ by less than about 1e-5 of the wider one as a cylinder of that radius
/// (measured: 1 to 1.00001 is bounded as a cylinder, 1 to 1.000011 and 0.01 to 0.01001 as
/// cones), from the narrow end towards the wide one; and one with equal radii (to 1e-10) as
/// a cylinder statement.
StoredBox coneBox(const Cone& c, const glm::dmat4& m)
{
    if (std::abs(c.capRadius - c.baseRadius) < 1e-10)
    {
        return cylinderBox(c.cap, c.base, c.baseRadius, m);
    }
    const bool capWide = c.capRadius > c.baseRadius;
    const glm::dvec3 narrow = capWide ? c.base : c.cap;
    const glm::dvec3 wide = capWide ? c.cap : c.base;
    const double narrowRadius = capWide ? c.baseRadius : c.capRadius;
    const double wideRadius = capWide ? c.capRadius : c.baseRadius;
    if (wideRadius - narrowRadius <= 1e-5 * std::abs(wideRadius))
    {
        return cylinderBox(narrow, wide, wideRadius, m);
    }
    const glm::dvec3 axisVector = wide - narrow;
    const double length = glm::length(axisVector);
    const glm::dvec3 axis = axisVector / length;
    const double toApex = narrowRadius * length / (wideRadius - narrowRadius);
    const double total = toApex + length;
    const glm::dmat4 frame =
        alongAxis(narrow - axis * toApex, axis, glm::dvec3(wideRadius, wideRadius, total));
    return transformed(store(glm::dvec3(-1.0, -1.0, toApex / total), glm::dvec3(1.0)), m * frame);
}

StoredBox discBox(const Disc& d, const glm::dmat4& m)
{
    const glm::dmat4 frame = alongAxis(d.center, d.normal, glm::dvec3(1.0));
    const glm::dvec3 half(d.radius, d.radius, discThickness);
    return transformed(store(-half, half), m * frame);
}

StoredBox torusBox(const Torus& t, const glm::dmat4& m)
{
    const double outer = t.major + std::abs(t.minor);
    const glm::dvec3 half(outer, std::abs(t.minor), outer);
    return transformed(store(-half, half), m);
}

/// POV-Ray's box: as wide as the widest of the lemon and the two spheres, from the bottom
/// sphere's bottom to the top sphere's top.
StoredBox ovusBox(const Ovus& v, const glm::dmat4& m)
{
    const OvusProfile profile = ovusProfile(v);
    const double widest = std::max(
        {profile.connectingRadius + profile.connectingCentre.x, v.bottomRadius, v.topRadius});
    return transformed(store(glm::dvec3(-widest, -v.bottomRadius, -widest),
                             glm::dvec3(widest, v.bottomRadius + v.topRadius, widest)),
                       m);
}

/// Triangles move their points, so their box stays tight. POV-Ray leaves a degenerate one
/// (see isDegenerate()) unbounded when it has no area, and else bounds the points as written.
StoredBox triangleBox(const Triangle& t, const glm::dmat4& m)
{
    const bool degenerate = isDegenerate(t);
    glm::dvec3 lo(HUGE_VAL);
    glm::dvec3 hi(-HUGE_VAL);
    for (const glm::dvec3& p : t.points)
    {
        const glm::dvec3 q = degenerate ? p : glm::dvec3(m * glm::dvec4(p, 1.0));
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
    }
    if (degenerate &&
        !(glm::length(glm::cross(t.points[2] - t.points[0], t.points[1] - t.points[0])) > 1e-10))
    {
        return infinite();
    }
    return store(lo - triangleMargin, hi + triangleMargin);
}

/// POV-Ray bounds a mesh by the box of its faces' vertices, moved as a box.
StoredBox meshBox(const Mesh& mesh, const glm::dmat4& m)
{
    glm::dvec3 lo(HUGE_VAL);
    glm::dvec3 hi(-HUGE_VAL);
    if (mesh.data)
    {
        for (const MeshTriangle& face : mesh.data->triangles)
        {
            for (std::uint32_t v : face.vertices)
            {
                lo = glm::min(lo, mesh.data->vertices[v]);
                hi = glm::max(hi, mesh.data->vertices[v]);
            }
        }
    }
    if (!(lo.x <= hi.x))
    {
        return infinite();
    }
    return transformed(store(lo, hi), m);
}

StoredBox boxInParent(const Object& object);

StoredBox unionBox(const std::vector<Object>& children)
{
    if (children.empty())
    {
        return infinite();
    }
    glm::dvec3 lo(HUGE_VAL);
    glm::dvec3 hi(-HUGE_VAL);
    for (const Object& child : children)
    {
        const StoredBox b = boxInParent(child);
        lo = glm::min(lo, b.low());
        hi = glm::max(hi, b.high());
    }
    const StoredBox result = store(lo, hi);
    return tooLarge(result) ? infinite() : result;
}

/// A plane child of an intersection whose normal lies along an axis bounds that axis on the
/// side of its inside (the other side when it is inverted); returns false for other planes.
bool clipByPlane(const Object& child, bool inverted, glm::dvec3& lo, glm::dvec3& hi)
{
    const Plane* plane = std::get_if<Plane>(&child.shape);
    if (!plane)
    {
        return false;
    }
    const glm::dvec3 n = glm::normalize(child.transform.normal(plane->normal));
    const double distance = glm::dot(n, child.transform.point(plane->normal * plane->distance));
    for (int axis = 0; axis < 3; ++axis)
    {
        const int a = (axis + 1) % 3;
        const int b = (axis + 2) % 3;
        if (std::abs(n[a]) >= axisTolerance || std::abs(n[b]) >= axisTolerance)
        {
            continue;
        }
        const double at = distance / n[axis];
        // inside: n·p ≤ d, so p[axis] ≤ at when n points up the axis, ≥ at when down
        if ((n[axis] > 0.0) != inverted)
        {
            hi[axis] = std::min(hi[axis], at);
        }
        else
        {
            lo[axis] = std::max(lo[axis], at);
        }
    }
    return true;
}

/// POV-Ray makes a difference an intersection with the subtracted objects inverted, and an
/// intersection's box is the overlap of its children's boxes, inverted children left out.
StoredBox intersectionBox(const std::vector<Object>& children, bool difference)
{
    glm::dvec3 lo(-2.0 * infiniteBound);
    glm::dvec3 hi(2.0 * infiniteBound);
    for (std::size_t i = 0; i < children.size(); ++i)
    {
        const Object& child = children[i];
        // `inverse` does not invert a triangle, so its box always counts.
        const bool inverted = !std::holds_alternative<Triangle>(child.shape) &&
                              child.inverse != (difference && i > 0);
        if (clipByPlane(child, inverted, lo, hi) || inverted)
        {
            continue;
        }
        const StoredBox b = boxInParent(child);
        lo = glm::max(lo, b.low());
        hi = glm::min(hi, b.high());
    }
    if (lo.x > hi.x || lo.y > hi.y || lo.z > hi.z)
    {
        return infinite(); // empty: POV-Ray keeps the infinite box it started with
    }
    const StoredBox result = store(lo, hi);
    return tooLarge(result) ? infinite() : result;
}

/// A CSG is bounded from its children, then its own transform moves that box as a box.
StoredBox csgBox(const Csg& csg, const Transform& transform)
{
    static const std::vector<Object> none;
    const std::vector<Object>& children = csg.children ? *csg.children : none;
    const StoredBox b = csg.kind == CsgKind::Union || csg.kind == CsgKind::Merge
                            ? unionBox(children)
                            : intersectionBox(children, csg.kind == CsgKind::Difference);
    return transform.isIdentity() ? b : transformed(b, transform.matrix);
}

/// The glyphs' control boxes from z = 0 to the thickness; nothing readable is infinite.
StoredBox textBox(const Text& text, const glm::dmat4& m)
{
    TextLayout layout;
    std::string error;
    if (!layoutText(text, 1, layout, error) || layout.empty)
    {
        return infinite();
    }
    Box box;
    box.corner1 = glm::dvec3(layout.min, 0.0);
    box.corner2 = glm::dvec3(layout.max, text.thickness);
    return boxBox(box, m);
}

StoredBox shapeBox(const Object& object);

/// A prism's box: its curves' extent in x and z (as a lathe's), h1 to h2 in y; a conic one
/// scaled by the larger height.
StoredBox prismBox(const Prism& p, const glm::dmat4& m)
{
    bool closed = false;
    glm::dvec2 lo(HUGE_VAL);
    glm::dvec2 hi(-HUGE_VAL);
    for (const std::vector<SplineSegment>& curve : prismCurves(p.spline, p.points, closed))
    {
        glm::dvec2 clo;
        glm::dvec2 chi;
        splineExtent(p.spline, curve, clo, chi);
        lo = glm::min(lo, clo);
        hi = glm::max(hi, chi);
    }
    if (!(lo.x <= hi.x))
    {
        return infinite();
    }
    if (p.conic)
    {
        const double s = std::max(std::abs(p.height1), std::abs(p.height2));
        lo = glm::min(lo * s, glm::dvec2(0.0));
        hi = glm::max(hi * s, glm::dvec2(0.0));
    }
    return transformed(glm::dvec3(lo.x, p.height1, lo.y), glm::dvec3(hi.x, p.height2, hi.y), m);
}

/// A quadric that is an axis-aligned ellipsoid (A, B, C > 0, no cross terms) has its box, as
/// POV-Ray gives it; every other polynomial, the infinite one.
StoredBox polynomialBox(const Polynomial& p, const glm::dmat4& m)
{
    const std::vector<double>& c = p.coefficients;
    if (p.keyword != "quadric" || c.size() != 10 || c[1] != 0.0 || c[2] != 0.0 || c[5] != 0.0)
    {
        return infinite();
    }
    // x² xy xz x y² yz y z² z 1
    const glm::dvec3 squares(c[0], c[4], c[7]);
    const glm::dvec3 linear(c[3], c[6], c[8]);
    if (!(squares.x > 0.0 && squares.y > 0.0 && squares.z > 0.0))
    {
        return infinite();
    }
    const glm::dvec3 centre = -linear / (2.0 * squares);
    const double r = glm::dot(linear * linear, 1.0 / (4.0 * squares)) - c[9];
    if (!(r > 0.0))
    {
        return infinite();
    }
    const glm::dvec3 half = glm::sqrt(r / squares);
    return transformed(centre - half, centre + half, m);
}

/// A container's box under `m`.
StoredBox containerBox(const Container& c, const glm::dmat4& m)
{
    return c.sphere ? transformed(c.center - c.radius, c.center + c.radius, m)
                    : transformed(c.lo, c.hi, m);
}

/// The box of `object` in its parent's space: its shape's, or its bounded_by's, cut to its
/// clipped_by's.
StoredBox boxInParent(const Object& object)
{
    const glm::dmat4& m = object.transform.matrix;
    StoredBox box =
        object.boundedBy ? transformed(unionBox(*object.boundedBy), m) : shapeBox(object);
    if (object.clippedBy && !object.boundedBy)
    {
        // A clipping object's box replaces the shape's where it is the smaller (povray: a
        // sphere clipped by a box takes the box's, even where the sphere ends inside it).
        const auto volume = [](const StoredBox& b) { return b.size.x * b.size.y * b.size.z; };
        for (const Object& clip : *object.clippedBy)
        {
            const StoredBox c = transformed(boxInParent(clip), m);
            if (volume(c) < volume(box))
            {
                box = c;
            }
        }
    }
    return box;
}

/// The box of `object`'s shape alone, in its parent's space.
StoredBox shapeBox(const Object& object)
{
    const glm::dmat4& m = object.transform.matrix;
    return std::visit(
        Overloaded{
            [&](const Sphere& s) { return sphereBox(s, m); },
            [&](const Box& b) { return boxBox(b, m); }, [&](const Plane&) { return infinite(); },
            [&](const Cylinder& c) { return cylinderBox(c.cap, c.base, c.radius, m); },
            [&](const Cone& c) { return coneBox(c, m); },
            [&](const Torus& t) { return torusBox(t, m); },
            [&](const Disc& d) { return discBox(d, m); },
            [&](const Triangle& t) { return triangleBox(t, m); },
            [&](const Text& t) { return textBox(t, m); },
            [&](const Csg& c) { return csgBox(c, object.transform); },
            [&](const Mesh& mesh) { return meshBox(mesh, m); },
            [&](const Polynomial& p) { return polynomialBox(p, m); },
            [&](const Superellipsoid&)
            { return transformed(glm::dvec3(-1.0001), glm::dvec3(1.0001), m); },
            [&](const Prism& p) { return prismBox(p, m); },
            [&](const Polygon& p)
            {
                // The points' box; POV-Ray gives a flat one a thickness of 2e-3.
                glm::dvec3 lo(HUGE_VAL);
                glm::dvec3 hi(-HUGE_VAL);
                for (const glm::dvec3& q : p.points)
                {
                    lo = glm::min(lo, q);
                    hi = glm::max(hi, q);
                }
                for (int a = 0; a < 3 && lo.x <= hi.x; ++a)
                {
                    if (hi[a] == lo[a])
                    {
                        lo[a] -= 1e-3;
                        hi[a] += 1e-3;
                    }
                }
                return lo.x <= hi.x ? transformed(lo, hi, m) : infinite();
            },
            [&](const Sor& sor)
            {
                const std::vector<SorSegment> segments = sorSegments(sor.points);
                if (segments.empty())
                {
                    return infinite();
                }
                const double r = sorMaxRadius(segments);
                return transformed(glm::dvec3(-r, segments.front().y1, -r),
                                   glm::dvec3(r, segments.back().y2, r), m);
            },
            [&](const Lathe& l)
            {
                // POV-Ray: the cylinder of the largest radius over the heights.
                glm::dvec2 lo;
                glm::dvec2 hi;
                splineExtent(l.spline, latheSegments(l.spline, l.points), lo, hi);
                return lo.x <= hi.x ? transformed(glm::dvec3(-hi.x, lo.y, -hi.x),
                                                  glm::dvec3(hi.x, hi.y, hi.x), m)
                                    : infinite();
            },
            [&](const Blob& b)
            {
                glm::dvec3 lo;
                glm::dvec3 hi;
                return blobBounds(b, lo, hi, true) ? transformed(lo, hi, m) : infinite();
            },
            [&](const HeightField& h)
            {
                if (!h.grid)
                {
                    return infinite();
                }
                // POV-Ray's box: the grid, from its lowest point (or the water) to its
                // highest, 0.001 sample units beyond.
                double lo = 0.0;
                double hi = 0.0;
                heightFieldRange(h, lo, hi);
                const double margin = 0.001 / 65536.0;
                return transformed(glm::dvec3(0.0, lo - margin, 0.0),
                                   glm::dvec3(1.0, hi + margin, 1.0), m);
            },
            // POV-Ray's box of an isosurface or a parametric is its container's.
            [&](const Isosurface& iso) { return containerBox(iso.container, m); },
            [&](const JuliaFractal& j)
            {
                // POV-Ray's box: its bounding sphere's, stored, then transformed.
                const double r = juliaBoundRadius(j);
                return transformed(store(glm::dvec3(-r), glm::dvec3(r)), m);
            },
            [&](const Parametric& par) { return containerBox(par.container, m); },
            [&](const SphereSweep& sweep)
            {
                glm::dvec3 lo;
                glm::dvec3 hi;
                return sphereSweepBounds(sweep, lo, hi) ? transformed(lo, hi, m) : infinite();
            },
            [&](const Ovus& v) { return ovusBox(v, m); },
            [&](const UnrenderedShape&) { return infinite(); }},
        object.shape);
}

} // namespace

Bounds worldBounds(const Object& object)
{
    const StoredBox b = boxInParent(object);
    Bounds out;
    for (int i = 0; i < 3; ++i)
    {
        out.min[i] = b.lowerLeft[i];
        // max_extent adds the size to the corner in single precision, as POV-Ray does.
        out.max[i] = single(b.lowerLeft[i] + b.size[i]);
    }
    return out;
}

} // namespace osgPov::scene
