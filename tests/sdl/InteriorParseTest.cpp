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
