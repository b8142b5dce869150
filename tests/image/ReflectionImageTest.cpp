// SPDX-License-Identifier: MIT
// Reflection image tests: POV-Ray's reflected rays (trace level 2) off a plane, drawn by a
// PlanarMirror pass: variable reflection with falloff, exponent and metallic, shadows and the
// sky seen in the mirror, no_reflection objects left out of it, no_image ones kept in it, rendered
// by POV-Ray and by osgPov at 160×120. The bound is the PSNR measured on the project's machine
// less 1.5 dB; ReflectionBoundCatches renders the scene as a wrong implementation would, and the
// PSNR must fall below the bound.

#include "BoundedScenes.h"

#include <gtest/gtest.h>

using namespace osgPov::imagetest;

namespace
{

// Measured with `build/bin/povcompare tests/image/reflection/X.pov -W 160 -H 120`.
const std::vector<BoundedScene> reflectionScenes = {
    {"floor", 49.8},         // 51.37 dB
    {"curved", 31.9},        // 33.44 dB (33.11 before the shadow atlas kept its layout)
    {"fresnel", 34.8},       // 36.32 dB (34.62 before)
    {"bumped", 23.4},        // 24.89 dB (21.76 as a flat mirror, the bumps in its shading only)
    {"no_image", 44.0},      // 45.53 dB
    {"union_floor", 26.4},   // 27.99 dB: the children of a union without bounds (16.08 while
                             // they had no mirrors; ours 50.35 dB from the same objects placed
                             // one by one)
    {"mesh_textures", 45.1}, // 46.69 dB: a mesh2 mirror by its texture_list
};

class ReflectionImage : public testing::TestWithParam<BoundedScene>
{
};

TEST_P(ReflectionImage, MatchesPovRay)
{
    expectWithinBound("reflection", GetParam());
}

INSTANTIATE_TEST_SUITE_P(ImageTest, ReflectionImage, testing::ValuesIn(reflectionScenes),
                         sceneName);

class ReflectionBoundCatches : public testing::TestWithParam<SceneMistake>
{
};

TEST_P(ReflectionBoundCatches, WrongReflection)
{
    expectCaught("reflection", reflectionScenes, GetParam());
}

INSTANTIATE_TEST_SUITE_P(
    ImageTest, ReflectionBoundCatches,
    testing::Values(
        // no reflection at all (21.71 dB)
        SceneMistake{"floor",
                     "finish { reflection { 0.15, 0.7 falloff 2 exponent 0.8 metallic 0.5 } }", "",
                     "reflectionIgnored"},
        // minimum and maximum swapped (27.93 dB)
        SceneMistake{"floor", "0.15, 0.7 falloff", "0.7, 0.15 falloff", "minMaxSwapped"},
        // falloff ignored: 1 (36.32 dB)
        SceneMistake{"floor", "falloff 2", "falloff 1", "falloffIgnored"},
        // exponent ignored: 1 (38.02 dB)
        SceneMistake{"floor", "exponent 0.8", "", "exponentIgnored"},
        // metallic reflection ignored (34.57 dB)
        SceneMistake{"floor", " metallic 0.5", "", "metallicIgnored"},
        // a no_reflection object seen in the mirror (45.37 dB)
        SceneMistake{"floor", " no_reflection }", " }", "noReflectionIgnored"},
        // the sphere's reflection left out, as before CubeMirror (19.73 dB)
        SceneMistake{"curved", "finish { reflection 0.6 phong 0.8 }", "finish { phong 0.8 }",
                     "sphereReflectionIgnored"},
        // the cylinder's variable reflection taken at its maximum (29.76 dB)
        SceneMistake{"curved", "reflection { 0.1, 0.9 falloff 2 }", "reflection 0.9",
                     "variableReflectionIgnored"},
        // the bumped torus's reflection left out (23.68 dB)
        SceneMistake{"curved", "finish { reflection 0.4 metallic }", "finish { metallic }",
                     "bumpedReflectionIgnored"},
        // fresnel ignored: the reflectivity follows the falloff from 0 to 1 (21.44 dB)
        SceneMistake{"fresnel", "finish { reflection { 0, 1 fresnel } }",
                     "finish { reflection { 0, 1 } }", "fresnelIgnored"},
        // the floor's ior ignored: fresnel at ior 1 gives the minimum, none (17.08 dB)
        SceneMistake{"fresnel", "finish { reflection { 0, 1 fresnel } } interior { ior 1.5 }",
                     "finish { reflection { 0, 1 fresnel } }", "fresnelIorIgnored"},
        // the sphere's ior taken as glass's (29.69 dB)
        SceneMistake{"fresnel", "interior { ior 2.4 }", "interior { ior 1.5 }", "fresnelIorOff"},
        // the bumps ignored, in the shading and the reflection (21.74 dB)
        SceneMistake{"bumped", "normal { ripples 0.5 frequency 4 translate <0.5, 0, -2> }", "",
                     "mirrorBumpsIgnored"},
        // the ripples' centre ignored (19.82 dB)
        SceneMistake{"bumped", " translate <0.5, 0, -2> }", " }", "mirrorBumpTransformIgnored"},
        // the no_image pyramid left out of the mirror, as before (35.97 dB)
        SceneMistake{"no_image", " no_image }", " no_image no_reflection }", "noImageNotReflected"},
        // a union's floor not reflecting (21.14 dB)
        SceneMistake{"union_floor",
                     "checker rgb 0.9 rgb <0.2, 0.4, 0.2> } finish { reflection 0.3 }",
                     "checker rgb 0.9 rgb <0.2, 0.4, 0.2> }", "unionFloorNotReflecting"},
        // a union's sphere not reflecting (17.60 dB)
        SceneMistake{"union_floor", "finish { reflection 0.6 phong 0.8 }", "finish { phong 0.8 }",
                     "unionSphereNotReflecting"},
        // the nested union's sphere not reflecting (25.70 dB)
        SceneMistake{"union_floor", "finish { reflection 0.5 }", "", "nestedUnionNotReflecting"},
        // its shadow lost, as when the maps fitted its 4·10^9-unit box (25.97 dB)
        SceneMistake{"no_image", " no_image }", " no_image no_shadow }", "noImageCastsNothing"},
        // the camera's rays meet it (21.51 dB)
        SceneMistake{"no_image", " no_image }", " }", "noImageSeen"},
        // the mesh's mirror faces left without their reflection, as when only the object's
        // own texture asked for a mirror (25.65 dB)
        SceneMistake{"mesh_textures", "finish { reflection 0.7 phong 0.6 }", "finish { phong 0.6 }",
                     "meshListMirrorIgnored"}),
    mistakeName);

} // namespace
