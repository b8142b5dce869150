// SPDX-License-Identifier: MIT
// Transparency and texture layer tests (pov-model.md §1.11): what lies behind a surface shows
// through its pigment's filter and transmit, a solid's far side through its near side, and a
// texture's layers are composed from the top down, each with its own finish. Each scene is
// rendered by POV-Ray and by osgPov at 160×120; each bound is the PSNR measured on the
// project's machine less 1.5 dB. TransparencyBoundCatches renders each scene as a wrong
// implementation would, and the PSNR must fall below the bound.

#include "BoundedScenes.h"

#include <gtest/gtest.h>

using namespace osgPov::compare;
using namespace osgPov::imagetest;

namespace
{

// Measured with `build/bin/povcompare tests/image/transparency/X.pov -W 160 -H 120`.
const std::vector<BoundedScene> transparencyScenes = {
    {"see_through", 41.6},      // 43.12 dB
    {"layers", 38.6},           // 40.11 dB
    {"layered_plane", 49.1},    // 50.62 dB
    {"refraction", 32.5},       // 34.07 dB
    {"refraction_holed", 20.9}, // 22.42 dB (12.80 while rays its cube misses came out black)
    {"union_refraction", 34.0}, // 35.46 dB: refracting children of unions (22.26 before)
    {"conserve_energy", 31.2},  // 32.72 dB: reflecting see-through surfaces, coloured, variable
    {"materials", 31.1},        // 32.66 dB: material { } with textures, interiors, layers
    {"merge", 33.1},            // 34.64 dB: see-through merges without their inner surfaces
    {"around_eye", 36.7},       // 38.29 dB: transmit 3 in a sphere of radius 0.001 around the eye
};

class TransparencyImage : public testing::TestWithParam<BoundedScene>
{
};

TEST_P(TransparencyImage, MatchesPovRay)
{
    expectWithinBound("transparency", GetParam());
}

INSTANTIATE_TEST_SUITE_P(ImageTest, TransparencyImage, testing::ValuesIn(transparencyScenes),
                         sceneName);

class TransparencyBoundCatches : public testing::TestWithParam<SceneMistake>
{
};

TEST_P(TransparencyBoundCatches, WrongComposition)
{
    expectCaught("transparency", transparencyScenes, GetParam());
}

INSTANTIATE_TEST_SUITE_P(
    ImageTest, TransparencyBoundCatches,
    testing::Values(
        // the spheres' merge drawn as a union, its inner surfaces showing (32.06 dB; the box's
        // 32.85 dB, too near the bound to test)
        SceneMistake{"merge", "merge {\n    sphere", "union {\n    sphere", "sphereMergeAsUnion"},
        // transmit above 1 clamped to 1: the same as the sphere cut away by the near plane
        // (9.81 dB)
        SceneMistake{"around_eye", "transmit 3 }", "transmit 1 }", "transmitAboveOneClamped"},
        // the glass material's interior ignored: drawn straight through (25.69 dB)
        SceneMistake{"materials", "interior { ior 1.5 }", "", "materialInteriorIgnored"},
        // a material from an array left out: the default texture (18.42 dB)
        SceneMistake{"materials", "material { Mats[1] }", "", "arrayMaterialIgnored"},
        // a material put on a pigment replaces it instead of lying on top (28.69 dB)
        SceneMistake{"materials", "pigment { rgb <0.2, 0.8, 0.3> }", "", "materialReplacesPigment"},
        // the layer added to a declared material replaces its texture (25.40 dB)
        SceneMistake{"materials", "material { M_Red texture", "material { texture",
                     "materialLayerReplaces"},
        // the material's transform ignored (24.40 dB)
        SceneMistake{"materials", "scale 0.25 }", "}", "materialTransformIgnored"},
        // conserve_energy ignored on the coloured mirror sphere (28.36 dB)
        SceneMistake{"conserve_energy", "reflection rgb <0.5, 0.3, 0.1> conserve_energy",
                     "reflection rgb <0.5, 0.3, 0.1>", "conserveEnergyIgnored"},
        // on the box, whose reflectivity varies with the angle (29.17 dB)
        SceneMistake{"conserve_energy", "falloff 2 } conserve_energy", "falloff 2 }",
                     "variableConserveEnergyIgnored"},
        // filter taken for transmit: white light through instead of the pigment's colour (26.34 dB)
        SceneMistake{"see_through", "rgbf <1, 0.45, 0.3, 0.7>", "rgbt <1, 0.45, 0.3, 0.7>",
                     "filterAsTransmit"},
        // half the filter (34.39 dB)
        SceneMistake{"see_through", "rgbf <1, 0.45, 0.3, 0.7>", "rgbf <1, 0.45, 0.3, 0.35>",
                     "filterHalved"},
        // the far sphere drawn opaque (37.07 dB)
        SceneMistake{"see_through", "rgbt <0.3, 0.5, 1, 0.5>", "rgb <0.3, 0.5, 1>",
                     "transmitIgnored"},
        // the box's transmit left out, its filter kept (34.41 dB)
        SceneMistake{"see_through", "rgbft <0.9, 0.9, 0.3, 0.4, 0.3>",
                     "rgbft <0.9, 0.9, 0.3, 0.4, 0>", "rgbftTransmitIgnored"},
        // the top layer left out (32.74 dB)
        SceneMistake{"layers",
                     "texture { pigment { rgbt <0.3, 0.3, 1, 0.85> } finish { phong 0.9 "
                     "phong_size 80 } }",
                     "", "topLayerLeftOut"},
        // the top layer's own finish ignored (35.53 dB)
        SceneMistake{"layers", "finish { phong 0.9 phong_size 80 }", "", "layerFinishIgnored"},
        // the stack's base drawn opaque: the floor does not show through (27.99 dB)
        SceneMistake{"layers", "rgbt <1, 1, 1, 0.6>", "rgb 1", "baseDrawnOpaque"},
        // the layers in the wrong order, the first written on top (32.85 dB)
        SceneMistake{"layers",
                     "texture { pigment { rgbt <1, 1, 1, 0.6> } }\n"
                     "  texture { pigment { gradient x color_map { [0 rgbt <1, 0.2, 0.1, 0.2>] "
                     "[1 rgbt <1, 1, 0, 1>] } } } }",
                     "texture { pigment { gradient x color_map { [0 rgbt <1, 0.2, 0.1, 0.2>] "
                     "[1 rgbt <1, 1, 0, 1>] } } }\n"
                     "  texture { pigment { rgbt <1, 1, 1, 0.6> } } }",
                     "layersReversed"},
        // the second raster layer left out (15.76 dB)
        SceneMistake{"layered_plane", "  texture { Raster(0.5, 0.08) rotate y * 90 } }", "  }",
                     "planeLayerLeftOut"},
        // the glass drawn straight through, without refraction
        // a union child's own interior ignored: it wears the union's ior 1.33 (19.65 dB)
        SceneMistake{"union_refraction", "finish { phong 0.9 phong_size 80 } interior { ior 1.5 }",
                     "finish { phong 0.9 phong_size 80 }", "childInteriorIgnored"},
        // the union's interior not worn by a child without one (26.70 dB)
        SceneMistake{"union_refraction",
                     "  interior { ior 1.33 fade_distance 0.5 fade_power 2 fade_color <0.2, 0.6, "
                     "0.3> }",
                     "", "unionInteriorNotInherited"},
        // a union child drawn straight through (23.88 dB)
        SceneMistake{"union_refraction", "interior { ior 1.5 }", "interior { ior 1 }",
                     "unionChildNotBent"},
        SceneMistake{"refraction", "interior { ior 1.5 }", "", "iorIgnored"},
        // a lower ior
        SceneMistake{"refraction", "interior { ior 1.5 }", "interior { ior 1.2 }", "iorOff"},
        // the interior's fade left out
        SceneMistake{"refraction", "fade_distance 0.5 fade_power 2", "", "fadeIgnored"},
        // the torus drawn opaque (17.50 dB)
        SceneMistake{"refraction_holed", "rgbf <1, 0.9, 0.7, 0.9>", "rgb <1, 0.9, 0.7>",
                     "holedDrawnOpaque"}),
    mistakeName);

} // namespace
