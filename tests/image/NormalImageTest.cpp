// SPDX-License-Identifier: MIT
// Normal image tests (issue #5): normal { } patterns tilting the shading normal as POV-Ray's
// do, rendered by POV-Ray and by osgPov at 160×120: the normal-only patterns (bumps, dents,
// wrinkles, ripples, waves) and patterns that tilt it by the slope of their value (granite,
// bozo, gradient, marble, onion), with amounts, bump_size, accuracy, turbulence and transforms.
// Each bound is the PSNR measured on the project's machine (llvmpipe, POV-Ray 3.7.0.10) less
// 1.5 dB; NormalBoundCatches renders each scene as a wrong implementation would, and the PSNR
// must fall below the bound.

#include "BoundedScenes.h"

#include <gtest/gtest.h>

using namespace osgPov::compare;
using namespace osgPov::imagetest;

namespace
{

// Measured with `build/bin/povcompare tests/image/normals/X.pov -W 160 -H 120`: what is left
// lies on silhouettes and where a highlight's edge falls between float and double.
const std::vector<BoundedScene> normalScenes = {
    {"bumps", 38.7},         // 40.26 dB
    {"slopes", 38.4},        // 39.94 dB
    {"back_side", 37.5},     // 39.02 dB: bumped surfaces seen from their back
    {"slope_map", 59.1},     // 60.69 dB: slope maps on onion, gradient, bozo; bumps ignores its own
    {"waves_count", 50.7},   // 52.26 dB: ripples and waves over number_of_waves 3
    {"list_patterns", 38.6}, // 40.16 dB: checker, hexagon and brick normals without entries
    {"bump_map", 33.5},      // 35.00 dB: bump maps by grey and by index, interpolated, spherical
    {"normal_maps", 34.0},   // 35.59 dB: normal_map, a list pattern's normals, average
};

class NormalImage : public testing::TestWithParam<BoundedScene>
{
};

TEST_P(NormalImage, MatchesPovRay)
{
    expectWithinBound("normals", GetParam());
}

INSTANTIATE_TEST_SUITE_P(ImageTest, NormalImage, testing::ValuesIn(normalScenes), sceneName);

class NormalBoundCatches : public testing::TestWithParam<SceneMistake>
{
};

TEST_P(NormalBoundCatches, WrongNormal)
{
    expectCaught("normals", normalScenes, GetParam());
}

INSTANTIATE_TEST_SUITE_P(
    ImageTest, NormalBoundCatches,
    testing::Values(
        // number_of_waves ignored: POV-Ray's ten sources summed (25.58 dB)
        SceneMistake{"waves_count", " number_of_waves 3", "", "waveCountIgnored"},
        // a bump map's use_index ignored: heights by grey (25.38 dB)
        SceneMistake{"bump_map", "bump_size 0.2 use_index", "bump_size 0.2", "useIndexIgnored"},
        // a bump map's interpolation ignored (32.98 dB)
        SceneMistake{"bump_map", "bump_size 4 interpolate 2", "bump_size 4",
                     "bumpInterpolationIgnored"},
        // a bump map's map_type ignored (32.29 dB)
        SceneMistake{"bump_map", "map_type 1 bump_size 3", "bump_size 3", "bumpMappingIgnored"},
        // a list pattern's normal dropped (21.02 dB)
        SceneMistake{"list_patterns", "normal { hexagon 1.6 accuracy 0.12 rotate y*15 }", "",
                     "listNormalDropped"},
        // brick's size and mortar ignored in a normal (25.36 dB)
        SceneMistake{"list_patterns", "brick_size <1, 0.5, 0.8> mortar 0.1 ", "",
                     "brickSizeIgnoredInNormal"},
        // hexagon's index through frequency 1: its third cell reads 0.99998 (25.82 dB)
        SceneMistake{"list_patterns", "hexagon 1.6 accuracy 0.12",
                     "hexagon 1.6 frequency 1 accuracy 0.12", "listIndexWrapped"},
        // the slope map left out (33.00 dB); its slopes taken as 0, the Hermite cubic's tangents
        // ignored (36.14 dB); a float entry read as a height with slope 0 (57.72 dB); a new
        // word in a normal from #default dropping the default's scale (30.93 dB)
        SceneMistake{"slope_map", "slope_map { [0 <0, 1>] [0.5 <1, 1>] [0.5 <1, -1>] [1 <0, -1>] }",
                     "", "slopeMapIgnored"},
        SceneMistake{"slope_map", "[0 <0.5, 1>] [0.25 <1, 0>] [0.5 <0.5, -1>]",
                     "[0 <0.5, 0>] [0.25 <1, 0>] [0.5 <0.5, 0>]", "slopesIgnored"},
        SceneMistake{"slope_map", "[0, 0.2] [0.6 <1, 3>]", "[0, <0.2, 0>] [0.6 <1, 3>]",
                     "floatEntryHeightOnly"},
        SceneMistake{"slope_map", "normal { triangle_wave }",
                     "normal { onion 0.8 triangle_wave scale 2.5 }", "defaultNormalScaleDropped"},
        // no normal at all (31.39 dB)
        // a back-facing wall tilted before its normal is turned to the ray, which reverses the
        // tilt: what osgPov drew before (29.17 dB)
        SceneMistake{"back_side", "bumps 0.8 scale 0.3", "bumps -0.8 scale 0.3",
                     "tiltedBeforeTurned"},
        SceneMistake{"bumps", "normal { bumps 1.6 scale 0.2 }", "", "bumpsIgnored"},
        // a normal map's entries started from the plain default, not #default's bump_size
        // (30.34 dB); average's weights taken as equal (32.73 dB); the map's entries not
        // blended between their values (32.85 dB); checker's two normals swapped (29.97 dB);
        // hexagon's third normal left flat (33.39 dB)
        SceneMistake{"normal_maps", "#default { normal { bump_size 1.5 } }", "",
                     "mapDefaultBumpSizeIgnored"},
        SceneMistake{"normal_maps", "[2 ripples", "[1 ripples", "averageWeightsIgnored"},
        SceneMistake{"normal_maps", "[0.2 marble turbulence 0.5 scale 0.5] [0.8 gradient",
                     "[0.5 marble turbulence 0.5 scale 0.5] [0.5 gradient", "mapNotBlended"},
        SceneMistake{"normal_maps",
                     "normal { bumps 0.8 scale 0.2 } normal { wrinkles 0.6 scale 0.3 rotate y*30 }",
                     "normal { wrinkles 0.6 scale 0.3 rotate y*30 } normal { bumps 0.8 scale 0.2 }",
                     "listNormalsSwapped"},
        SceneMistake{"normal_maps", " normal { marble 3 scale 0.3 }", "", "hexagonThirdFlat"},
        // the amount after the pattern word ignored: the default 0.5 (34.05 dB)
        SceneMistake{"bumps", "bumps 1.6 scale 0.2", "bumps scale 0.2", "amountIgnored"},
        // the normal's own scale dropped (30.25 dB)
        SceneMistake{"bumps", "bumps 1.6 scale 0.2", "bumps 1.6", "normalScaleDropped"},
        // bump_size ignored (38.07 dB)
        SceneMistake{"bumps", "dents bump_size 2", "dents", "bumpSizeIgnored"},
        // the normal's rotation ignored (33.49 dB)
        SceneMistake{"bumps", "scale 0.5 rotate z*30", "scale 0.5", "normalRotationIgnored"},
        // ripples' frequency ignored (25.56 dB)
        SceneMistake{"bumps", "ripples 0.6 frequency 3", "ripples 0.6", "frequencyIgnored"},
        // the turbulence warp of a normal ignored (35.86 dB)
        SceneMistake{"bumps", "scale 0.15 turbulence 1.2", "scale 0.15", "turbulenceIgnored"},
        // a slope pattern's amount doubled (31.75 dB)
        SceneMistake{"slopes", "granite 0.4 accuracy", "granite 0.8 accuracy", "slopeAmount"},
        // accuracy ignored: the default 0.02 (27.85 dB)
        SceneMistake{"slopes", "granite 0.4 accuracy 0.08", "granite 0.4", "accuracyIgnored"},
        // the texture's scale not moving its normal (32.76 dB)
        SceneMistake{"slopes", "finish { phong 0.7 } scale 1.5", "finish { phong 0.7 }",
                     "textureScaleIgnored"},
        // the wave read as a ramp (27.13 dB)
        SceneMistake{"slopes", "frequency 4 sine_wave", "frequency 4", "waveIgnored"}),
    mistakeName);

} // namespace
