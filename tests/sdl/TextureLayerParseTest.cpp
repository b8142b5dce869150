// SPDX-License-Identifier: MIT
// Layered textures into the scene model (pov-model.md §1.11): each texture written after the
// first lies on top of it, in a flat list from the lowest layer up; declared layered textures
// keep their stack; transforms move every layer; the object's earlier transforms move none.
#include "TestScene.h"

#include <gtest/gtest.h>

using namespace osgPov;
using sdltest::TestScene;

TEST(TextureLayerParse, LaterTexturesLieOnTopInOrder)
{
    const TestScene t("sphere { 0, 1 texture { pigment { rgb 1 } }\n"
                      "  texture { pigment { rgbt <1, 0, 0, 0.5> } finish { phong 1 } }\n"
                      "  texture { pigment { rgbf <0, 0, 1, 0.7> } } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const scene::Texture& texture = t.object(0).texture;
    EXPECT_EQ(texture.pigment.color.rgb, glm::dvec3(1.0));
    ASSERT_EQ(texture.layers.size(), 2u);
    EXPECT_EQ(texture.layers[0]->pigment.color.transmit, 0.5);
    EXPECT_EQ(texture.layers[0]->finish.phong, 1.0);
    EXPECT_EQ(texture.layers[1]->pigment.color.filter, 0.7);
    EXPECT_TRUE(texture.layers[1]->layers.empty());
    EXPECT_FALSE(texture.unrendered) << "layers are typed";
}

TEST(TextureLayerParse, DeclaredStacksKeepTheirLayersAndStackFlat)
{
    const TestScene t("#declare Two = texture { pigment { rgb 0.5 } }\n"
                      "  texture { pigment { rgbt <1, 1, 0, 0.9> } }\n"
                      "sphere { 0, 1 texture { Two } }\n"
                      "sphere { 0, 1 texture { pigment { rgb 0 } } texture { Two } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    ASSERT_EQ(t.object(0).texture.layers.size(), 1u);
    EXPECT_EQ(t.object(0).texture.layers[0]->pigment.color.transmit, 0.9);
    // A stack laid on a texture adds its own layers, bottom first, in one list.
    const scene::Texture& stacked = t.object(1).texture;
    EXPECT_EQ(stacked.pigment.color.rgb, glm::dvec3(0.0));
    ASSERT_EQ(stacked.layers.size(), 2u);
    EXPECT_EQ(stacked.layers[0]->pigment.color.rgb, glm::dvec3(0.5));
    EXPECT_EQ(stacked.layers[1]->pigment.color.transmit, 0.9);
}

TEST(TextureLayerParse, TransformsMoveEveryLayer)
{
    const TestScene t("#declare Two = texture { pigment { checker rgb 0 rgb 1 } }\n"
                      "  texture { pigment { gradient x color_map { [0 rgbt 1] [1 rgbt 0] } } }\n"
                      "sphere { 0, 1 texture { Two scale 2 } }\n"
                      "sphere { 0, 1 scale 4 texture { pigment { rgb 1 } }\n"
                      "  texture { pigment { bozo color_map { [0 rgbt 1] [1 rgbt 0] } } } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const scene::Texture& scaled = t.object(0).texture;
    ASSERT_TRUE(scaled.pigment.pattern);
    ASSERT_EQ(scaled.layers.size(), 1u);
    ASSERT_TRUE(scaled.layers[0]->pigment.pattern);
    EXPECT_DOUBLE_EQ(scaled.pigment.pattern->transform.inverse[0][0], 0.5);
    EXPECT_DOUBLE_EQ(scaled.layers[0]->pigment.pattern->transform.inverse[0][0], 0.5);
    // The object's scale written before its textures moves neither layer.
    const scene::Texture& later = t.object(1).texture;
    ASSERT_EQ(later.layers.size(), 1u);
    ASSERT_TRUE(later.layers[0]->pigment.pattern);
    EXPECT_DOUBLE_EQ(later.layers[0]->pigment.pattern->transform.inverse[0][0], 4.0);
    EXPECT_TRUE(later.patterned());
}

TEST(TextureLayerParse, CheckerOfTexturesKeepsBothEntriesAndMovesWithTheTexture)
{
    const TestScene t(
        "#declare A = texture { pigment { rgb <1, 0, 0> } finish { phong 1 } }\n"
        "sphere { 0, 1 texture { checker texture { A } texture { pigment { rgb 1 } }\n"
        "  scale 0.5 } }\n"
        "sphere { 0, 1 texture { checker texture { A } } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const scene::Texture& texture = t.object(0).texture;
    ASSERT_TRUE(texture.list);
    ASSERT_EQ(texture.list->entries.size(), 2u);
    EXPECT_EQ(texture.list->entries[0]->finish.phong, 1.0);
    EXPECT_EQ(texture.list->entries[1]->pigment.color.rgb, glm::dvec3(1.0));
    EXPECT_DOUBLE_EQ(texture.list->transform.inverse[0][0], 2.0);
    EXPECT_FALSE(texture.unrendered) << "typed";
    EXPECT_TRUE(texture.patterned());
    // One entry: the second is the default texture (black cells in povray's render).
    ASSERT_TRUE(t.object(1).texture.list);
    EXPECT_EQ(t.object(1).texture.list->entries[1]->finish.phong, 0.0);
    EXPECT_EQ(t.object(1).texture.list->entries[1]->pigment.color.rgb, glm::dvec3(0.0));
}

// interior_texture { ... }: a texture for the surface's inside, typed, not moved by the object's
// transforms written before it (as a texture is not).
TEST(TextureLayerParse, InteriorTextureIsTypedAndPlacedAsATexture)
{
    const TestScene t("sphere { 0, 1 scale 4 pigment { rgb 1 }\n"
                      "  interior_texture { pigment { checker rgb 0 rgb 1 scale 2 } } }\n"
                      "sphere { 0, 1 }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const scene::Object& open = t.object(0);
    ASSERT_TRUE(open.interiorTexture);
    ASSERT_TRUE(open.interiorTexture->pigment.pattern);
    // pattern → object space: its own scale 2, then the inverse of the object's scale 4.
    EXPECT_DOUBLE_EQ(open.interiorTexture->pigment.pattern->transform.inverse[0][0], 2.0);
    EXPECT_EQ(open.texture.pigment.color.rgb, glm::dvec3(1.0));
    EXPECT_FALSE(t.object(1).interiorTexture);
    EXPECT_EQ(t.diagnostics().find("interior_texture"), std::string::npos) << t.diagnostics();
}

// tiles { TEXTURE... tile2 TEXTURE... }: a checker of textures, the first tile where checker
// puts its second entry, a tile's textures layered.
TEST(TextureLayerParse, TilesAreACheckerOfTexturesWithTheTilesSwapped)
{
    const TestScene t(
        "#declare A = texture { pigment { rgb <1, 0, 0> } finish { phong 1 } }\n"
        "sphere { 0, 1 texture { tiles { texture { A } tile2 texture { pigment { rgb 1 } }\n"
        "  texture { pigment { rgbt <0, 0, 1, 0.5> } } } scale 0.5 } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const scene::Texture& texture = t.object(0).texture;
    ASSERT_TRUE(texture.list);
    ASSERT_EQ(texture.list->entries.size(), 2u);
    EXPECT_EQ(texture.list->entries[1]->finish.phong, 1.0);
    EXPECT_EQ(texture.list->entries[0]->pigment.color.rgb, glm::dvec3(1.0));
    ASSERT_EQ(texture.list->entries[0]->layers.size(), 1u);
    EXPECT_EQ(texture.list->entries[0]->layers[0]->pigment.color.transmit, 0.5);
    EXPECT_DOUBLE_EQ(texture.list->transform.inverse[0][0], 2.0);
    EXPECT_FALSE(texture.unrendered) << "typed";

    const TestScene missing("sphere { 0, 1 texture { tiles { texture { pigment { rgb 1 } } } } }");
    EXPECT_FALSE(missing.scene);
    EXPECT_NE(missing.diagnostics().find("tiles needs a texture before and after tile2"),
              std::string::npos)
        << missing.diagnostics();
}

// texture { PATTERN texture_map {...} }: the pattern, each entry's value and texture; the
// entries lie in the pattern's space, moved by its transforms before and after the map.
TEST(TextureLayerParse, TextureMapsKeepPatternValuesAndEntries)
{
    const TestScene t(
        "#declare A = texture { pigment { gradient x } finish { phong 1 } }\n"
        "sphere { 0, 1 texture { gradient y scale 3 turbulence 0.2\n"
        "  texture_map { [0.25 A] [0.5, pigment { rgb 1 } finish { diffuse 0.2 }] [0.5 A] }\n"
        "  scale 2 } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const scene::Texture& texture = t.object(0).texture;
    ASSERT_TRUE(texture.list);
    ASSERT_TRUE(texture.list->pattern);
    EXPECT_FALSE(texture.unrendered) << "typed";
    const scene::PigmentPattern& pattern = *texture.list->pattern;
    EXPECT_EQ(pattern.pattern.kind, scene::PatternKind::Gradient);
    EXPECT_EQ(pattern.pattern.turbulence, glm::dvec3(0.2));
    EXPECT_DOUBLE_EQ(pattern.transform.inverse[0][0], 1.0 / 6.0) << "both scales";
    ASSERT_EQ(texture.list->values, (std::vector<double>{0.25, 0.5, 0.5}));
    ASSERT_EQ(texture.list->entries.size(), 3u);
    EXPECT_EQ(texture.list->entries[0]->finish.phong, 1.0);
    EXPECT_EQ(texture.list->entries[1]->finish.diffuse, 0.2);
    ASSERT_TRUE(texture.list->entries[2]->pigment.pattern);
    EXPECT_DOUBLE_EQ(texture.list->entries[2]->pigment.pattern->transform.inverse[0][0], 1.0 / 6.0)
        << "both scales";
    EXPECT_TRUE(texture.patterned());
}

// A declared texture map put in two entries of another is copied by each entry's move into
// the outer pattern's space, and is still one texture: a run of equal entries (the builder
// draws such a run as one, where a second entry would blend the inner map with itself).
TEST(TextureLayerParse, ADeclaredMapInTwoEntriesIsOneTexture)
{
    const TestScene t("#declare T = texture { gradient y texture_map { [0 pigment { rgb 0 }] "
                      "[1 pigment { rgb 1 }] } }\n"
                      "box { 0, 1 texture { gradient y scale 10 texture_map { [0 T] [1 T] } } }\n"
                      "box { 0, 1 texture { gradient y texture_map { [0 T] [1 T scale 2] } } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const scene::TextureList& same = *t.object(0).texture.list;
    ASSERT_EQ(same.entries.size(), 2u);
    EXPECT_NE(same.entries[0]->list, same.entries[1]->list) << "two copies";
    EXPECT_EQ(*same.entries[0], *same.entries[1]);
    const scene::TextureList& moved = *t.object(1).texture.list;
    ASSERT_EQ(moved.entries.size(), 2u);
    EXPECT_FALSE(*moved.entries[0] == *moved.entries[1]);
}

// average's weights may be left out (1 each); hexagon and brick take one texture per cell,
// the missing ones the default texture.
TEST(TextureLayerParse, AveragesAndCellsOfTextures)
{
    const TestScene t(
        "#declare A = texture { pigment { rgb <1, 0, 0> } }\n"
        "sphere { 0, 1 texture { average texture_map { [A] [3 pigment { rgb 1 }] } } }\n"
        "plane { y, 0 texture { hexagon texture { A } texture { pigment { rgb 1 } } } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const scene::TextureList& average = *t.object(0).texture.list;
    EXPECT_EQ(average.pattern->pattern.kind, scene::PatternKind::Average);
    EXPECT_EQ(average.values, (std::vector<double>{1.0, 3.0}));
    const scene::TextureList& cells = *t.object(1).texture.list;
    EXPECT_EQ(cells.pattern->pattern.kind, scene::PatternKind::Hexagon);
    ASSERT_EQ(cells.entries.size(), 3u);
    EXPECT_EQ(cells.entries[0]->pigment.color.rgb, glm::dvec3(1, 0, 0));
    EXPECT_EQ(cells.entries[2]->pigment.color.rgb, glm::dvec3(0.0)) << "the default texture";
}

TEST(TextureLayerParse, APatternedTextureNeedsItsMap)
{
    const TestScene missing("sphere { 0, 1\n  texture { bozo scale 2 } }\n");
    EXPECT_FALSE(missing.scene);
    EXPECT_NE(missing.firstError().find("2:11: error: a patterned texture needs a texture_map"),
              std::string::npos)
        << missing.firstError();
    const TestScene empty("sphere { 0, 1 texture { bozo texture_map { } } }\n");
    EXPECT_FALSE(empty.scene);
    EXPECT_NE(empty.firstError().find("1:30: error: empty texture map"), std::string::npos)
        << empty.firstError();
}

// Elements of arrays of textures, pigments and finishes stand where declared ones do.
TEST(TextureLayerParse, ArrayElementsOfTexturesPigmentsAndFinishes)
{
    const TestScene t("#declare T = array[1][2] { { texture { pigment { rgb <1, 0, 0> } },\n"
                      "                             texture { pigment { rgb <0, 1, 0> } } } }\n"
                      "#declare P = array[2] { pigment { rgb <0, 0, 1> }, rgb <0.5, 0.5, 0> }\n"
                      "#declare F = array[1] { finish { phong 0.7 } }\n"
                      "sphere { 0, 1 texture { T[0][1] } }\n"
                      "sphere { 0, 1 pigment { P[0] } finish { F[0] } }\n"
                      "sphere { 0, 1 pigment { P[1] } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    EXPECT_EQ(t.object(0).texture.pigment.color.rgb, glm::dvec3(0, 1, 0));
    EXPECT_FALSE(t.object(0).texture.unrendered);
    EXPECT_EQ(t.object(1).texture.pigment.color.rgb, glm::dvec3(0, 0, 1));
    EXPECT_EQ(t.object(1).texture.finish.phong, 0.7);
    EXPECT_EQ(t.object(2).texture.pigment.color.rgb, glm::dvec3(0.5, 0.5, 0));
    const TestScene wrong("#declare F = array[1] { finish { phong 0.7 } }\n"
                          "sphere { 0, 1 texture { F[0] } }\n");
    EXPECT_FALSE(wrong.scene);
    EXPECT_NE(wrong.firstError().find("2:25: error: a texture was expected in texture {}, found "
                                      "a finish"),
              std::string::npos)
        << wrong.firstError();
}
