// SPDX-License-Identifier: MIT
// Sphere sweeps and parametric surfaces as meshes: every vertex on the shape's surface, with
// the surface's own normal; nothing outside a parametric's container.
#include "builder/ParametricMesh.h"
#include "builder/SphereSweepMesh.h"
#include "scene/SphereSweep.h"

#include "sdl/Parse.h"

#include "scene/Diagnostics.h"
#include "scene/Scene.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>

using namespace osgPov;
using namespace osgPov::builder;

namespace
{

/// The least of |p − c(u)| − r(u) over the sweep, by dense sampling: 0 on the union's
/// surface, negative inside it.
double sweepDistance(const scene::SphereSweep& sweep, const glm::dvec3& p)
{
    double best = HUGE_VAL;
    for (const scene::SweepSegment& s : scene::sphereSweepSegments(sweep))
    {
        for (int i = 0; i <= 20000; ++i)
        {
            const glm::dvec4 c = s.at(i / 20000.0);
            best = std::min(best, glm::length(p - glm::dvec3(c)) - std::abs(c.w));
        }
    }
    return best;
}

} // namespace

TEST(SphereSweepMesh, TubeVerticesLieOnTheUnionsSurfaceWithTheSpheresNormals)
{
    scene::SphereSweep sweep;
    sweep.spline = scene::SweepSpline::CubicSpline;
    sweep.spheres = {
        {0, 0, 0, 0.3}, {1, 0, 0, 0.3}, {2, 1, 0, 0.5}, {3, 1, 1, 0.2}, {4, 0, 0, 0.2}};
    const TriangleMesh mesh = tessellateSphereSweep(sweep, Tessellation{});
    ASSERT_FALSE(mesh.triangles.empty());
    int onSurface = 0;
    for (std::size_t v = 0; v < mesh.positions.size(); v += 7)
    {
        const glm::dvec3& p = mesh.positions[v];
        const double d = sweepDistance(sweep, p);
        // Nothing drawn outside the union (up to the sampling of u above).
        EXPECT_LT(d, 1e-6) << p.x << " " << p.y << " " << p.z;
        if (std::abs(d) < 1e-6)
        {
            ++onSurface;
            // The surface's normal there: away from the centre of the sphere it lies on, so a
            // step along it leaves the union and a step against it enters.
            EXPECT_GT(sweepDistance(sweep, p + 1e-3 * mesh.normals[v]), 0.5e-3);
            EXPECT_LT(sweepDistance(sweep, p - 1e-3 * mesh.normals[v]), -0.5e-3);
        }
    }
    // The end spheres' halves inside the tube are the only vertices inside.
    EXPECT_GT(onSurface, static_cast<int>(mesh.positions.size() / 7 / 2));
}

TEST(SphereSweepMesh, LinearSweepsRoundTheirCornersAndCountTheirRings)
{
    scene::SphereSweep sweep;
    sweep.spheres = {{0, 0, 0, 0.5}, {2, 0, 0, 0.5}, {2, 2, 0, 0.5}};
    Tessellation t;
    t.sphereSegments = 16;
    const TriangleMesh mesh = tessellateSphereSweep(sweep, t);
    // Two straight tubes of one band each (2 × 16 quads) and a sphere at each of the three
    // spheres (16 × 8 cells: 16 × 2 caps + 16 × 6 × 2 triangles).
    EXPECT_EQ(mesh.triangles.size(), 2u * 16u * 2u + 3u * (16u * 2u + 16u * 6u * 2u));
    // The corner's sphere reaches the outer corner, where the tubes alone leave a notch.
    const glm::dvec3 corner = glm::normalize(glm::dvec3(1, -1, 0)) * 0.5 + glm::dvec3(2, 0, 0);
    bool reached = false;
    for (const glm::dvec3& p : mesh.positions)
    {
        reached = reached || glm::length(p - corner) < 0.1;
    }
    EXPECT_TRUE(reached);
    // A sphere that holds the next one (the radius falls faster than the centre moves): no
    // tube, the larger sphere alone.
    scene::SphereSweep held;
    held.spheres = {{0, 0, 0, 1}, {0.1, 0, 0, 0.2}};
    const TriangleMesh one = tessellateSphereSweep(held, t);
    for (const glm::dvec3& p : one.positions)
    {
        EXPECT_LE(glm::length(p), 1.0 + 1e-12);
    }
}

namespace
{

scene::Parametric parametricOf(const std::string& text)
{
    scene::SourceManager sources;
    scene::CollectingSink sink;
    const std::optional<scene::Scene> scene =
        sdl::parseSceneText("p.pov", text, sdl::ParseOptions{}, sources, sink);
    EXPECT_TRUE(scene);
    return scene ? std::get<scene::Parametric>(scene->objects.at(0).shape) : scene::Parametric{};
}

} // namespace

TEST(ParametricMesh, ASphereParametrisedByLatitudeAndLongitudeCutByItsBox)
{
    const scene::Parametric sphere =
        parametricOf("parametric { function { 1.5 * cos(u) * cos(v) }, function { 1.5 * sin(v) },\n"
                     "  function { 1.5 * sin(u) * cos(v) } <0, -pi / 2>, <2 * pi, pi / 2>\n"
                     "  contained_by { box { -2, <2, 1, 2> } } }");
    const TriangleMesh mesh = tessellateParametric(sphere, Tessellation{});
    ASSERT_FALSE(mesh.triangles.empty());
    EXPECT_FALSE(mesh.solid);
    for (const auto& tri : mesh.triangles)
    {
        for (const std::uint32_t v : tri)
        {
            const glm::dvec3& p = mesh.positions[v];
            EXPECT_NEAR(glm::length(p), 1.5, 1e-3); // the clip's cut points lie on chords
            EXPECT_LE(p.y, 1.0 + 1e-9);             // nothing above the container
            EXPECT_GT(std::abs(glm::dot(mesh.normals[v], glm::normalize(p))), 0.99);
        }
    }
    // Each triangle winds as du × dv, as its corners' normals point.
    for (const auto& tri : mesh.triangles)
    {
        const glm::dvec3 n = glm::cross(mesh.positions[tri[1]] - mesh.positions[tri[0]],
                                        mesh.positions[tri[2]] - mesh.positions[tri[0]]);
        EXPECT_GE(glm::dot(n, mesh.normals[tri[0]]), 0.0);
    }
}

TEST(ParametricMesh, PointsWhereAFunctionIsNotFiniteLeaveTheirCellsOut)
{
    // 1 / u is infinite along u = 0: the cells there are left out, the rest drawn.
    const scene::Parametric p = parametricOf(
        "parametric { function { 0.1 / u }, function { v }, function { 0 } <0, 0>, <1, 1> }");
    const TriangleMesh mesh = tessellateParametric(p, Tessellation{});
    ASSERT_FALSE(mesh.triangles.empty());
    for (const auto& tri : mesh.triangles)
    {
        for (const std::uint32_t k : tri)
        {
            EXPECT_TRUE(std::isfinite(mesh.positions[k].x));
        }
    }
    EXPECT_TRUE(tessellateParametric(scene::Parametric{}, Tessellation{}).triangles.empty());
}
