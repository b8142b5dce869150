// SPDX-License-Identifier: MIT
// Camera image tests: POV-Ray's projections that form no plane image (fisheye,
// ultra_wide_angle, omnimax, panoramic, cylinder 1 and 2, spherical), drawn through a cube map
// around the eye that each pixel reads along POV-Ray's own ray for it (ProjectionCube), the
// floor's reflection through a cube seen from the eye's mirror image; mesh cameras (a pinhole
// and an orthographic mesh drawn as those cameras, a bent mesh and two meshes side by side
// drawn through cubes); rendered by POV-Ray and by osgPov at 160×120. Each bound is the PSNR
// measured on the project's machine less 1.5 dB (a perspective view of the same room reaches 45.7
// dB: the cube's sampling, 2 texels a pixel by default, costs 12 to 15 dB on the aliased checker
// edges); CameraBoundCatches renders each scene as a wrong implementation would, and the PSNR must
// fall below the bound.

#include "BoundedScenes.h"

#include <gtest/gtest.h>

using namespace osgPov::compare;
using namespace osgPov::imagetest;

namespace
{

// Measured with `build/bin/povcompare tests/image/cameras/X.pov -W 160 -H 120`.
const std::vector<BoundedScene> cameraScenes = {
    {"fisheye", 30.1},          // 31.62 dB
    {"ultra_wide_angle", 30.5}, // 32.06 dB
    {"omnimax", 30.8},          // 32.35 dB
    {"panoramic", 30.7},        // 32.21 dB
    {"cylinder1", 28.7},        // 30.27 dB
    {"cylinder2", 32.5},        // 34.05 dB
    {"spherical", 28.9},        // 30.46 dB
    // mesh_camera (tests/image/cameras/mesh_camera.inc makes the meshes):
    {"mesh_pinhole", 32.0}, // 33.57 dB: drawn as the perspective camera it makes up
    {"mesh_ortho", 35.4},   // 36.96 dB: as the orthographic one
    {"mesh_lens", 26.7},    // 28.23 dB: a cube around the rays' nearest point
    {"mesh_stereo", 29.2},  // 30.76 dB: a cube for each half
    {"lens_normal", 30.2},  // 31.71 dB: a lens tilted by waves, through a cube
    {"lens_crackle", 30.3}, // 31.81 dB: by crackle's slope
};

class CameraImage : public testing::TestWithParam<BoundedScene>
{
};

TEST_P(CameraImage, MatchesPovRay)
{
    expectWithinBound("cameras", GetParam());
}

INSTANTIATE_TEST_SUITE_P(ImageTest, CameraImage, testing::ValuesIn(cameraScenes), sceneName);

class CameraBoundCatches : public testing::TestWithParam<SceneMistake>
{
};

TEST_P(CameraBoundCatches, WrongProjection)
{
    expectCaught("cameras", cameraScenes, GetParam());
}

INSTANTIATE_TEST_SUITE_P(
    ImageTest, CameraBoundCatches,
    testing::Values(
        SceneMistake{"fisheye", "fisheye angle 270", "fisheye angle 260",
                     "fisheyeAngleOff"}, // 21.74 dB
        SceneMistake{"fisheye", "Floor_Reflection = 0.25", "Floor_Reflection = 0",
                     "floorReflectionLeftOut"},                                          // 23.02 dB
        SceneMistake{"ultra_wide_angle", "angle 200", "angle 190", "ultraWideAngleOff"}, // 20.38 dB
        SceneMistake{"omnimax", "    omnimax", "    fisheye angle 180",
                     "omnimaxAsFisheye"}, // 9.53 dB
        SceneMistake{"panoramic", "    panoramic", "    cylinder 1 angle 180",
                     "panoramicAsCylinder"}, // 12.54 dB
        SceneMistake{"cylinder1", "    cylinder 1", "    cylinder 2",
                     "cylinderAxisSwapped"},                                     // 10.74 dB
        SceneMistake{"cylinder2", "angle 150", "angle 140", "cylinderAngleOff"}, // 24.27 dB
        SceneMistake{"spherical", "angle 360, 160", "angle 360",
                     "verticalAngleIgnored"}, // 16.92 dB
        SceneMistake{"mesh_pinhole", "image_height, 64, 0)", "image_height, 60, 0)",
                     "meshAngleOff"}, // 18.91 dB
        SceneMistake{"mesh_ortho", "image_height, 5)", "image_height, 4.5)",
                     "meshHeightOff"},                                   // 17.79 dB
        SceneMistake{"mesh_lens", "80, 0.15)", "80, 0)", "lensIgnored"}, // 16.65 dB
        SceneMistake{"mesh_stereo", "mesh_camera { 1 2", "mesh_camera { 1 0",
                     "sideBySideAsOne"}, // 5.98 dB
        SceneMistake{"lens_normal", "    normal { waves 0.2 frequency 6 phase 0.3 }\n", "",
                     "lensNormalIgnored"},                                      // 14.47 dB
        SceneMistake{"lens_normal", " phase 0.3", "", "lensWavesPhaseIgnored"}, // 13.80 dB
        SceneMistake{"lens_crackle", "    normal { crackle 0.1 scale 0.2 }\n", "",
                     "lensCrackleIgnored"}), // 21.62 dB
    mistakeName);

} // namespace
