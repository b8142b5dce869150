// SPDX-License-Identifier: MIT
// Marching tetrahedra (ImplicitSurface), polynomial meshes and clipping of meshes.
#include "MeshChecks.h"
#include "builder/ClipMesh.h"
#include "builder/ImplicitSurface.h"
#include "builder/PolynomialMesh.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

using namespace osgPov;
using namespace osgPov::builder;

namespace
{

/// x² + y² + z² − r², negative inside.
ImplicitFunction sphere(double r)
{
    return {[r](const glm::dvec3& p) { return glm::dot(p, p) - r * r; },
            [](const glm::dvec3& p) { return 2.0 * p; }};
}

scene::Polynomial quadricSphere(double r)
{
    scene::Polynomial p;
    p.keyword = "quadric";
    p.coefficients = {1, 0, 0, 0, 1, 0, 0, 1, 0, -r * r};
    return p;
}

} // namespace

TEST(ImplicitSurface, VerticesLieOnTheSurfaceWithItsNormals)
{
    const TriangleMesh mesh = meshImplicit(sphere(0.8), GridBox{}, 24, false);
    ASSERT_GT(mesh.triangles.size(), 1000u);
    for (std::size_t v = 0; v < mesh.positions.size(); ++v)
    {
        EXPECT_NEAR(glm::length(mesh.positions[v]), 0.8, 1e-6);
        EXPECT_NEAR(glm::dot(mesh.normals[v], glm::normalize(mesh.positions[v])), 1.0, 1e-9);
    }
    // Wound outwards: each face's normal agrees with the surface's.
    for (const auto& t : mesh.triangles)
    {
        const glm::dvec3 n = glm::cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                                        mesh.positions[t[2]] - mesh.positions[t[0]]);
        EXPECT_GT(glm::dot(n, mesh.positions[t[0]]), 0.0);
    }
    EXPECT_TRUE(buildertest::closesUp(mesh)); // the surface is inside the box: no cracks
}

TEST(ImplicitSurface, ClosedMeshesAreCutByTheBox)
{
    // A sphere of radius 1 in a box that ends at z = 0.5: a cap closes it there.
    const TriangleMesh open =
        meshImplicit(sphere(1.0), {glm::dvec3(-2.0), glm::dvec3(2, 2, 0.5)}, 32, false);
    const TriangleMesh closed =
        meshImplicit(sphere(1.0), {glm::dvec3(-2.0), glm::dvec3(2, 2, 0.5)}, 32, true);
    EXPECT_FALSE(buildertest::closesUp(open));
    EXPECT_TRUE(buildertest::closesUp(closed));
    EXPECT_TRUE(closed.solid);
    double top = -HUGE_VAL;
    for (const glm::dvec3& p : closed.positions)
    {
        top = std::max(top, p.z);
    }
    EXPECT_NEAR(top, 0.5, 1e-12);
}

TEST(ImplicitSurface, ExtentFindsWhereTheSurfaceIs)
{
    GridBox extent;
    bool touches[6] = {};
    ASSERT_TRUE(
        surfaceExtent(sphere(0.25), {glm::dvec3(-4.0), glm::dvec3(4.0)}, 64, extent, &touches));
    for (int a = 0; a < 3; ++a)
    {
        EXPECT_LT(extent.lo[a], -0.25);
        EXPECT_GT(extent.lo[a], -0.25 - 3 * 8.0 / 64);
        EXPECT_GT(extent.hi[a], 0.25);
        EXPECT_LT(extent.hi[a], 0.25 + 3 * 8.0 / 64);
        EXPECT_FALSE(touches[2 * a] || touches[2 * a + 1]);
    }
    EXPECT_FALSE(surfaceExtent(sphere(10.0), GridBox{}, 16, extent)); // all inside: no surface
}

TEST(PolynomialMesh, FindsAFiniteSurfaceAndCutsAnInfiniteOne)
{
    const PolynomialMesh small =
        tessellatePolynomial(quadricSphere(3.0), SearchRegion{}, 32, false);
    EXPECT_FALSE(small.cutAtLimit);
    ASSERT_FALSE(small.mesh.triangles.empty());
    for (const glm::dvec3& p : small.mesh.positions)
    {
        EXPECT_NEAR(glm::length(p), 3.0, 1e-5);
    }
    // x² + y² = 1 along z: infinite, cut at the search limit along z only.
    scene::Polynomial cylinder = quadricSphere(1.0);
    cylinder.coefficients[7] = 0.0;
    const PolynomialMesh cut = tessellatePolynomial(cylinder, SearchRegion{}, 32, false);
    EXPECT_TRUE(cut.cutAtLimit);
    SearchRegion region;
    region.box = {glm::dvec3(-5, -5, -1), glm::dvec3(5, 5, 1)};
    region.bounded[0] = region.bounded[1] = region.bounded[2] = true;
    const PolynomialMesh bounded = tessellatePolynomial(cylinder, region, 32, true);
    EXPECT_FALSE(bounded.cutAtLimit);
    EXPECT_TRUE(buildertest::closesUp(bounded.mesh));
}

TEST(ClipMesh, KeepsOnlyWhatThePredicateHoldsAndCutsAlongIt)
{
    TriangleMesh mesh = tessellateBox(glm::dvec3(-1.0), glm::dvec3(1.0));
    // A sphere of radius 0.5 around a face's centre: smaller than any of the box's triangles.
    const auto keep = [](const glm::dvec3& p)
    { return glm::length(p - glm::dvec3(0, 0, -1)) < 0.5; };
    clipMesh(mesh, keep, 0.05);
    ASSERT_FALSE(mesh.triangles.empty());
    EXPECT_FALSE(mesh.solid);
    double area = 0.0;
    for (const auto& t : mesh.triangles)
    {
        for (std::uint32_t v : t)
        {
            EXPECT_LE(glm::length(mesh.positions[v] - glm::dvec3(0, 0, -1)), 0.5 + 1e-9);
        }
        area += 0.5 * glm::length(glm::cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                                             mesh.positions[t[2]] - mesh.positions[t[0]]));
    }
    EXPECT_NEAR(area, 3.14159265 * 0.25, 0.01); // the disc the sphere cuts from the face
}

TEST(ClipMesh, OnlyThePiecesNearACutAreSplit)
{
    // A long thin triangle (a cylinder's side) cut near one end: halved along its length, it
    // stays a few pieces, and a triangle kept everywhere it is looked at stays whole.
    TriangleMesh mesh;
    mesh.positions = {{0, 0, 0}, {4, 0, 0}, {0, 0.05, 0}, {0, 1, 1}, {1, 1, 1}, {0, 2, 1}};
    mesh.normals.assign(mesh.positions.size(), glm::dvec3(0, 0, 1));
    mesh.triangles = {{0, 1, 2}, {3, 4, 5}};
    clipMesh(
        mesh, [](const glm::dvec3& p) { return p.x < 3.3; }, 0.05);
    double area = 0.0;
    std::size_t pieces = 0;
    bool wholeKept = false;
    for (const auto& t : mesh.triangles)
    {
        wholeKept = wholeKept || t == std::array<std::uint32_t, 3>{3, 4, 5};
        if (mesh.positions[t[0]].z != 0.0)
        {
            continue;
        }
        ++pieces;
        for (std::uint32_t v : t)
        {
            EXPECT_LE(mesh.positions[v].x, 3.3 + 1e-6);
        }
        area += 0.5 * glm::length(glm::cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                                             mesh.positions[t[2]] - mesh.positions[t[0]]));
    }
    EXPECT_TRUE(wholeKept);
    // The part of the triangle left of x = 3.3: all but the tip's (0.7/4)² share.
    EXPECT_NEAR(area, 0.1 * (1.0 - 0.7 * 0.7 / 16.0), 1e-6);
    EXPECT_LE(pieces, 40u);
}
