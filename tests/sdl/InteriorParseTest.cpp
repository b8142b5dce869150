// SPDX-License-Identifier: MIT
// interior { } into the scene model's Interior: ior and fade on an object, through a declared
// interior (later keywords override it), and inside material { }.
#include "TestScene.h"
#include "scene/Interior.h"

#include <gtest/gtest.h>

using namespace osgPov;
using sdltest::TestScene;

TEST(InteriorParse, IorAndFadeThroughDeclaredInteriorsAndMaterials)
{
    const TestScene t("#declare I_G = interior { ior 1.5 fade_distance 2 fade_power 2 }\n"
                      "sphere { 0, 1 pigment { rgbt 1 } interior { I_G fade_power 1001\n"
                      "  fade_color <1, 0, 0> } }\n"
                      "sphere { 0, 1 material { texture { pigment { rgbf 0.9 } }\n"
                      "  interior { ior 1.33 } } }\n"
                      "sphere { 0, 1 pigment { rgb 1 } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const std::optional<scene::Interior> glass = scene::interiorOf(t.object(0));
    ASSERT_TRUE(glass);
    EXPECT_EQ(glass->ior, 1.5);
    EXPECT_EQ(glass->fadeDistance, 2.0);
    EXPECT_EQ(glass->fadePower, 1001.0);
    EXPECT_EQ(glass->fadeColor, glm::dvec3(1.0, 0.0, 0.0));
    EXPECT_TRUE(glass->refracts());
    const std::optional<scene::Interior> water = scene::interiorOf(t.object(1));
    ASSERT_TRUE(water);
    EXPECT_EQ(water->ior, 1.33);
    EXPECT_FALSE(scene::interiorOf(t.object(2)));
}

TEST(InteriorParse, FadeFollowsPovRaysFormulas)
{
    scene::Interior i;
    EXPECT_EQ(i.fade(5.0), glm::dvec3(1.0)); // no fade_distance: none
    i.fadeDistance = 2.0;
    i.fadePower = 2.0;
    i.fadeColor = glm::dvec3(0.5, 0.0, 1.0);
    // fade_colour + (1 − fade_colour) / (1 + (d / fade_distance)^fade_power)
    const glm::dvec3 f = i.fade(2.0);
    EXPECT_DOUBLE_EQ(f.x, 0.5 + 0.5 / 2.0);
    EXPECT_DOUBLE_EQ(f.y, 0.5);
    EXPECT_DOUBLE_EQ(f.z, 1.0);
    i.fadePower = 1000.0; // exponential from 1000 on
    EXPECT_DOUBLE_EQ(i.fade(2.0).y, std::exp(-1.0));
}

// material { } gives the object its texture (layered as a texture written in its place) and
// its interior; declared materials, array elements and transforms go with it.
TEST(InteriorParse, MaterialsCarryTheirTextureAndInterior)
{
    const TestScene t(
        "#declare M = material { texture { pigment { rgbf <1, 0, 0, 0.5> } finish { diffuse 0.2 } "
        "}\n"
        "  interior { ior 1.4 } }\n"
        "#declare A = array[2] { M, material { texture { pigment { rgb 0.5 } } } }\n"
        "sphere { 0, 1 material { M } }\n"
        "sphere { 0, 1 material { A[1] } }\n"
        "sphere { 0, 1 pigment { rgb 1 } material { texture { pigment { rgbt 0.5 } } } }\n"
        "sphere { 0, 1 material { M texture { pigment { rgb <0, 1, 0> } } interior { ior 2 } } }\n"
        "sphere { 0, 1 material { texture { pigment { checker } } scale 2 } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const scene::Object& declared = t.object(0);
    EXPECT_TRUE(declared.textured);
    EXPECT_EQ(declared.texture.pigment.color.rgb, glm::dvec3(1, 0, 0));
    EXPECT_EQ(declared.texture.pigment.color.filter, 0.5);
    EXPECT_EQ(declared.texture.finish.diffuse, 0.2);
    ASSERT_TRUE(scene::interiorOf(declared));
    EXPECT_EQ(scene::interiorOf(declared)->ior, 1.4);

    EXPECT_EQ(t.object(1).texture.pigment.color.rgb, glm::dvec3(0.5));
    EXPECT_FALSE(scene::interiorOf(t.object(1)));

    // After a pigment, the material's texture lies on top as a layer.
    const scene::Object& layered = t.object(2);
    ASSERT_EQ(layered.texture.layers.size(), 1u);
    EXPECT_EQ(layered.texture.pigment.color.rgb, glm::dvec3(1));
    EXPECT_EQ(layered.texture.layers[0]->pigment.color.transmit, 0.5);

    // A texture added to a declared material is a layer on its texture; the later ior wins.
    const scene::Object& extended = t.object(3);
    ASSERT_EQ(extended.texture.layers.size(), 1u);
    EXPECT_EQ(extended.texture.pigment.color.rgb, glm::dvec3(1, 0, 0));
    EXPECT_EQ(extended.texture.layers[0]->pigment.color.rgb, glm::dvec3(0, 1, 0));
    ASSERT_TRUE(scene::interiorOf(extended));
    EXPECT_EQ(scene::interiorOf(extended)->ior, 2.0);

    const scene::Object& scaled = t.object(4);
    ASSERT_TRUE(scaled.texture.pigment.pattern);
    EXPECT_FALSE(scaled.texture.pigment.pattern->transform.isIdentity());
}

TEST(InteriorParse, AMaterialHoldsMaterialsOnly)
{
    const TestScene t("#declare T = texture { pigment { rgb 1 } }\n"
                      "sphere { 0, 1 material { T } }\n");
    EXPECT_FALSE(t.scene);
    EXPECT_NE(t.firstError().find("2:26: error: a material identifier was expected in material "
                                  "{}, found a texture"),
              std::string::npos)
        << t.firstError();
}
