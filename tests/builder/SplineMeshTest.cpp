// SPDX-License-Identifier: MIT
// Lathe meshes from each spline type: on the revolved curve, closed when the profile closes.
#include "MeshChecks.h"
#include "builder/SplineMesh.h"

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
