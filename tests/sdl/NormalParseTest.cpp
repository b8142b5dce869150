// SPDX-License-Identifier: MIT
// normal { ... } into the scene model: the pattern, its amount in each spelling, accuracy,
// modifiers and transforms, where textures and objects move it, and what stays untyped.
#include "TestScene.h"
#include "scene/ImageMap.h"

#include <gtest/gtest.h>

using namespace osgPov;
using sdltest::TestScene;

namespace
{

const scene::NormalPattern& normalOf(const TestScene& t, std::size_t object = 0)
{
    const auto& n = t.object(object).texture.normal.pattern;
    if (!n)
    {
        ADD_FAILURE() << "object " << object << " has no normal pattern";
        static const scene::NormalPattern none;
        return none;
    }
    return *n;
}

} // namespace

TEST(NormalParse, PatternAndAmountInEachSpelling)
{
    const TestScene t("sphere { 0, 1 normal { bumps 0.4 scale 0.2 } }\n"
                      "sphere { 0, 1 normal { dents bump_size 2 } }\n"
                      "sphere { 0, 1 normal { granite, 0.3 accuracy 0.05 } }\n"
                      "sphere { 0, 1 normal { gradient y 0.6 frequency 4 sine_wave } }\n"
                      "sphere { 0, 1 normal { ripples frequency 3 } }\n"
                      "sphere { 0, 1 normal { wrinkles turbulence 0.5 octaves 3 } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    EXPECT_EQ(normalOf(t, 0).pattern.pattern.kind, scene::PatternKind::Bumps);
    EXPECT_EQ(normalOf(t, 0).amount, 0.4);
    EXPECT_DOUBLE_EQ(normalOf(t, 0).pattern.transform.inverse[0][0], 5.0);
    EXPECT_EQ(normalOf(t, 1).pattern.pattern.kind, scene::PatternKind::Dents);
    EXPECT_EQ(normalOf(t, 1).amount, 2.0);
    EXPECT_EQ(normalOf(t, 2).amount, 0.3);
    EXPECT_EQ(normalOf(t, 2).accuracy, 0.05);
    const scene::NormalPattern& g = normalOf(t, 3);
    EXPECT_EQ(g.pattern.pattern.kind, scene::PatternKind::Gradient);
    EXPECT_EQ(g.pattern.pattern.gradient, glm::dvec3(0, 1, 0));
    EXPECT_EQ(g.amount, 0.6);
    EXPECT_EQ(g.pattern.pattern.frequency, 4.0);
    EXPECT_EQ(g.pattern.pattern.wave, scene::Wave::Sine);
    EXPECT_EQ(normalOf(t, 4).pattern.pattern.kind, scene::PatternKind::Ripples);
    EXPECT_EQ(normalOf(t, 4).amount, 0.5); // POV-Ray's default
    EXPECT_EQ(normalOf(t, 4).pattern.pattern.frequency, 3.0);
    EXPECT_EQ(normalOf(t, 5).pattern.pattern.turbulence, glm::dvec3(0.5));
    EXPECT_EQ(normalOf(t, 5).pattern.pattern.turbulenceParams.octaves, 3);
    for (std::size_t i = 0; i < 6; ++i)
    {
        EXPECT_FALSE(t.object(i).texture.normal.unrendered) << i;
    }
}

TEST(NormalParse, TexturesAndLaterObjectTransformsMoveIt)
{
    // The texture's scale moves its normal; the object's transform written before the normal
    // does not (the pattern stays in the object's own space, as pigments do).
    const TestScene t("sphere { 0, 1 texture { normal { bumps } scale 2 } }\n"
                      "sphere { 0, 1 translate x*3 normal { bumps } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    EXPECT_DOUBLE_EQ(normalOf(t, 0).pattern.transform.matrix[0][0], 2.0);
    // Pattern space → object space undoes the translation written before.
    const glm::dvec3 origin = normalOf(t, 1).pattern.transform.point(glm::dvec3(0.0));
    EXPECT_DOUBLE_EQ(origin.x, -3.0);
}

TEST(NormalParse, WhatHasNoTypedFormStaysUntyped)
{
    const TestScene t("#declare C = normal { cells 0.5 }\n"
                      "sphere { 0, 1 normal { cells 0.5 } }\n"
                      "sphere { 0, 1 normal { C } }\n"
                      "sphere { 0, 1 normal { gradient x normal_map { [0 bumps] [1 C] } } }\n"
                      "sphere { 0, 1 normal { granite no_bump_scale } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    for (std::size_t i = 0; i < 3; ++i)
    {
        EXPECT_FALSE(t.object(i).texture.normal.pattern) << i;
        ASSERT_TRUE(t.object(i).texture.normal.unrendered) << i;
    }
    EXPECT_EQ(t.object(0).texture.normal.unrendered->entries.at(0).keyword, "cells");
    // A map with an untyped entry is untyped whole: the rest would not be the normal.
    EXPECT_EQ(t.object(2).texture.normal.unrendered->entries.at(0).keyword.rfind("normal_map", 0),
              0u);
    // A typed pattern keeps what it cannot type beside it.
    EXPECT_TRUE(t.object(3).texture.normal.pattern);
    ASSERT_TRUE(t.object(3).texture.normal.unrendered);
    EXPECT_EQ(t.object(3).texture.normal.unrendered->entries.at(0).keyword, "no_bump_scale");
}

TEST(NormalParse, DeclaredNormalsAreTyped)
{
    // `normal { N ... }` starts from a copy of N, which later modifiers change; a declared
    // normal starts from the default one (its bump_size here).
    const TestScene t("#default { normal { bump_size 0.7 } }\n"
                      "#declare N = normal { bumps scale 0.2 }\n"
                      "sphere { 0, 1 normal { N } }\n"
                      "sphere { 0, 1 normal { N bump_size 2 translate x } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    EXPECT_EQ(normalOf(t, 0).pattern.pattern.kind, scene::PatternKind::Bumps);
    EXPECT_EQ(normalOf(t, 0).amount, 0.7);
    EXPECT_DOUBLE_EQ(normalOf(t, 0).pattern.transform.matrix[0][0], 0.2);
    EXPECT_EQ(normalOf(t, 1).amount, 2.0);
    EXPECT_DOUBLE_EQ(normalOf(t, 1).pattern.transform.point(glm::dvec3(0.0)).x, 1.0);
    EXPECT_FALSE(t.object(0).texture.normal.unrendered);
}

TEST(NormalParse, NormalMapsListsAndAverages)
{
    // Entries start from the default normal (bump_size 1.5 without a pattern); a list
    // pattern's normals are its entries by index, declared ones among them; average's weights
    // default to 1; each entry's transforms are its own, in the map pattern's space.
    const TestScene t("#default { normal { bump_size 1.5 } }\n"
                      "#declare D = normal { dents 0.3 }\n"
                      "sphere { 0, 1 normal { gradient x normal_map { [0.3 marble scale 2] "
                      "[0.7, bumps 0.2] } scale 3 } }\n"
                      "sphere { 0, 1 normal { checker normal { granite }, D } }\n"
                      "sphere { 0, 1 normal { hexagon D normal { wrinkles } } }\n"
                      "sphere { 0, 1 normal { average normal_map { [2 bumps] [ripples] } } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const scene::NormalPattern& map = normalOf(t, 0);
    ASSERT_EQ(map.normalMap.size(), 2u);
    EXPECT_EQ(map.normalMap[0].value, 0.3);
    EXPECT_EQ(map.normalMap[0].normal->pattern.pattern.kind, scene::PatternKind::Marble);
    EXPECT_EQ(map.normalMap[0].normal->amount, 1.5);
    EXPECT_DOUBLE_EQ(map.normalMap[0].normal->pattern.transform.matrix[0][0], 2.0);
    EXPECT_EQ(map.normalMap[1].value, 0.7);
    EXPECT_EQ(map.normalMap[1].normal->amount, 0.2);
    EXPECT_DOUBLE_EQ(map.pattern.transform.matrix[0][0], 3.0);
    const scene::NormalPattern& checker = normalOf(t, 1);
    EXPECT_EQ(checker.pattern.pattern.kind, scene::PatternKind::Checker);
    ASSERT_EQ(checker.normalMap.size(), 2u);
    EXPECT_EQ(checker.normalMap[0].normal->pattern.pattern.kind, scene::PatternKind::Granite);
    EXPECT_EQ(checker.normalMap[1].normal->pattern.pattern.kind, scene::PatternKind::Dents);
    EXPECT_EQ(checker.normalMap[1].normal->amount, 0.3);
    EXPECT_EQ(checker.normalMap[1].value, 1.0);
    // hexagon's third, left out, is the default normal's: it has no pattern, so it tilts
    // nothing (bumps of amount 0).
    const scene::NormalPattern& hexagon = normalOf(t, 2);
    ASSERT_EQ(hexagon.normalMap.size(), 3u);
    ASSERT_TRUE(hexagon.normalMap[2].normal);
    EXPECT_EQ(hexagon.normalMap[2].normal->amount, 0.0);
    const scene::NormalPattern& average = normalOf(t, 3);
    ASSERT_EQ(average.normalMap.size(), 2u);
    EXPECT_EQ(average.normalMap[0].value, 2.0);
    EXPECT_EQ(average.normalMap[1].value, 1.0);
    for (std::size_t i = 0; i < 4; ++i)
    {
        EXPECT_FALSE(t.object(i).texture.normal.unrendered) << i;
    }
}

TEST(NormalParse, ListPatternsWithoutNormalEntriesTakeTheSlopeOfTheirIndex)
{
    // `brick 0.75`, `hexagon 1.6` (advanced/mist.pov, textures/patterns/hexagon.pov): typed,
    // with their modifiers; followed by normals those are the entries.
    const TestScene t("#declare A = 0.4;\n"
                      "sphere { 0, 1 normal { brick 0.75 brick_size <2, 1, 1> mortar 0.1 "
                      "scale 0.1 } }\n"
                      "sphere { 0, 1 normal { hexagon A } }\n"
                      "sphere { 0, 1 normal { checker } }\n"
                      "#declare N = normal { bumps }\n"
                      "sphere { 0, 1 normal { checker N, normal { dents } } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    EXPECT_EQ(normalOf(t, 0).pattern.pattern.kind, scene::PatternKind::Brick);
    EXPECT_EQ(normalOf(t, 0).amount, 0.75);
    EXPECT_EQ(normalOf(t, 0).pattern.pattern.brickSize, glm::dvec3(2, 1, 1));
    EXPECT_EQ(normalOf(t, 0).pattern.pattern.mortar, 0.1);
    EXPECT_DOUBLE_EQ(normalOf(t, 0).pattern.transform.matrix[0][0], 0.1);
    EXPECT_EQ(normalOf(t, 1).pattern.pattern.kind, scene::PatternKind::Hexagon);
    EXPECT_EQ(normalOf(t, 1).amount, 0.4);
    EXPECT_EQ(normalOf(t, 2).pattern.pattern.kind, scene::PatternKind::Checker);
    for (std::size_t i = 0; i < 3; ++i)
    {
        EXPECT_FALSE(t.object(i).texture.normal.unrendered) << i;
    }
    EXPECT_EQ(normalOf(t, 3).normalMap.size(), 2u);
}

TEST(NormalParse, BumpMapsAreImagesWithTheirSizeAsAmount)
{
    const TestScene t(
        "sphere { 0, 1 normal { bump_map { png \"plasma2.png\" bump_size 2 "
        "use_index interpolate 2 } scale 3 } }\n"
        "sphere { 0, 1 normal { bump_map { png \"plasma2.png\" map_type 1 } 0.7 } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const scene::NormalPattern& a = normalOf(t, 0);
    EXPECT_EQ(a.pattern.pattern.kind, scene::PatternKind::ImageMap);
    EXPECT_EQ(a.amount, 2.0);
    ASSERT_TRUE(a.pattern.pattern.imageMap);
    EXPECT_TRUE(a.pattern.pattern.imageMap->useIndex);
    EXPECT_EQ(a.pattern.pattern.imageMap->interpolate, 2);
    EXPECT_TRUE(a.pattern.pattern.imageMap->image);
    EXPECT_FALSE(a.pattern.pattern.imageMap->image->indices.empty()); // a palette file
    EXPECT_DOUBLE_EQ(a.pattern.transform.matrix[0][0], 3.0);
    const scene::NormalPattern& b = normalOf(t, 1);
    EXPECT_EQ(b.amount, 0.7);
    EXPECT_FALSE(b.pattern.pattern.imageMap->useIndex);
    EXPECT_EQ(b.pattern.pattern.imageMap->mapping, scene::ImageMap::Mapping::Spherical);
}

TEST(NormalParse, SlopeMapsAsPovRayReadsThem)
{
    // Entries with and without commas, a float for both height and slope, and a slope map on
    // a normal whose pattern comes from #default.
    const TestScene t("sphere { 0, 1 normal { granite slope_map { [0 <0, 1>] [0.5, <1, -2>] "
                      "[1 0.25] } } }\n"
                      "#default { normal { onion 0.8 } }\n"
                      "sphere { 0, 1 normal { slope_map { [0.2 <0.5, 0>] } } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const std::vector<scene::SlopeMapEntry> first = {{0, 0, 1}, {0.5, 1, -2}, {1, 0.25, 0.25}};
    EXPECT_EQ(normalOf(t, 0).slopeMap, first);
    EXPECT_FALSE(t.object(0).texture.normal.unrendered);
    EXPECT_EQ(normalOf(t, 1).pattern.pattern.kind, scene::PatternKind::Onion);
    EXPECT_EQ(normalOf(t, 1).amount, 0.8);
    const std::vector<scene::SlopeMapEntry> second = {{0.2, 0.5, 0}};
    EXPECT_EQ(normalOf(t, 1).slopeMap, second);
}

TEST(NormalParse, NumberOfWavesIsAGlobalSetting)
{
    const TestScene none("sphere { 0, 1 normal { ripples } }\n");
    ASSERT_TRUE(none.scene) << none.diagnostics();
    EXPECT_EQ(none.scene->globals.numberOfWaves, 10);
    const TestScene three("global_settings { number_of_waves 3.7 }\n");
    ASSERT_TRUE(three.scene) << three.diagnostics();
    EXPECT_EQ(three.scene->globals.numberOfWaves, 3);
    TestScene("global_settings { number_of_waves 0 }")
        .expectFirstError("1:35", "number_of_waves must be 1 to 256");
}

TEST(NormalParse, MistakesAreErrorsWithTheirPlace)
{
    TestScene("sphere { 0, 1 normal { bumps accuracy 0 } }")
        .expectFirstError("1:39", "accuracy must be positive");
    TestScene("sphere { 0, 1 normal { bumps 0.5 ").expectFirstError("1:22", "'}' expected");
    TestScene("sphere { 0, 1 normal { bumps slope_map { } } }")
        .expectFirstError("1:40", "empty slope map");
    TestScene("sphere { 0, 1 normal { bumps slope_map { [0 <1, 2>] 0.5 } } }")
        .expectFirstError("1:53", "'[' to start a slope map entry");
    TestScene("sphere { 0, 1 normal { average } }")
        .expectFirstError("1:22", "average needs a normal_map");
    TestScene("sphere { 0, 1 normal { gradient x normal_map { } } }")
        .expectFirstError("1:46", "empty normal map");
    TestScene("sphere { 0, 1 normal { gradient x normal_map { [0.5 ] } } }")
        .expectFirstError("1:48", "no normal type given");
    TestScene("sphere { 0, 1 normal { gradient x normal_map { [0.5 bumps } } }")
        .expectFirstError("1:48", "']' expected to close the normal map entry");
    TestScene("sphere { 0, 1 normal { checker normal { bumps } } }")
        .expectFirstError("1:49", "second normal expected");
}
