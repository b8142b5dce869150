// SPDX-License-Identifier: MIT
// Pigment patterns as the parser reads them: the pattern word and its list entries, colour
// maps (inline, declared, the old two-value entries), the modifiers, and where the pattern lies:
// transforms of the pigment and texture move it, object transforms only when written after the
// texture (pov-model.md §7), and a child of a CSG wears its parent's pattern where the parent is.
#include "TestScene.h"
#include "scene/ImageMap.h"

#include <glm/geometric.hpp>
#include <glm/gtx/transform.hpp>
#include <gtest/gtest.h>

#include <cmath>

using namespace osgPov;
using sdltest::TestScene;

namespace
{

const scene::PigmentPattern& patternOf(const TestScene& t, std::size_t object = 0)
{
    static const scene::PigmentPattern none;
    EXPECT_TRUE(t.scene) << t.diagnostics();
    if (!t.scene || t.scene->objects.size() <= object ||
        !t.scene->objects[object].texture.pigment.pattern)
    {
        ADD_FAILURE() << "no pattern: " << t.diagnostics();
        return none;
    }
    return *t.scene->objects[object].texture.pigment.pattern;
}

/// The pigment's colour at a world point, as POV-Ray would evaluate it.
/// Expects the red of each of the first `objects` objects' pattern at each point to be
/// expected(object, point), within `tolerance` (what povray printed, to its decimals).
template <std::size_t N, class Expected>
void expectRedAt(const TestScene& t, std::size_t objects, const glm::dvec3 (&points)[N],
                 Expected expected, double tolerance)
{
    for (std::size_t o = 0; o < objects; ++o)
    {
        for (std::size_t i = 0; i < N; ++i)
        {
            EXPECT_NEAR(patternOf(t, o).at(points[i]).rgb.r, expected(o, i), tolerance)
                << "object " << o << ", point " << i;
        }
    }
}

scene::Color colorAtWorld(const TestScene& t, const glm::dvec3& world)
{
    const scene::Object& o = t.object(0);
    return patternOf(t).at(o.transform.inverse * glm::dvec4(world, 1.0));
}

} // namespace

TEST(PatternParse, ListPatternsTakeColoursAndPigments)
{
    const TestScene t(
        "#declare Red = rgb <1, 0, 0>;\n"
        "#declare P = pigment { rgb <0, 0, 1> }\n"
        "sphere { 0, 1 pigment { checker Red, pigment { P } } }\n"
        "sphere { 0, 1 pigment { hexagon color rgb 1 } }\n"
        "sphere { 0, 1 pigment { brick rgb 0.8, rgb <0.5, 0.2, 0.1> brick_size <2, 1, 1> "
        "mortar 0.2 } }\n");
    const scene::PigmentPattern& c = patternOf(t, 0);
    EXPECT_EQ(c.pattern.kind, scene::PatternKind::Checker);
    ASSERT_EQ(c.list.size(), 2u);
    EXPECT_EQ(c.list[0].rgb, glm::dvec3(1, 0, 0));
    EXPECT_EQ(c.list[1].rgb, glm::dvec3(0, 0, 1));
    // One colour given: the others keep POV-Ray's defaults (green, red).
    const scene::PigmentPattern& h = patternOf(t, 1);
    ASSERT_EQ(h.list.size(), 3u);
    EXPECT_EQ(h.list[0].rgb, glm::dvec3(1));
    EXPECT_EQ(h.list[1].rgb, glm::dvec3(0, 1, 0));
    EXPECT_EQ(h.list[2].rgb, glm::dvec3(1, 0, 0));
    const scene::PigmentPattern& b = patternOf(t, 2);
    EXPECT_EQ(b.pattern.brickSize, glm::dvec3(2, 1, 1));
    EXPECT_DOUBLE_EQ(b.pattern.mortar, 0.2);
    EXPECT_EQ(b.list[1].rgb, glm::dvec3(0.5, 0.2, 0.1));
}

TEST(PatternParse, QuickColourIsReadAndLeftAsPovRayLeavesIt)
{
    // povray draws quick_color only below +Q6; at its default +Q9 the pigment is unchanged.
    const TestScene t("sphere { 0, 1 pigment { checker rgb 1, rgb 0 quick_color rgb <1, 0, 0> } }\n"
                      "sphere { 0, 1 pigment { rgb 0.5 quick_colour rgb <0, 1, 0> } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    EXPECT_FALSE(t.object(0).texture.pigment.unrendered);
    EXPECT_EQ(patternOf(t, 0).list[0].rgb, glm::dvec3(1.0));
    EXPECT_FALSE(t.object(1).texture.pigment.unrendered);
    EXPECT_EQ(t.object(1).texture.pigment.color.rgb, glm::dvec3(0.5));
}

TEST(PatternParse, ColourMapsInlineDeclaredAndTwoValued)
{
    const TestScene t("#declare M = color_map { [0 rgb 0] [0.5 rgbft <1, 0, 0, 0.2, 0.3>] }\n"
                      "sphere { 0, 1 pigment { gradient y color_map { M } frequency 2 phase 0.1 "
                      "sine_wave } }\n"
                      "sphere { 0, 1 pigment { onion colour_map { [0.2, 0.6 color rgb 1 color "
                      "rgb <0, 1, 0>] } poly_wave 3 } }\n"
                      "sphere { 0, 1 pigment { radial M } }\n");
    const scene::PigmentPattern& g = patternOf(t, 0);
    EXPECT_EQ(g.pattern.gradient, glm::dvec3(0, 1, 0));
    ASSERT_EQ(g.colorMap.size(), 2u);
    EXPECT_DOUBLE_EQ(g.colorMap[1].value, 0.5);
    EXPECT_DOUBLE_EQ(g.colorMap[1].color.filter, 0.2);
    EXPECT_DOUBLE_EQ(g.colorMap[1].color.transmit, 0.3);
    EXPECT_DOUBLE_EQ(g.pattern.frequency, 2.0);
    EXPECT_DOUBLE_EQ(g.pattern.phase, 0.1);
    EXPECT_EQ(g.pattern.wave, scene::Wave::Sine);
    const scene::PigmentPattern& o = patternOf(t, 1);
    ASSERT_EQ(o.colorMap.size(), 2u);
    EXPECT_DOUBLE_EQ(o.colorMap[0].value, 0.2);
    EXPECT_DOUBLE_EQ(o.colorMap[1].value, 0.6);
    EXPECT_EQ(o.colorMap[1].color.rgb, glm::dvec3(0, 1, 0));
    EXPECT_EQ(o.pattern.wave, scene::Wave::Poly);
    EXPECT_DOUBLE_EQ(o.pattern.waveExponent, 3.0);
    EXPECT_EQ(patternOf(t, 2).colorMap.size(), 2u); // a declared map without a colour_map block
}

// `sphere { ... translate x*10 pigment { checker scale 2 } scale 3 }`: POV-Ray's pattern is
// scale 2 then scale 3; the translation written before the pigment does not move it.
TEST(PatternParse, ObjectTransformsMoveOnlyTexturesWrittenBeforeThem)
{
    const TestScene t("box { -100, 100 translate x*10 pigment { checker rgb 0, rgb 1 scale 2 } "
                      "scale 3 }");
    // Pattern space = world / 6: the cell boundary at pattern x = 1 lies at world x = 6.
    EXPECT_EQ(colorAtWorld(t, {5.9, 0.5, 0.5}).rgb, glm::dvec3(0));
    EXPECT_EQ(colorAtWorld(t, {6.1, 0.5, 0.5}).rgb, glm::dvec3(1));
    EXPECT_EQ(colorAtWorld(t, {11.9, 0.5, 0.5}).rgb, glm::dvec3(1));
    EXPECT_EQ(colorAtWorld(t, {12.1, 0.5, 0.5}).rgb, glm::dvec3(0));
}

// An object without a texture wears the default texture current when the statement that puts
// it in the scene ends, in world space: neither a #default written after its #declare nor the
// object's own transforms are lost or move it (povray 3.7 checked).
TEST(PatternParse, TheDefaultTextureIsGivenWhenTheObjectEntersTheScene)
{
    const TestScene t("#default { pigment { rgb <1, 0, 0> } }\n"
                      "#declare A = box { -100, 100 scale 3 }\n"
                      "#default { pigment { checker rgb 0, rgb 1 } }\n"
                      "object { A translate x*0.5 }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    ASSERT_TRUE(t.object(0).texture.pigment.pattern) << "the later default";
    // The cell boundary stays at world x = 1, whatever the box's scale and translation.
    EXPECT_EQ(colorAtWorld(t, {0.9, 0.5, 0.5}).rgb, glm::dvec3(0));
    EXPECT_EQ(colorAtWorld(t, {1.1, 0.5, 0.5}).rgb, glm::dvec3(1));
}

// A declared object without a texture that gets a pigment, normal or finish in the statement
// that places it starts from the default texture current then, in world space, not from the
// one it was made with (which its own scale has moved): povray 3.7 checked.
TEST(PatternParse, ADeclaredObjectsTextureStartsFromTheDefaultCurrentWhenPlaced)
{
    const TestScene t("#declare A = box { -100, 100 scale 3 }\n"
                      "#default { pigment { checker rgb 0, rgb 1 } finish { phong 0.7 } }\n"
                      "object { A finish { diffuse 0.3 } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    ASSERT_TRUE(t.object(0).texture.pigment.pattern);
    EXPECT_EQ(colorAtWorld(t, {0.9, 0.5, 0.5}).rgb, glm::dvec3(0));
    EXPECT_EQ(colorAtWorld(t, {1.1, 0.5, 0.5}).rgb, glm::dvec3(1));
    EXPECT_EQ(t.object(0).texture.finish.phong, 0.7);
    EXPECT_EQ(t.object(0).texture.finish.diffuse, 0.3);
}

TEST(PatternParse, TextureTransformsMoveItsPigment)
{
    const TestScene t("box { -100, 100 texture { pigment { checker rgb 0, rgb 1 } scale 4 } }");
    EXPECT_EQ(colorAtWorld(t, {3.9, 0.5, 0.5}).rgb, glm::dvec3(0));
    EXPECT_EQ(colorAtWorld(t, {4.1, 0.5, 0.5}).rgb, glm::dvec3(1));
}

TEST(PatternParse, TurbulenceAndNoiseModifiers)
{
    const TestScene t(
        "global_settings { noise_generator 1 }\n"
        "sphere { 0, 1 pigment { gradient x turbulence 0.5 octaves 3 omega 0.7 "
        "lambda 2.5 noise_generator 3 } }\n"
        "sphere { 0, 1 pigment { agate turbulence <1, 2, 3> octaves 40 agate_turb 0.3 } }\n"
        "sphere { 0, 1 pigment { marble } }\n"
        "sphere { 0, 1 pigment { wood ramp_wave octaves 0 } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    EXPECT_EQ(t.scene->globals.noiseGenerator, 1);
    const scene::Pattern& g = t.object(0).texture.pigment.pattern->pattern;
    EXPECT_EQ(g.kind, scene::PatternKind::Gradient);
    EXPECT_FALSE(t.object(0).texture.pigment.unrendered);
    EXPECT_EQ(g.turbulence, glm::dvec3(0.5)); // a float is every axis
    EXPECT_EQ(g.turbulenceParams, (scene::TurbulenceParams{3, 2.5, 0.7}));
    EXPECT_EQ(g.noiseGenerator, 3);
    const scene::Pattern& a = t.object(1).texture.pigment.pattern->pattern;
    EXPECT_EQ(a.turbulence, glm::dvec3(1, 2, 3));
    EXPECT_EQ(a.turbulenceParams.octaves, 10); // POV-Ray keeps 1 to 10
    EXPECT_EQ(a.agateTurb, 0.3);
    EXPECT_EQ(a.noiseGenerator, 0); // the scene's
    // Marble and wood default to the triangle wave; a written wave replaces it.
    EXPECT_EQ(t.object(2).texture.pigment.pattern->pattern.wave, scene::Wave::Triangle);
    const scene::Pattern& w = t.object(3).texture.pigment.pattern->pattern;
    EXPECT_EQ(w.wave, scene::Wave::Ramp);
    EXPECT_EQ(w.turbulenceParams.octaves, 1);
    TestScene("sphere { 0, 1 pigment { bozo noise_generator 4 } }")
        .expectFirstError("1:46", "noise_generator must be 1, 2 or 3");
}

TEST(PatternParse, CrackleAndItsModifiers)
{
    const TestScene t("sphere { 0, 1 pigment { crackle } }\n"
                      "sphere { 0, 1 pigment { crackle form <0, 1, -1> metric 3 offset 0.4 "
                      "solid turbulence 0.2 } }\n"
                      "sphere { 0, 1 pigment { crackle metric <1, 5, 5> } }\n"
                      "sphere { 0, 1 normal { crackle 0.7 form x scale 0.5 } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const scene::Pattern& plain = t.object(0).texture.pigment.pattern->pattern;
    EXPECT_EQ(plain.kind, scene::PatternKind::Crackle);
    // POV-Ray's defaults
    EXPECT_EQ(plain.crackleForm, glm::dvec3(-1, 1, 0));
    EXPECT_EQ(plain.crackleMetric, 2.0);
    EXPECT_EQ(plain.crackleOffset, 0.0);
    EXPECT_FALSE(plain.crackleSolid);
    const scene::Pattern& all = t.object(1).texture.pigment.pattern->pattern;
    EXPECT_FALSE(t.object(1).texture.pigment.unrendered);
    EXPECT_EQ(all.crackleForm, glm::dvec3(0, 1, -1));
    EXPECT_EQ(all.crackleMetric, 3.0);
    EXPECT_EQ(all.crackleOffset, 0.4);
    EXPECT_TRUE(all.crackleSolid);
    EXPECT_EQ(all.turbulence, glm::dvec3(0.2));
    // A vector metric, as older scenes write it: POV-Ray reads its x.
    EXPECT_EQ(t.object(2).texture.pigment.pattern->pattern.crackleMetric, 1.0);
    const auto& normal = t.object(3).texture.normal.pattern;
    ASSERT_TRUE(normal);
    EXPECT_EQ(normal->pattern.pattern.kind, scene::PatternKind::Crackle);
    EXPECT_EQ(normal->pattern.pattern.crackleForm, glm::dvec3(1, 0, 0));
    EXPECT_DOUBLE_EQ(normal->amount, 0.7);
}

TEST(PatternParse, UntypedPatternsStayGeneric)
{
    const TestScene t("sphere { 0, 1 pigment { cells color_map { [0 rgb 0] [1 rgb 1] } } }");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    EXPECT_FALSE(t.object(0).texture.pigment.pattern);
    EXPECT_TRUE(t.object(0).texture.pigment.unrendered);
}

TEST(PatternParse, MistakesAreErrorsWithTheirPlace)
{
    TestScene("sphere { 0, 1 pigment { gradient 0 } }")
        .expectFirstError("1:34", "gradient vector is zero");
    TestScene("sphere { 0, 1 pigment { checker color_map { } } }")
        .expectFirstError("1:33", "empty colour map");
    TestScene("sphere { 0, 1 pigment { onion color_map { [0.5] } } }")
        .expectFirstError("1:43", "a colour map entry is");
}

TEST(PatternParse, SkySphereKeepsItsPigmentsEmissionAndTransform)
{
    const TestScene t("sky_sphere { pigment { gradient y color_map { [0 rgb 1] [1 rgb 0] } } "
                      "rotate x*10 pigment { rgb <0, 0, 1> } emission 2 }");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    ASSERT_TRUE(t.scene->skySphere);
    const scene::SkySphere& sky = *t.scene->skySphere;
    ASSERT_EQ(sky.pigments.size(), 2u);
    ASSERT_TRUE(sky.pigments[0].pattern);
    EXPECT_EQ(sky.pigments[0].pattern->pattern.kind, scene::PatternKind::Gradient);
    EXPECT_EQ(sky.pigments[1].color.rgb, glm::dvec3(0, 0, 1));
    EXPECT_EQ(sky.emission, glm::dvec3(2));
    EXPECT_FALSE(sky.transform.isIdentity());
    EXPECT_TRUE(t.scene->unrendered.empty());
}

TEST(PatternParse, PigmentMapsBlendWholePigmentsAsPovRay)
{
    // Colours povray 3.7.0.10 printed for the same pigments through `function { pigment {} }`:
    // a gradient over a solid, a declared bozo turned, and a checker (each entry's own
    // transforms, then the map's scale and translate written after it); average with weights,
    // one left out (1); checker with pigment entries.
    const TestScene t(
        "#declare PA = pigment { bozo color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 1, 0>] } "
        "scale 0.3 }\n"
        "sphere { 0, 1 pigment { gradient x\n"
        "  pigment_map { [0.2 rgb <0, 0, 1>] [0.5 PA rotate z*30]\n"
        "                [0.9 checker rgb 1, rgb <0.2, 0.3, 0.4> scale 0.25] }\n"
        "  scale 2 translate 0.3 } }\n"
        "sphere { 0, 1 pigment { average\n"
        "  pigment_map { [1 rgb <1, 0, 0>] [3 gradient y color_map { [0 rgb 0] [1 rgb <0, 0, 1>] "
        "}]\n"
        "                [0.5 rgbt <0, 1, 0, 0.5>] [PA] } } }\n"
        "sphere { 0, 1 pigment { checker pigment { gradient x color_map { [0 rgb 0] [1 rgb 1] } "
        "},\n"
        "                       pigment { rgb <1, 0.5, 0> } scale 0.5 } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const auto colourAt = [&](std::size_t object, const glm::dvec3& p)
    { return patternOf(t, object).at(p); };
    const auto expectColour = [](const scene::Color& c, const glm::dvec3& rgb, double transmit)
    {
        EXPECT_NEAR(c.rgb.r, rgb.r, 1e-6);
        EXPECT_NEAR(c.rgb.g, rgb.g, 1e-6);
        EXPECT_NEAR(c.rgb.b, rgb.b, 1e-6);
        EXPECT_NEAR(c.transmit, transmit, 1e-6);
    };
    expectColour(colourAt(0, {0.1, 0.2, 0.3}), {1, 1, 1}, 0);
    expectColour(colourAt(0, {0.9, 0.4, 0.1}), {0.194988519, 0.138344809, 0.666666687}, 0);
    expectColour(colourAt(0, {1.2, 0.7, -0.2}), {0.454117149, 0.379216164, 0.166666687}, 0);
    expectColour(colourAt(0, {1.75, 0.1, 0.35}), {0.364412814, 0.354337186, 0.225000024}, 0);
    expectColour(colourAt(0, {2.05, 0.3, 0.2}), {0.960492551, 0.977007508, 0.937500060}, 0);
    expectColour(colourAt(1, {0.3, 0.4, 0.2}), {0.291740209, 0.162805229, 0.218181834},
                 0.045454547);
    expectColour(colourAt(1, {0.1, 0.85, 0.7}), {0.285880238, 0.168665215, 0.463636398},
                 0.045454547);
    expectColour(colourAt(2, {0.2, 0.1, 0.1}), {0.4, 0.4, 0.4}, 0);
    expectColour(colourAt(2, {0.7, 0.1, 0.1}), {1, 0.5, 0}, 0);
    // The weight left out is 1; the checker's pigments became a map over its two cells.
    EXPECT_DOUBLE_EQ(patternOf(t, 1).pigmentMap.at(3).value, 1.0);
    EXPECT_EQ(patternOf(t, 2).pigmentMap.size(), 2u);
}

TEST(PatternParse, PigmentMapMistakesAreDiagnosed)
{
    EXPECT_NE(TestScene("sphere { 0, 1 pigment { gradient x pigment_map { } } }\n")
                  .diagnostics()
                  .find("1:48: error: empty pigment map"),
              std::string::npos);
    EXPECT_NE(TestScene("sphere { 0, 1 pigment { gradient x pigment_map { [0.5 rgb 1 } } }\n")
                  .diagnostics()
                  .find("1:61: error: unexpected '}'"),
              std::string::npos);
    // An entry of no typed form keeps the whole pigment untyped, as before it was typed.
    const TestScene untyped(
        "sphere { 0, 1 pigment { average pigment_map { [tiling 3 color_map { [0 rgb 0] "
        "[1 rgb 1] }] } } }\n");
    ASSERT_TRUE(untyped.scene) << untyped.diagnostics();
    EXPECT_EQ(untyped.object(0).texture.pigment.pattern, nullptr);
    ASSERT_NE(untyped.object(0).texture.pigment.unrendered, nullptr);
    EXPECT_EQ(untyped.object(0).texture.pigment.unrendered->entries.at(0).keyword, "tiling");
}

TEST(PatternParse, FunctionPatternsAsPovRay)
{
    // What povray 3.7.0.10 printed through `function { pigment {} }` for the same pigments:
    // `function { x }` keeps the fraction of values above 1 (1 stays 1) and the colour map wraps
    // the negative ones, frequency applying after; a function of a pigment function's channel,
    // select and a pattern function.
    const TestScene t(
        "sphere { 0, 1 pigment { function { x } color_map { [0 rgb 0] [1 rgb 1] } } }\n"
        "sphere { 0, 1 pigment { function { x } color_map { [0 rgb 0] [1 rgb 1] } frequency 2 } }\n"
        "#declare F = function { pigment { onion color_map { [0 rgb <0.9, 0.7, 0.2>] "
        "[1 rgb <0.2, 0.1, 0.6>] } scale 0.4 rotate z*30 } }\n"
        "#declare C = function { pattern { checker scale 0.5 } }\n"
        "sphere { 0, 1 pigment { function { pow(F(x, y, z).y, 2) + select(x, 0.3, 1.2) + "
        "C(x, y, z) * 0.25 } color_map { [0 rgb 0] [1 rgb <1, 0.5, 0.25>] } } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    ASSERT_EQ(patternOf(t).pattern.kind, scene::PatternKind::Function);
    ASSERT_NE(patternOf(t).pattern.function, nullptr);
    const std::pair<double, double> plain[] = {{-1.75, 0.250010014}, {-1.0, 0.0}, {-0.25, 0.75},
                                               {0.5, 0.5},           {1.0, 1.0},  {1.25, 0.25},
                                               {2.0, 0.0},           {2.5, 0.5}};
    for (const auto& [x, red] : plain)
    {
        EXPECT_NEAR(patternOf(t, 0).at({x, 0, 0}).rgb.r, red, 1e-6) << x;
    }
    const std::pair<double, double> doubled[] = {{-1.5, 0.00002},     {-0.25, 0.5},
                                                 {0.5, 1.0},          {1.0, 0.999989986},
                                                 {1.75, 0.499989986}, {2.0, 0.0}};
    for (const auto& [x, red] : doubled)
    {
        EXPECT_NEAR(patternOf(t, 1).at({x, 0, 0}).rgb.r, red, 1e-6) << x;
    }
    const std::pair<glm::dvec3, double> called[] = {{{0.1, 0.2, 0.3}, 0.219251946},
                                                    {{-0.4, 0.35, 0.1}, 0.788877487},
                                                    {{0.7, -0.2, 0.45}, 0.579710782},
                                                    {{1.3, 0.6, -0.8}, 0.859365880},
                                                    {{-0.05, -0.9, 0.2}, 0.815262198}};
    for (const auto& [p, red] : called)
    {
        const scene::Color c = patternOf(t, 2).at(p);
        EXPECT_NEAR(c.rgb.r, red, 1e-6) << p.x;
        EXPECT_NEAR(c.rgb.g, red * 0.5, 1e-6) << p.x;
    }
}

TEST(PatternParse, PigmentPatternsReadTheirPigmentsGreyAsPovRay)
{
    // What povray 3.7.0.10 printed through `function { pigment {} }`: the inner pigment lies in
    // the outer pattern's space with its own transforms, and frequency, the colour map and the
    // outer turbulence apply to its grey (0.297 r + 0.589 g + 0.114 b) as to any pattern's.
    const TestScene t(
        "sphere { 0, 1 pigment { pigment_pattern { onion color_map { [0 rgb <0.9, 0.7, 0.2>] "
        "[1 rgb <0.2, 0.1, 0.6>] } scale 0.4 rotate z*30 } color_map { [0 rgb 0] "
        "[1 rgb <1, 0.5, 0.25>] } scale 1.5 } }\n"
        "sphere { 0, 1 pigment { pigment_pattern { rgb <1.5, 1.2, 0.9> } color_map { [0 rgb 0] "
        "[1 rgb 1] } frequency 2 } }\n"
        "sphere { 0, 1 pigment { pigment_pattern { checker rgb 0.2, rgb 0.9 scale 0.5 } "
        "turbulence 0.3 color_map { [0 rgb 0] [1 rgb 1] } } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    ASSERT_EQ(patternOf(t).pattern.kind, scene::PatternKind::PigmentPattern);
    ASSERT_NE(patternOf(t).pattern.pigment, nullptr);
    const glm::dvec3 points[] = {{0.1, 0.2, 0.3},
                                 {-0.4, 0.35, 0.1},
                                 {0.7, -0.2, 0.45},
                                 {1.3, 0.6, -0.8},
                                 {-0.05, -0.9, 0.2}};
    const double expected[3][5] = {
        {0.380804539, 0.237554312, 0.482486516, 0.324115187, 0.424515694},
        {0.509779930, 0.509779930, 0.509779930, 0.509779930, 0.509779930},
        {0.200000003, 0.200000003, 0.200000003, 0.899999976, 0.899999976}};
    expectRedAt(
        t, 3, points, [&](std::size_t o, std::size_t i) { return expected[o][i]; }, 2e-6);
    EXPECT_NEAR(patternOf(t, 0).at(points[0]).rgb.g, 0.190402269, 2e-6);
}

TEST(PatternParse, FunctionPatternsThatCannotCompileSayWhy)
{
    // The pattern stays typed (its colour map and modifiers read on) with no code and the
    // reason, which the builder warns with.
    const TestScene t("sphere { 0, 1 pigment { function { Nowhere(x) } color_map { [0 rgb 0] "
                      "[1 rgb 1] } scale 2 } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const scene::PigmentPattern& p = patternOf(t);
    EXPECT_EQ(p.pattern.kind, scene::PatternKind::Function);
    EXPECT_EQ(p.pattern.function, nullptr);
    EXPECT_NE(p.pattern.functionProblem.find("Nowhere"), std::string::npos)
        << p.pattern.functionProblem;
    EXPECT_EQ(p.colorMap.size(), 2u);
    EXPECT_DOUBLE_EQ(p.transform.matrix[0][0], 2.0);
}

TEST(PatternParse, WarpsAndMapEntriesAsPovRay)
{
    // What povray 3.7.0.10 printed through `function { pigment {} }`: repeat with offset and
    // flip, a warp between transforms, a turbulence warp beside classic turbulence, and pigment
    // map entries read at the point the map's pattern reads (after all its transforms and
    // warps, wherever written).
    const TestScene t(
        "#declare G = function { (x + 3) * 0.1 + (y + 3) * 0.01 + (z + 3) * 0.001 }\n"
        "#declare E = pigment { function { G(x, y, z) } color_map { [0 rgb 0] [1 rgb 1] } }\n"
        "sphere { 0, 1 pigment { E warp { repeat x * 0.5 offset <0, 0.3, 0> flip x } } }\n"
        "sphere { 0, 1 pigment { E scale 2 warp { repeat x * 0.5 } translate 0.2 } }\n"
        "sphere { 0, 1 pigment { E turbulence 0.3 warp { turbulence <0.2, 0.5, 0.1> } "
        "rotate y*20 warp { repeat x*0.7 flip y } } }\n"
        "sphere { 0, 1 pigment { gradient x scale 2 pigment_map { [0 E] [1 E] } } }\n"
        "sphere { 0, 1 pigment { gradient x turbulence 0.5 pigment_map { [0 E] [1 E] } } }\n"
        "sphere { 0, 1 pigment { average pigment_map { [1 E] [1 E] } translate x*0.3 "
        "warp { repeat x * 0.5 } scale 2 } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const glm::dvec3 points[] = {{0.1, 0.2, 0.3}, {0.7, -0.4, 0.1}, {-1.3, 0.9, -0.6}};
    const double expected[6][3] = {
        {0.345299989, 0.362100005, 0.362399995}, {0.353049994, 0.354950011, 0.336100012},
        {0.319181055, 0.299759239, 0.373555630}, {0.339150012, 0.366050005, 0.272199988},
        {0.341527045, 0.397089362, 0.221413493}, {0.309150010, 0.336050004, 0.342200011}};
    expectRedAt(
        t, 6, points, [&](std::size_t o, std::size_t i) { return expected[o][i]; }, 1e-6);
    EXPECT_EQ(patternOf(t, 2).warps.size(), 2u);
    EXPECT_NE(TestScene("sphere { 0, 1 pigment { gradient x warp { repeat <1, 1, 0> } } }\n")
                  .diagnostics()
                  .find("1:43: error: the repeat vector must be parallel to x, y or z"),
              std::string::npos);
}

TEST(PatternParse, SpiralsAsPovRay)
{
    // What povray 3.7.0.10 printed (6 decimals) through `function { pigment {} }`: both
    // spirals with their arms (negative and fractional ones truncated), the triangle wave they
    // default to, the classic turbulence they read inside (the point is not moved), frequency,
    // phase, other waves and transforms.
    const TestScene t(
        "#version 3.7;\n"
        "#declare M = color_map { [0 rgb 0] [1 rgb 1] }\n"
        "sphere { 0, 1 pigment { spiral1 3 color_map { M } } }\n"
        "sphere { 0, 1 pigment { spiral2 5 color_map { M } } }\n"
        "sphere { 0, 1 pigment { spiral1 2 turbulence 0.4 color_map { M } } }\n"
        "sphere { 0, 1 pigment { spiral2 -3 frequency 2 phase 0.3 ramp_wave color_map { M } } }\n"
        "sphere { 0, 1 pigment { spiral1 4.7 sine_wave scale 0.5 rotate x*30 color_map { M } } "
        "}\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const glm::dvec3 points[] = {{0.3, 0.7, 0.2},   {-1.2, 0.4, -0.5}, {0.9, -1.7, 2.2},
                                 {-0.4, -0.6, 1.3}, {2.5, 0.1, -3.1},  {0, 0, 0.45}};
    const double expected[6][5] = {{0.536471, 0.488811, 0.035520, 0.634075, 0.273713},
                                   {0.277467, 0.095105, 0.800731, 0.685482, 0.769583},
                                   {0.711951, 0.261824, 0.684466, 0.041592, 0.983219},
                                   {0.519361, 0.902768, 0.203731, 0.622982, 0.523761},
                                   {0.342175, 0.743270, 0.653660, 0.760330, 0.459602},
                                   {0.900000, 0.200000, 0.045764, 0.099980, 0.995815}};
    expectRedAt(
        t, 5, points, [&](std::size_t o, std::size_t i) { return expected[i][o]; }, 1.5e-6);
}

TEST(PatternParse, QuiltedAsPovRay)
{
    // What povray 3.7.0.10 printed (6 decimals) through `function { pigment {} }`: quilted with
    // its defaults (control0 and control1 both 1, not 0 and 1), with both controls written,
    // scaled, and with one control, a wave and a turn.
    const TestScene t("#version 3.7;\n"
                      "#declare M = color_map { [0 rgb 0] [1 rgb 1] }\n"
                      "sphere { 0, 1 pigment { quilted color_map { M } } }\n"
                      "sphere { 0, 1 pigment { quilted control0 0 control1 1 color_map { M } } }\n"
                      "sphere { 0, 1 pigment { quilted control0 -0.5 control1 1.5 scale 0.35 "
                      "color_map { M } } }\n"
                      "sphere { 0, 1 pigment { quilted control1 0.2 sine_wave rotate x*30 "
                      "color_map { M } } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const glm::dvec3 points[] = {{0.3, 0.7, 0.2},   {-1.2, 0.4, -0.5}, {0.9, -1.7, 2.2},
                                 {-0.4, -0.6, 1.3}, {2.5, 0.1, -3.1},  {0, 0, 0.45}};
    const double expected[6][4] = {
        {0.214742, 0.099639, 0.271089, 0.918607}, {0.104740, 0.036451, 0.042491, 0.960237},
        {0.312365, 0.193179, 0.081188, 0.942467}, {0.087687, 0.023187, 0.129749, 0.831103},
        {0.282694, 0.184124, 0.217623, 0.646569}, {0.394173, 0.321329, 0.453030, 0.975554}};
    expectRedAt(
        t, 4, points, [&](std::size_t o, std::size_t i) { return expected[i][o]; }, 1.5e-6);
}

TEST(PatternParse, FractalsAsPovRay)
{
    // What povray 3.7.0.10 printed (6 decimals) through `function { pigment {} }`: mandel with
    // exponents 2, 3 and 5, julia with 2 and 4, magnet 1 and 2 of both kinds, every interior
    // and exterior type with factors (interior 6 is POV-Ray's a² + b²·factor), a julia point
    // read without its comma, and a transformed magnet.
    const TestScene t(
        "#version 3.7;\n"
        "#declare M = color_map { [0 rgb 0] [1 rgb 1] }\n"
        "sphere { 0, 1 pigment { mandel 30 interior 1, 0.7 color_map { M } } }\n"
        "sphere { 0, 1 pigment { mandel 25 exponent 3 exterior 6, 0.2 interior 2, 0.5 "
        "color_map { M } } }\n"
        "sphere { 0, 1 pigment { mandel 20 exponent 5 exterior 4, 0.3 interior 6, 0.5 "
        "color_map { M } } }\n"
        "sphere { 0, 1 pigment { julia <0.3, 0.44>, 40 exterior 2, 0.6 interior 5, 3 "
        "color_map { M } } }\n"
        "sphere { 0, 1 pigment { julia <-0.6, 0.2>, 30 exponent 4 exterior 3, 0.4 interior 1, 2 "
        "color_map { M } } }\n"
        "sphere { 0, 1 pigment { magnet 1 mandel 40 interior 4, 1 exterior 0, 0.35 "
        "color_map { M } } }\n"
        "sphere { 0, 1 pigment { magnet 2 julia <1.7, 0.6>, 30 interior 1, 1 color_map { M } } }\n"
        "sphere { 0, 1 pigment { magnet 1 julia <1.3, 0.2> 30 exterior 6, 0.01 scale 0.5 "
        "rotate z*20 color_map { M } } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const glm::dvec3 points[] = {{0.3, 0.2, 0.1}, {-0.7, 0.35, 1}, {0.36, 0.1, -2},
                                 {-1.2, 0.13, 0}, {0.9, 0.6, 0.4}, {-0.1, -0.8, 0.3}};
    const double expected[8][6] = {{0.236974, 0.088414, 0.016245, 0.070872, 0.000000, 0.060769},
                                   {0.136608, 0.606405, 0.191521, 0.589776, 0.279843, 0.111952},
                                   {0.106793, 0.272710, 0.136051, 0.463895, 0.476902, 0.972831},
                                   {0.028876, 0.128287, 0.254122, 0.951604, 0.131260, 0.700502},
                                   {0.721110, 0.884761, 0.747262, 0.194538, 0.935672, 0.457411},
                                   {0.074379, 0.350000, 0.063995, 0.350000, 0.022335, 0.000021},
                                   {0.066667, 0.633333, 0.066667, 0.400000, 0.033333, 0.200000},
                                   {0.010004, 1.000000, 0.010014, 1.000000, 0.009997, 1.000000}};
    expectRedAt(
        t, 8, points, [&](std::size_t o, std::size_t i) { return expected[o][i]; }, 1.5e-6);
    // Exterior types 7 and 8: bands of the iteration count, modulo the factor's whole part (8:
    // of 1 + the factor), over the factor; 1 where the orbit stays (interior 0's factor).
    const TestScene bands("#declare M = color_map { [0 rgb 0] [1 rgb 1] }\n"
                          "sphere { 0, 1 pigment { mandel 1000 exterior 7, 5 color_map { M } } }\n"
                          "sphere { 0, 1 pigment { julia <0.3, 0.44>, 500 exterior 8, 3.5 "
                          "color_map { M } } }\n");
    ASSERT_TRUE(bands.scene) << bands.diagnostics();
    const glm::dvec3 near[] = {{-0.75, 0.1, 0}, {0.26, 0.01, 0}, {-1.26, 0.38, 0},
                               {0.3, 0.5, 0},   {-0.1, 0.66, 0}, {0.2, -0.56, 0}};
    const double banded[2][6] = {{0.2, 1.0, 0.8, 1.0, 1.0, 0.0},
                                 {0.571429, 0.857143, 0.285714, 1.0, 1.0, 1.0}};
    expectRedAt(
        bands, 2, near, [&](std::size_t o, std::size_t i) { return banded[o][i]; }, 1.5e-6);
}

TEST(PatternParse, RipplesAndWavesAsPovRay)
{
    // What povray 3.7.0.10 printed (6 decimals) through `function { pigment {} }`: the
    // frequency and phase act in the pattern and again on its value; frequency 0 leaves every
    // wave at its phase (0.5). Parse-time functions read ten sources whatever number_of_waves
    // says (checked: the same values after `global_settings { number_of_waves 3 }`).
    const TestScene t("#declare M = color_map { [0 rgb 0] [1 rgb 1] }\n"
                      "global_settings { number_of_waves 3 }\n"
                      "sphere { 0, 1 pigment { ripples color_map { M } } }\n"
                      "sphere { 0, 1 pigment { ripples frequency 3 phase 0.2 color_map { M } } }\n"
                      "sphere { 0, 1 pigment { waves color_map { M } } }\n"
                      "sphere { 0, 1 pigment { waves frequency 3 phase 0.2 color_map { M } } }\n"
                      "sphere { 0, 1 pigment { ripples frequency 0 color_map { M } } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const glm::dvec3 points[] = {
        {0.3, 0.1, 0.7}, {1.3, -2.1, 0.4}, {5, 3, -2}, {0.01, 0.02, 0.03}, {-7.5, 2.2, 9.1}};
    const double expected[5][5] = {{0.256223, 0.461300, 0.564710, 0.544583, 0.492220},
                                   {0.185234, 0.703770, 0.367100, 0.028609, 0.836268},
                                   {0.700892, 0.551894, 0.416166, 0.651561, 0.480747},
                                   {0.900914, 0.303542, 0.525015, 0.526008, 0.575520},
                                   {0.5, 0.5, 0.5, 0.5, 0.5}};
    expectRedAt(
        t, 5, points, [&](std::size_t o, std::size_t i) { return expected[o][i]; }, 1.5e-6);
}

TEST(PatternParse, UvMappingReadsTheSurfacesCoordinates)
{
    const TestScene t(
        "#macro Tri() triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> uv_vectors <0, 0>, <1, 0>, "
        "<0, 1> } #end\n"
        "mesh { Tri() translate x*3 texture { uv_mapping pigment { gradient x } "
        "normal { bumps } scale 2 } }\n"
        "mesh { Tri() translate x*3 pigment { uv_mapping gradient x } }\n"
        "mesh { Tri() translate x*3 pigment { gradient x } }\n"
        "mesh { Tri() uv_mapping rotate y*20 pigment { bozo } normal { dents } }\n"
        "mesh { Tri() normal { uv_mapping wrinkles } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    // The texture's uv_mapping reaches its pigment and normal; its own scale stays, the
    // object's translation written before it is not undone (uv space does not move).
    EXPECT_TRUE(patternOf(t, 0).uvMapping);
    EXPECT_EQ(patternOf(t, 0).transform.matrix, glm::dmat4(glm::scale(glm::dvec3(2.0))));
    ASSERT_TRUE(t.object(0).texture.normal.pattern);
    EXPECT_TRUE(t.object(0).texture.normal.pattern->pattern.uvMapping);
    EXPECT_TRUE(patternOf(t, 1).uvMapping);
    EXPECT_EQ(patternOf(t, 1).transform.matrix, glm::dmat4(1.0));
    // Without it the pattern stays where the object was before its translation.
    EXPECT_FALSE(patternOf(t, 2).uvMapping);
    EXPECT_EQ(patternOf(t, 2).transform.matrix, glm::translate(glm::dvec3(-3, 0, 0)));
    // The object's uv_mapping reaches the pigment and normal written after it.
    EXPECT_TRUE(patternOf(t, 3).uvMapping);
    EXPECT_EQ(patternOf(t, 3).transform.matrix, glm::dmat4(1.0));
    EXPECT_TRUE(t.object(3).texture.normal.pattern->pattern.uvMapping);
    EXPECT_TRUE(t.object(4).texture.normal.pattern->pattern.uvMapping);
    // povray accepts uv_mapping only first, and on an object only before its texture.
    TestScene("sphere { 0, 1 pigment { gradient x uv_mapping } }")
        .expectFirstError("1:36", "uv_mapping must come first in 'pigment {'");
    TestScene("sphere { 0, 1 texture { pigment { rgb 1 } uv_mapping } }")
        .expectFirstError("1:43", "uv_mapping must come first in 'texture {'");
    TestScene("sphere { 0, 1 normal { bumps uv_mapping } }")
        .expectFirstError("1:30", "uv_mapping must come first in 'normal {'");
    TestScene("sphere { 0, 1 pigment { rgb 1 } uv_mapping }")
        .expectFirstError("1:33", "uv_mapping must come before the object's texture");
}

TEST(PatternParse, SlopeAsPovRayStoresIt)
{
    // The simple form; ranges kept as the low value and high − low; the weights from the
    // vectors' written lengths, the vectors made unit; point_at's point as written.
    const TestScene t("sphere { 0, 1 pigment { slope y } }\n"
                      "sphere { 0, 1 pigment { slope { -y*3, 0, 0.5 altitude y, 0.005, 0.4 } } }\n"
                      "sphere { 0, 1 pigment { slope { point_at <1, 2, 3>, 0.25, 0.75 } } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const scene::SlopeParams& simple = patternOf(t, 0).pattern.slope;
    EXPECT_EQ(patternOf(t, 0).pattern.kind, scene::PatternKind::Slope);
    EXPECT_EQ(simple.vector, glm::dvec3(0, 1, 0));
    EXPECT_EQ(simple.slopeWeight, 1.0);
    EXPECT_EQ(simple.altitudeWeight, 0.0);
    const scene::SlopeParams& both = patternOf(t, 1).pattern.slope;
    EXPECT_EQ(both.vector, glm::dvec3(0, -1, 0));
    EXPECT_EQ(both.low, 0.0);
    EXPECT_EQ(both.range, 0.5);
    EXPECT_EQ(both.altitude, glm::dvec3(0, 1, 0));
    EXPECT_EQ(both.altitudeLow, 0.005);
    EXPECT_DOUBLE_EQ(both.altitudeRange, 0.395);
    EXPECT_EQ(both.slopeWeight, 0.75);
    EXPECT_EQ(both.altitudeWeight, 0.25);
    const scene::SlopeParams& at = patternOf(t, 2).pattern.slope;
    EXPECT_TRUE(at.pointAt);
    EXPECT_EQ(at.vector, glm::dvec3(1, 2, 3));
    EXPECT_EQ(at.low, 0.25);
    EXPECT_EQ(at.range, 0.5);
    // A point alone has no surface: 0, as povray's pattern functions give.
    EXPECT_EQ(patternOf(t, 0).at({0, 1, 0}).rgb, glm::dvec3(0));
    // The value at a surface point: asin of the slope mapped to [0, 1], ranges, weights.
    EXPECT_NEAR(scene::slopePatternValue(simple, {}, {}, {0, 1, 0}), 1.0 - 1e-10, 1e-12);
    EXPECT_NEAR(scene::slopePatternValue(simple, {}, {}, glm::normalize(glm::dvec3(1, 1, 0))), 0.75,
                1e-12);
    EXPECT_NEAR(scene::slopePatternValue(both, {0, 0.2, 0}, {}, {1, 0, 0}),
                std::fmod(0.75 * 1.0 + 0.25 * (0.2 - 0.005) / 0.395, 1.0), 1e-12);
    EXPECT_NEAR(scene::slopePatternValue(at, {}, {1, 0, 3}, {0, 1, 0}),
                std::fmod((1.0 - 0.25) / 0.5, 1.0), 1e-12);
}

TEST(PatternParse, SlopeMistakesReported)
{
    TestScene("sphere { 0, 1 pigment { slope { point_at <1, 2, 3> altitude y } } }\n")
        .expectFirstError("1:52", "altitude cannot be used with point_at");
    TestScene("sphere { 0, 1 pigment { slope { <0, 0, 0> altitude 0 } } }\n")
        .expectFirstError("1:31", "slope and altitude vectors are both zero");
    const TestScene t("sphere { 0, 1 pigment { slope { y, 0.3, 0.3 } } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    EXPECT_EQ(patternOf(t).pattern.slope.range, 0.0);
    EXPECT_NE(t.diagnostics().find("1:36: warning: zero slope range, ignored"), std::string::npos)
        << t.diagnostics();
}

TEST(PatternParse, FractalMistakesReported)
{
    TestScene("sphere { 0, 1 pigment { magnet 3 mandel 20 } }\n")
        .expectFirstError("1:32", "magnet type must be 1 or 2");
    TestScene("sphere { 0, 1 pigment { magnet 1 bozo } }\n")
        .expectFirstError("1:34", "'mandel' or 'julia' expected");
    TestScene("sphere { 0, 1 pigment { mandel 20 exterior 9, 1 } }\n")
        .expectFirstError("1:44", "exterior type must be 0 to 8");
    TestScene("sphere { 0, 1 pigment { mandel 20 exterior 7, 0.5 } }\n")
        .expectFirstError("1:47", "exterior type 7 needs a factor of at least 1");
    TestScene("sphere { 0, 1 pigment { mandel 20 exterior 8, 0 } }\n")
        .expectFirstError("1:47", "exterior type 8 needs a positive factor");
    TestScene("sphere { 0, 1 pigment { julia <0, 1>, 20 interior -1, 1 } }\n")
        .expectFirstError("1:51", "interior type must be 0 to 6");
    TestScene("sphere { 0, 1 pigment { magnet 2 mandel 20 exponent 3 } }\n")
        .expectFirstError("1:44", "exponent is only for mandel and julia");
    // An exponent beyond 2 to 33: povray warns and takes 2.
    const TestScene t("sphere { 0, 1 pigment { mandel 20 exponent 40 } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    EXPECT_EQ(patternOf(t).pattern.fractal.exponent, 2);
    EXPECT_NE(t.diagnostics().find("1:44: warning: fractal exponent 40 is outside 2 to 33"),
              std::string::npos)
        << t.diagnostics();
}

TEST(PatternParse, ImageMapsAsPovRay)
{
    // What povray 3.7.0.10 printed (6 decimals) through `function { pigment {} }` for two small
    // PNGs of the image tests (8 × 6 RGB, 4 × 4 RGBA): the planar, cylindrical, spherical and
    // torus mappings, no interpolation, bilinear, normalised distance, `once` (clear off the
    // image), transmit all over the alpha, sRGB decoded to the linear working space.
    const std::string dir = std::string(OSGPOV_SOURCE_DIR) + "/tests/image/patterns/";
    const std::string rgb = "\"" + dir + "image_rgb.png\"";
    const std::string alpha = "\"" + dir + "image_alpha.png\"";
    const TestScene t("#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
                      "sphere { 0, 1 pigment { image_map { png " +
                      rgb +
                      " } } }\n"
                      "sphere { 0, 1 pigment { image_map { png " +
                      rgb +
                      " interpolate 2 } scale 2 } }\n"
                      "sphere { 0, 1 pigment { image_map { png " +
                      alpha +
                      " once transmit all 0.2 } } }\n"
                      "sphere { 0, 1 pigment { image_map { png " +
                      rgb +
                      " map_type 2 } } }\n"
                      "sphere { 0, 1 pigment { image_map { png " +
                      rgb +
                      " map_type 1 interpolate 2 } } }\n"
                      "sphere { 0, 1 pigment { image_map { png " +
                      rgb +
                      " map_type 5 interpolate 2 } } }\n"
                      "sphere { 0, 1 pigment { image_map { png " +
                      rgb + " map_type 2 interpolate 4 once } } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const glm::dvec3 points[] = {
        {0.1, 0.2, 0.3}, {0.7, -0.4, 0.1}, {-1.3, 0.9, -0.6}, {0.45, 0.55, 0.2}};
    const double expected[7][4][5] = {{{0.003035, 0.456411, 0, 0, 0},
                                       {0.401978, 0.127438, 0.061246, 0, 0},
                                       {0.401978, 0.006995, 0, 0, 0},
                                       {0.144128, 0.127438, 0.023153, 0, 0}},
                                      {{0.085010, 0.689765, 0.087699, 0, 0},
                                       {0.091173, 0.033729, 0.003727, 0, 0},
                                       {0.091173, 0.235288, 0.027910, 0, 0},
                                       {0.036751, 0.427287, 0.018823, 0, 0}},
                                      {{0.577581, 0, 0.187821, 0, 0.2},
                                       {1, 1, 1, 0, 1},
                                       {1, 1, 1, 0, 1},
                                       {0.577581, 0.045186, 0.021219, 0, 0.847059}},
                                      {{0.023153, 0.456411, 0.011612, 0, 0},
                                       {0.003035, 0.127438, 0, 0, 0},
                                       {0.254152, 0.006995, 0, 0, 0},
                                       {0.003035, 0.127438, 0, 0, 0}},
                                      {{0.027248, 0.079974, 0.003477, 0, 0},
                                       {0.264807, 0.356070, 0.133327, 0, 0},
                                       {0.261626, 0.080409, 0.024195, 0, 0},
                                       {0.003689, 0.041163, 0.000062, 0, 0}},
                                      {{0.027248, 0.168768, 0.004753, 0, 0},
                                       {0.264807, 0.612900, 0.245867, 0, 0},
                                       {0.261626, 0.080321, 0.024164, 0, 0},
                                       {0.003689, 0.018006, 0.000020, 0, 0}},
                                      {{0.029121, 0.507486, 0.017205, 0, 0},
                                       {1, 1, 1, 0, 1},
                                       {0.257163, 0.007835, 0.000292, 0, 0},
                                       {0.004246, 0.138166, 0.000336, 0, 0}}};
    for (std::size_t o = 0; o < 7; ++o)
    {
        for (std::size_t i = 0; i < 4; ++i)
        {
            const scene::Color c = patternOf(t, o).at(points[i]);
            const double got[5] = {c.rgb.r, c.rgb.g, c.rgb.b, c.filter, c.transmit};
            for (int k = 0; k < 5; ++k)
            {
                EXPECT_NEAR(got[k], expected[o][i][k], 1.5e-6)
                    << "object " << o << ", point " << i << ", channel " << k;
            }
        }
    }
    // What cannot be drawn says why; a missing file is an error.
    const TestScene gif("sphere { 0, 1 pigment { image_map { gif \"x.gif\" } } }\n");
    EXPECT_NE(gif.diagnostics().find("cannot find image_map image \"x.gif\""), std::string::npos);
}

TEST(PatternParse, LegacyScenesReadPicturesThatSayNoEncodingAsStored)
{
    // What povray 3.7.0.10 printed for a #version 3.6 scene with assumed_gamma 1.5: a palette
    // PNG without gAMA or sRGB chunk gives its stored 85 as the working 1/3, a PNG with gAMA
    // 1/2.2 is decoded by it to the working gamma.
    const std::string patterns = std::string(OSGPOV_SOURCE_DIR) + "/tests/image/patterns/";
    const std::string images = std::string(OSGPOV_SOURCE_DIR) + "/tests/scene/images/";
    const TestScene t("#version 3.6;\nglobal_settings { assumed_gamma 1.5 }\n"
                      "sphere { 0, 1 pigment { image_map { png \"" +
                      patterns +
                      "image_palette.png\" } } }\n"
                      "sphere { 0, 1 pigment { image_map { png \"" +
                      images + "formats.png\" } } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const struct
    {
        std::size_t object;
        glm::dvec3 point;
        glm::dvec3 rgb;
    } expected[] = {{0, {0.4, 0.9, 0}, {1, 0.333333, 1}},
                    {1, {0.1, 0.9, 0}, {0.570886, 0.116860, 0.150162}},
                    {1, {0.6, 0.3, 0}, {0.049840, 0.220635, 0.186006}}};
    for (const auto& e : expected)
    {
        const glm::dvec3 got = patternOf(t, e.object).at(e.point).rgb;
        for (int k = 0; k < 3; ++k)
        {
            EXPECT_NEAR(got[k], e.rgb[k], 1.5e-6) << "object " << e.object << ", channel " << k;
        }
    }
}

TEST(PatternParse, MaterialMapPixelsPickTexturesAsPovRay)
{
    // povray renders of three textures: a palette picture's indices 0 1 2 3 / 4 3 2 1 pick
    // 0 1 2 2 / 1 2 2 1 (3 the last, 4 modulo three); a picture without a palette picks by
    // its stored red, 1 2 130 200 picking 1 2 1 2.
    const std::string dir = std::string(OSGPOV_SOURCE_DIR) + "/tests/image/patterns/";
    const std::string textures = " texture { pigment { rgb 1 } } texture { pigment { rgb 2 } }"
                                 " texture { pigment { rgb 3 } } } } }\n";
    const TestScene t("#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
                      "sphere { 0, 1 texture { material_map { png \"" +
                      dir + "image_palette.png\"" + textures +
                      "sphere { 0, 1 texture { material_map { png \"" + dir +
                      "material_reds.png\"" + textures);
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const auto entries = [&](std::size_t o)
    {
        const scene::TextureList* list = t.object(o).texture.list.get();
        return list && list->materialEntries ? *list->materialEntries
                                             : std::vector<std::uint16_t>{};
    };
    EXPECT_EQ(entries(0), (std::vector<std::uint16_t>{0, 1, 2, 2, 1, 2, 2, 1}));
    EXPECT_EQ(entries(1), (std::vector<std::uint16_t>{1, 2, 1, 2}));
    ASSERT_NE(t.object(0).texture.list, nullptr);
    EXPECT_EQ(t.object(0).texture.list->entries.size(), 3u);
    // As in POV-Ray, a material_map needs its textures, each in `texture { }`.
    const TestScene none("sphere { 0, 1 texture { material_map { png \"" + dir +
                         "image_palette.png\" } } }\n");
    EXPECT_FALSE(none.scene);
    EXPECT_NE(none.firstError().find("material_map needs its textures"), std::string::npos)
        << none.firstError();
}

TEST(PatternParse, PaletteEntriesFilterAndTransmitAsPovRay)
{
    // What povray 3.7.0.10 printed through `function { pigment {} }` for a 4 × 2 palette PNG
    // (entry 0 white and clear by its tRNS chunk): on a palette, `transmit all` sets each
    // entry's transmit in place of its alpha, and later assignments win; interpolation blends
    // the corners' filter and transmit.
    const std::string dir = std::string(OSGPOV_SOURCE_DIR) + "/tests/image/patterns/";
    const std::string palette = "\"" + dir + "image_palette.png\"";
    const std::string entries =
        " transmit all 0.2 transmit 1, 0.5 filter 2, 0.6 filter 3, 0.3 transmit 3, 0.3";
    const TestScene t("#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
                      "sphere { 0, 1 pigment { image_map { png " +
                      palette + entries +
                      " } } }\n"
                      "sphere { 0, 1 pigment { image_map { png " +
                      palette + entries + " interpolate 2 } } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    struct Expected
    {
        std::size_t object;
        glm::dvec3 point;
        double rgbft[5];
    };
    const Expected expected[] = {
        {0, {0.1, 0.9, 0}, {1, 1, 1, 0, 0.2}},
        {0, {0.4, 0.9, 0}, {1, 0.090842, 1, 0, 0.5}},
        {0, {0.6, 0.9, 0}, {1, 1, 0.090842, 0.6, 0.2}},
        {0, {0.9, 0.9, 0}, {0.090842, 1, 1, 0.3, 0.3}},
        {0, {0.1, 0.2, 0}, {0, 0, 0, 0, 0.2}},
        {1, {0.3, 0.6, 0}, {0.719077, 0.464512, 0.91, 0.063, 0.368}},
        {1, {0.55, 0.45, 0}, {0.836352, 0.890901, 0.363589, 0.474, 0.254}},
    };
    for (const Expected& e : expected)
    {
        const scene::Color c = patternOf(t, e.object).at(e.point);
        const double got[5] = {c.rgb.r, c.rgb.g, c.rgb.b, c.filter, c.transmit};
        for (int k = 0; k < 5; ++k)
        {
            EXPECT_NEAR(got[k], e.rgbft[k], 1.5e-6)
                << "object " << e.object << ", x " << e.point.x << ", channel " << k;
        }
    }
    // As POV-Ray: an entry of a picture without a palette, or past the palette, is an error.
    const TestScene rgb("sphere { 0, 1 pigment { image_map { png \"" + dir +
                        "image_rgb.png\" transmit 3, 0.5 } } }\n");
    EXPECT_FALSE(rgb.scene);
    EXPECT_NE(rgb.firstError().find("test.pov:1:"), std::string::npos) << rgb.firstError();
    EXPECT_NE(rgb.firstError().find("has no palette"), std::string::npos) << rgb.firstError();
    const TestScene past("sphere { 0, 1 pigment { image_map { png " + palette +
                         " filter 5, 0.5 } } }\n");
    EXPECT_FALSE(past.scene);
    EXPECT_NE(past.firstError().find("palette entry 5 is out of range"), std::string::npos)
        << past.firstError();
    const TestScene below("sphere { 0, 1 pigment { image_map { png " + palette +
                          " filter -1, 0.5 } } }\n");
    EXPECT_TRUE(below.scene) << below.diagnostics(); // -0.99 truncates to entry 0
}

TEST(PatternParse, MappingWarpsAndBlackHolesAsPovRay)
{
    // povray 3.7.0.10's values through `function { pigment {} }`: planar (turned, at a
    // distance), cylindrical (dist_exp 0.5), spherical (turned, dist_exp 1), toroidal (major
    // radius, turned), cubic, and black holes (falloff, strength; inverse).
    const TestScene t(
        "#declare G = function { (x + 3) * 0.1 + (y + 3) * 0.01 + (z + 3) * 0.001 }\n"
        "#declare E = pigment { function { G(x, y, z) } color_map { [0 rgb 0] [1 rgb 1] } }\n"
        "sphere { 0, 1 pigment { E warp { planar <0, 1, 0>, 0.3 } } }\n"
        "sphere { 0, 1 pigment { E warp { cylindrical dist_exp 0.5 } } }\n"
        "sphere { 0, 1 pigment { E warp { spherical orientation <1, 0, 0> dist_exp 1 } } }\n"
        "sphere { 0, 1 pigment { E warp { toroidal major_radius 0.8 orientation y } } }\n"
        "sphere { 0, 1 pigment { E warp { cubic } } }\n"
        "sphere { 0, 1 pigment { E warp { black_hole <0.2, 0.1, 0>, 1.5 falloff 1.5 "
        "strength 0.8 } } }\n"
        "sphere { 0, 1 pigment { E warp { black_hole <0, 0, 0>, 0.4 inverse } } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const glm::dvec3 points[] = {
        {0.1, 0.2, 0.3}, {0.7, -0.4, 0.1}, {-1.3, 0.9, -0.6}, {0.45, 0.55, 0.2}};
    const double expected[7][4] = {{0.340200007, 0.399599999, 0.200900003, 0.375550002},
                                   {0.346495122, 0.331606150, 0.411495119, 0.343663424},
                                   {0.372884691, 0.416952789, 0.512629986, 0.412441403},
                                   {0.348581940, 0.331365585, 0.379538447, 0.334185869},
                                   {0.381077766, 0.398461908, 0.347184628, 0.389004558},
                                   {0.340515643, 0.412781864, 0.211400002, 0.395632684},
                                   {0.345248699, 0.399100006, 0.211400002, 0.383700013}};
    expectRedAt(
        t, 7, points, [&](std::size_t o, std::size_t i) { return expected[o][i]; }, 1e-6);
    // A black hole's repeat has no typed form: the warp stays untyped (and is warned).
    const TestScene repeated("sphere { 0, 1 pigment { gradient x warp { black_hole 0, 0.4 "
                             "repeat <1, 1, 0> } } }\n");
    ASSERT_TRUE(repeated.scene) << repeated.diagnostics();
    EXPECT_TRUE(patternOf(repeated).warps.empty());
    ASSERT_NE(repeated.object(0).texture.pigment.unrendered, nullptr);
}
