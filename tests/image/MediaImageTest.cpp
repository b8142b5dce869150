// SPDX-License-Identifier: MIT
// Media image tests: POV-Ray's participating media (interior { media {...} } in spheres and
// boxes, and atmospheric `media {}`) drawn by osgPovMaterial's media volumes, rendered by POV-Ray
// and by osgPov at 160×120: emission through patterned densities, absorption cut by an opaque
// object inside the container, a spotlight scattered (Henyey-Greenstein) with the shadow of an
// object in the beam, haze in a room, a camera inside a solid that is not hollow (no media at
// all, as POV-Ray), containers made of several solids (difference, intersection, merge,
// union), and a light dimmed by the haze on its way (media_attenuation). The bound is the PSNR
// measured on the project's machine less 1.5 dB; MediaBoundCatches renders each scene as a wrong
// implementation would, and the PSNR must fall below the bound.

#include "BoundedScenes.h"

#include <gtest/gtest.h>

using namespace osgPov::imagetest;

namespace
{

// Measured with `build/bin/povcompare tests/image/media/X.pov -W 160 -H 120`.
const std::vector<BoundedScene> mediaScenes = {
    {"emission", 44.4},     // 45.92 dB
    {"absorption", 43.2},   // 44.70 dB
    {"scattering", 41.8},   // 43.38 dB
    {"atmosphere", 35.1},   // 36.65 dB
    {"inside_solid", 68.4}, // 69.93 dB
    {"csg", 33.0},          // 34.58 dB
    {"attenuation", 38.4},  // 39.94 dB
    {"shadow_rays", 44.5},  // 46.04 dB: shadow rays through boxes, a sphere and a shell
};

class MediaImage : public testing::TestWithParam<BoundedScene>
{
};

TEST_P(MediaImage, MatchesPovRay)
{
    expectWithinBound("media", GetParam());
}

INSTANTIATE_TEST_SUITE_P(ImageTest, MediaImage, testing::ValuesIn(mediaScenes), sceneName);

class MediaBoundCatches : public testing::TestWithParam<SceneMistake>
{
};

TEST_P(MediaBoundCatches, WrongMedia)
{
    expectCaught("media", mediaScenes, GetParam());
}

INSTANTIATE_TEST_SUITE_P(
    ImageTest, MediaBoundCatches,
    testing::Values(
        // emission taken twice (31.6 dB)
        SceneMistake{"emission", "emission 0.9", "emission 1.8", "emissionTwice"},
        // the media's own transform left out of its densities (23.9 dB)
        SceneMistake{"emission", "    scale 1.6\n", "\n", "mediaTransformIgnored"},
        // `emission color ...` read as no emission (20.7 dB)
        SceneMistake{"emission", "emission color rgb <0.1, 0.3, 0.6>", "emission 0",
                     "emissionColourLost"},
        // absorption the same in every channel (22.4 dB)
        SceneMistake{"absorption", "absorption rgb <0.15, 0.4, 0.7>", "absorption rgb 0.4167",
                     "absorptionGrey"},
        // the path through the media half as long (23.0 dB)
        SceneMistake{"absorption", "absorption rgb <0.15, 0.4, 0.7>",
                     "absorption rgb <0.075, 0.2, 0.35>", "pathHalved"},
        // isotropic scattering whatever the type (37.9 dB)
        SceneMistake{"scattering", "scattering { 5, rgb 0.06 eccentricity 0.4 }",
                     "scattering { 1, rgb 0.06 }", "phaseIgnored"},
        // every light scatters, media_interaction ignored (20.7 dB)
        SceneMistake{"scattering", "rgb 0.3 media_interaction off", "rgb 0.3 media_interaction on",
                     "interactionIgnored"},
        // no shadow in the beam (18.9 dB)
        SceneMistake{"scattering", "sphere { <0.5, 3, 0.5>, 0.7",
                     "sphere { <0.5, 3, 0.5>, 0.7 no_shadow", "beamUnshadowed"},
        // scattered light not taken out of the ray (19.1 dB)
        SceneMistake{"scattering", "eccentricity 0.4 }", "eccentricity 0.4 extinction 0 }",
                     "extinctionIgnored"},
        // the atmosphere's absorption left out (28.3 dB)
        SceneMistake{"atmosphere", "absorption rgb 0.02", "", "atmosphereAbsorptionIgnored"},
        // no shadow in the haze (20.9 dB)
        SceneMistake{"atmosphere", "cylinder { <0.4, 0, 0.4>, <0.4, 3, 0.4>, 0.35",
                     "cylinder { <0.4, 0, 0.4>, <0.4, 3, 0.4>, 0.35 no_shadow", "hazeUnshadowed"},
        // a shell's hole filled (30.6 dB)
        SceneMistake{"csg", "difference {", "merge {", "shellMerged"},
        // a merge's overlap taken twice, as a union's (32.7 dB)
        SceneMistake{"csg", "merge {\n  box", "union {\n  box", "mergeAsUnion"},
        // a lens drawn as the two whole spheres (20.2 dB)
        SceneMistake{"csg", "intersection {", "merge {", "lensMerged"},
        // the box of coloured absorption casting nothing (28.10 dB)
        SceneMistake{"shadow_rays", "<-0.8, 1.9, 1.2> hollow", "<-0.8, 1.9, 1.2> hollow no_shadow",
                     "shadowRaysUndimmed"},
        // the floor inside the sphere lit undimmed (28.70 dB)
        SceneMistake{"shadow_rays", "<0.6, 0.3, -0.4>, 1.1 hollow",
                     "<0.6, 0.3, -0.4>, 1.1 hollow no_shadow", "insideUndimmed"},
        // the shell's shadow taken for a whole sphere's (29.65 dB)
        SceneMistake{"shadow_rays", "difference {", "merge {", "shellShadowAsSphere"},
        // the box that holds the second light cut just below it, so that its shadow rays
        // cross the box's top: the floor inside dimmed nearly all the way to the light, as
        // if the part past the last crossing counted (28.18 dB)
        SceneMistake{"shadow_rays", "<3.6, 1.6, -0.4> hollow", "<3.6, 0.75, -0.4> hollow",
                     "lastSegmentCounted"},
        // the light the haze should dim reaches the room whole (18.3 dB)
        SceneMistake{"attenuation", "rgb 2 media_attenuation on", "rgb 2 media_attenuation off",
                     "attenuationIgnored"},
        // every light dimmed, media_attenuation on or not (34.4 dB)
        SceneMistake{"attenuation", "rgb 0.2 media_interaction off",
                     "rgb 0.2 media_interaction off media_attenuation on", "everyLightDimmed"},
        // media drawn although the camera is inside a solid that is not hollow (18.1 dB)
        SceneMistake{"inside_solid", "plane { z, 3 pigment", "plane { z, 3 hollow pigment",
                     "insideSolidIgnored"}),
    mistakeName);

} // namespace
