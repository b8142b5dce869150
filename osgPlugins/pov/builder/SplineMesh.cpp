// SPDX-License-Identifier: MIT
#include "SplineMesh.h"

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
    const int around = std::max(16, tessellation.sphereSegments);
    auto runs = sampleProfile(lathe.spline, segments, std::max(8, tessellation.sphereSegments / 6));
    if (closes(runs.front().front().p, runs.back().back().p))
    {
        runs.back().back().p = runs.front().front().p; // a closed profile: its ends weld
    }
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
                const auto add = [&](std::uint32_t p, std::uint32_t q, std::uint32_t r)
                {
                    if (mesh.positions[p] != mesh.positions[q] &&
                        mesh.positions[q] != mesh.positions[r] &&
                        mesh.positions[p] != mesh.positions[r])
                    {
                        mesh.triangles.push_back({p, q, r});
                    }
                };
                add(v[0], v[1], v[2]);
                add(v[0], v[2], v[3]);
            }
        }
    }
    const glm::dvec2 start = segments.front().at(0.0);
    const glm::dvec2 end = segments.back().at(1.0);
    mesh.solid = closes(start, end) || (start.x == 0.0 && end.x == 0.0);
    return mesh;
}

} // namespace osgPov::builder
