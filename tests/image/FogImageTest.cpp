// SPDX-License-Identifier: MIT
// Fog image tests: fog { } blended into every camera ray as POV-Ray 3.7 does (docs/fog.md):
// constant fogs with filter and transmit over surfaces, the horizon and the background, and a
// ground fog with fog_offset, fog_alt and a turned up vector over a sky_sphere, and both with
// turbulence, rendered by POV-Ray and by osgPov at 160×120. Each bound is the PSNR measured on the
// project's machine less 1.5 dB; FogBoundCatches renders each scene as a wrong implementation
// would, and the PSNR must fall below the bound.

#include "BoundedScenes.h"

#include <gtest/gtest.h>

using namespace osgPov::compare;
using namespace osgPov::imagetest;

namespace
{

// Measured with `build/bin/povcompare tests/image/fog/X.pov -W 160 -H 120`.
const std::vector<BoundedScene> fogScenes = {
    {"constant", 63.1},          // 64.64 dB
    {"ground", 66.5},            // 68.09 dB
    {"turbulence", 70.5},        // 72.02 dB: a constant and a ground fog, each with turbulence
    {"light_attenuation", 70.5}, // 72.02 dB: a light dimmed by the fogs (media_attenuation)
};

class FogImage : public testing::TestWithParam<BoundedScene>
{
};

TEST_P(FogImage, MatchesPovRay)
{
    expectWithinBound("fog", GetParam());
}

INSTANTIATE_TEST_SUITE_P(ImageTest, FogImage, testing::ValuesIn(fogScenes), sceneName);

class FogBoundCatches : public testing::TestWithParam<SceneMistake>
{
};

TEST_P(FogBoundCatches, WrongFog)
{
    expectCaught("fog", fogScenes, GetParam());
}

INSTANTIATE_TEST_SUITE_P(
    ImageTest, FogBoundCatches,
    testing::Values(
        // media_attenuation ignored with fog: the light not dimmed (20.83 dB); every light
        // dimmed, media_attenuation or not (47.10 dB)
        SceneMistake{"light_attenuation", "rgb 4 media_attenuation on", "rgb 4",
                     "lightNotDimmedByFog"},
        SceneMistake{"light_attenuation", "color rgb <0.3, 0.25, 0.2> }",
                     "color rgb <0.3, 0.25, 0.2> media_attenuation on }", "everyLightDimmedByFog"},
        // the first fog left out (10.15 dB)
        SceneMistake{"constant", "fog { distance 12 color rgb <0.8, 0.75, 0.7> }", "",
                     "fogIgnored"},
        // its distance off by a sixth (36.11 dB)
        SceneMistake{"constant", "distance 12", "distance 14", "distanceOff"},
        // the second fog's filter ignored (30.94 dB)
        SceneMistake{"constant", "<0.3, 0.5, 0.3, 0.5, 0.2>", "<0.3, 0.5, 0.3, 0, 0.2>",
                     "filterIgnored"},
        // the second fog's transmit ignored (40.32 dB)
        SceneMistake{"constant", "<0.3, 0.5, 0.3, 0.5, 0.2>", "<0.3, 0.5, 0.3, 0.5, 0>",
                     "transmitIgnored"},
        // fog turbulence left out, as before it was drawn (31.88 dB)
        SceneMistake{"turbulence",
                     "turbulence <0.6, 0.3, 0.6> octaves 4 omega 0.6 lambda 2.2 turb_depth 0.8", "",
                     "turbulenceIgnored"},
        // octaves ignored (50.57 dB)
        SceneMistake{"turbulence", "octaves 4", "octaves 6", "turbulenceOctavesIgnored"},
        // turb_depth ignored: its default 0.5 (39.32 dB)
        SceneMistake{"turbulence", "turb_depth 0.8", "", "turbDepthIgnored"},
        // the turbulence vector taken for one scale (45.04 dB)
        SceneMistake{"turbulence", "<0.6, 0.3, 0.6>", "<0.6, 0.6, 0.6>", "turbulenceVectorAsScale"},
        // the ground fog's turbulence left out (45.40 dB)
        SceneMistake{"turbulence", "turbulence 0.9 turb_depth 0.5", "", "groundTurbulenceIgnored"},
        // a ground fog drawn as a constant one (27.69 dB)
        SceneMistake{"ground", "fog_type 2", "fog_type 1", "groundAsConstant"},
        // fog_offset ignored (29.15 dB)
        SceneMistake{"ground", "fog_offset 0.5", "fog_offset 0", "offsetIgnored"},
        // fog_alt off by a factor of two (31.59 dB)
        SceneMistake{"ground", "fog_alt 0.7", "fog_alt 1.4", "altOff"},
        // the up vector's tilt ignored (31.22 dB)
        SceneMistake{"ground", "up <0, 1, 0.1>", "up <0, 1, 0>", "upIgnored"}),
    mistakeName);

} // namespace
