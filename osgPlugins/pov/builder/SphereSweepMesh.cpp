// SPDX-License-Identifier: MIT
#include "SphereSweepMesh.h"

#include "scene/SphereSweep.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace osgPov::builder
{

namespace
{

/// The circle where the sphere at u touches the envelope of its neighbours: for the family
/// |p − c(u)|² = r(u)², the points with (p − c)·c' = −r r' — a circle of radius
/// sqrt(r² − (r r' / |c'|)²) about c − (r r' / |c'|²) c'. None where |r'| ≥ |c'| (the sphere
/// holds its neighbours).
struct Ring
{
    bool valid = false;
    glm::dvec3 centre{0.0};
    glm::dvec3 axis{0.0}; // unit, along c'
    double radius = 0.0;
};

Ring ringAt(const glm::dvec4& sphere, const glm::dvec4& derivative)
{
    Ring ring;
    const glm::dvec3 d(derivative);
    const double length = glm::length(d);
    const double r = sphere.w;
    if (!(length > 0.0) || !(std::abs(derivative.w) < length))
    {
        return ring;
    }
    const double offset = -r * derivative.w / length; // along the unit axis
    ring.axis = d / length;
    ring.centre = glm::dvec3(sphere) + offset * ring.axis;
    ring.radius = std::sqrt(std::max(0.0, r * r - offset * offset));
    ring.valid = ring.radius > 0.0;
    return ring;
}

/// How many rings a segment needs: one per `angle` the spine's direction turns (sampled), at
/// least 16 for a cubic one, whose radius varies too.
int stepsFor(const scene::SweepSegment& s, bool linear, double angle)
{
    if (linear)
    {
        return 1;
    }
    constexpr int probes = 64;
    double turning = 0.0;
    glm::dvec3 previous(s.derivative(0.0));
    for (int i = 1; i <= probes; ++i)
    {
        const glm::dvec3 d(s.derivative(double(i) / probes));
        const double lengths = glm::length(previous) * glm::length(d);
        if (lengths > 0.0)
        {
            turning += std::acos(std::clamp(glm::dot(previous, d) / lengths, -1.0, 1.0));
        }
        previous = d;
    }
    return std::clamp(static_cast<int>(std::ceil(turning / angle)), 16, 1024);
}

/// Appends `part` to `mesh`.
void append(TriangleMesh& mesh, const TriangleMesh& part)
{
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(), part.positions.begin(), part.positions.end());
    mesh.normals.insert(mesh.normals.end(), part.normals.begin(), part.normals.end());
    for (const auto& t : part.triangles)
    {
        mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    }
}

void appendSphere(TriangleMesh& mesh, const glm::dvec4& sphere, const Tessellation& t)
{
    if (std::abs(sphere.w) > 0.0)
    {
        append(mesh, tessellate(scene::Shape{scene::Sphere{glm::dvec3(sphere), sphere.w}}, t));
    }
}

} // namespace

TriangleMesh tessellateSphereSweep(const scene::SphereSweep& sweep,
                                   const Tessellation& tessellation)
{
    TriangleMesh mesh;
    const std::vector<scene::SweepSegment> segments = scene::sphereSweepSegments(sweep);
    if (segments.empty())
    {
        return mesh;
    }
    const bool linear = sweep.spline == scene::SweepSpline::Linear;
    const int around = std::max(8, tessellation.sphereSegments);
    const double angle = 2.0 * M_PI / around;
    // The ring's frame is carried along the spine (parallel transport), so the tube does not
    // twist between rings.
    glm::dvec3 e1(0.0);
    for (const scene::SweepSegment& s : segments)
    {
        const int steps = stepsFor(s, linear, angle);
        std::vector<std::uint32_t> previousRing;
        glm::dvec4 largestHeld(0.0); // the largest sphere of a run without rings
        bool holding = false;
        for (int j = 0; j <= steps; ++j)
        {
            const double u = double(j) / steps;
            const glm::dvec4 sphere = s.at(u);
            const Ring ring = ringAt(sphere, s.derivative(u));
            if (!ring.valid)
            {
                // The sphere holds its neighbours here: the largest of the run is the surface,
                // and the tube ends on the sphere before the run.
                if (!previousRing.empty())
                {
                    appendSphere(mesh, s.at(double(j - 1) / steps), tessellation);
                }
                if (!holding || std::abs(sphere.w) > std::abs(largestHeld.w))
                {
                    largestHeld = sphere;
                }
                holding = true;
                previousRing.clear();
                continue;
            }
            if (holding)
            {
                appendSphere(mesh, largestHeld, tessellation);
                appendSphere(mesh, sphere, tessellation);
                holding = false;
            }
            e1 = e1 - glm::dot(e1, ring.axis) * ring.axis;
            if (glm::length(e1) > 1e-6)
            {
                e1 = glm::normalize(e1);
            }
            else
            {
                glm::dvec3 unused;
                frameAround(ring.axis, e1, unused);
            }
            const glm::dvec3 e2 = glm::cross(ring.axis, e1);
            std::vector<std::uint32_t> current;
            for (int k = 0; k < around; ++k)
            {
                const double theta = angle * k;
                const glm::dvec3 p =
                    ring.centre + ring.radius * (std::cos(theta) * e1 + std::sin(theta) * e2);
                current.push_back(static_cast<std::uint32_t>(mesh.positions.size()));
                mesh.positions.push_back(p);
                mesh.normals.push_back(glm::normalize(p - glm::dvec3(sphere)));
            }
            if (!previousRing.empty())
            {
                // (e1, e2, axis) is right-handed: these quads face away from the spine.
                for (int k = 0; k < around; ++k)
                {
                    const int next = (k + 1) % around;
                    mesh.triangles.push_back({previousRing[k], previousRing[next], current[next]});
                    mesh.triangles.push_back({previousRing[k], current[next], current[k]});
                }
            }
            previousRing = std::move(current);
        }
        if (holding)
        {
            appendSphere(mesh, largestHeld, tessellation);
        }
    }
    // The round ends, and (between straight segments) the corners.
    const std::vector<glm::dvec4> joints = scene::sphereSweepJoints(segments);
    for (std::size_t i = 0; i < joints.size(); ++i)
    {
        if (linear || i == 0 || i + 1 == joints.size())
        {
            appendSphere(mesh, joints[i], tessellation);
        }
    }
    mesh.solid = true;
    return mesh;
}

} // namespace osgPov::builder
