// SPDX-License-Identifier: MIT
// Lathe meshes from each spline type: on the revolved curve, closed when the profile closes;
// the same for prisms, sor and ovus.
#include "MeshChecks.h"
#include "builder/SplineMesh.h"
#include "scene/Ovus.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

using namespace osgPov;
using namespace osgPov::builder;

namespace
{

scene::Lathe lathe(scene::SplineType type, std::vector<glm::dvec2> points)
{
    scene::Lathe l;
    l.spline = type;
    l.points = std::move(points);
    return l;
}

} // namespace

TEST(LatheMesh, ClosedProfilesMakeSolids)
{
    // objects/lathe1b.pov's ring: a quadratic spline whose curve starts and ends at <2, -1>.
    const scene::Lathe ring = lathe(scene::SplineType::Quadratic, {{2, 1},
                                                                   {2, -1},
                                                                   {3, -1},
                                                                   {3.4, -2},
                                                                   {4, -1.1},
                                                                   {3.6, -0.9},
                                                                   {2.6, 0},
                                                                   {3.6, 0.9},
                                                                   {4, 1.1},
                                                                   {3.4, 2},
                                                                   {3, 1},
                                                                   {2, 1},
                                                                   {2, -1}});
    const TriangleMesh mesh = tessellateLathe(ring, Tessellation{});
    EXPECT_TRUE(mesh.solid);
    EXPECT_TRUE(buildertest::closesUp(mesh));
    // A vase open at its top is no solid.
    const TriangleMesh vase = tessellateLathe(
        lathe(scene::SplineType::Linear, {{0, 0}, {1, 0}, {1.2, 2}}), Tessellation{});
    EXPECT_FALSE(vase.solid);
}

TEST(LatheMesh, VerticesLieOnTheTurnedSpline)
{
    // A Bézier quarter circle of radius 1 (control points at 0.5523): every vertex lies at a
    // distance 1 from the origin within the Bézier's own 2.7e-4.
    const double k = 0.5523;
    const TriangleMesh mesh = tessellateLathe(
        lathe(scene::SplineType::Bezier, {{0, -1}, {k, -1}, {1, -k}, {1, 0}}), Tessellation{});
    ASSERT_FALSE(mesh.triangles.empty());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v)
    {
        EXPECT_NEAR(glm::length(mesh.positions[v]), 1.0, 3e-4);
        EXPECT_GT(glm::dot(mesh.normals[v], mesh.positions[v]), 0.99);
    }
}

namespace
{

scene::Prism prism(scene::SplineType type, std::vector<glm::dvec2> points, bool conic = false)
{
    scene::Prism p;
    p.spline = type;
    p.points = std::move(points);
    p.conic = conic;
    p.height1 = conic ? 0.2 : -1.0;
    p.height2 = 1.0;
    return p;
}

} // namespace

TEST(PrismMesh, ClosedSolidsWithHolesAndConicSweeps)
{
    // logo.inc's triangle, and a square with a square hole (two curves, even-odd).
    const TriangleMesh triangle = tessellatePrism(
        prism(scene::SplineType::Linear, {{-1, 2}, {1, 2}, {0, -4}, {-1, 2}}), Tessellation{});
    EXPECT_TRUE(buildertest::closesUp(triangle));
    const TriangleMesh frame = tessellatePrism(prism(scene::SplineType::Linear, {{-2, -2},
                                                                                 {2, -2},
                                                                                 {2, 2},
                                                                                 {-2, 2},
                                                                                 {-2, -2},
                                                                                 {-1, -1},
                                                                                 {1, -1},
                                                                                 {1, 1},
                                                                                 {-1, 1},
                                                                                 {-1, -1}}),
                                               Tessellation{});
    EXPECT_TRUE(buildertest::closesUp(frame));
    // Walls face away from the filled region: out on the outer square, in on the hole.
    int walls = 0;
    for (std::size_t v = 0; v < frame.positions.size(); ++v)
    {
        const glm::dvec3& p = frame.positions[v];
        const glm::dvec3& n = frame.normals[v];
        if (std::abs(n.x) == 1.0)
        {
            const double side = p.x > 0.0 ? 1.0 : -1.0;
            EXPECT_EQ(n.x, std::abs(p.x) == 2.0 ? side : -side) << p.x << " " << p.z;
            ++walls;
        }
    }
    EXPECT_EQ(walls, 16); // 2 walls along z on each square, 4 corners each
    const TriangleMesh cone =
        tessellatePrism(prism(scene::SplineType::Cubic,
                              {{0, 1}, {1, 0}, {0, -1}, {-1, 0}, {0, 1}, {1, 0}, {0, -1}}, true),
                        Tessellation{});
    EXPECT_TRUE(buildertest::closesUp(cone));
}

TEST(SorMesh, RadiiFollowTheFittedCubicAndDiscsCloseIt)
{
    // Each segment passes through its two points' squared radii with POV-Ray's slopes, and the
    // mesh lies on that cubic.
    scene::Sor sor;
    sor.points = {{0.5, -1}, {1, 0}, {1.5, 1}, {1.2, 2}, {1.4, 3}};
    const std::vector<scene::SorSegment> segments = scene::sorSegments(sor.points);
    ASSERT_EQ(segments.size(), 2u);
    EXPECT_NEAR(segments[0].radiusSquared(0.0), 1.0, 1e-12);
    EXPECT_NEAR(segments[0].radiusSquared(1.0), 2.25, 1e-12);
    EXPECT_NEAR(segments[1].radiusSquared(2.0), 1.44, 1e-12);
    // The slope of r² at the second point: 2r · (1.5 − 0.5) / (1 − (−1)).
    EXPECT_NEAR(segments[0].slopeOfSquare(0.0), 2.0 * 1.0 * 0.5, 1e-12);
    const TriangleMesh mesh = tessellateSor(sor, Tessellation{});
    EXPECT_TRUE(mesh.solid);
    EXPECT_TRUE(buildertest::closesUp(mesh));
    for (const glm::dvec3& p : mesh.positions)
    {
        const double r2 = p.x * p.x + p.z * p.z;
        if (p.y > 0.0 && p.y < 1.0 && r2 > 0.0)
        {
            EXPECT_NEAR(r2, segments[0].radiusSquared(p.y), 1e-9);
        }
    }
    sor.open = true;
    EXPECT_FALSE(buildertest::closesUp(tessellateSor(sor, Tessellation{})));
}

TEST(OvusMesh, VerticesLieOnTheOutlineWithItsNormalsAndClose)
{
    for (const scene::Ovus& ovus : {scene::Ovus{1.0, 0.65}, scene::Ovus{0.45, 0.85}})
    {
        const TriangleMesh mesh = tessellateOvus(ovus, Tessellation{});
        ASSERT_FALSE(mesh.triangles.empty());
        EXPECT_TRUE(mesh.solid);
        EXPECT_TRUE(buildertest::closesUp(mesh));
        const scene::OvusProfile profile = scene::ovusProfile(ovus);
        double lo = HUGE_VAL;
        double hi = -HUGE_VAL;
        for (std::size_t v = 0; v < mesh.positions.size(); ++v)
        {
            const glm::dvec3& p = mesh.positions[v];
            const glm::dvec2 q(std::sqrt(p.x * p.x + p.z * p.z), p.y);
            // The arc the point belongs to, by its height, and that arc's outward normal.
            glm::dvec2 centre = profile.connectingCentre;
            double radius = profile.connectingRadius;
            if (q.y <= profile.bottomJoint.y)
            {
                centre = glm::dvec2(0.0);
                radius = ovus.bottomRadius;
            }
            else if (q.y >= profile.topJoint.y)
            {
                centre = glm::dvec2(0.0, ovus.bottomRadius);
                radius = ovus.topRadius;
            }
            EXPECT_NEAR(glm::length(q - centre), radius, 1e-9) << p.x << " " << p.y << " " << p.z;
            const glm::dvec2 n = glm::normalize(q - centre);
            const double h = std::sqrt(p.x * p.x + p.z * p.z);
            if (h > 1e-6)
            {
                const glm::dvec3 expected(n.x * p.x / h, n.y, n.x * p.z / h);
                EXPECT_NEAR(glm::dot(mesh.normals[v], expected), 1.0, 1e-9);
            }
            lo = std::min(lo, p.y);
            hi = std::max(hi, p.y);
        }
        EXPECT_DOUBLE_EQ(lo, -ovus.bottomRadius);
        EXPECT_NEAR(hi, ovus.bottomRadius + ovus.topRadius, 1e-12);
    }
}
