// SPDX-License-Identifier: MIT
#include "SplineMesh.h"

#include "TextMesh.h"
#include "scene/Ovus.h"
#include "scene/PolynomialShape.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace osgPov::builder
{

namespace
{

/// A point of a profile and its normal in the profile's plane.
struct ProfilePoint
{
    glm::dvec2 p;
    glm::dvec2 n;
};

/// The profile's samples, one run per spline segment (the runs share their end points, not
/// their normals).
std::vector<std::vector<ProfilePoint>>
sampleProfile(scene::SplineType type, const std::vector<scene::SplineSegment>& segments,
              int samples)
{
    std::vector<std::vector<ProfilePoint>> runs;
    const int steps = type == scene::SplineType::Linear ? 1 : std::max(1, samples);
    for (std::size_t k = 0; k < segments.size(); ++k)
    {
        const scene::SplineSegment& s = segments[k];
        std::vector<ProfilePoint> run;
        for (int j = 0; j <= steps; ++j)
        {
            const double t = double(j) / steps;
            glm::dvec2 tangent = s.tangent(t);
            if (!(glm::length(tangent) > 0.0))
            {
                // A cusp: the chord to the nearest sample.
                tangent = s.at(std::min(1.0, t + 1e-3)) - s.at(std::max(0.0, t - 1e-3));
            }
            const double length = glm::length(tangent);
            const glm::dvec2 n =
                length > 0.0 ? glm::dvec2(tangent.y, -tangent.x) / length : glm::dvec2(1.0, 0.0);
            // Where one segment ends the next begins, to the bit, so that the runs weld.
            const bool joint = j == steps && k + 1 < segments.size();
            run.push_back({joint ? segments[k + 1].at(0.0) : s.at(t), n});
        }
        runs.push_back(std::move(run));
    }
    return runs;
}

/// The curve ends where it starts, up to the rounding of its polynomials.
bool closes(const glm::dvec2& start, const glm::dvec2& end)
{
    return glm::length(end - start) <= 1e-9 * std::max(1.0, glm::length(start));
}

/// Adds the triangle unless two of its corners coincide (an apex, a point on the axis).
void addUnlessCollapsed(TriangleMesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c)
{
    const auto& p = mesh.positions;
    if (p[a] != p[b] && p[b] != p[c] && p[a] != p[c])
    {
        mesh.triangles.push_back({a, b, c});
    }
}

/// The profile runs turned about y in `around` steps, into `mesh`.
void revolve(const std::vector<std::vector<ProfilePoint>>& runs, int around, TriangleMesh& mesh)
{
    for (const std::vector<ProfilePoint>& run : runs)
    {
        const auto first = static_cast<std::uint32_t>(mesh.positions.size());
        for (const ProfilePoint& q : run)
        {
            for (int a = 0; a <= around; ++a)
            {
                const double theta = 2.0 * M_PI * (a % around) / around;
                const double c = std::cos(theta);
                const double s = std::sin(theta);
                mesh.positions.emplace_back(q.p.x * c, q.p.y, q.p.x * s);
                mesh.normals.push_back(glm::normalize(glm::dvec3(q.n.x * c, q.n.y, q.n.x * s)));
            }
        }
        const auto at = [&](std::size_t j, int a)
        { return first + static_cast<std::uint32_t>(j * (around + 1) + a); };
        for (std::size_t j = 0; j + 1 < run.size(); ++j)
        {
            for (int a = 0; a < around; ++a)
            {
                std::uint32_t v[4] = {at(j, a), at(j + 1, a), at(j + 1, a + 1), at(j, a + 1)};
                // Wound so that the face agrees with the profile's normal.
                const glm::dvec3 face = glm::cross(mesh.positions[v[2]] - mesh.positions[v[0]],
                                                   mesh.positions[v[3]] - mesh.positions[v[1]]);
                const glm::dvec3 normal = mesh.normals[v[0]] + mesh.normals[v[1]] +
                                          mesh.normals[v[2]] + mesh.normals[v[3]];
                if (glm::dot(face, normal) < 0.0)
                {
                    std::swap(v[1], v[3]);
                }
                // A corner on the axis collapses a triangle: leave it out.
                addUnlessCollapsed(mesh, v[0], v[1], v[2]);
                addUnlessCollapsed(mesh, v[0], v[2], v[3]);
            }
        }
    }
}

} // namespace

TriangleMesh tessellateLathe(const scene::Lathe& lathe, const Tessellation& tessellation)
{
    TriangleMesh mesh;
    const std::vector<scene::SplineSegment> segments =
        scene::latheSegments(lathe.spline, lathe.points);
    if (segments.empty())
    {
        return mesh;
    }
    auto runs = sampleProfile(lathe.spline, segments, std::max(8, tessellation.sphereSegments / 6));
    if (closes(runs.front().front().p, runs.back().back().p))
    {
        runs.back().back().p = runs.front().front().p; // a closed profile: its ends weld
    }
    revolve(runs, std::max(16, tessellation.sphereSegments), mesh);
    const glm::dvec2 start = segments.front().at(0.0);
    const glm::dvec2 end = segments.back().at(1.0);
    mesh.solid = closes(start, end) || (start.x == 0.0 && end.x == 0.0);
    return mesh;
}

TriangleMesh tessellatePrism(const scene::Prism& prism, const Tessellation& tessellation)
{
    TriangleMesh mesh;
    bool closed = false;
    std::vector<std::vector<scene::SplineSegment>> curves =
        scene::prismCurves(prism.spline, prism.points, closed);
    if (!closed && prism.spline != scene::SplineType::Linear && !curves.empty())
    {
        curves.pop_back(); // POV-Ray ignores a curve that does not close
    }
    const int samples = std::max(8, tessellation.sphereSegments / 6);
    std::vector<std::vector<std::vector<ProfilePoint>>> runs;
    std::vector<scene::Contour> contours;
    for (const auto& curve : curves)
    {
        auto curveRuns = sampleProfile(prism.spline, curve, samples);
        // The last sample is the curve's first point, to the bit.
        curveRuns.back().back().p = curveRuns.front().front().p;
        scene::Contour contour;
        for (const auto& run : curveRuns)
        {
            for (std::size_t j = 0; j + 1 < run.size(); ++j)
            {
                contour.push_back(run[j].p);
            }
        }
        contours.push_back(std::move(contour));
        runs.push_back(std::move(curveRuns));
    }
    if (contours.empty())
    {
        return mesh;
    }
    const double h[2] = {prism.height1, prism.height2};
    // The section at height y: (x, y, z), scaled by y for a conic prism.
    const auto at = [&](const glm::dvec2& p, double y)
    {
        const double s = prism.conic ? y : 1.0;
        return glm::dvec3(p.x * s, y, p.y * s);
    };
    const auto vertex = [&](const glm::dvec3& p, const glm::dvec3& n)
    {
        mesh.positions.push_back(p);
        mesh.normals.push_back(n);
        return static_cast<std::uint32_t>(mesh.positions.size() - 1);
    };
    for (std::size_t c = 0; c < runs.size(); ++c)
    {
        // Which side of this curve the filled region lies on (even-odd over all curves): a
        // point a little to the right of the middle of its first piece (not of a corner, where
        // the right side may lie outside whatever the curve's turn).
        const ProfilePoint& q0 = runs[c].front()[0];
        const ProfilePoint& q1 = runs[c].front()[1];
        const glm::dvec2 middle = 0.5 * (q0.p + q1.p);
        const double size = std::max(1e-300, glm::length(q1.p - q0.p));
        const glm::dvec2 probe = middle + 1e-4 * size * glm::normalize(q0.n + q1.n);
        int inside = 0;
        for (const scene::Contour& contour : contours)
        {
            inside += scene::containsPoint(contour, probe) ? 1 : 0;
        }
        const double outward = inside % 2 == 1 ? -1.0 : 1.0; // q.n is the right side
        for (const auto& run : runs[c])
        {
            const auto first = static_cast<std::uint32_t>(mesh.positions.size());
            for (const ProfilePoint& p : run)
            {
                const glm::dvec2 o = outward * p.n;
                for (double y : h)
                {
                    // A conic wall leans: its normal is (o, −(o·p)) in (x, z; y), unnormalised.
                    const glm::dvec3 n = prism.conic ? glm::dvec3(o.x, -glm::dot(o, p.p), o.y)
                                                     : glm::dvec3(o.x, 0.0, o.y);
                    vertex(at(p.p, y), glm::normalize(n));
                }
            }
            for (std::uint32_t j = 0; j + 1 < run.size(); ++j)
            {
                std::uint32_t v[4] = {first + 2 * j, first + 2 * j + 2, first + 2 * j + 3,
                                      first + 2 * j + 1};
                const glm::dvec3 face = glm::cross(mesh.positions[v[2]] - mesh.positions[v[0]],
                                                   mesh.positions[v[3]] - mesh.positions[v[1]]);
                if (glm::dot(face, mesh.normals[v[0]] + mesh.normals[v[2]]) < 0.0)
                {
                    std::swap(v[1], v[3]);
                }
                addUnlessCollapsed(mesh, v[0], v[1], v[2]);
                addUnlessCollapsed(mesh, v[0], v[2], v[3]);
            }
        }
    }
    if (!prism.open)
    {
        for (const std::array<glm::dvec2, 3>& t : triangulateContours(contours))
        {
            for (int k = 0; k < 2; ++k)
            {
                if (prism.conic && h[k] == 0.0)
                {
                    continue; // the apex: no face
                }
                // The faces look down at h1 and up at h2; the triangles are counter-clockwise
                // in (x, z), which faces −y (x × z = −y).
                const glm::dvec3 n(0.0, k == 0 ? -1.0 : 1.0, 0.0);
                const std::uint32_t a = vertex(at(t[0], h[k]), n);
                const std::uint32_t b = vertex(at(t[1], h[k]), n);
                const std::uint32_t c = vertex(at(t[2], h[k]), n);
                const bool flip = k == 1; // a conic section scaled by y < 0 keeps its turn
                mesh.triangles.push_back(flip ? std::array<std::uint32_t, 3>{a, c, b}
                                              : std::array<std::uint32_t, 3>{a, b, c});
            }
        }
    }
    mesh.solid = !prism.open;
    return mesh;
}

TriangleMesh tessellateOvus(const scene::Ovus& ovus, const Tessellation& tessellation)
{
    TriangleMesh mesh;
    const scene::OvusProfile profile = scene::ovusProfile(ovus);
    const int segments = std::max(16, tessellation.sphereSegments);
    // Each arc's angular step shrinks with the root of its radius, so that every arc's chords
    // stray as far from it as the larger sphere's (ρ·Δ²/8).
    const double reference = std::max(ovus.bottomRadius, ovus.topRadius);
    const auto arc = [&](const glm::dvec2& centre, double radius, double from, double to)
    {
        std::vector<ProfilePoint> run;
        if (!(radius > 0.0))
        {
            return run;
        }
        const double step = 2.0 * M_PI / segments * std::sqrt(reference / radius);
        const int steps = std::max(1, int(std::ceil(std::abs(to - from) / step)));
        for (int j = 0; j <= steps; ++j)
        {
            const double a = from + (to - from) * j / steps;
            const glm::dvec2 n(std::cos(a), std::sin(a));
            run.push_back({centre + radius * n, n});
        }
        return run;
    };
    const auto angle = [](const glm::dvec2& from, const glm::dvec2& to)
    { return std::atan2(to.y - from.y, to.x - from.x); };
    const glm::dvec2 bottomCentre(0.0, 0.0);
    const glm::dvec2 topCentre(0.0, ovus.bottomRadius);
    std::vector<std::vector<ProfilePoint>> runs;
    runs.push_back(arc(bottomCentre, ovus.bottomRadius, -0.5 * M_PI,
                       angle(bottomCentre, profile.bottomJoint)));
    runs.push_back(arc(profile.connectingCentre, profile.connectingRadius,
                       angle(profile.connectingCentre, profile.bottomJoint),
                       angle(profile.connectingCentre, profile.topJoint)));
    runs.push_back(arc(topCentre, ovus.topRadius, angle(topCentre, profile.topJoint), 0.5 * M_PI));
    runs.erase(std::remove_if(runs.begin(), runs.end(),
                              [](const std::vector<ProfilePoint>& run) { return run.size() < 2; }),
               runs.end());
    if (runs.empty())
    {
        return mesh;
    }
    // The poles on the axis and the joints shared, to the bit, so that the mesh closes.
    runs.front().front().p = glm::dvec2(0.0, -ovus.bottomRadius);
    runs.back().back().p.x = 0.0;
    for (std::size_t k = 1; k < runs.size(); ++k)
    {
        runs[k].front().p = runs[k - 1].back().p;
    }
    revolve(runs, segments, mesh);
    mesh.solid = true;
    return mesh;
}

TriangleMesh tessellateSor(const scene::Sor& sor, const Tessellation& tessellation)
{
    TriangleMesh mesh;
    const std::vector<scene::SorSegment> segments = scene::sorSegments(sor.points);
    if (segments.empty())
    {
        return mesh;
    }
    const int steps = std::max(8, tessellation.sphereSegments / 6);
    std::vector<std::vector<ProfilePoint>> runs(1);
    for (std::size_t k = 0; k < segments.size(); ++k)
    {
        const scene::SorSegment& s = segments[k];
        for (int j = k == 0 ? 0 : 1; j <= steps; ++j)
        {
            const double y = s.y1 + (s.y2 - s.y1) * j / steps;
            const double r = std::sqrt(std::max(0.0, s.radiusSquared(y)));
            // The profile r(y) turns with dr/dy = (dr²/dy) / 2r; its outward normal is
            // (1, −dr/dy), written here as (2r, −dr²/dy) to stay finite on the axis.
            const glm::dvec2 n(2.0 * r, -s.slopeOfSquare(y));
            const double length = glm::length(n);
            runs[0].push_back({{r, y}, length > 0.0 ? n / length : glm::dvec2(1.0, 0.0)});
        }
    }
    const int around = std::max(16, tessellation.sphereSegments);
    revolve(runs, around, mesh);
    if (!sor.open)
    {
        // The base and cap discs at the first and last heights.
        for (int end = 0; end < 2; ++end)
        {
            const ProfilePoint& rim = end == 0 ? runs[0].front() : runs[0].back();
            if (!(rim.p.x > 0.0))
            {
                continue;
            }
            const glm::dvec3 n(0.0, end == 0 ? -1.0 : 1.0, 0.0);
            const auto centre = static_cast<std::uint32_t>(mesh.positions.size());
            mesh.positions.emplace_back(0.0, rim.p.y, 0.0);
            mesh.normals.push_back(n);
            for (int a = 0; a <= around; ++a)
            {
                const double theta = 2.0 * M_PI * (a % around) / around;
                mesh.positions.emplace_back(rim.p.x * std::cos(theta), rim.p.y,
                                            rim.p.x * std::sin(theta));
                mesh.normals.push_back(n);
            }
            for (int a = 0; a < around; ++a)
            {
                const std::uint32_t p = centre + 1 + static_cast<std::uint32_t>(a);
                // (x, z) turning counter-clockwise faces −y: the base as it is, the cap reversed.
                if (end == 0)
                {
                    mesh.triangles.push_back({centre, p, p + 1});
                }
                else
                {
                    mesh.triangles.push_back({centre, p + 1, p});
                }
            }
        }
    }
    mesh.solid = !sor.open;
    return mesh;
}

TriangleMesh tessellatePolygon(const scene::Polygon& polygon)
{
    TriangleMesh mesh;
    scene::PolygonPlane plane;
    if (!scene::polygonPlane(polygon, plane))
    {
        return mesh;
    }
    // Counter-clockwise in (u, v) faces u × v, the normal.
    for (const std::array<glm::dvec2, 3>& t : triangulateContours(plane.loops))
    {
        const auto first = static_cast<std::uint32_t>(mesh.positions.size());
        for (const glm::dvec2& q : t)
        {
            mesh.positions.push_back(plane.origin + q.x * plane.u + q.y * plane.v);
            mesh.normals.push_back(plane.normal);
        }
        mesh.triangles.push_back({first, first + 1, first + 2});
    }
    return mesh;
}

} // namespace osgPov::builder
