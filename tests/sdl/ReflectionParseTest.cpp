// SPDX-License-Identifier: MIT
// finish { reflection ... } in each of POV-Ray 3.7's spellings, stored as POV-Ray stores it
// (pov-model.md §1.10).
#include "TestScene.h"

#include <gtest/gtest.h>

using namespace osgPov;
using sdltest::TestScene;

TEST(ReflectionParse, EverySpelling)
{
    const TestScene t(
        "sphere { 0, 1 finish { reflection 0.3 } }\n"
        "sphere { 0, 1 finish { reflection rgb <0.1, 0.2, 0.3> } }\n"
        "sphere { 0, 1 finish { reflection { 0.1, 0.9 falloff 2 exponent 4 "
        "metallic } } }\n"
        "sphere { 0, 1 finish { reflection { 0.8 fresnel } reflection_exponent 2 } }\n"
        "sphere { 0, 1 finish { reflection { 0.4 metallic 0.5 } } }\n"
        "sphere { 0, 1 finish { reflection { 0.0 1.0 fresnel on } } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const auto finish = [&](std::size_t i) -> const scene::Finish&
    { return t.object(i).texture.finish; };
    EXPECT_EQ(finish(0).reflectionMin, glm::dvec3(0.3));
    EXPECT_EQ(finish(0).reflectionMax, glm::dvec3(0.3));
    EXPECT_TRUE(finish(0).reflects());
    EXPECT_EQ(finish(1).reflectionMax, glm::dvec3(0.1, 0.2, 0.3));
    EXPECT_EQ(finish(2).reflectionMin, glm::dvec3(0.1));
    EXPECT_EQ(finish(2).reflectionMax, glm::dvec3(0.9));
    EXPECT_EQ(finish(2).reflectionFalloff, 2.0);
    EXPECT_EQ(finish(2).reflectionPower, 0.25); // POV-Ray stores 1 / exponent
    EXPECT_EQ(finish(2).reflectionMetallic, 1.0);
    // fresnel with one colour: that colour is the maximum, the minimum black.
    EXPECT_EQ(finish(3).reflectionMin, glm::dvec3(0.0));
    EXPECT_EQ(finish(3).reflectionMax, glm::dvec3(0.8));
    EXPECT_TRUE(finish(3).reflectionFresnel);
    EXPECT_EQ(finish(3).reflectionPower, 0.5);
    EXPECT_EQ(finish(4).reflectionMetallic, 0.5);
    EXPECT_FALSE(finish(4).unrendered);
    // Two colours without the comma (gamma_showcase.pov writes them so).
    EXPECT_EQ(finish(5).reflectionMin, glm::dvec3(0.0));
    EXPECT_EQ(finish(5).reflectionMax, glm::dvec3(1.0));
    EXPECT_TRUE(finish(5).reflectionFresnel);
    // The default finish reflects nothing.
    EXPECT_FALSE(TestScene("sphere { 0, 1 }").object(0).texture.finish.reflects());
    EXPECT_FALSE(finish(0).conserveEnergy);
}

TEST(ReflectionParse, ConserveEnergyTakesAnOptionalBoolean)
{
    const TestScene t("sphere { 0, 1 finish { reflection 0.3 conserve_energy } }\n"
                      "sphere { 0, 1 finish { conserve_energy off reflection 0.3 } }\n"
                      "sphere { 0, 1 finish { conserve_energy 1 } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    EXPECT_TRUE(t.object(0).texture.finish.conserveEnergy);
    EXPECT_FALSE(t.object(0).texture.finish.unrendered); // typed: no warning
    EXPECT_FALSE(t.object(1).texture.finish.conserveEnergy);
    EXPECT_EQ(t.object(1).texture.finish.reflectionMax, glm::dvec3(0.3));
    EXPECT_TRUE(t.object(2).texture.finish.conserveEnergy);
}

TEST(ReflectionParse, MistakesAreErrorsWithTheirPlace)
{
    TestScene("sphere { 0, 1 finish { reflection { 0.5 exponent 0 } } }")
        .expectFirstError("1:50", "must not be 0");
    TestScene("sphere { 0, 1 finish { reflection { 0.5 shiny } } }")
        .expectFirstError("1:41", "reflection");
}

TEST(ReflectionParse, AnUnclosedBlockNamesItsBrace)
{
    TestScene("sphere { 0, 1 finish { reflection { 0.5 ").expectFirstError("1:35", "'}' expected");
}

TEST(ReflectionParse, IridAndItsWavelengthsAsPovRayStoresThem)
{
    // POV-Ray reads irid's turbulence as a vector and keeps its x (pov-model.md §1.1); the
    // wavelengths default to <0.70, 0.52, 0.48>.
    const TestScene t(
        "sphere { 0, 1 finish { irid { 0.3 thickness 0.5 turbulence <0.7, 1, 1> } } }\n"
        "sphere { 0, 1 finish { irid { 0.2 } } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const scene::Finish& f = t.object(0).texture.finish;
    EXPECT_EQ(f.irid, 0.3);
    EXPECT_EQ(f.iridThickness, 0.5);
    EXPECT_EQ(f.iridTurbulence, 0.7);
    EXPECT_EQ(t.object(1).texture.finish.iridThickness, 0.0);
    EXPECT_EQ(t.scene->globals.iridWavelength, glm::dvec3(0.70, 0.52, 0.48));
    const TestScene w("global_settings { irid_wavelength <0.6, 0.5, 0.4> }\n");
    ASSERT_TRUE(w.scene) << w.diagnostics();
    EXPECT_EQ(w.scene->globals.iridWavelength, glm::dvec3(0.6, 0.5, 0.4));
    const TestScene bad("sphere { 0, 1 finish { irid { 0.3 thickness 0.5 phong 1 } } }\n");
    EXPECT_FALSE(bad.scene);
    EXPECT_NE(bad.firstError().find("test.pov:1:"), std::string::npos) << bad.firstError();
}
