// SPDX-License-Identifier: MIT
// Radiosity image tests: POV-Ray's gathered light (global_settings { radiosity {...} }) drawn by
// a RadiosityGather, light gathered at one point of the scene: a ground and objects lit by an
// emitting sky alone, and a room lit by one light bouncing twice, rendered by POV-Ray and by
// osgPov at 160×120. The bound is the PSNR measured on the project's machine less 1.5 dB;
// RadiosityBoundCatches renders each scene as a wrong implementation would, and the PSNR must
// fall below the bound.

#include "BoundedScenes.h"

#include <gtest/gtest.h>

using namespace osgPov::imagetest;

namespace
{

// Measured with `build/bin/povcompare tests/image/radiosity/X.pov -W 160 -H 120`.
const std::vector<BoundedScene> radiosityScenes = {
    {"sky", 26.2},  // 27.77 dB
    {"room", 24.0}, // 25.49 dB (a point's gather lights corners as much as the room's middle)
};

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
        // recursion_limit ignored: bounces until the light settles (17.96 dB)
        SceneMistake{"room", "recursion_limit 2 gray", "recursion_limit 5 gray", "extraBounces"}),
    mistakeName);

} // namespace
