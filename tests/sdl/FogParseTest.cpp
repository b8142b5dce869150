// SPDX-License-Identifier: MIT
// fog { ... } into the scene model, with POV-Ray 3.7's defaults and spellings.
#include "TestScene.h"

#include <gtest/gtest.h>

using namespace osgPov;
using sdltest::TestScene;

TEST(FogParse, EveryFieldAndPovRaysDefaults)
{
    const TestScene t("#declare Mist = rgb <0.5, 0.6, 0.7>;\n"
                      "fog { distance 12 color rgbft <0.1, 0.2, 0.3, 0.4, 0.5> }\n"
                      "fog { fog_type 2 30 Mist fog_offset 1.5 fog_alt 0.25 up <0, 2, 0> "
                      "rotate z*90 }\n"
                      "fog { }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    ASSERT_EQ(t.scene->fogs.size(), 3u);
    const scene::Fog& a = t.scene->fogs[0];
    EXPECT_EQ(a.type, 1);
    EXPECT_EQ(a.distance, 12.0);
    EXPECT_EQ(a.color.filter, 0.4);
    EXPECT_EQ(a.color.transmit, 0.5);
    EXPECT_EQ(a.up, glm::dvec3(0, 1, 0));
    const scene::Fog& b = t.scene->fogs[1];
    EXPECT_EQ(b.type, 2);
    EXPECT_EQ(b.distance, 30.0); // the old spelling without `distance`
    EXPECT_EQ(b.color.rgb, glm::dvec3(0.5, 0.6, 0.7));
    EXPECT_EQ(b.offset, 1.5);
    EXPECT_EQ(b.alt, 0.25);
    // The transforms turn the up vector, which ends unit length.
    EXPECT_NEAR(b.up.x, -1.0, 1e-12);
    EXPECT_NEAR(b.up.y, 0.0, 1e-12);
    EXPECT_FALSE(b.turbulent);
    // POV-Ray's defaults: distance 0 (no fog drawn), black, fog_alt 0.
    const scene::Fog& c = t.scene->fogs[2];
    EXPECT_EQ(c.distance, 0.0);
    EXPECT_EQ(c.color.rgb, glm::dvec3(0.0));
    EXPECT_EQ(c.alt, 0.0);
}

TEST(FogParse, TranslateWarnsAndTurbulenceIsRead)
{
    const TestScene t("fog { distance 5 translate y turbulence 0.3 octaves 4 turb_depth 0.2 }");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    ASSERT_EQ(t.scene->fogs.size(), 1u);
    EXPECT_TRUE(t.scene->fogs[0].turbulent);
    EXPECT_EQ(t.scene->fogs[0].turbulence, glm::dvec3(0.3));
    EXPECT_EQ(t.scene->fogs[0].turbulenceParams.octaves, 4);
    EXPECT_DOUBLE_EQ(t.scene->fogs[0].turbDepth, 0.2);
    EXPECT_NE(t.diagnostics().find("cannot be translated"), std::string::npos);
    // Octaves as POV-Ray keeps them (1 to 10); omega, lambda and turb_depth's defaults.
    const TestScene u("fog { distance 5 omega 0.7 octaves 40 }\nfog { distance 5 lambda 3 }");
    ASSERT_TRUE(u.scene) << u.diagnostics();
    EXPECT_EQ(u.scene->fogs[0].turbulenceParams.octaves, 10);
    EXPECT_DOUBLE_EQ(u.scene->fogs[0].turbulenceParams.omega, 0.7);
    EXPECT_DOUBLE_EQ(u.scene->fogs[0].turbulenceParams.lambda, 2.0);
    EXPECT_DOUBLE_EQ(u.scene->fogs[1].turbulenceParams.lambda, 3.0);
    EXPECT_DOUBLE_EQ(u.scene->fogs[1].turbDepth, 0.5);
    EXPECT_TRUE(u.scene->fogs[1].turbulent);
    TestScene("fog { distance 5 ").expectFirstError("1:5", "'}' expected");
}
