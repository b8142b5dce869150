// SPDX-License-Identifier: MIT
// media { } into the scene model's Media: coefficients, the scattering block, declared media and
// densities, density maps, the media's transforms moving the densities written before them,
// several media in one interior, atmospheric media, and lights' media_interaction.
#include "TestScene.h"
#include "scene/Interior.h"
#include "scene/Media.h"

#include <gtest/gtest.h>

using namespace osgPov;
using sdltest::TestScene;

TEST(MediaParse, CoefficientsScatteringAndDeclaredMedia)
{
    const TestScene t(
        "#declare M = media { absorption rgb <0.1, 0.2, 0.3>\n"
        "  scattering { 5, rgb 0.5 eccentricity 0.25 extinction 0.5 } }\n"
        "sphere { 0, 1 hollow interior {\n"
        "  media { M emission color rgb <1, 0, 0> intervals 2 samples 3, 9 method 3 }\n"
        "  media { emission 0.5 } } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const std::optional<scene::Interior> interior = scene::interiorOf(t.object(0));
    ASSERT_TRUE(interior);
    ASSERT_EQ(interior->media.size(), 2u);
    const scene::Media& m = interior->media[0];
    EXPECT_EQ(m.absorption, glm::dvec3(0.1, 0.2, 0.3));
    EXPECT_EQ(m.emission, glm::dvec3(1.0, 0.0, 0.0)); // `emission color ...`
    EXPECT_EQ(m.scattering, glm::dvec3(0.5));
    EXPECT_EQ(m.scatteringType, scene::Media::Scattering::HenyeyGreenstein);
    EXPECT_EQ(m.eccentricity, 0.25);
    EXPECT_EQ(m.extinction, 0.5);
    EXPECT_EQ(m.intervals, 2);
    EXPECT_EQ(m.minSamples, 3);
    EXPECT_EQ(m.maxSamples, 9);
    EXPECT_EQ(m.method, 3);
    EXPECT_TRUE(m.densities.empty());
    EXPECT_EQ(interior->media[1].emission, glm::dvec3(0.5));
    EXPECT_EQ(interior->media[1].scattering, glm::dvec3(0.0));
    EXPECT_TRUE(interior->media[1].acts());
}

TEST(MediaParse, DensitiesAreTypedPigmentsMovedByTheMedia)
{
    const TestScene t("#declare D = density { spherical color_map { [0 rgb 0] [1 rgb 1] } }\n"
                      "box { -1, 1 hollow interior { media { emission 1\n"
                      "  density { D scale 2 }\n"
                      "  translate x\n"
                      "  density { rgb <1, 0.5, 0.25> }\n"
                      "  density { boxed density_map { [0 D] [1 rgb 1] } } } } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const std::optional<scene::Interior> interior = scene::interiorOf(t.object(0));
    ASSERT_TRUE(interior);
    ASSERT_EQ(interior->media.size(), 1u);
    const std::vector<scene::Pigment>& d = interior->media[0].densities;
    ASSERT_EQ(d.size(), 3u);
    // The declared density, scaled in its block, then moved by the media's translate.
    ASSERT_TRUE(d[0].pattern);
    EXPECT_EQ(d[0].pattern->pattern.kind, scene::PatternKind::Spherical);
    EXPECT_EQ(d[0].pattern->transform.point(glm::dvec3(1.0, 0.0, 0.0)), glm::dvec3(3.0, 0.0, 0.0));
    // A solid density, written after the translate: not moved, its colour kept.
    EXPECT_FALSE(d[1].pattern);
    EXPECT_EQ(d[1].color.rgb, glm::dvec3(1.0, 0.5, 0.25));
    // density_map: its entries are densities, a declared one among them.
    ASSERT_TRUE(d[2].pattern);
    ASSERT_EQ(d[2].pattern->pigmentMap.size(), 2u);
    ASSERT_TRUE(d[2].pattern->pigmentMap[0].pigment->pattern);
    EXPECT_EQ(d[2].pattern->pigmentMap[0].pigment->pattern->pattern.kind,
              scene::PatternKind::Spherical);
    EXPECT_EQ(d[2].pattern->pigmentMap[1].pigment->color.rgb, glm::dvec3(1.0));
    EXPECT_FALSE(d[2].unrendered);
}

TEST(MediaParse, AtmosphericMediaAndLightsThatDoNotScatter)
{
    const TestScene t("media { scattering { 1, rgb 0.1 } }\n"
                      "light_source { <0, 5, 0> rgb 1 media_interaction off }\n"
                      "light_source { <0, 5, 0> rgb 1 media_interaction on media_attenuation }\n"
                      "light_source { <0, 5, 0> rgb 1 }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    ASSERT_EQ(t.scene->lights.size(), 3u);
    EXPECT_FALSE(t.scene->lights[0].mediaInteraction);
    EXPECT_TRUE(t.scene->lights[1].mediaInteraction);
    EXPECT_TRUE(t.scene->lights[2].mediaInteraction);
    EXPECT_FALSE(t.scene->lights[0].mediaAttenuation);
    EXPECT_TRUE(t.scene->lights[1].mediaAttenuation);
    std::vector<scene::Media> atmosphere;
    for (const scene::GenericItemRef& item : t.scene->unrendered)
    {
        if (item->keyword == "media")
        {
            scene::addMedia(*item, atmosphere);
        }
    }
    ASSERT_EQ(atmosphere.size(), 1u);
    EXPECT_EQ(atmosphere[0].scattering, glm::dvec3(0.1));
    EXPECT_EQ(atmosphere[0].scatteringType, scene::Media::Scattering::Isotropic);
}
