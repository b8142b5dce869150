// SPDX-License-Identifier: MIT
// Ray intersection and inside tests of the typed shapes. Every hit is found in the object's own
// space, the ray mapped there by the inverse transform: the ray's parameter t is the same in
// every space, so hits of CSG children compare directly and a hit point in any space is its
// ray's origin + t * direction there. Each surface's normal goes to world space by its
// object-to-world transform (the inverse transpose) where it is found.
#include "Intersect.h"
#include "SplineInside.h"

#include "HeightFieldShape.h"
#include "JuliaFractal.h"

#include "Overloaded.h"
#include "Ovus.h"
#include "Polynomial.h"
#include "PolynomialShape.h"
#include "SphereSweep.h"
#include "Spline2.h"
#include "TextLayout.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace osgPov::scene
{

namespace
{

/// Hits nearer than this to the ray's origin (world units) are not reported, so that a ray
/// started on a surface leaves it.
constexpr double minDistance = 1e-6;

/// A surface crossing: the ray parameter and the normal (a primitive's own space until
/// collectHits() takes it to world space).
struct RayHit
{
    double t = 0.0;
    glm::dvec3 normal{0.0};
};

/// A ray in some object's space: o + t * d, d not normalised (t is the world distance).
struct LocalRay
{
    glm::dvec3 o{0.0};
    glm::dvec3 d{0.0};

    glm::dvec3 at(double t) const { return o + t * d; }
};

void addHit(std::vector<RayHit>& out, double t, const glm::dvec3& normal)
{
    if (t > minDistance)
    {
        out.push_back({t, normal});
    }
}

void sphereHits(const Sphere& s, const LocalRay& r, std::vector<RayHit>& out)
{
    const glm::dvec3 oc = r.o - s.center;
    double t[2];
    const int n = solveQuadratic(glm::dot(r.d, r.d), 2.0 * glm::dot(r.d, oc),
                                 glm::dot(oc, oc) - s.radius * s.radius, t);
    for (int i = 0; i < n; ++i)
    {
        addHit(out, t[i], glm::normalize(r.at(t[i]) - s.center));
    }
}

void boxHits(const Box& box, const LocalRay& r, std::vector<RayHit>& out)
{
    double tNear = 0.0;
    double tFar = 0.0;
    glm::dvec3 nNear(0.0);
    glm::dvec3 nFar(0.0);
    if (rayBoxSpan(r.o, r.d, glm::min(box.corner1, box.corner2), glm::max(box.corner1, box.corner2),
                   tNear, tFar, &nNear, &nFar))
    {
        addHit(out, tNear, nNear);
        addHit(out, tFar, nFar);
    }
}

void planeHits(const Plane& p, const LocalRay& r, std::vector<RayHit>& out)
{
    const double dn = glm::dot(p.normal, r.d);
    if (dn != 0.0)
    {
        addHit(out, (p.distance - glm::dot(p.normal, r.o)) / dn, p.normal);
    }
}

/// The ray against the end disc of a cylinder or cone: the plane through `center` across
/// `axis`, within `radius`; `normal` is the disc's outward one.
void capHit(const glm::dvec3& center, const glm::dvec3& axis, double radius,
            const glm::dvec3& normal, const LocalRay& r, std::vector<RayHit>& out)
{
    const double dn = glm::dot(axis, r.d);
    if (dn == 0.0 || radius <= 0.0)
    {
        return;
    }
    const double t = glm::dot(axis, center - r.o) / dn;
    const glm::dvec3 q = r.at(t) - center;
    if (glm::dot(q, q) <= radius * radius)
    {
        addHit(out, t, normal);
    }
}

/// Cylinders and cones in one: the radius runs linearly from base to cap.
void coneHits(const glm::dvec3& base, double baseRadius, const glm::dvec3& cap, double capRadius,
              bool open, const LocalRay& r, std::vector<RayHit>& out)
{
    const glm::dvec3 axisVector = cap - base;
    const double length = glm::length(axisVector);
    const glm::dvec3 a = axisVector / length;
    const double k = (capRadius - baseRadius) / length; // radius change per unit of axis
    const glm::dvec3 w = r.o - base;
    const double s0 = glm::dot(w, a);
    const double sd = glm::dot(r.d, a);
    const glm::dvec3 wp = w - s0 * a; // the parts across the axis
    const glm::dvec3 dp = r.d - sd * a;
    // |wp + t dp|² = (baseRadius + k (s0 + t sd))²
    const double rho0 = baseRadius + k * s0;
    double t[2];
    const int n =
        solveQuadratic(glm::dot(dp, dp) - k * k * sd * sd, 2.0 * (glm::dot(dp, wp) - k * sd * rho0),
                       glm::dot(wp, wp) - rho0 * rho0, t);
    for (int i = 0; i < n; ++i)
    {
        const double s = s0 + t[i] * sd;
        const double radiusThere = baseRadius + k * s;
        if (s < 0.0 || s > length || radiusThere < 0.0)
        {
            continue; // outside the ends, or on the mirrored nappe of a cone
        }
        const glm::dvec3 q = wp + t[i] * dp;
        const double ql = glm::length(q);
        if (ql == 0.0)
        {
            continue; // the apex: no normal there
        }
        addHit(out, t[i], glm::normalize(q / ql - k * a));
    }
    if (!open)
    {
        capHit(base, a, baseRadius, -a, r, out);
        capHit(cap, a, capRadius, a, r, out);
    }
}

/// A prism: its walls where the ray's line meets the surface over each curve segment (a
/// vertical wall, or a cone from the origin for `conic_sweep`: either way a line in the
/// curve's plane, so a cubic in the segment's parameter), its two faces where the section's
/// curves hold the point (even-odd), unless `open`.
void prismHits(const Prism& prism, const LocalRay& r, std::vector<RayHit>& out)
{
    const double low = std::min(prism.height1, prism.height2);
    const double high = std::max(prism.height1, prism.height2);
    const glm::dvec3& o = r.o;
    const glm::dvec3& d = r.d;
    // The curve points (u, v) = (x, z) whose wall the line crosses: A u + B v + C = 0.
    const double A = prism.conic ? o.y * d.z - o.z * d.y : d.z;
    const double B = prism.conic ? o.x * d.y - o.y * d.x : -d.x;
    const double C = o.z * d.x - o.x * d.z;
    bool closed = false;
    for (const std::vector<SplineSegment>& curve : prismCurves(prism.spline, prism.points, closed))
    {
        for (const SplineSegment& s : curve)
        {
            const std::vector<double> c{A * s.d.x + B * s.d.y + C, A * s.c.x + B * s.c.y,
                                        A * s.b.x + B * s.b.y, A * s.a.x + B * s.a.y};
            for (const double u : realRootsIn(c, 0.0, 1.0))
            {
                const glm::dvec2 q = s.at(u);
                const glm::dvec2 tangent = s.tangent(u);
                double t = 0.0;
                glm::dvec3 normal(tangent.y, 0.0, -tangent.x);
                if (prism.conic)
                {
                    // o + t d = y (q.x, 1, q.y), y = o.y + t d.y.
                    const double dx = d.x - d.y * q.x;
                    const double dz = d.z - d.y * q.y;
                    t = std::abs(dx) >= std::abs(dz) ? (o.y * q.x - o.x) / dx
                                                     : (o.y * q.y - o.z) / dz;
                    normal.y = tangent.x * q.y - tangent.y * q.x;
                }
                else
                {
                    const double dd = d.x * d.x + d.z * d.z;
                    if (dd == 0.0)
                    {
                        continue;
                    }
                    t = ((q.x - o.x) * d.x + (q.y - o.z) * d.z) / dd;
                }
                const double y = o.y + t * d.y;
                if (y >= low && y <= high && glm::length(normal) > 0.0)
                {
                    // POV-Ray's Bézier walls face the other way (povray's trace() normals).
                    const double side = prism.spline == SplineType::Bezier ? -1.0 : 1.0;
                    addHit(out, t, side * glm::normalize(normal));
                }
            }
        }
    }
    if (prism.open || d.y == 0.0)
    {
        return;
    }
    for (const double h : {low, high})
    {
        const double t = (h - o.y) / d.y;
        const glm::dvec3 x = r.at(t);
        glm::dvec2 q(x.x, x.z);
        if (prism.conic)
        {
            if (h == 0.0)
            {
                continue;
            }
            q /= h;
        }
        if (insidePrismSection(prism, q))
        {
            addHit(out, t, glm::dvec3(0.0, 1.0, 0.0)); // POV-Ray's, on both faces
        }
    }
}

/// A surface of revolution: on each segment x² + z² = r²(y), cubic in y, is cubic in t along
/// the ray; the base and cap discs close it unless `open`.
void sorHits(const Sor& sor, const LocalRay& r, std::vector<RayHit>& out)
{
    const std::vector<SorSegment> segments = sorSegments(sor.points);
    if (segments.empty())
    {
        return;
    }
    const double reach = sorMaxRadius(segments);
    const double p = r.o.y;
    const double q = r.d.y;
    for (const SorSegment& s : segments)
    {
        double t0 = 0.0;
        double t1 = 0.0;
        const double lo = std::min(s.y1, s.y2);
        const double hi = std::max(s.y1, s.y2);
        if (!rayBoxSpan(r.o, r.d, glm::dvec3(-reach, lo, -reach), glm::dvec3(reach, hi, reach), t0,
                        t1))
        {
            continue;
        }
        // x(t)² + z(t)² − r²(p + q t), by powers of t.
        const std::vector<double> c{r.o.x * r.o.x + r.o.z * r.o.z - s.radiusSquared(p),
                                    2.0 * (r.o.x * r.d.x + r.o.z * r.d.z) - q * s.slopeOfSquare(p),
                                    r.d.x * r.d.x + r.d.z * r.d.z - q * q * (3.0 * s.a * p + s.b),
                                    -s.a * q * q * q};
        for (const double t : realRootsIn(c, t0, t1))
        {
            const glm::dvec3 x = r.at(t);
            addHit(out, t, glm::normalize(glm::dvec3(2.0 * x.x, -s.slopeOfSquare(x.y), 2.0 * x.z)));
        }
    }
    if (sor.open || q == 0.0)
    {
        return;
    }
    // The base disc at the first segment's bottom, the cap at the last one's top.
    const auto disc = [&](double y, double radiusSquared, double facing)
    {
        const double t = (y - p) / q;
        const glm::dvec3 x = r.at(t);
        if (x.x * x.x + x.z * x.z <= radiusSquared)
        {
            addHit(out, t, glm::dvec3(0.0, facing, 0.0));
        }
    };
    disc(segments.front().y1, segments.front().radiusSquared(segments.front().y1), -1.0);
    disc(segments.back().y2, segments.back().radiusSquared(segments.back().y2), 1.0);
}

/// A lathe: each spline segment's surface of revolution. A linear segment is a cone frustum
/// (or a flat ring), hit exactly; a curved one is found on 256 frusta along it, then Newton's
/// method on the curve itself (radius² and height along the ray against r(t)² and y(t)) takes
/// the hit onto it. The normal is POV-Ray's, from the curve's tangent: (y', −r') in (radius,
/// height), which faces outwards of the region the curve bounds when it runs anticlockwise.
void latheHits(const Lathe& lathe, const LocalRay& r, std::vector<RayHit>& out)
{
    const int pieces = lathe.spline == SplineType::Linear ? 1 : 256;
    std::vector<RayHit> found;
    for (const SplineSegment& segment : latheSegments(lathe.spline, lathe.points))
    {
        glm::dvec2 a = segment.at(0.0);
        for (int k = 1; k <= pieces; ++k)
        {
            const double t0 = static_cast<double>(k - 1) / pieces;
            const double t1 = static_cast<double>(k) / pieces;
            const glm::dvec2 b = segment.at(t1);
            found.clear();
            if (a.y != b.y)
            {
                coneHits({0.0, a.y, 0.0}, std::abs(a.x), {0.0, b.y, 0.0}, std::abs(b.x), true, r,
                         found);
            }
            else if (r.d.y != 0.0)
            {
                // A flat ring between the two radii.
                const double t = (a.y - r.o.y) / r.d.y;
                const glm::dvec3 p = r.at(t);
                const double rho = std::sqrt(p.x * p.x + p.z * p.z);
                if (rho >= std::min(std::abs(a.x), std::abs(b.x)) &&
                    rho <= std::max(std::abs(a.x), std::abs(b.x)))
                {
                    addHit(found, t, {0.0, 1.0, 0.0});
                }
            }
            for (RayHit hit : found)
            {
                // Where along the piece, then onto the curve.
                const glm::dvec3 p = r.at(hit.t);
                const double rho = std::sqrt(p.x * p.x + p.z * p.z);
                double u = a.y != b.y ? (p.y - a.y) / (b.y - a.y)
                                      : (rho - std::abs(a.x)) / (std::abs(b.x) - std::abs(a.x));
                double t = t0 + std::clamp(std::isfinite(u) ? u : 0.0, 0.0, 1.0) * (t1 - t0);
                double s = hit.t;
                for (int i = 0; i < 4 && pieces > 1; ++i)
                {
                    const glm::dvec3 q = r.at(s);
                    const glm::dvec2 c = segment.at(t);
                    const glm::dvec2 dc = segment.tangent(t);
                    const double f1 = q.x * q.x + q.z * q.z - c.x * c.x;
                    const double f2 = q.y - c.y;
                    const double a11 = 2.0 * (q.x * r.d.x + q.z * r.d.z);
                    const double a12 = -2.0 * c.x * dc.x;
                    const double a21 = r.d.y;
                    const double a22 = -dc.y;
                    const double det = a11 * a22 - a12 * a21;
                    if (det == 0.0)
                    {
                        break;
                    }
                    s -= (f1 * a22 - f2 * a12) / det;
                    t -= (a11 * f2 - a21 * f1) / det;
                }
                const glm::dvec3 q = r.at(s);
                const double radius = std::sqrt(q.x * q.x + q.z * q.z);
                const glm::dvec2 dc = segment.tangent(std::clamp(t, 0.0, 1.0));
                const glm::dvec2 n = glm::dvec2(dc.y, -dc.x);
                if (radius == 0.0 || n == glm::dvec2(0.0))
                {
                    continue; // on the axis, or a curve that stops: no normal
                }
                addHit(out, s,
                       glm::normalize(glm::dvec3(q.x / radius * n.x, n.y, q.z / radius * n.x)));
            }
            a = b;
        }
    }
}

void torusHits(const Torus& torus, const LocalRay& r, std::vector<RayHit>& out)
{
    for (double t : torusCrossings(torus.major, torus.minor, r.o, r.d))
    {
        const glm::dvec3 x = r.at(t);
        const glm::dvec3 radial(x.x, 0.0, x.z);
        const double rl = glm::length(radial);
        const glm::dvec3 centre = rl > 0.0 ? radial * (torus.major / rl) : glm::dvec3(0.0);
        addHit(out, t, glm::normalize(x - centre));
    }
}

void discHits(const Disc& disc, const LocalRay& r, std::vector<RayHit>& out)
{
    const double dn = glm::dot(disc.normal, r.d);
    if (dn == 0.0)
    {
        return;
    }
    const double t = glm::dot(disc.normal, disc.center - r.o) / dn;
    const glm::dvec3 q = r.at(t) - disc.center;
    const double q2 = glm::dot(q, q);
    if (q2 <= disc.radius * disc.radius && q2 >= disc.holeRadius * disc.holeRadius)
    {
        addHit(out, t, disc.normal);
    }
}

/// Whether a smooth triangle's three normals lie on one side of its plane, `normal` being
/// POV-Ray's geometric one; POV-Ray drops a triangle where they do not.
bool normalsAgree(const std::array<glm::dvec3, 3>& normals, const glm::dvec3& normal)
{
    int above = 0;
    int below = 0;
    for (const glm::dvec3& n : normals)
    {
        const double d = glm::dot(n, normal);
        above += d > 0.0;
        below += d < 0.0;
    }
    return above == 3 || below == 3;
}

/// A triangle's hit, its normal in world space (`toWorld`: the triangle's object-to-world
/// transform). POV-Ray moves a triangle's points and its normals (each made unit length)
/// into place and works there: its normal is e2 × e1 of the moved points, a smooth one's the
/// blend of the moved normals, and a smooth one whose moved normals disagree is dropped.
void triangleHits(const Triangle& tri, const LocalRay& r, const Transform& toWorld,
                  std::vector<RayHit>& out)
{
    const glm::dvec3 e1 = tri.points[1] - tri.points[0];
    const glm::dvec3 e2 = tri.points[2] - tri.points[0];
    const glm::dvec3 pv = glm::cross(r.d, e2);
    const double det = glm::dot(e1, pv);
    if (det == 0.0)
    {
        return;
    }
    const glm::dvec3 tv = r.o - tri.points[0];
    const double u = glm::dot(tv, pv) / det;
    if (u < 0.0 || u > 1.0)
    {
        return;
    }
    const glm::dvec3 qv = glm::cross(tv, e1);
    const double v = glm::dot(r.d, qv) / det;
    if (v < 0.0 || u + v > 1.0)
    {
        return;
    }
    const double t = glm::dot(e2, qv) / det;
    const glm::dvec3 p0 = toWorld.point(tri.points[0]);
    const glm::dvec3 normal = glm::normalize(
        glm::cross(toWorld.point(tri.points[2]) - p0, toWorld.point(tri.points[1]) - p0));
    if (!tri.smooth)
    {
        addHit(out, t, normal);
        return;
    }
    std::array<glm::dvec3, 3> normals;
    for (std::size_t i = 0; i < 3; ++i)
    {
        normals[i] = glm::normalize(toWorld.normal(tri.normals[i]));
    }
    if (!normalsAgree(normals, normal))
    {
        return;
    }
    const glm::dvec3 n = (1.0 - u - v) * normals[0] + u * normals[1] + v * normals[2];
    addHit(out, t, glm::dot(n, n) > 0.0 ? glm::normalize(n) : normal);
}

/// A face of a mesh as a triangle, in the mesh's space.
Triangle meshFace(const MeshData& mesh, const MeshTriangle& face)
{
    Triangle tri;
    tri.smooth = face.smooth;
    for (std::size_t k = 0; k < 3; ++k)
    {
        tri.points[k] = mesh.vertices[face.vertices[k]];
        if (face.smooth)
        {
            tri.normals[k] = mesh.normals[face.normals[k]];
        }
    }
    return tri;
}

/// Every face of a mesh is tested: no hierarchy of boxes yet, as the queries are few.
void meshHits(const Mesh& mesh, const LocalRay& r, const Transform& toWorld,
              std::vector<RayHit>& out)
{
    if (!mesh.data)
    {
        return;
    }
    for (const MeshTriangle& face : mesh.data->triangles)
    {
        const Triangle tri = meshFace(*mesh.data, face);
        if (!isDegenerate(tri))
        {
            triangleHits(tri, r, toWorld, out);
        }
    }
}

/// POV-Ray's inside test of a mesh with an inside_vector: a point is inside when a ray from
/// it along that vector crosses the surface an odd number of times.
bool insideMesh(const Mesh& mesh, const glm::dvec3& p)
{
    if (!mesh.data || !mesh.data->insideVector)
    {
        return false;
    }
    std::vector<RayHit> hits;
    meshHits(mesh, LocalRay{p, *mesh.data->insideVector}, Transform{}, hits);
    return hits.size() % 2 == 1;
}

/// A light source inside a CSG: POV-Ray's queries pass through it and find no inside.
bool isLightSource(const Object& object)
{
    const UnrenderedShape* u = std::get_if<UnrenderedShape>(&object.shape);
    return u && u->item && u->item->keyword == "light_source";
}

/// The parts POV-Ray gives no inside, inverted or not: triangles and light sources.
bool isPatch(const Object& object)
{
    const Mesh* mesh = std::get_if<Mesh>(&object.shape);
    return std::holds_alternative<Triangle>(object.shape) || isLightSource(object) ||
           (mesh && !(mesh->data && mesh->data->insideVector));
}

bool insideFlipped(const Object& object, const glm::dvec3& point, bool flip);

CsgRule csgRule(CsgKind kind, bool inverted)
{
    using Keep = CsgRule::Keep;
    switch (kind)
    {
    case CsgKind::Union:
        return inverted ? CsgRule{Keep::InsideOthers, true, true}
                        : CsgRule{Keep::All, false, false};
    case CsgKind::Merge:
        return inverted ? CsgRule{Keep::InsideOthers, true, true}
                        : CsgRule{Keep::OutsideOthers, false, false};
    case CsgKind::Intersection:
        return inverted ? CsgRule{Keep::OutsideOthers, true, true}
                        : CsgRule{Keep::InsideOthers, false, false};
    case CsgKind::Difference:
        break;
    }
    return inverted ? CsgRule{Keep::OutsideOthers, true, false}
                    : CsgRule{Keep::InsideOthers, false, true};
}

void collectHits(const Object& object, const LocalRay& outer, const Transform& parentToWorld,
                 bool flip, std::vector<RayHit>& out);

/// The surfaces of a CSG: each child's hits, kept where the operation leaves them exposed.
void csgHits(const Csg& csg, bool inverted, const LocalRay& r, const Transform& toWorld,
             std::vector<RayHit>& out)
{
    if (!csg.children)
    {
        return;
    }
    const std::vector<Object>& children = *csg.children;
    const CsgRule rule = csgRule(csg.kind, inverted);
    auto flipOf = [&](std::size_t i) { return i == 0 ? rule.flipFirst : rule.flipRest; };
    std::vector<RayHit> hits;
    for (std::size_t i = 0; i < children.size(); ++i)
    {
        hits.clear();
        collectHits(children[i], r, toWorld, flipOf(i), hits);
        for (const RayHit& h : hits)
        {
            bool keep = true;
            const glm::dvec3 p = r.at(h.t);
            for (std::size_t j = 0; keep && j < children.size(); ++j)
            {
                if (j == i || rule.keep == CsgRule::Keep::All)
                {
                    continue;
                }
                const bool in = insideFlipped(children[j], p, flipOf(j));
                keep = rule.keep == CsgRule::Keep::InsideOthers ? in : !in;
            }
            if (keep)
            {
                out.push_back(h);
            }
        }
    }
}

/// POV-Ray's rays end at this distance (its MAX_DISTANCE): no polynomial root beyond it.
constexpr double maxPolynomialDistance = 1e7;

void polynomialHits(const Polynomial& polynomial, const LocalRay& r, std::vector<RayHit>& out)
{
    // Along the unit direction from the point nearest the origin, as the torus: the
    // coefficients stay small wherever the ray starts.
    const double scale = glm::length(r.d);
    const glm::dvec3 d = r.d / scale;
    const double tc = -glm::dot(r.o, d);
    const glm::dvec3 p = r.o + tc * d;
    const std::vector<double> c = alongRay(polynomial, p, d);
    const double reach = maxPolynomialDistance * scale;
    for (double u : realRootsIn(c, -tc, reach))
    {
        const glm::dvec3 n = gradient(polynomial, p + u * d);
        addHit(out, (tc + u) / scale, glm::length(n) > 0.0 ? n : -d);
    }
}

template <class Function>
void signChangeHits(const Function& f, double t0, double t1, const LocalRay& r,
                    std::vector<RayHit>& out, double h = 1e-6);

/// The hits of an implicit surface f = 0 (negative inside) with no closed form: f sampled along
/// the part of the ray inside the box lo..hi, each sign change refined by bisection; the
/// normal from central differences.
template <class Function>
void implicitHits(const Function& f, const glm::dvec3& boxLo, const glm::dvec3& boxHi,
                  const LocalRay& r, std::vector<RayHit>& out)
{
    double t0 = 0.0;
    double t1 = 0.0;
    if (rayBoxSpan(r.o, r.d, boxLo - 1e-9, boxHi + 1e-9, t0, t1) && std::max(t0, 0.0) < t1)
    {
        signChangeHits(f, std::max(t0, 0.0), t1, r, out);
    }
}

/// The sign changes of f (negative inside) along the ray from t0 to t1, found by sampling and
/// refined by bisection; the normal from central differences of step `h`.
template <class Function>
void signChangeHits(const Function& f, double t0, double t1, const LocalRay& r,
                    std::vector<RayHit>& out, double h)
{
    constexpr int steps = 512;
    const auto along = [&](double t) { return f(r.at(t)); };
    double ta = t0;
    double fa = along(ta);
    for (int s = 1; s <= steps; ++s)
    {
        const double tb = t0 + (t1 - t0) * s / steps;
        const double fb = along(tb);
        if ((fa < 0.0) != (fb < 0.0))
        {
            const double t = bisectSignChange(along, ta, tb, fa < 0.0);
            const glm::dvec3 p = r.at(t);
            glm::dvec3 n(0.0);
            for (int a = 0; a < 3; ++a)
            {
                glm::dvec3 step(0.0);
                step[a] = h;
                n[a] = f(p + step) - f(p - step);
            }
            addHit(out, t, glm::length(n) > 0.0 ? n : -r.d);
        }
        ta = tb;
        fa = fb;
    }
}

/// A polygon is hit where the ray meets its plane inside an odd number of its loops; its
/// normal is the plane's whichever side is hit, as a plane's.
void polygonHits(const Polygon& polygon, const LocalRay& r, std::vector<RayHit>& out)
{
    PolygonPlane plane;
    if (!polygonPlane(polygon, plane))
    {
        return;
    }
    const double along = glm::dot(r.d, plane.normal);
    if (along == 0.0)
    {
        return;
    }
    const double t = glm::dot(plane.origin - r.o, plane.normal) / along;
    const glm::dvec3 q = r.at(t) - plane.origin;
    const glm::dvec2 p(glm::dot(q, plane.u), glm::dot(q, plane.v));
    bool in = false;
    for (const std::vector<glm::dvec2>& loop : plane.loops)
    {
        in = in != containsPoint(loop, p); // even-odd over all loops
    }
    if (in)
    {
        addHit(out, t, plane.normal);
    }
}

void blobHits(const Blob& blob, const LocalRay& r, std::vector<RayHit>& out)
{
    glm::dvec3 lo;
    glm::dvec3 hi;
    if (blobBounds(blob, lo, hi))
    {
        implicitHits([&](const glm::dvec3& p) { return evaluate(blob, p); }, lo, hi, r, out);
    }
}

/// Where the ray is inside an isosurface's container: from t0 to t1, with the container's
/// normals there; false when it misses.
bool containerSpan(const Isosurface& iso, const LocalRay& r, double& t0, double& t1, glm::dvec3& n0,
                   glm::dvec3& n1)
{
    const Container& c = iso.container;
    if (c.sphere)
    {
        const glm::dvec3 oc = r.o - c.center;
        double t[2];
        if (solveQuadratic(glm::dot(r.d, r.d), 2.0 * glm::dot(r.d, oc),
                           glm::dot(oc, oc) - c.radius * c.radius, t) < 2)
        {
            return false;
        }
        t0 = std::min(t[0], t[1]);
        t1 = std::max(t[0], t[1]);
        n0 = r.at(t0) - c.center;
        n1 = r.at(t1) - c.center;
        return true;
    }
    return rayBoxSpan(r.o, r.d, c.lo, c.hi, t0, t1, &n0, &n1) && t0 < t1;
}

/// An isosurface: the sign changes of F − threshold inside its container, and, unless `open`,
/// the container's surface where F is below the threshold (as POV-Ray's closed isosurface).
void isosurfaceHits(const Isosurface& iso, const LocalRay& r, std::vector<RayHit>& out)
{
    double t0 = 0.0;
    double t1 = 0.0;
    glm::dvec3 n0(0.0);
    glm::dvec3 n1(0.0);
    if (!iso.function || !containerSpan(iso, r, t0, t1, n0, n1) || t1 <= 0.0)
    {
        return;
    }
    const auto f = [&](const glm::dvec3& p) { return iso.function->at(p) - iso.threshold; };
    if (!iso.open)
    {
        if (t0 > 0.0 && f(r.at(t0)) < 0.0)
        {
            addHit(out, t0, n0);
        }
        if (f(r.at(t1)) < 0.0)
        {
            addHit(out, t1, n1);
        }
    }
    signChangeHits(f, std::max(t0, 0.0), t1, r, out, iso.accuracy);
}

/// Whether the ray meets the box lo..hi at some t ≥ 0.
bool meetsBox(const glm::dvec3& lo, const glm::dvec3& hi, const LocalRay& r)
{
    double t0 = 0.0;
    double t1 = 0.0;
    return rayBoxSpan(r.o, r.d, lo, hi, t0, t1) && t1 >= 0.0;
}

/// All hits of `object` along `outer` (a ray in its parent's space), normals in world space
/// (`parentToWorld` takes the parent's space there); `flip`: the object is inverted by the
/// CSG above it.
void collectHits(const Object& object, const LocalRay& outer, const Transform& parentToWorld,
                 bool flip, std::vector<RayHit>& out)
{
    // POV-Ray skips a CSG whose bounding box the ray misses. That matters where the box does
    // not hold all of its surface: an intersection with a union that has inverted members.
    if (std::holds_alternative<Csg>(object.shape))
    {
        const Bounds b = worldBounds(object);
        if (!meetsBox(b.min, b.max, outer))
        {
            return;
        }
    }
    const bool inverted = object.inverse != flip;
    Transform toWorld = object.transform;
    toWorld.append(parentToWorld);
    const glm::dmat4& inv = object.transform.inverse;
    const LocalRay r{glm::dvec3(inv * glm::dvec4(outer.o, 1.0)),
                     glm::dvec3(inv * glm::dvec4(outer.d, 0.0))};
    const std::size_t first = out.size();
    bool inWorld = false; // normals already in world space (and flipped as they should be)
    std::visit(Overloaded{[&](const Sphere& s) { sphereHits(s, r, out); },
                          [&](const Box& b) { boxHits(b, r, out); },
                          [&](const Plane& p) { planeHits(p, r, out); },
                          [&](const Cylinder& c)
                          { coneHits(c.base, c.radius, c.cap, c.radius, c.open, r, out); },
                          [&](const Cone& c)
                          { coneHits(c.base, c.baseRadius, c.cap, c.capRadius, c.open, r, out); },
                          [&](const Torus& t) { torusHits(t, r, out); },
                          [&](const Disc& d) { discHits(d, r, out); },
                          [&](const Triangle& t)
                          {
                              // `inverse` changes nothing on a triangle.
                              if (!isDegenerate(t))
                              {
                                  triangleHits(t, r, toWorld, out);
                              }
                              inWorld = true;
                          },
                          [&](const Csg& c)
                          {
                              csgHits(c, inverted, r, toWorld, out);
                              inWorld = true;
                          },
                          [&](const Text&) {},
                          [&](const Polynomial& p) { polynomialHits(p, r, out); },
                          [&](const Superellipsoid& e)
                          {
                              implicitHits([&](const glm::dvec3& p) { return evaluate(e, p); },
                                           glm::dvec3(-1.0), glm::dvec3(1.0), r, out);
                          },
                          [&](const Blob& b) { blobHits(b, r, out); },
                          [&](const Isosurface& i) { isosurfaceHits(i, r, out); },
                          [&](const HeightField& h)
                          {
                              for (const HeightFieldHit& hit : heightFieldHits(h, r.o, r.d))
                              {
                                  addHit(out, hit.t, hit.normal);
                              }
                          },
                          [&](const JuliaFractal& j)
                          {
                              for (const JuliaHit& hit : juliaHits(j, r.o, r.d))
                              {
                                  addHit(out, hit.t, hit.normal);
                              }
                          },
                          [&](const Lathe& l) { latheHits(l, r, out); },
                          [&](const Parametric&) {},
                          [&](const SphereSweep& s)
                          {
                              for (const SweepHit& hit : sphereSweepHits(s, r.o, r.d))
                              {
                                  addHit(out, hit.t, hit.normal);
                              }
                          },
                          [&](const Ovus& v)
                          {
                              for (const OvusHit& hit : ovusHits(v, r.o, r.d))
                              {
                                  addHit(out, hit.t, hit.normal);
                              }
                          },
                          [&](const Prism& p) { prismHits(p, r, out); },
                          [&](const Sor& s) { sorHits(s, r, out); },
                          [&](const Polygon& p) { polygonHits(p, r, out); },
                          [&](const Mesh& m)
                          {
                              // A mesh's normals are its faces', inverted or not.
                              meshHits(m, r, toWorld, out);
                              inWorld = true;
                          },
                          [&](const UnrenderedShape&) {}},
               object.shape);
    if (object.clippedBy)
    {
        // A clipped surface keeps its hits inside the clipping objects only.
        const auto end =
            std::remove_if(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(),
                           [&](const RayHit& h) { return !insideClip(object, r.at(h.t)); });
        out.erase(end, out.end());
    }
    if (inWorld)
    {
        return;
    }
    for (std::size_t i = first; i < out.size(); ++i)
    {
        // An inverted solid's normals point into it.
        const glm::dvec3 n = glm::normalize(toWorld.normal(out[i].normal));
        out[i].normal = inverted ? -n : n;
    }
}

bool insideCone(const glm::dvec3& base, double baseRadius, const glm::dvec3& cap, double capRadius,
                const glm::dvec3& p)
{
    const glm::dvec3 axisVector = cap - base;
    const double length = glm::length(axisVector);
    const glm::dvec3 a = axisVector / length;
    const glm::dvec3 w = p - base;
    const double s = glm::dot(w, a);
    if (!(s > 0.0 && s < length))
    {
        return false;
    }
    const glm::dvec3 q = w - s * a;
    const double radius = baseRadius + (capRadius - baseRadius) * s / length;
    return glm::dot(q, q) < radius * radius;
}

/// The inside test of a primitive in its own space, before any inversion.
bool insidePrimitive(const Shape& shape, const glm::dvec3& p)
{
    return std::visit(
        Overloaded{
            [&](const Sphere& s)
            {
                const glm::dvec3 q = p - s.center;
                return glm::dot(q, q) < s.radius * s.radius;
            },
            [&](const Box& b)
            {
                // On the faces counts as inside, as POV-Ray's test has it.
                const glm::dvec3 lo = glm::min(b.corner1, b.corner2);
                const glm::dvec3 hi = glm::max(b.corner1, b.corner2);
                return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z &&
                       p.z <= hi.z;
            },
            [&](const Plane& pl) { return glm::dot(pl.normal, p) <= pl.distance; },
            [&](const Cylinder& c) { return insideCone(c.base, c.radius, c.cap, c.radius, p); },
            [&](const Cone& c) { return insideCone(c.base, c.baseRadius, c.cap, c.capRadius, p); },
            [&](const Torus& t)
            {
                const double radial = std::sqrt(p.x * p.x + p.z * p.z) - t.major;
                return radial * radial + p.y * p.y <= t.minor * t.minor;
            },
            [&](const Disc& d)
            {
                // POV-Ray's disc is inside like a plane: behind its normal, strictly.
                return glm::dot(d.normal, p - d.center) < 0.0;
            },
            [&](const Triangle&) { return false; }, [&](const Csg&) { return false; },
            [&](const Text&) { return false; }, [&](const Mesh& m) { return insideMesh(m, p); },
            [&](const Polynomial& poly) { return evaluate(poly, p) < 0.0; },
            [&](const Superellipsoid& e) { return evaluate(e, p) < 0.0; },
            // At the threshold counts as inside (povray: a field of exactly the threshold).
            [&](const Blob& b) { return evaluate(b, p) < 1e-6; },
            [&](const Lathe& l) { return insideLathe(l, p); },
            [&](const Prism& pr) { return insidePrism(pr, p); },
            [&](const Sor& s) { return insideSor(s, p); }, [&](const Polygon&) { return false; },
            [&](const Isosurface& iso) {
                return iso.container.contains(p) && iso.function &&
                       iso.function->at(p) <= iso.threshold;
            },
            [&](const HeightField& h) { return insideHeightField(h, p); },
            [&](const JuliaFractal& j) { return insideJulia(j, p); },
            // A parametric is a surface: POV-Ray gives it no inside.
            [&](const Parametric&) { return false; },
            [&](const SphereSweep& s) { return insideSphereSweep(s, p); },
            [&](const Ovus& v) { return insideOvus(v, p); },
            [&](const UnrenderedShape&) { return false; }},
        shape);
}

/// POV-Ray's inside test of `object`, inverted once more when `flip` (by a CSG above it).
/// `inverse` leaves a triangle without an inside; a CSG pushes its inversion down to its
/// children (see CsgRule).
bool insideFlipped(const Object& object, const glm::dvec3& point, bool flip)
{
    if (isPatch(object))
    {
        return false;
    }
    const bool inverted = object.inverse != flip;
    const glm::dvec3 p(object.transform.inverse * glm::dvec4(point, 1.0));
    if (!insideClip(object, p))
    {
        return false; // POV-Ray tests the clipping objects first, before any inversion
    }
    const Csg* csg = std::get_if<Csg>(&object.shape);
    if (!csg)
    {
        return insidePrimitive(object.shape, p) != inverted;
    }
    static const std::vector<Object> none;
    const std::vector<Object>& children = csg->children ? *csg->children : none;
    const CsgRule rule = csgRule(csg->kind, inverted);
    // A union (merge) is inside any child, an intersection inside all; as rules go,
    // OutsideOthers is a merge and All a union.
    const bool any = rule.keep != CsgRule::Keep::InsideOthers;
    for (std::size_t i = 0; i < children.size(); ++i)
    {
        const bool in = insideFlipped(children[i], p, i == 0 ? rule.flipFirst : rule.flipRest);
        if (in == any)
        {
            return any;
        }
    }
    return !any;
}

template <class Predicate> const Object* findPart(const Object& object, Predicate is)
{
    if (is(object))
    {
        return &object;
    }
    if (const Csg* csg = std::get_if<Csg>(&object.shape); csg && csg->children)
    {
        for (const Object& child : *csg->children)
        {
            if (const Object* found = findPart(child, is))
            {
                return found;
            }
        }
    }
    return nullptr;
}

} // namespace

const Object* unsupportedPart(const Object& object, Query query)
{
    const Object* clipPart = nullptr;
    const Object* part =
        findPart(object,
                 [&](const Object& o)
                 {
                     // Text has its bounds, not its inside or rays yet; a parametric has
                     // no inside and no rays yet, the spline shapes have both.
                     const bool spline = std::holds_alternative<Parametric>(o.shape);
                     const bool untyped =
                         std::holds_alternative<UnrenderedShape>(o.shape) ||
                         (std::holds_alternative<Text>(o.shape) && query != Query::Bounds) ||
                         (spline && query == Query::Trace);
                     if (untyped && !isLightSource(o))
                     {
                         return true;
                     }
                     if (!o.clippedBy)
                     {
                         return false;
                     }
                     for (const Object& clip : *o.clippedBy)
                     {
                         clipPart = unsupportedPart(clip, query);
                         if (clipPart)
                         {
                             return true;
                         }
                     }
                     return false;
                 });
    return clipPart ? clipPart : part;
}

const Object* patchPart(const Object& object)
{
    return findPart(object, [](const Object& o) { return isPatch(o); });
}

std::optional<Hit> intersect(const Object& object, const Ray& ray)
{
    const double length = glm::length(ray.direction);
    if (!(length > 0.0) || !std::isfinite(length))
    {
        return std::nullopt;
    }
    const LocalRay r{ray.origin, ray.direction / length};
    std::vector<RayHit> hits;
    collectHits(object, r, Transform{}, false, hits);
    const auto nearest = std::min_element(
        hits.begin(), hits.end(), [](const RayHit& a, const RayHit& b) { return a.t < b.t; });
    if (nearest == hits.end())
    {
        return std::nullopt;
    }
    return Hit{nearest->t, r.at(nearest->t), nearest->normal};
}

CsgRule csgRuleFor(CsgKind kind, bool inverted)
{
    return csgRule(kind, inverted);
}

bool insideInverted(const Object& object, const glm::dvec3& point, bool flip)
{
    return insideFlipped(object, point, flip);
}

bool insideClip(const Object& object, const glm::dvec3& p)
{
    if (!object.clippedBy)
    {
        return true;
    }
    return std::all_of(object.clippedBy->begin(), object.clippedBy->end(),
                       [&](const Object& clip) { return inside(clip, p); });
}

bool inside(const Object& object, const glm::dvec3& point)
{
    return insideFlipped(object, point, false);
}

bool isDegenerate(const Triangle& triangle)
{
    const glm::dvec3 normal = glm::cross(triangle.points[2] - triangle.points[0],
                                         triangle.points[1] - triangle.points[0]);
    if (!(glm::length(normal) > 1e-10))
    {
        return true; // no area
    }
    return triangle.smooth && !normalsAgree(triangle.normals, normal);
}

} // namespace osgPov::scene
