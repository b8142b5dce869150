// SPDX-License-Identifier: MIT
// CSG booleans (geometry #4): which child each surface comes from, where it lies, and which way
// its normals face.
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
