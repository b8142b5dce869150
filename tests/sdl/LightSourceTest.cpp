// SPDX-License-Identifier: MIT
// light_source as POV-Ray 3.7 reads it (pov-model.md §4): spotlight and cylinder defaults, the
// keyword-order rules (checked with povray), area_light grids, looks_like and transforms.
#include "TestScene.h"

#include <gtest/gtest.h>

using namespace osgPov;
using sdltest::TestScene;

namespace
{

const scene::LightSource& onlyLight(const TestScene& t)
{
    EXPECT_TRUE(t.scene) << t.diagnostics();
    static const scene::LightSource none;
    return t.scene && t.scene->lights.size() == 1 ? t.scene->lights[0] : none;
}

} // namespace

TEST(LightSource, SpotlightDefaultsAndValues)
{
    const TestScene d("light_source { <0, 5, 0> rgb 1 spotlight point_at 0 }");
    const scene::LightSource& l = onlyLight(d);
    EXPECT_EQ(l.type, scene::LightSource::Type::Spot);
    EXPECT_DOUBLE_EQ(l.radius, 30.0);
    EXPECT_DOUBLE_EQ(l.falloff, 45.0);
    EXPECT_DOUBLE_EQ(l.tightness, 0.0);
    EXPECT_EQ(l.pointAt, glm::dvec3(0.0));

    const TestScene v("light_source { <0, 5, 0> rgb 1 spotlight radius 10 falloff 15 "
                      "tightness 20 point_at <1, 0, 0> }");
    EXPECT_DOUBLE_EQ(onlyLight(v).radius, 10.0);
    EXPECT_DOUBLE_EQ(onlyLight(v).falloff, 15.0);
    EXPECT_DOUBLE_EQ(onlyLight(v).tightness, 20.0);
}

TEST(LightSource, CylinderDefaults)
{
    const TestScene t("light_source { <0, 5, 0> rgb 1 cylinder point_at 0 }");
    EXPECT_EQ(onlyLight(t).type, scene::LightSource::Type::Cylinder);
    EXPECT_DOUBLE_EQ(onlyLight(t).radius, 0.75);
    EXPECT_DOUBLE_EQ(onlyLight(t).falloff, 1.0);
}

TEST(LightSource, ConeKeywordsNeedTheTypeFirst)
{
    // povray: "Keyword 'radius' cannot be used with standard light source".
    TestScene("light_source { 0 rgb 1 radius 10 spotlight }")
        .expectFirstError("1:24", "'radius' cannot be used with a standard light source");
    TestScene("light_source { 0 rgb 1 tightness 10 cylinder }")
        .expectFirstError("1:24", "'tightness' cannot be used");
    TestScene("light_source { 0 rgb 1 point_at <0, 1, 0> parallel }")
        .expectFirstError("1:24", "'point_at' cannot be used");
    // parallel first makes point_at legal.
    const TestScene ok("light_source { 0 rgb 1 parallel point_at <0, -1, 0> }");
    EXPECT_TRUE(onlyLight(ok).parallel);
}

TEST(LightSource, ShadowlessAfterSpotlightMakesAPointLight)
{
    const TestScene after("light_source { 0 rgb 1 spotlight shadowless }");
    EXPECT_EQ(onlyLight(after).type, scene::LightSource::Type::Point);
    EXPECT_TRUE(onlyLight(after).shadowless);
    const TestScene before("light_source { 0 rgb 1 shadowless spotlight }");
    EXPECT_EQ(onlyLight(before).type, scene::LightSource::Type::Spot);
    EXPECT_TRUE(onlyLight(before).shadowless);
}

TEST(LightSource, AreaLightGridAndModifiers)
{
    const TestScene t("light_source { <0, 5, 0> rgb 1 area_light <4, 0, 0>, <0, 0, 2>, 5, 3 "
                      "adaptive 1 jitter circular orient area_illumination on }");
    const scene::LightSource& l = onlyLight(t);
    EXPECT_TRUE(l.isArea);
    EXPECT_EQ(l.area.axis1, glm::dvec3(4, 0, 0));
    EXPECT_EQ(l.area.axis2, glm::dvec3(0, 0, 2));
    EXPECT_EQ(l.area.size1, 5);
    EXPECT_EQ(l.area.size2, 3);
    EXPECT_EQ(l.area.adaptive, 1);
    EXPECT_TRUE(l.area.jitter);
    EXPECT_TRUE(l.area.circular);
    // orient needs a square grid (as POV-Ray warns).
    EXPECT_FALSE(l.area.orient);
    EXPECT_NE(t.diagnostics().find("orient needs circular"), std::string::npos);
    EXPECT_TRUE(l.area.areaIllumination);

    TestScene("light_source { 0 rgb 1 area_light x, z, 0, 3 }")
        .expectFirstError("1:41", "area_light sizes must be between 1 and 10000");
}

TEST(LightSource, TransformsMoveThePointsAndTurnTheAxes)
{
    const TestScene t("light_source { <1, 0, 0> rgb 1 spotlight point_at <1, -1, 0> "
                      "area_light <2, 0, 0>, <0, 0, 2>, 2, 2 rotate z*90 translate <0, 5, 0> }");
    const scene::LightSource& l = onlyLight(t);
    EXPECT_NEAR(l.position.x, 0.0, 1e-12);
    EXPECT_NEAR(l.position.y, 6.0, 1e-12);
    EXPECT_NEAR(l.pointAt.x, 1.0, 1e-12);
    EXPECT_NEAR(l.pointAt.y, 6.0, 1e-12);
    EXPECT_NEAR(l.area.axis1.y, 2.0, 1e-12); // a direction: rotated, not translated
    EXPECT_NEAR(l.area.axis1.x, 0.0, 1e-12);
}

TEST(LightSource, LooksLikeIsMovedToTheLightAndCastsNoShadow)
{
    const TestScene t("light_source { <0, 5, 0> rgb 1 looks_like { sphere { 0, 0.5 } } "
                      "translate <1, 0, 0> }");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    ASSERT_EQ(t.scene->objects.size(), 1u);
    const scene::Object& o = t.object(0);
    EXPECT_TRUE(o.noShadow);
    const glm::dvec3 centre = o.transform.point(glm::dvec3(0.0));
    EXPECT_NEAR(centre.x, 1.0, 1e-12);
    EXPECT_NEAR(centre.y, 5.0, 1e-12);
    EXPECT_NEAR(t.scene->lights.at(0).position.x, 1.0, 1e-12);

    // A declared object, with modifiers, as in qtvr/qtvrpanorama.pov.
    const TestScene d(
        "#declare Sun = sphere { 0, 6 }\n"
        "light_source { 0 rgb 1 looks_like { Sun scale 2 } translate <-100, 50, 0> }");
    ASSERT_TRUE(d.scene) << d.diagnostics();
    ASSERT_EQ(d.scene->objects.size(), 1u);
    EXPECT_NEAR(d.object(0).transform.point(glm::dvec3(1, 0, 0)).x, -98.0, 1e-12);
    EXPECT_TRUE(d.object(0).noShadow);
}

// radiosity/cornell.pov: `light_source { SubPatch translate ... }` of a declared area spotlight.
TEST(LightSource, DeclaredLightIsCopiedAndMovedOn)
{
    const TestScene t("#declare L = light_source { <1, 5, 0> rgb <1, 0.5, 0.25> spotlight "
                      "radius 10 point_at <1, 0, 0> area_light x, z, 2, 2 "
                      "looks_like { sphere { 0, 0.5 } } }\n"
                      "light_source { L translate <2, 0, 0> }\n"
                      "light_source { L falloff 20 }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    ASSERT_EQ(t.scene->lights.size(), 2u); // the declaration itself lights nothing
    const scene::LightSource& moved = t.scene->lights[0];
    EXPECT_EQ(moved.type, scene::LightSource::Type::Spot);
    EXPECT_NEAR(moved.position.x, 3.0, 1e-12);
    EXPECT_NEAR(moved.position.y, 5.0, 1e-12);
    EXPECT_NEAR(moved.pointAt.x, 3.0, 1e-12);
    EXPECT_DOUBLE_EQ(moved.radius, 10.0);
    EXPECT_TRUE(moved.isArea);
    EXPECT_EQ(moved.area.size1, 2);
    EXPECT_NEAR(moved.color.y, 0.5, 1e-12);
    const scene::LightSource& changed = t.scene->lights[1];
    EXPECT_NEAR(changed.position.x, 1.0, 1e-12);
    EXPECT_DOUBLE_EQ(changed.falloff, 20.0); // a cone keyword on the copy: it is a spotlight
    // Each use places its own looks_like object, moved with its light.
    ASSERT_EQ(t.scene->objects.size(), 2u);
    EXPECT_NEAR(t.object(0).transform.point(glm::dvec3(0.0)).x, 3.0, 1e-12);
    EXPECT_NEAR(t.object(1).transform.point(glm::dvec3(0.0)).x, 1.0, 1e-12);
    EXPECT_TRUE(t.object(0).noShadow);
}

TEST(LightSource, LightsInsideCsgAndObjectsOfLightsMoveWithThem)
{
    const TestScene t("#declare S = light_source { <0, 5, 0> rgb 1 spotlight point_at 0\n"
                      "  looks_like { sphere { 0, 0.1 } } }\n"
                      "#declare U = union { light_source { <1, 2, 3> rgb 0.5 }\n"
                      "  object { S rotate z*90 } sphere { 0, 1 } translate x }\n"
                      "object { U translate y }\n"
                      "object { S translate z }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    ASSERT_EQ(t.scene->lights.size(), 3u);
    const auto near = [](const glm::dvec3& a, const glm::dvec3& b)
    { return glm::length(a - b) < 1e-9; };
    // In the union: its translate, then the object's.
    EXPECT_TRUE(near(t.scene->lights[0].position, glm::dvec3(2.0, 3.0, 3.0)));
    EXPECT_DOUBLE_EQ(t.scene->lights[0].color.x, 0.5);
    // object { S rotate } in the union: rotated, then moved with it; point_at too.
    EXPECT_EQ(t.scene->lights[1].type, scene::LightSource::Type::Spot);
    EXPECT_TRUE(near(t.scene->lights[1].position, glm::dvec3(-4.0, 1.0, 0.0)));
    EXPECT_TRUE(near(t.scene->lights[1].pointAt, glm::dvec3(1.0, 1.0, 0.0)));
    // object { S } on its own lights the scene.
    EXPECT_TRUE(near(t.scene->lights[2].position, glm::dvec3(0.0, 5.0, 1.0)));
    // Each placed its looks_like object where it is; the union keeps its sphere only.
    ASSERT_EQ(t.scene->objects.size(), 3u);
    int looksLike = 0;
    for (const scene::Object& o : t.scene->objects)
    {
        if (const auto* csg = std::get_if<scene::Csg>(&o.shape))
        {
            EXPECT_EQ(csg->children->size(), 1u);
        }
        else
        {
            ++looksLike;
            EXPECT_TRUE(o.noShadow);
        }
    }
    EXPECT_EQ(looksLike, 2);
    EXPECT_TRUE(t.scene->unrendered.empty());
}
