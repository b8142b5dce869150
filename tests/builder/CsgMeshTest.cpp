// SPDX-License-Identifier: MIT
// CSG booleans (geometry #4): which child each surface comes from, where it lies, and which way
// its normals face.
#include "builder/CsgClassify.h"
#include "builder/CsgExtent.h"
#include "builder/CsgMesh.h"
#include "sdl/Parse.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

using namespace osgPov;

namespace
{

struct Evaluated
{
    scene::SourceManager sources;
    scene::CollectingSink sink;
    std::optional<scene::Scene> scene;
    builder::CsgResult result;

    explicit Evaluated(const std::string& text)
    {
        scene = sdl::parseSceneText("csg.pov", text, {}, sources, sink);
        EXPECT_TRUE(scene.has_value());
        if (scene)
        {
            const scene::Object& o = scene->objects.at(0);
            result = builder::evaluateCsg(o, o.texture, builder::Tessellation{32});
        }
    }

    const builder::CsgPart* partOf(const std::string& keyword) const
    {
        for (const builder::CsgPart& p : result.parts)
        {
            if (scene::shapeKeyword(p.object->shape) == keyword)
            {
                return &p;
            }
        }
        return nullptr;
    }
};

/// The corners of a mesh's triangles (a cut mesh keeps the positions it no longer uses).
std::vector<glm::dvec3> drawn(const builder::TriangleMesh& mesh)
{
    std::vector<glm::dvec3> points;
    for (const auto& t : mesh.triangles)
    {
        for (const std::uint32_t v : t)
        {
            points.push_back(mesh.positions[v]);
        }
    }
    return points;
}

} // namespace

TEST(CsgMesh, DifferenceKeepsTheBoxOutsideAndTheSphereInsideFacingIn)
{
    const Evaluated e("difference { box { -1, 1 pigment { rgb x } } sphere { <1, 1, 1>, 1 } }");
    EXPECT_TRUE(e.result.problems.empty());
    ASSERT_EQ(e.result.parts.size(), 2u);
    const builder::CsgPart* box = e.partOf("box");
    const builder::CsgPart* sphere = e.partOf("sphere");
    ASSERT_TRUE(box && sphere);
    EXPECT_EQ(box->texture->pigment.color.rgb.r, 1.0);
    for (const glm::dvec3& p : box->mesh.positions)
    {
        EXPECT_GE(glm::length(p - glm::dvec3(1, 1, 1)), 1.0 - 1e-3); // outside the sphere
    }
    for (std::size_t i = 0; i < sphere->mesh.positions.size(); ++i)
    {
        const glm::dvec3 p = sphere->mesh.positions[i];
        EXPECT_LE(glm::max(glm::abs(p).x, glm::max(glm::abs(p).y, glm::abs(p).z)), 1.0 + 1e-9);
        // The cut surface faces out of what is left: towards the sphere's centre.
        EXPECT_GT(glm::dot(sphere->mesh.normals[i], glm::dvec3(1, 1, 1) - p), 0.0);
    }
}

TEST(CsgMesh, IntersectionWithAPlaneCutsAtThePlane)
{
    const Evaluated e("intersection { sphere { 0, 1 } plane { <0, 2, 0>, 0.5 } }");
    EXPECT_TRUE(e.result.problems.empty());
    const builder::CsgPart* sphere = e.partOf("sphere");
    const builder::CsgPart* plane = e.partOf("plane");
    ASSERT_TRUE(sphere && plane);
    for (const glm::dvec3& p : sphere->mesh.positions)
    {
        EXPECT_LE(p.y, 0.5 + 1e-9);
    }
    ASSERT_FALSE(plane->mesh.positions.empty());
    for (std::size_t i = 0; i < plane->mesh.positions.size(); ++i)
    {
        EXPECT_NEAR(plane->mesh.positions[i].y, 0.5, 1e-9);
        EXPECT_NEAR(plane->mesh.normals[i].y, 1.0, 1e-9);
    }
}

TEST(CsgMesh, InverseChildIsSubtractedAndTransformsApply)
{
    const Evaluated e("intersection { box { -1, 1 } sphere { 0, 1 inverse scale 1.2 } "
                      "translate 5*x }");
    const builder::CsgPart* sphere = e.partOf("sphere");
    ASSERT_TRUE(sphere);
    for (const glm::dvec3& p : sphere->mesh.positions)
    {
        EXPECT_NEAR(glm::length(p), 1.2, 0.02); // the object's own translate is left to OSG
    }
}

TEST(CsgMesh, ChildrenWithoutAClosedMeshAreClassifiedByTheirInside)
{
    // A disc has no closed mesh, but POV-Ray gives it the inside of its plane (below it): the
    // lower half of the sphere, capped by the disc's part inside the sphere.
    const Evaluated e("intersection { sphere { 0, 1 } disc { 0, y, 2 } }");
    EXPECT_TRUE(e.result.problems.empty());
    const builder::CsgPart* sphere = e.partOf("sphere");
    const builder::CsgPart* disc = e.partOf("disc");
    ASSERT_TRUE(sphere && disc);
    for (const builder::CsgPart* part : {sphere, disc})
    {
        for (const auto& t : part->mesh.triangles)
        {
            for (const std::uint32_t v : t)
            {
                EXPECT_LE(part->mesh.positions[v].y, 1e-9);
                EXPECT_LE(glm::length(part->mesh.positions[v]), 1.0 + 1e-9);
            }
        }
    }
    // A triangle has no inside at all: what lies inside it is nothing, so nothing is kept of
    // the sphere, and the triangle's part inside the sphere is.
    const Evaluated t(
        "intersection { sphere { 0, 1 } triangle { <-3, 0, -3>, <3, 0, -3>, <0, 0, 3> } }");
    EXPECT_TRUE(t.result.problems.empty());
    EXPECT_EQ(t.partOf("sphere"), nullptr);
    ASSERT_NE(t.partOf("triangle"), nullptr);
}

TEST(CsgMesh, InfiniteLeavesAreCutToTheRegionTheyClose)
{
    // A pyramid of planes alone (POV-Ray bounds it by infinity): six slanted sides and the
    // inverted ground plane, every surface kept within the solid they close.
    const Evaluated pyramid("intersection {\n"
                            "#for (I, 0, 5) plane { x, 0 rotate z * 30 translate x * 0.5 "
                            "rotate y * 60 * I } #end\n"
                            "plane { y, 0 inverse } }");
    EXPECT_TRUE(pyramid.result.problems.empty());
    ASSERT_EQ(pyramid.result.parts.size(), 7u);
    double top = -HUGE_VAL;
    for (const builder::CsgPart& part : pyramid.result.parts)
    {
        for (const glm::dvec3& p : drawn(part.mesh))
        {
            EXPECT_GE(p.y, -1e-9);
            EXPECT_LE(std::hypot(p.x, p.z), 0.5 / std::cos(M_PI / 6.0) + 1e-9);
            top = std::max(top, p.y);
        }
    }
    // The apex: 0.5 from the axis, the sides rise at tan(60°).
    EXPECT_NEAR(top, 0.5 * std::tan(M_PI / 3.0), 1e-6);
    // A half pipe of two infinite quadric cylinders and three planes: the quadrics are meshed
    // only between the planes, and nothing is said to reach infinity.
    const Evaluated pipe("intersection {\n"
                         "quadric { <0, 1, 1>, <0, 0, 0>, <0, 0, 0>, -1 }\n"
                         "quadric { <0, 1, 1>, <0, 0, 0>, <0, 0, 0>, -0.81 inverse }\n"
                         "plane { y, 0 inverse } plane { x, -3 inverse } plane { x, 3 } }");
    EXPECT_TRUE(pipe.result.problems.empty()) << pipe.result.problems.front().first;
    const builder::CsgPart* quadric = pipe.partOf("quadric");
    ASSERT_NE(quadric, nullptr);
    for (const glm::dvec3& p : drawn(quadric->mesh))
    {
        EXPECT_LE(std::abs(p.x), 3.0 + 1e-6);
        EXPECT_GE(p.y, -1e-6);
    }
}

TEST(CsgClassify, AClippedUnionsPlaneReachesAsFarAsItsClip)
{
    // advanced/quilt1.pov: a floor plane, a sphere and a clip box 5000 wide. The plane is kept
    // to the clip's edges, not to the sphere's box.
    scene::SourceManager sources;
    scene::CollectingSink sink;
    const std::optional<scene::Scene> scene =
        sdl::parseSceneText("clip.pov",
                            "union { plane { y, 0 } sphere { <0, 1, 0>, 1 } "
                            "clipped_by { box { <-2500, -1, -10000>, <2500, 5, 1> } } }",
                            {}, sources, sink);
    ASSERT_TRUE(scene.has_value());
    const scene::Object& u = scene->objects.at(0);
    const auto parts = builder::classifyCsg(u, u.texture, builder::Tessellation{32});
    ASSERT_TRUE(parts.has_value());
    double lo = HUGE_VAL;
    double hi = -HUGE_VAL;
    for (const builder::CsgPart& part : *parts)
    {
        if (scene::shapeKeyword(part.object->shape) != std::string("plane"))
        {
            continue;
        }
        for (const glm::dvec3& p : drawn(part.mesh))
        {
            lo = std::min(lo, p.z);
            hi = std::max(hi, p.x);
        }
    }
    EXPECT_NEAR(lo, -10000.0, 1e-3); // the cut found by bisection on edges
    EXPECT_NEAR(hi, 2500.0, 1e-3);
    // Clipped by a plane alone, nothing finite bounds it: no parts (the caller draws it
    // unclipped and says so) rather than a floor cut to the sphere's box.
    const std::optional<scene::Scene> open = sdl::parseSceneText(
        "clip.pov",
        "union { plane { y, 0 } sphere { <0, 1, 0>, 1 } clipped_by { plane { x, 0 } } }", {},
        sources, sink);
    ASSERT_TRUE(open.has_value());
    const scene::Object& v = open->objects.at(0);
    EXPECT_FALSE(builder::classifyCsg(v, v.texture, builder::Tessellation{32}).has_value());
}

TEST(CsgExtent, TheBoxOfTheRegionPlanesBoxesAndBoundsClose)
{
    const auto extentOf = [](const std::string& text)
    {
        scene::SourceManager sources;
        scene::CollectingSink sink;
        const std::optional<scene::Scene> scene =
            sdl::parseSceneText("extent.pov", text, {}, sources, sink);
        EXPECT_TRUE(scene.has_value());
        return builder::csgExtent(scene->objects.at(0), glm::dmat4(1.0), 1024.0);
    };
    const auto expectBox =
        [](const std::optional<builder::GridBox>& box, const glm::dvec3& lo, const glm::dvec3& hi)
    {
        ASSERT_TRUE(box.has_value());
        for (int a = 0; a < 3; ++a)
        {
            EXPECT_NEAR(box->lo[a], lo[a], 1e-6) << a;
            EXPECT_NEAR(box->hi[a], hi[a], 1e-6) << a;
        }
    };
    // Six planes, the cube they close turned 45° about y, then moved.
    expectBox(extentOf("intersection { plane { x, 1 } plane { -x, 1 } plane { y, 1 } "
                       "plane { -y, 1 } plane { z, 1 } plane { -z, 1 } rotate 45 * y "
                       "translate <5, 0, 0> }"),
              {5 - std::sqrt(2.0), -1, -std::sqrt(2.0)}, {5 + std::sqrt(2.0), 1, std::sqrt(2.0)});
    // A plane cuts a sphere's box; an inverted plane keeps the other side.
    expectBox(extentOf("intersection { sphere { 0, 2 } plane { y, 0.5 } }"), {-2, -2, -2},
              {2, 0.5, 2});
    expectBox(extentOf("intersection { sphere { 0, 2 } plane { y, 0.5 inverse } }"), {-2, 0.5, -2},
              {2, 2, 2});
    // A difference reaches as far as its first child, a union as its farthest one.
    expectBox(extentOf("difference { box { -1, 1 } sphere { 0, 5 } }"), {-1, -1, -1}, {1, 1, 1});
    expectBox(extentOf("union { box { -1, 1 } sphere { <4, 0, 0>, 1 } }"), {-1, -1, -1}, {5, 1, 1});
    // An infinite cylinder along x is closed by two planes across it.
    expectBox(extentOf("intersection { quadric { <0, 1, 1>, <0, 0, 0>, <0, 0, 0>, -4 } "
                       "plane { x, 3 } plane { -x, 3 } }"),
              {-3, -2, -2}, {3, 2, 2});
    // bounded_by holds all of it; a single plane, or one with an inverted sphere, reaches
    // infinity.
    expectBox(extentOf("intersection { plane { y, 0 } plane { x, 0 } "
                       "bounded_by { box { -2, 2 } } }"),
              {-2, -2, -2}, {0, 0, 2});
    EXPECT_FALSE(extentOf("intersection { plane { y, 0 } sphere { 0, 1 inverse } }"));
}

TEST(CsgMesh, DisjointIntersectionIsEmpty)
{
    const Evaluated e("intersection { sphere { 0, 1 } sphere { 5*x, 1 } }");
    EXPECT_TRUE(e.result.problems.empty());
    EXPECT_TRUE(e.result.parts.empty());
}

TEST(CsgMesh, PastTheDeadlineEveryChildIsDrawnAsItIsAndSaidSo)
{
    scene::SourceManager sources;
    scene::CollectingSink sink;
    const auto scene =
        sdl::parseSceneText("late.pov",
                            "difference { isosurface { function { sqrt(x*x + y*y + z*z) - 0.9 } }\n"
                            "  sphere { <1, 0, 0>, 0.5 } sphere { <-1, 0, 0>, 0.5 } }",
                            {}, sources, sink);
    ASSERT_TRUE(scene.has_value());
    const scene::Object& o = scene->objects.at(0);
    builder::Tessellation coarse{32};
    coarse.implicitCells = 20;
    const builder::CsgResult late =
        builder::evaluateCsg(o, o.texture, coarse, std::chrono::steady_clock::time_point::min());
    ASSERT_FALSE(late.problems.empty());
    EXPECT_NE(late.problems.front().first.find("time limit"), std::string::npos);
    // The isosurface is drawn whole (no boolean cut it): some vertex lies inside a sphere.
    bool uncut = false;
    for (const builder::CsgPart& p : late.parts)
    {
        for (const glm::dvec3& v : p.mesh.positions)
        {
            uncut = uncut || (scene::shapeKeyword(p.object->shape) == std::string("isosurface") &&
                              glm::length(v - glm::dvec3(1, 0, 0)) < 0.45);
        }
    }
    EXPECT_TRUE(uncut);
    const builder::CsgResult onTime = builder::evaluateCsg(o, o.texture, coarse);
    EXPECT_TRUE(onTime.problems.empty());
}
