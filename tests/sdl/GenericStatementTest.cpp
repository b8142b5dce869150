// SPDX-License-Identifier: MIT
// The generic grammar (sdl #3): statements without a typed scene model are kept as
// scene::GenericItem trees with every value evaluated. Several snippets come from POV-Ray 3.7's
// own sample scenes (the file is named above each).
#include "TestScene.h"

#include "sdl/Token.h"

#include "scene/Diagnostics.h"
#include "scene/GenericItem.h"
#include "scene/Object.h"

#include <gtest/gtest.h>

#include <string>
#include <variant>

using namespace osgPov;

namespace
{

struct Parsed : sdltest::TestScene
{
    explicit Parsed(const std::string& text) : TestScene(text, {}, "scene.pov") {}

    /// The generic items, objects' first: an unrendered shape's item, or the untyped modifiers
    /// of a typed object; then the other statements (fog, sky_sphere, ...).
    std::vector<scene::GenericItemRef> items() const
    {
        std::vector<scene::GenericItemRef> out;
        for (const scene::Object& o : scene->objects)
        {
            if (const auto* u = std::get_if<scene::UnrenderedShape>(&o.shape))
            {
                out.push_back(u->item);
            }
            else if (o.unrendered)
            {
                out.push_back(o.unrendered);
            }
        }
        out.insert(out.end(), scene->unrendered.begin(), scene->unrendered.end());
        return out;
    }

    /// The scene owns the item, so the reference outlives the vector.
    const scene::GenericItem& item(std::size_t i) const { return *items().at(i); }
};

/// The nested block of `entry`, failing the test when it is none.
const scene::GenericItem& blockOf(const scene::GenericEntry& entry)
{
    const scene::GenericItem* block = entry.block();
    EXPECT_NE(block, nullptr) << entry.keyword;
    static const scene::GenericItem empty;
    return block ? *block : empty;
}

double floatAt(const scene::GenericEntry& entry, std::size_t i)
{
    const double* f = std::get_if<double>(&entry.values.at(i));
    EXPECT_NE(f, nullptr) << entry.keyword << " value " << i;
    return f ? *f : -999.0;
}

scene::GenericVector vectorAt(const scene::GenericEntry& entry, std::size_t i)
{
    const scene::GenericVector* v = std::get_if<scene::GenericVector>(&entry.values.at(i));
    EXPECT_NE(v, nullptr) << entry.keyword << " value " << i;
    return v ? *v : scene::GenericVector{};
}

void expectError(const Parsed& p, const std::string& place, const std::string& inMessage)
{
    p.expectFirstError(place, inMessage);
}

} // namespace

TEST(GenericStatement, GenericShapeKeepsEntriesAndModifiersInOrder)
{
    const Parsed p("light_group {\n"
                   "  sphere { <0, 1, 0>, 0.5, 1 }\n"
                   "  cylinder { 0, y, 0.2, 1 }\n"
                   "  translate <1, 2, 3> hollow\n"
                   "}\n");
    ASSERT_TRUE(p.scene) << p.diagnostics();
    ASSERT_EQ(p.scene->objects.size(), 1u);
    EXPECT_TRUE(p.scene->unrendered.empty());
    ASSERT_EQ(p.items().size(), 1u);
    const scene::GenericItem& u = p.item(0);
    EXPECT_EQ(u.keyword, "light_group");
    EXPECT_FALSE(u.supplementsTyped);
    EXPECT_EQ(u.loc.line, 1u);
    EXPECT_EQ(u.loc.column, 1u);
    ASSERT_EQ(u.entries.size(), 4u);
    EXPECT_EQ(u.entries[0].keyword, "sphere");
    EXPECT_EQ(u.entries[0].loc.line, 2u);
    const scene::GenericItem& s = blockOf(u.entries[0]);
    ASSERT_EQ(s.entries.size(), 1u);
    EXPECT_EQ(s.entries[0].keyword, "");
    ASSERT_EQ(s.entries[0].values.size(), 3u);
    EXPECT_EQ(vectorAt(s.entries[0], 0)[1], 1.0);
    EXPECT_EQ(floatAt(s.entries[0], 1), 0.5);
    const scene::GenericItem& c = blockOf(u.entries[1]);
    ASSERT_EQ(c.entries.size(), 1u);
    EXPECT_EQ(c.entries[0].values.size(), 4u);
    EXPECT_EQ(u.entries[2].keyword, "translate");
    EXPECT_EQ(vectorAt(u.entries[2], 0)[2], 3.0);
    EXPECT_EQ(u.entries[3].keyword, "hollow");
}

TEST(GenericStatement, GenericShapesNestInTypedCsg)
{
    const Parsed p("difference { box { -1, 1 } intersection { sphere { 0, 1.2 } "
                   "light_group { sphere { 0, 1 } translate <1, 0, 0> } } "
                   "rotate y*45 }\n");
    ASSERT_TRUE(p.scene) << p.diagnostics();
    ASSERT_EQ(p.scene->objects.size(), 1u);
    const auto& d = std::get<scene::Csg>(p.scene->objects[0].shape);
    EXPECT_EQ(d.kind, scene::CsgKind::Difference);
    ASSERT_EQ(d.children->size(), 2u);
    const auto& i = std::get<scene::Csg>(d.children->at(1).shape);
    EXPECT_EQ(i.kind, scene::CsgKind::Intersection);
    ASSERT_EQ(i.children->size(), 2u);
    const auto& group = std::get<scene::UnrenderedShape>(i.children->at(1).shape);
    EXPECT_EQ(group.item->keyword, "light_group");
    EXPECT_EQ(vectorAt(group.item->entries.at(1), 0)[0], 1.0);
}

TEST(GenericStatement, SplineFlagsLeaveThePointsToTheBlock)
{
    // A sphere sweep in a light_group (read as a block: nothing typed reads groups yet).
    const Parsed p("light_group { sphere_sweep { cubic_spline 4, <0, 0, 0>, 0.1, <1, 0, 0>, 0.1, "
                   "<1, 1, 0>, 0.1, <0, 1, 0>, 0.1 tolerance 0.01 } }\n");
    ASSERT_TRUE(p.scene) << p.diagnostics();
    const scene::GenericItem& sweep = blockOf(p.item(0).entries.at(0));
    ASSERT_EQ(sweep.entries.size(), 3u);
    EXPECT_EQ(sweep.entries[0].keyword, "cubic_spline");
    EXPECT_TRUE(sweep.entries[0].values.empty());
    EXPECT_EQ(sweep.entries[1].keyword, "");
    EXPECT_EQ(sweep.entries[1].values.size(), 9u);
    EXPECT_EQ(sweep.entries[2].keyword, "tolerance");
}

// subsurface/subsurface.pov and qtvr/qtvrpanorama.pov
TEST(GenericStatement, SkySphereWithMapsFromSampleScenes)
{
    const Parsed p("sky_sphere {\n"
                   "  pigment {\n"
                   "    gradient y\n"
                   "    color_map {\n"
                   "      [0.0 rgb <0.6,0.7,1.0>]\n"
                   "      [0.7 rgb <0.0,0.1,0.8>]\n"
                   "    }\n"
                   "  }\n"
                   "}\n"
                   "sky_sphere\n"
                   "{\n"
                   "  pigment\n"
                   "  {\n"
                   "    average\n"
                   "    pigment_map\n"
                   "    {\n"
                   "      [ gradient y  // gradient sky\n"
                   "        color_map { [0.0 color blue 0.2] [1.0 color rgb 1] } ]\n"
                   "      [ bozo turbulence 0.7 scale <0.5,0.1,0.5>  // and clouds\n"
                   "        color_map { [0.7 rgbf <0.8,0.8,1,1>] [0.8 color rgbf "
                   "<0.5,0.5,0.5,0.8>] [1.0 rgb 1]} ]\n"
                   "    }\n"
                   "  }\n"
                   "}\n");
    ASSERT_TRUE(p.scene) << p.diagnostics();
    // Skies are typed (the later one replaces the earlier, as in POV-Ray), and so is the
    // average of a pigment map whose weights are left out (1 each).
    EXPECT_TRUE(p.scene->unrendered.empty());
    ASSERT_TRUE(p.scene->skySphere);
    ASSERT_EQ(p.scene->skySphere->pigments.size(), 1u);
    const scene::Pigment& sky = p.scene->skySphere->pigments[0];
    ASSERT_TRUE(sky.pattern);
    EXPECT_FALSE(sky.unrendered);
    EXPECT_EQ(sky.pattern->pattern.kind, scene::PatternKind::Average);
    ASSERT_EQ(sky.pattern->pigmentMap.size(), 2u);
    EXPECT_EQ(sky.pattern->pigmentMap[0].value, 1.0);
    EXPECT_EQ(sky.pattern->pigmentMap[1].value, 1.0);
    const scene::Pigment& clouds = *sky.pattern->pigmentMap[1].pigment;
    ASSERT_TRUE(clouds.pattern);
    EXPECT_EQ(clouds.pattern->pattern.kind, scene::PatternKind::Bozo);
    EXPECT_EQ(clouds.pattern->pattern.turbulence, glm::dvec3(0.7));
    EXPECT_EQ(clouds.pattern->colorMap.size(), 3u);
}

TEST(GenericStatement, FogRainbowAndAtmosphericMedia)
{
    const Parsed p("fog { distance 150 color rgb <0.3, 0.5, 0.2> fog_type 2 fog_offset 25 "
                   "fog_alt 1 turbulence <0.5, 0.5, 1> }\n"
                   "rainbow { angle 42.5 width 5 distance 1.0e7 direction <-0.2, -0.2, 1> "
                   "jitter 0.01 color_map { [0.000 color rgbt <1, 0, 0, 1>] [1.0 color rgbt "
                   "<1, 0, 1, 1>] } }\n"
                   "media { scattering { 1, rgb 0.01 extinction 0.5 } samples 1, 10 "
                   "method 3 intervals 1 }\n");
    ASSERT_TRUE(p.scene) << p.diagnostics();
    // The fog is typed (FogParseTest.cpp); rainbow and media stay generic.
    ASSERT_EQ(p.scene->fogs.size(), 1u);
    EXPECT_EQ(p.scene->fogs[0].type, 2);
    EXPECT_TRUE(p.scene->fogs[0].turbulent);
    ASSERT_EQ(p.scene->unrendered.size(), 2u);
    EXPECT_EQ(p.item(0).keyword, "rainbow");
    EXPECT_EQ(floatAt(*p.item(0).find("distance"), 0), 1.0e7);
    const scene::GenericItem& media = p.item(1);
    const scene::GenericEntry* samples = media.find("samples");
    ASSERT_NE(samples, nullptr);
    EXPECT_EQ(samples->values.size(), 2u);
    const scene::GenericItem& scattering = blockOf(*media.find("scattering"));
    ASSERT_EQ(scattering.entries.size(), 2u);
    EXPECT_EQ(scattering.entries[0].values.size(), 2u);
    EXPECT_EQ(scattering.entries[1].keyword, "extinction");
}

TEST(GenericStatement, TypedObjectKeepsRenderingWithUntypedModifiers)
{
    const Parsed p("sphere { 0, 1 pigment { rgb <1, 0, 0> }\n"
                   "  interior { ior 1.5 fade_distance 2 }\n"
                   "  normal { bumps 0.4 scale 0.2 }\n"
                   "  translate x photons { target reflection on } }\n");
    ASSERT_TRUE(p.scene) << p.diagnostics();
    ASSERT_EQ(p.scene->objects.size(), 1u);
    const scene::Object& o = p.scene->objects[0];
    EXPECT_EQ(o.texture.pigment.color.rgb.r, 1.0);
    EXPECT_DOUBLE_EQ(o.transform.point(glm::dvec3(0.0)).x, 1.0);
    ASSERT_EQ(p.items().size(), 1u);
    const scene::GenericItem& rest = p.item(0);
    EXPECT_TRUE(rest.supplementsTyped);
    EXPECT_EQ(rest.keyword, "sphere");
    // The normal is typed now: on the texture, not among the untyped modifiers.
    ASSERT_TRUE(o.texture.normal.pattern);
    EXPECT_EQ(o.texture.normal.pattern->pattern.pattern.kind, scene::PatternKind::Bumps);
    EXPECT_EQ(o.texture.normal.pattern->amount, 0.4);
    ASSERT_EQ(rest.entries.size(), 2u);
    EXPECT_EQ(rest.entries[0].keyword, "interior");
    EXPECT_EQ(floatAt(*blockOf(rest.entries[0]).find("ior"), 0), 1.5);
    const scene::GenericItem& photons = blockOf(rest.entries[1]);
    ASSERT_EQ(photons.entries.size(), 2u);
    EXPECT_EQ(floatAt(photons.entries[1], 0), 1.0); // reflection on
}

TEST(GenericStatement, ObjectOfDeclaredTypedObjectStaysTyped)
{
    const Parsed p("#declare S = sphere { 0, 2 pigment { rgb 1 } }\n"
                   "object { S translate <0, 3, 0> no_shadow }\n"
                   "object { S }\n");
    ASSERT_TRUE(p.scene) << p.diagnostics();
    EXPECT_TRUE(p.scene->unrendered.empty());
    ASSERT_EQ(p.scene->objects.size(), 2u);
    const scene::Object& o = p.scene->objects[0];
    EXPECT_EQ(std::get<scene::Sphere>(o.shape).radius, 2.0);
    EXPECT_DOUBLE_EQ(o.transform.point(glm::dvec3(0.0)).y, 3.0);
    EXPECT_TRUE(o.noShadow);
    EXPECT_EQ(o.loc.line, 2u);
    EXPECT_FALSE(p.scene->objects[1].noShadow);
}

TEST(GenericStatement, DeclaredTypedObjectWithUntypedModifiers)
{
    const Parsed p("#declare Glass = sphere { 0, 1 interior { ior 1.5 } }\n"
                   "object { Glass scale 2 }\n");
    ASSERT_TRUE(p.scene) << p.diagnostics();
    ASSERT_EQ(p.scene->objects.size(), 1u);
    ASSERT_EQ(p.items().size(), 1u);
    EXPECT_TRUE(p.item(0).supplementsTyped);
    EXPECT_EQ(p.item(0).entries.at(0).keyword, "interior");
}

TEST(GenericStatement, DeclaredGenericShapesAreCopiedAndExtended)
{
    const Parsed p("#declare C = light_group { sphere { 0, 1 } }\n"
                   "#declare N = normal { bumps 0.4 }\n"
                   "#declare P = pigment { rgb <0, 1, 0> }\n"
                   "object { C translate x normal { N } pigment { P } }\n"
                   "object { C }\n");
    ASSERT_TRUE(p.scene) << p.diagnostics();
    ASSERT_EQ(p.scene->objects.size(), 2u);
    const scene::Object& moved = p.scene->objects[0];
    EXPECT_EQ(moved.loc.line, 4u);
    const auto& sweep = std::get<scene::UnrenderedShape>(moved.shape);
    EXPECT_EQ(sweep.item->keyword, "light_group");
    EXPECT_EQ(sweep.item->entries.size(), 1u); // the declared item itself is unchanged
    EXPECT_DOUBLE_EQ(moved.transform.point(glm::dvec3(0.0)).x, 1.0);
    EXPECT_EQ(moved.texture.pigment.color.rgb.g, 1.0);
    // A declared normal is typed: the texture's normal is its copy.
    EXPECT_FALSE(moved.unrendered);
    EXPECT_FALSE(moved.texture.normal.unrendered);
    ASSERT_TRUE(moved.texture.normal.pattern);
    EXPECT_EQ(moved.texture.normal.pattern->pattern.pattern.kind, scene::PatternKind::Bumps);
    EXPECT_EQ(moved.texture.normal.pattern->amount, 0.4);
    const scene::Object& plain = p.scene->objects[1];
    EXPECT_EQ(std::get<scene::UnrenderedShape>(plain.shape).item, sweep.item); // shared
    EXPECT_FALSE(plain.unrendered);
}

TEST(GenericStatement, TypedObjectsInsideCsgAreCopiedWithTheirModifiers)
{
    const Parsed p("#declare S = sphere { 0, 1 }\n"
                   "union { object { S } object { S translate x } }\n");
    ASSERT_TRUE(p.scene) << p.diagnostics();
    ASSERT_EQ(p.scene->objects.size(), 1u);
    const auto& u = std::get<scene::Csg>(p.scene->objects[0].shape);
    ASSERT_EQ(u.children->size(), 2u);
    EXPECT_TRUE(u.children->at(0).transform.isIdentity());
    EXPECT_DOUBLE_EQ(u.children->at(1).transform.point(glm::dvec3(0.0)).x, 1.0);
}

TEST(GenericStatement, TextureLayersAndDeclaredTexturesInGenericObjects)
{
    const Parsed p("#declare T = texture { pigment { rgb 1 } finish { phong 1 } }\n"
                   "light_group { sphere { 0, 1 }\n"
                   "  texture { T }\n"
                   "  texture { pigment { checker color rgb 1 color rgbt <0, 0, 0, 1> "
                   "scale 0.1 } }\n"
                   "  texture { pigment { granite color_map { [0 rgbt 1] [1 rgbt 0] } } "
                   "normal { granite 0.3 } finish { reflection { 0.1, 0.5 fresnel on } "
                   "conserve_energy } }\n"
                   "}\n");
    ASSERT_TRUE(p.scene) << p.diagnostics();
    const scene::GenericItem& shape = p.item(0);
    ASSERT_EQ(shape.entries.size(), 4u);
    const scene::GenericItem& first = blockOf(shape.entries[1]);
    EXPECT_TRUE(std::holds_alternative<std::shared_ptr<const scene::Texture>>(
        first.entries.at(0).values.at(0)));
    const scene::GenericItem& checker = blockOf(blockOf(shape.entries[2]).entries.at(0));
    ASSERT_EQ(checker.entries.size(), 4u);
    EXPECT_EQ(checker.entries[0].keyword, "checker");
    EXPECT_EQ(checker.entries[2].keyword, "color");
    EXPECT_EQ(vectorAt(checker.entries[2], 0)[4], 1.0);
    const scene::GenericItem& third = blockOf(shape.entries[3]);
    const scene::GenericItem& finish = blockOf(*third.find("finish"));
    const scene::GenericItem& reflection = blockOf(finish.entries.at(0));
    EXPECT_EQ(reflection.entries.at(0).values.size(), 2u);
    EXPECT_EQ(finish.entries.at(1).keyword, "conserve_energy");
}

TEST(GenericStatement, MatrixKeepsTwelveNumbers)
{
    const Parsed p("light_group { threshold 0.6 sphere { <0.75, 0, 0>, 1, 1 } "
                   "cylinder { -x, x, 0.5, -1 } matrix <1, 0, 0, 0, 1, 0, 0.5, 0, 1, 0, 0, 0> "
                   "}\n");
    ASSERT_TRUE(p.scene) << p.diagnostics();
    const scene::GenericEntry* m = p.item(0).find("matrix");
    ASSERT_NE(m, nullptr);
    ASSERT_EQ(m->values.size(), 12u);
    EXPECT_EQ(floatAt(*m, 6), 0.5);
    const scene::GenericItem& component = blockOf(p.item(0).entries.at(1));
    EXPECT_EQ(component.entries.at(0).values.size(), 3u);
}

TEST(GenericStatement, TypedStatementsKeepTheirUntypedParts)
{
    const Parsed p("global_settings { assumed_gamma 1 max_trace_level 10\n"
                   "  radiosity { pretrace_start 0.08 pretrace_end 0.04 count 35 } }\n"
                   "camera { location <0, 1, -5> look_at 0 aperture 0.4 blur_samples 20 "
                   "focal_point <0, 1, 0> }\n"
                   "light_source { <10, 10, -10> color rgb 1 spotlight radius 10 falloff 15 "
                   "point_at 0 area_light <5, 0, 0>, <0, 0, 5>, 5, 5 adaptive 1 jitter }\n");
    ASSERT_TRUE(p.scene) << p.diagnostics();
    EXPECT_EQ(p.scene->globals.maxTraceLevel, 10);
    ASSERT_TRUE(p.scene->camera);
    ASSERT_EQ(p.scene->lights.size(), 1u);
    // The light's spotlight and area_light are typed now (LightSourceTest).
    ASSERT_EQ(p.scene->unrendered.size(), 2u);
    EXPECT_EQ(p.item(0).keyword, "global_settings");
    EXPECT_TRUE(p.item(0).supplementsTyped);
    EXPECT_EQ(p.item(0).entries.at(0).keyword, "radiosity");
    EXPECT_EQ(p.item(1).keyword, "camera");
    EXPECT_EQ(p.item(1).entries.size(), 3u);
    EXPECT_EQ(p.scene->lights[0].area.size1, 5);
}

// What the gathered light depends on is typed; POV-Ray's defaults otherwise (3.7's docs).
TEST(GenericStatement, RadiositySettingsAreTyped)
{
    const Parsed none("global_settings { assumed_gamma 1 }\n");
    ASSERT_TRUE(none.scene) << none.diagnostics();
    EXPECT_FALSE(none.scene->globals.radiosity.has_value());
    const Parsed defaults("global_settings { radiosity { count 35 } }\n");
    ASSERT_TRUE(defaults.scene) << defaults.diagnostics();
    ASSERT_TRUE(defaults.scene->globals.radiosity.has_value());
    EXPECT_EQ(defaults.scene->globals.radiosity->brightness, 1.0);
    EXPECT_EQ(defaults.scene->globals.radiosity->recursionLimit, 2);
    EXPECT_EQ(defaults.scene->globals.radiosity->grayThreshold, 0.0);
    const Parsed set("global_settings { radiosity { brightness 0.5*3 recursion_limit 3 "
                     "gray_threshold 0.25 adc_bailout 0.01/2 } }\n");
    ASSERT_TRUE(set.scene) << set.diagnostics();
    ASSERT_TRUE(set.scene->globals.radiosity.has_value());
    EXPECT_EQ(set.scene->globals.radiosity->brightness, 1.5);
    EXPECT_EQ(set.scene->globals.radiosity->recursionLimit, 3);
    EXPECT_EQ(set.scene->globals.radiosity->grayThreshold, 0.25);
    EXPECT_EQ(set.scene->globals.radiosity->loc.line, 1u);
    expectError(Parsed("global_settings {\n radiosity { recursion_limit 0 } }\n"), "2:14",
                "recursion_limit must be 1 to 20");
}

// bsp/Tango.pov, textures/patterns/fractals3.pov, radiosity/cornell.pov
TEST(GenericStatement, SampleSceneQuirks)
{
    const Parsed p("light_source {0*x color rgb 2.9 area_light <8,0,0> <0,0,8> 8, 8 adaptive 2 "
                   "jitter circular orient translate <100,0,-100>}\n"
                   "box { <-2,-2,0><2,2,.1> }\n"
                   "#declare Patch = light_source { <0, 10, 0> rgb 1 area_light x, z, 2, 2 }\n"
                   "light_source { Patch translate <1, 0, 0> }\n");
    ASSERT_TRUE(p.scene) << p.diagnostics();
    ASSERT_EQ(p.scene->lights.size(), 2u);
    EXPECT_DOUBLE_EQ(p.scene->lights[0].position.x, 100.0);
    // Axes without a comma between them; the typed light holds the whole grid.
    const scene::AreaLight& area = p.scene->lights[0].area;
    EXPECT_EQ(area.axis2, glm::dvec3(0, 0, 8));
    EXPECT_EQ(area.size2, 8);
    EXPECT_EQ(area.adaptive, 2);
    EXPECT_TRUE(area.jitter && area.circular && area.orient);
    EXPECT_EQ(std::get<scene::Box>(p.scene->objects.at(0).shape).corner2.z, 0.1);
    // The declared light, copied and moved on: typed (LightSource.DeclaredLightIsCopied...).
    EXPECT_DOUBLE_EQ(p.scene->lights[1].position.x, 1.0);
    EXPECT_EQ(p.scene->lights[1].area.size1, 2);
    EXPECT_TRUE(p.scene->unrendered.empty());
}

TEST(GenericStatement, DirectivesRunInsideGenericBlocks)
{
    const Parsed p("light_group { sphere { 0, 1, 1 }\n#declare R = 2;\n sphere { 0, R, 1 } }\n");
    ASSERT_TRUE(p.scene) << p.diagnostics();
    const scene::GenericItem& second = blockOf(p.item(0).entries.at(1));
    EXPECT_EQ(floatAt(second.entries.at(0), 1), 2.0);
}

TEST(GenericStatement, UnclosedBlocksNameTheirOpening)
{
    expectError(Parsed("union {\n  sphere { 0, 1 }\n"), "1:7", "'}' expected to close 'union {'");
    expectError(Parsed("fog { color_map { [0 rgb 1\n"), "1:19", "']'");
    expectError(Parsed("isosurface { function { x + \n"), "1:23", "'function {'");
}

TEST(GenericStatement, BadEntriesAreErrorsWithTheirPlace)
{
    expectError(Parsed("union { sphere { 0, 1 } ) }\n"), "1:25", "union");
    expectError(Parsed("#declare A = array[2]\nunion { A }\n"), "2:9", "array");
    expectError(Parsed("object { Missing }\n"), "1:10", "undeclared");
    expectError(Parsed("#declare F = 1;\nobject { F }\n"), "2:10", "object identifier");
    expectError(Parsed("light_group { matrix <1, 2, 3> }\n"), "1:30", "matrix");
    expectError(Parsed("sphere { 0, 1 sky y }\n"), "1:15", "sky"); // still an error
}

TEST(GenericStatement, DeepNestingFailsCleanly)
{
    std::string text;
    for (int i = 0; i < 2000; ++i)
    {
        text += "union { ";
    }
    const Parsed p(text);
    EXPECT_FALSE(p.scene.has_value());
    EXPECT_NE(p.firstError().find("nested too deeply"), std::string::npos) << p.firstError();

    std::string brackets = "fog { color_map { ";
    for (int i = 0; i < 2000; ++i)
    {
        brackets += "[ ";
    }
    const Parsed q(brackets);
    EXPECT_FALSE(q.scene.has_value());
    EXPECT_NE(q.firstError().find("nested too deeply"), std::string::npos) << q.firstError();
}

TEST(GenericStatement, EveryPrefixFailsCleanly)
{
    const std::string scene =
        "#declare S = sphere { 0, 1 }\n"
        "union { object { S } cylinder { 0, y, 0.5 open }\n"
        "  texture { pigment { checker color rgb 1 color rgb 0 } }\n"
        "  interior { ior 1.3 } }\n"
        "fog { distance 10 color_map { [0 rgb 1] [1, 2 rgb 0] } }\n"
        "isosurface { function { x*x - y } matrix <1,0,0,0,1,0,0,0,1,0,0,0> }\n";
    ASSERT_TRUE(Parsed(scene).scene.has_value()) << Parsed(scene).diagnostics();
    for (std::size_t n = 0; n < scene.size(); ++n)
    {
        SCOPED_TRACE("prefix of " + std::to_string(n) + " characters");
        const Parsed p(scene.substr(0, n));
        if (!p.scene)
        {
            ASSERT_TRUE(p.sink.hasErrors());
            EXPECT_TRUE(p.sink.firstError()->loc.valid());
        }
    }
}
