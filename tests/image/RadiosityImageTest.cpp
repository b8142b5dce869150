// SPDX-License-Identifier: MIT
// Radiosity image tests: POV-Ray's gathered light (global_settings { radiosity {...} }) drawn by
// a RadiosityGather, light gathered at up to 8 probes off what the camera sees and blended by
// nearness: a ground and objects lit by an
// emitting sky alone, a room lit by one light bouncing twice, and the same room with glowing
// media that radiosity does not see (POV-Ray's radiosity rays ignore media), and the room through
// a fisheye (drawn through a cube of views), rendered by POV-Ray and by osgPov at 160×120. The
// bound is the PSNR measured on the project's machine less 1.5 dB; RadiosityBoundCatches renders
// each scene as a wrong implementation would, and the PSNR must fall below the bound.

#include "BoundedScenes.h"

#include <gtest/gtest.h>

using namespace osgPov::imagetest;

namespace
{

// Measured with `build/bin/povcompare tests/image/radiosity/X.pov -W 160 -H 120`.
const std::vector<BoundedScene> radiosityScenes = {
    {"sky", 26.2},     // 27.77 dB
    {"room", 29.9},    // 31.46 dB (25.50 gathered at one point: the red wall's light everywhere)
    {"media", 29.8},   // 31.32 dB (25.86 at one point; 20.45 while the gather drew the media)
    {"fisheye", 24.4}, // 25.93 dB (23.98 at one point; 14.06 while the shadow maps were laid
                       // out twice in a frame)
};

double boundOf(const char* name)
{
    for (const BoundedScene& s : radiosityScenes)
    {
        if (std::string(s.name) == name)
        {
            return s.bound;
        }
    }
    return 0.0;
}

// Gathered at one point, as before the probes, the room falls below its bound (25.50 dB).
TEST(RadiosityImage, OneProbeMissesTheBound)
{
    const osgPov::compare::ComparisonReport r =
        compare("radiosity/room.pov", "radiosity-room-one-probe", {}, {"--radiosity-probes", "1"});
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_LT(r.metrics.psnr, boundOf("room"));
}

class RadiosityImage : public testing::TestWithParam<BoundedScene>
{
};

TEST_P(RadiosityImage, MatchesPovRay)
{
    expectWithinBound("radiosity", GetParam());
}

INSTANTIATE_TEST_SUITE_P(ImageTest, RadiosityImage, testing::ValuesIn(radiosityScenes), sceneName);

class RadiosityBoundCatches : public testing::TestWithParam<SceneMistake>
{
};

TEST_P(RadiosityBoundCatches, WrongRadiosity)
{
    expectCaught("radiosity", radiosityScenes, GetParam());
}

INSTANTIATE_TEST_SUITE_P(
    ImageTest, RadiosityBoundCatches,
    testing::Values(
        // nothing gathered (3.81 dB)
        SceneMistake{"sky", "brightness 1", "brightness 0", "gatheredIgnored"},
        // brightness taken twice (12.92 dB)
        SceneMistake{"sky", "brightness 1", "brightness 2", "brightnessTwice"},
        // the gathered colour greyed whatever gray_threshold says (20.05 dB)
        SceneMistake{"sky", "brightness 1", "brightness 1 gray_threshold 1", "alwaysGrey"},
        // nothing gathered in the room: its ambient dropped and nothing in its place (11.26 dB)
        SceneMistake{"room", "brightness 1", "brightness 0", "roomGatheredIgnored"},
        // recursion_limit ignored: bounces until the light settles (20.85 dB)
        SceneMistake{"room", "recursion_limit 2 gray", "recursion_limit 5 gray", "extraBounces"},
        // nothing gathered in the fisheye's cube faces (14.06 dB)
        SceneMistake{"fisheye", "brightness 1", "brightness 0", "fisheyeGatheredIgnored"},
        // the glow gathered, as from a glowing surface (20.44 dB)
        SceneMistake{
            "media",
            "pigment { rgbt 1 } hollow\n  interior { media { emission rgb <2, 1.6, 0.6> } }",
            "pigment { rgb <1, 0.8, 0.3> } finish { emission 1.4 diffuse 0 }", "mediaGathered"}),
    mistakeName);

} // namespace
