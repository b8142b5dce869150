// SPDX-License-Identifier: MIT
// Typed object statements (geometry #4): each shape's parameters, CSG children and the
// modifiers that reach the scene model, with POV-Ray's conventions.
#include "TestScene.h"

#include "scene/Object.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <string>
#include <variant>

using namespace osgPov;

namespace
{

struct Parsed : sdltest::TestScene
{
    explicit Parsed(const std::string& text) : TestScene(text, {}, "scene.pov") {}
};

void expectNear(const glm::dvec3& a, const glm::dvec3& b)
{
    EXPECT_NEAR(glm::length(a - b), 0.0, 1e-12) << a.x << " " << a.y << " " << a.z;
}

} // namespace

TEST(ObjectStatement, ShapesReadTheirParameters)
{
    const Parsed p("cylinder { <1, 2, 3>, <1, 5, 3>, 0.5 open }\n"
                   "cone { 0, 1, y, 0.25 }\n"
                   "torus { 2, 0.5 sturm }\n"
                   "disc { <0, 1, 0>, <0, 0, 2>, 3, 1 }\n"
                   "triangle { 0, x, y }\n"
                   "smooth_triangle { 0, <0, 0, 2>, x, z, y, -z }\n");
    ASSERT_TRUE(p.scene) << p.firstError();
    ASSERT_EQ(p.scene->objects.size(), 6u);
    const auto& cylinder = std::get<scene::Cylinder>(p.object(0).shape);
    expectNear(cylinder.cap, {1, 5, 3});
    EXPECT_EQ(cylinder.radius, 0.5);
    EXPECT_TRUE(cylinder.open);
    const auto& cone = std::get<scene::Cone>(p.object(1).shape);
    EXPECT_EQ(cone.baseRadius, 1.0);
    EXPECT_EQ(cone.capRadius, 0.25);
    EXPECT_FALSE(cone.open);
    EXPECT_EQ(std::get<scene::Torus>(p.object(2).shape).minor, 0.5);
    const auto& disc = std::get<scene::Disc>(p.object(3).shape);
    expectNear(disc.normal, {0, 0, 1}); // made unit length
    EXPECT_EQ(disc.holeRadius, 1.0);
    EXPECT_FALSE(std::get<scene::Triangle>(p.object(4).shape).smooth);
    const auto& smooth = std::get<scene::Triangle>(p.object(5).shape);
    EXPECT_TRUE(smooth.smooth);
    expectNear(smooth.normals[0], {0, 0, 1});
    expectNear(smooth.points[2], {0, 1, 0});
    EXPECT_TRUE(p.sink.diagnostics().empty());
}

TEST(ObjectStatement, OvusReadsItsRadiiOrBecomesASphere)
{
    // povray: a top radius of twice the bottom one or more is "substituted" by the top sphere,
    // with a warning; a negative radius is a parse error.
    const Parsed p("ovus { 1, 0.65 }\n"
                   "ovus { 0.5, 1.0 }\n");
    ASSERT_TRUE(p.scene) << p.firstError();
    ASSERT_EQ(p.scene->objects.size(), 2u);
    const auto& ovus = std::get<scene::Ovus>(p.object(0).shape);
    EXPECT_EQ(ovus.bottomRadius, 1.0);
    EXPECT_EQ(ovus.topRadius, 0.65);
    const auto& sphere = std::get<scene::Sphere>(p.object(1).shape);
    expectNear(sphere.center, {0, 0.5, 0});
    EXPECT_EQ(sphere.radius, 1.0);
    EXPECT_NE(p.diagnostics().find("scene.pov:2:1: warning: ovus top radius"), std::string::npos)
        << p.diagnostics();
    Parsed("ovus { 1, -0.5 }\n").expectFirstError("1:1", "ovus radii must not be negative");
}

TEST(ObjectStatement, PlaneDistanceIsAlongTheUnitNormal)
{
    // povray renders plane { <0, 2, 0>, 1 } exactly as plane { y, 1 }.
    const Parsed p("plane { <0, 2, 0>, 1 }\n");
    ASSERT_TRUE(p.scene) << p.firstError();
    const auto& plane = std::get<scene::Plane>(p.object(0).shape);
    expectNear(plane.normal, {0, 1, 0});
    EXPECT_EQ(plane.distance, 1.0);
}

TEST(ObjectStatement, CsgKeepsChildrenModifiersAndFlags)
{
    const Parsed p("#declare U = union { sphere { 0, 1 } box { 0, 1 pigment { rgb x } } }\n"
                   "difference { object { U } cylinder { -x, x, 0.2 inverse } no_shadow\n"
                   "  pigment { rgb y } translate z no_image }\n"
                   "object { U }\n");
    ASSERT_TRUE(p.scene) << p.firstError();
    ASSERT_EQ(p.scene->objects.size(), 2u);
    const scene::Object& d = p.object(0);
    const auto& csg = std::get<scene::Csg>(d.shape);
    EXPECT_EQ(csg.kind, scene::CsgKind::Difference);
    ASSERT_EQ(csg.children->size(), 2u);
    EXPECT_TRUE(csg.children->at(1).inverse);
    EXPECT_TRUE(d.noShadow);
    EXPECT_TRUE(d.noImage);
    EXPECT_TRUE(d.textured);
    EXPECT_DOUBLE_EQ(d.transform.point(glm::dvec3(0.0)).z, 1.0);
    const auto& inner = std::get<scene::Csg>(csg.children->at(0).shape);
    EXPECT_FALSE(inner.children->at(0).textured); // takes the parent's texture when built
    EXPECT_TRUE(inner.children->at(1).textured);
    // Both instances of U share its children.
    EXPECT_EQ(inner.children, std::get<scene::Csg>(p.object(1).shape).children);
}

TEST(ObjectStatement, TransformBlocksAndDeclaredTransforms)
{
    const Parsed p("#declare T = transform { scale 2 translate x }\n"
                   "sphere { 0, 1 transform T }\n"
                   "sphere { 0, 1 transform { T inverse } }\n"
                   "sphere { 0, 1 transform { rotate 90*z transform { T } } }\n");
    ASSERT_TRUE(p.scene) << p.firstError();
    expectNear(p.object(0).transform.point({1, 0, 0}), {3, 0, 0});
    expectNear(p.object(1).transform.point({3, 0, 0}), {1, 0, 0});
    expectNear(p.object(2).transform.point({1, 0, 0}), {1, 2, 0});
}

TEST(ObjectStatement, LightsInsideCsgLightTheScene)
{
    const Parsed p("union { sphere { 0, 1 } light_source { <0, 2, 0> rgb 1 } translate x }\n");
    ASSERT_TRUE(p.scene) << p.firstError();
    const auto& csg = std::get<scene::Csg>(p.object(0).shape);
    EXPECT_EQ(csg.children->size(), 1u); // the sphere; the light went to the scene's lights
    ASSERT_EQ(p.scene->lights.size(), 1u);
    expectNear(p.scene->lights[0].position, {1, 2, 0});
}

TEST(ObjectStatement, BadShapesAreErrorsWithTheirPlace)
{
    const auto expectError =
        [](const std::string& text, const std::string& place, const std::string& inMessage)
    { Parsed(text).expectFirstError(place, inMessage); };
    // POV-Ray stops on both as well ("Degenerate cylinder/cone").
    expectError("cylinder { y, y, 1 }", "1:1", "degenerate cylinder");
    expectError("\n  cone { 0, 1, 0, 0.5 }", "2:3", "degenerate cone");
    expectError("disc { 0, 0, 1 }", "1:11", "disc normal");
    expectError("smooth_triangle { 0, 0, x, y, y, z }", "1:22", "normal");
    expectError("union { sphere { 0, 1 } fog { distance 2 } }", "1:25", "not an object");
    expectError("union { sphere { 0, 1 }", "1:7", "'}' expected to close 'union {'");
    expectError("#declare T = 1;\nsphere { 0, 1 transform T }", "2:25", "transform identifier");
}

TEST(ObjectStatement, ObjectOfADeclaredLightIsThatLight)
{
    // advanced/desk/desk.pov: `object { Lamp_Light_Source }`.
    const Parsed p("#declare L = light_source { <0, 5, 0> rgb 1 }\n"
                   "object { L translate x }\n");
    ASSERT_TRUE(p.scene) << p.firstError();
    EXPECT_TRUE(p.scene->objects.empty());
    EXPECT_TRUE(p.scene->unrendered.empty());
    ASSERT_EQ(p.scene->lights.size(), 1u);
    expectNear(p.scene->lights[0].position, {1, 5, 0});
}

TEST(ObjectStatement, TextFindsItsFontAndReadsItsParameters)
{
    const Parsed p("#declare S = \"Hi\";\n"
                   "text { ttf \"timrom.ttf\" concat(S, \"!\") 0.25, <0.1, 0, 0> scale 2 }\n");
    ASSERT_TRUE(p.scene) << p.firstError();
    const auto& text = std::get<scene::Text>(p.object(0).shape);
    EXPECT_EQ(text.font, "timrom.ttf");
    EXPECT_NE(text.fontPath.find("timrom.ttf"), std::string::npos); // POV-Ray's include folder
    EXPECT_EQ(text.string, "Hi!");
    EXPECT_EQ(text.thickness, 0.25);
    EXPECT_EQ(text.offset, glm::dvec3(0.1, 0, 0));
    const Parsed missing("text { ttf \"nofont.ttf\" \"x\" 1, 0 }");
    EXPECT_NE(missing.firstError().find("scene.pov:1:12: error: cannot find font file"),
              std::string::npos)
        << missing.firstError();
}

TEST(ObjectStatement, InternalFontsAreTheFontsPovRayShips)
{
    // povray's max_extent of text { internal N "A" 1, 0 } equals that of these files.
    const Parsed p("text { internal 0 \"A\" 1, 0 }\ntext { internal 3 \"A\" 1, 0 }\n");
    ASSERT_TRUE(p.scene) << p.firstError();
    EXPECT_EQ(std::get<scene::Text>(p.object(0).shape).font, "povlogo.ttf");
    EXPECT_EQ(std::get<scene::Text>(p.object(1).shape).font, "crystal.ttf");
    EXPECT_NE(Parsed("text { internal 7 \"A\" 1, 0 }").firstError().find("internal font 7"),
              std::string::npos);
}
