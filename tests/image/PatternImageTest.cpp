// SPDX-License-Identifier: MIT
// Pattern image tests (issue #5): the pigment patterns without noise (checker, hexagon, brick,
// gradient, radial, onion, spherical, cylindrical, boxed, planar) and with it (bozo, spotted,
// granite, dents, wrinkles, leopard, marble, wood, agate), function patterns, warps, image maps,
// turbulence and the noise generators,
// colour maps, frequency, phase and every wave, with the transforms of pigments, textures and
// objects, rendered by POV-Ray and by osgPov at 160×120. Each bound is the PSNR measured on the
// project's machine (llvmpipe, POV-Ray 3.7.0.10) less a margin, written next to it.
// PatternBoundCatches proves each bound tight: osgPov renders the scene as a wrong implementation
// would, and the PSNR must fall below.

#include "BoundedScenes.h"

#include <gtest/gtest.h>

using namespace osgPov::compare;
using namespace osgPov::imagetest;

namespace
{

// Measured with `build/bin/povcompare tests/image/patterns/X.pov -W 160 -H 120`. What error is
// left lies on pattern edges (a pixel centre a float's width from a cell boundary), silhouettes
// and shadow edges.
const std::vector<BoundedScene> patternScenes = {
    {"checker", 47.7},    // 49.23 dB
    {"gradient", 44.9},   // 46.44 dB
    {"shapes", 45.9},     // 47.44 dB
    {"waves", 69.0},      // 70.54 dB: flat boxes seen from above, no silhouettes
    {"bricks", 45.5},     // 47.09 dB
    {"csg", 40.0},        // 41.59 dB: cut faces wear the texture; a declared CSG placed twice
    {"sky", 49.3},        // 50.86 dB: a gradient sky_sphere, turned, with emission
    {"sky_solid", 70.5},  // 72.04 dB: a transmitting sky over the background
    {"sky_legacy", 68.0}, // 69.52 dB: a #version 3.6 sky with filter, transmit and emission
    {"sky_layers", 56.1}, // 57.66 dB: three sky pigments, filter and transmit over lower ones
    {"sky_layers_legacy", 56.0},  // 57.56 dB: the same under #version 3.6's compositing
    {"long_map", 71.0},           // 72.53 dB: colour maps of 200 and 90 entries
    {"pigment_map", 37.7},        // 39.20 dB: pigment maps, nested, average, a checker of pigments
    {"texture_checker", 41.9},    // 43.45 dB: a checker of whole textures
    {"texture_tiles", 46.9},      // 48.41 dB: tiles, the old checker of textures
    {"interior_texture", 39.0},   // 40.51 dB: the inside's own texture, seen and casting
    {"texture_map", 43.5},        // 45.08 dB: texture maps, nested, average, hexagon of textures
    {"function", 51.3},           // 52.82 dB: function patterns, pigment and pattern functions
    {"function_noise", 42.5},     // 44.09 dB: f_ridged_mf, f_ridge, f_noise3d, f_noise_generator
    {"noise_perlin", 49.7},       // 51.25 dB: noise_generator 3 (Perlin's gradient noise)
    {"function_transform", 69.8}, // 71.31 dB: a transform function's component
    {"pigment_pattern", 43.2},    // 44.75 dB: a pigment's grey as pattern, in pigments and normals
    {"warps", 50.1},              // 51.67 dB: repeat and turbulence warps among transforms
    {"warps_mapping", 42.5},      // 44.05 dB: black hole, spherical, toroidal, cylindrical, cubic
    {"image_map", 31.5},          // 33.09 dB: every image mapping, once, alpha, interpolation
    {"image_formats", 32.9},      // 34.42 dB: GIF, Targa, PPM maps; GIF and POT height fields
    {"palette_entries", 46.2},    // 47.79 dB: palette entries' filter and transmit, cast too
    {"material_map", 41.7},       // 43.26 dB: palette indices and stored reds pick textures
    {"spirals", 48.1},            // 49.67 dB: spiral1 and spiral2, a spiral normal, turbulence
    {"noise", 45.4},              // 46.98 dB: POV-Ray's noise, float on the GPU, double in povray
    {"turbulence", 42.8},         // 44.34 dB
    {"quilted", 43.5},            // 45.00 dB: quilted pigments and normals, controls written
    {"fractals", 40.3},           // 41.88 dB: mandel, julia, magnet; a mandel normal
    {"slope", 45.5},              // 47.04 dB: slope, ranges, altitude, point_at, a texture map
    {"texture_map_nested", 44.9}, // 46.43 dB: a map in a run of equal entries; terrain maps
    {"ripples", 52.0},            // 53.57 dB: ripples and waves pigments, number_of_waves 5
    {"uv_mapping", 44.7},         // 46.22 dB: meshes, mesh2, a bicubic_patch; a cylinder has no uv
};

class PatternImage : public testing::TestWithParam<BoundedScene>
{
};

TEST_P(PatternImage, MatchesPovRay)
{
    expectWithinBound("patterns", GetParam());
}

INSTANTIATE_TEST_SUITE_P(ImageTest, PatternImage, testing::ValuesIn(patternScenes), sceneName);

class PatternBoundCatches : public testing::TestWithParam<SceneMistake>
{
};

TEST_P(PatternBoundCatches, WrongPattern)
{
    expectCaught("patterns", patternScenes, GetParam());
}

INSTANTIATE_TEST_SUITE_P(
    ImageTest, PatternBoundCatches,
    testing::Values(
        // the pigment's own scale dropped (26.55 dB)
        SceneMistake{"checker", "rgb <1, 0.9, 0.3> scale 0.5", "rgb <1, 0.9, 0.3>",
                     "pigmentScaleDropped"},
        // checker's default colours taken for black and white (11.00 dB)
        SceneMistake{"checker", "checker scale 0.5", "checker rgb 0, rgb 1 scale 0.5",
                     "defaultListColours"},
        // gradient's vector not normalised (29.76 dB)
        SceneMistake{"gradient", "gradient <1, 1, 0> color_map",
                     "gradient <1, 1, 0> scale 0.70710678 color_map", "gradientNotNormalised"},
        // frequency and phase ignored (16.22 dB)
        SceneMistake{"gradient", "gradient y frequency 3 phase 0.2", "gradient y",
                     "frequencyIgnored"},
        // a triangle wave read as a ramp (21.52 dB)
        SceneMistake{"waves", "frequency 2 triangle_wave", "frequency 2 ramp_wave",
                     "triangleAsRamp"},
        // poly_wave's exponent off by one (34.41 dB)
        SceneMistake{"waves", "poly_wave 3", "poly_wave 2", "polyExponent"},
        // radial's own default map replaced by the grey ramp (29.84 dB)
        SceneMistake{"shapes", "radial frequency 4",
                     "radial frequency 4 color_map { [0 rgb 0] [1 rgb 1] }", "radialDefaultMap"},
        // brick's mortar and brick entries swapped (15.20 dB)
        SceneMistake{"bricks", "brick rgb 0.8, rgb <0.6, 0.25, 0.15>",
                     "brick rgb <0.6, 0.25, 0.15>, rgb 0.8", "brickEntriesSwapped"},
        // hexagon's entries in the wrong order (16.32 dB)
        SceneMistake{"bricks", "hexagon rgb <0.8, 0.2, 0.2>, rgb <0.9, 0.9, 0.85>",
                     "hexagon rgb <0.9, 0.9, 0.85>, rgb <0.8, 0.2, 0.2>", "hexagonOrder"},
        // the CSG's later transforms not moving its texture (25.09 dB)
        SceneMistake{"csg",
                     "  pigment { checker rgb <0.9, 0.3, 0.2>, rgb <1, 0.9, 0.7> scale 0.4 }\n"
                     "  rotate y*25 translate <-2.2, 0, 0.5>",
                     "  rotate y*25 translate <-2.2, 0, 0.5>\n"
                     "  pigment { checker rgb <0.9, 0.3, 0.2>, rgb <1, 0.9, 0.7> scale 0.4 }",
                     "csgTextureNotMoved"},
        // the sky's own transform ignored (19.26 dB)
        SceneMistake{"sky", "  rotate z*20\n", "", "skyTransformIgnored"},
        // the sky's emission ignored (32.11 dB)
        SceneMistake{"sky", "  emission 0.9\n", "", "skyEmissionIgnored"},
        // bozo's own default map replaced by the grey ramp (17.76 dB)
        SceneMistake{"noise", "bozo scale 0.4", "bozo color_map { [0 rgb 0] [1 rgb 1] } scale 0.4",
                     "bozoDefaultMap"},
        // granite without its 4× finer point (21.96 dB)
        SceneMistake{"noise", "granite color_map { Stone } scale 3",
                     "granite color_map { Stone } scale 12", "graniteNotFourTimesFiner"},
        // the lattice noise read through generator 1 instead of 3.7's default 2 (18.92 dB)
        SceneMistake{"noise", "global_settings { assumed_gamma 1.0 }",
                     "global_settings { assumed_gamma 1.0 noise_generator 1 }",
                     "generatorOneForTwo"},
        // the turbulence warp ignored (16.91 dB)
        SceneMistake{"turbulence", "turbulence 0.4 scale 0.7 octaves 3", "scale 0.7",
                     "turbulenceWarpIgnored"},
        // octaves ignored: the default six summed (25.83 dB)
        SceneMistake{"turbulence", "scale 0.7 octaves 3", "scale 0.7 octaves 6", "octavesIgnored"},
        // omega and lambda ignored (33.41 dB)
        SceneMistake{"turbulence", "omega 0.7 lambda 2.5", "", "omegaLambdaIgnored"},
        // marble read with the ramp wave instead of its triangle default (20.96 dB)
        SceneMistake{"turbulence", "marble turbulence 1.2", "marble ramp_wave turbulence 1.2",
                     "marbleRampWave"},
        // wood's turbulence ignored (31.42 dB)
        SceneMistake{"turbulence", "wood turbulence <0.08, 0.08, 0>", "wood",
                     "woodTurbulenceIgnored"},
        // agate_turb ignored: the default 1 (23.00 dB)
        SceneMistake{"turbulence", "agate agate_turb 0.7", "agate", "agateTurbIgnored"},
        // a pattern's own noise_generator ignored (24.87 dB)
        SceneMistake{"turbulence", "bozo noise_generator 1", "bozo", "patternGeneratorIgnored"},
        // the background not seen through a transmitting sky (15.15 dB)
        SceneMistake{"sky_solid", "background { rgb <0.6, 0.1, 0.1> }", "",
                     "skyOverBackgroundIgnored"},
        // the legacy sky's filter taken for transmit (29.72 dB)
        SceneMistake{"sky_legacy", "rgbft <0.2, 0.4, 0.6, 0.3, 0.2>",
                     "rgbft <0.2, 0.4, 0.6, 0, 0.5>", "legacySkyFilterAsTransmit"},
        // only the top pigments of a layered sky drawn: the lowest left out (15.32 dB)
        SceneMistake{
            "sky_layers",
            "  pigment { gradient y color_map { [0 rgb <0.9, 0.7, 0.5>] [0.4 rgb <0.3, "
            "0.5, 0.9>]\n                                   [1 rgb <0.05, 0.1, 0.4>] } }\n",
            "", "lowestSkyLayerLeftOut"},
        // the filtering middle layer left out (27.46 dB)
        SceneMistake{"sky_layers",
                     "[0.0 rgbf <0.9, 0.9, 0.8, 0.2>] [0.5 rgbf <0.7, 0.7, 0.7, 0.7>]",
                     "[0.0 rgbf 1] [0.5 rgbf 1]", "middleSkyLayerLeftOut"},
        // a #version 3.6 sky composed as 3.7 composes it (15.32 dB)
        SceneMistake{"sky_layers_legacy", "#version 3.6;", "#version 3.7;", "legacySkyLayersAs37"},
        // a colour map cut after 64 entries (14.77 dB)
        SceneMistake{"long_map", "#for (I, 0, 199)", "#for (I, 0, 63)", "longMapCutAt64"},
        // a pigment map entry's own scale ignored (27.91 dB)
        SceneMistake{"pigment_map", "rgb <0.6, 0.2, 0.1> scale 0.2]", "rgb <0.6, 0.2, 0.1>]",
                     "entryTransformIgnored"},
        // average's weights ignored (34.05 dB)
        SceneMistake{"pigment_map", "[4 gradient y", "[1 gradient y", "averageWeightsIgnored"},
        // a checker's patterned pigments drawn with one colour each (17.74 dB)
        SceneMistake{"pigment_map", "checker pigment { Rings } pigment { Clouds rotate y*30 }",
                     "checker rgb <0.9, 0.8, 0.1>, rgb <0.3, 0.4, 0.9>", "listPigmentsFlat"},
        // a nested pigment map drawn with its entries' first colours (33.77 dB)
        SceneMistake{
            "pigment_map", "[0.8 gradient x pigment_map { [0 Rings] [1 rgb <0.1, 0.1, 0.6>] }",
            "[0.8 gradient x color_map { [0 rgb <0.9, 0.8, 0.1>] [1 rgb <0.1, 0.1, 0.6>] }",
            "nestedMapFlat"},
        // the sky's cloud entry drawn as one colour (23.80 dB)
        SceneMistake{"pigment_map", "[0.3 Clouds scale <1, 0.3, 1>]", "[0.3 rgb <0.3, 0.4, 0.9>]",
                     "skyEntryFlat"},
        // a function's value above 1 clamped instead of wrapped (20.78 dB)
        SceneMistake{"function", "mod(abs(x), 1.5) * 0.6 + select(z - 1, 0.2, 0.7) }",
                     "min(mod(abs(x), 1.5) * 0.6 + select(z - 1, 0.2, 0.7), 1) }",
                     "functionValueClamped"},
        // a colour function's .y read as its .x (34.94 dB)
        SceneMistake{"function", "Pig_fn(x, y, z).y, New_G", "Pig_fn(x, y, z).x, New_G",
                     "colourChannelIgnored"},
        // a pigment function's own transforms ignored (26.52 dB)
        SceneMistake{"function", "scale 0.4 rotate z*30 translate <0.2, 0, 0> }", "}",
                     "calleeTransformIgnored"},
        // pow ignored (26.45 dB)
        SceneMistake{"function", ", 2.2) }", ", 1) }", "powIgnored"},
        // the transform function's y taken for its x (10.42 dB), its translation lost (9.48)
        SceneMistake{"function_transform", "F(x, y, z).x", "F(x, y, z).y",
                     "transformComponentWrong"},
        SceneMistake{"function_transform", "translate <0.3, 0, 0> }", "}",
                     "transformTranslationLost"},
        // select's branches swapped (16.19 dB)
        SceneMistake{"function", "select(z - 1, 0.2, 0.7)", "select(z - 1, 0.7, 0.2)",
                     "selectSwapped"},
        // the checker's pattern function taken as 0 (34.16 dB)
        SceneMistake{"function", "(1 - Chk(x, y, z))", "(1 - Chk(x, y, z) * 0)",
                     "patternFunctionIgnored"},
        // the comparison in the sky's function taken as false (37.86 dB)
        SceneMistake{"function", "abs(y) * 2 + 0.1 * (x > 0)", "abs(y) * 2", "comparisonIgnored"},
        // f_ridged_mf's offset misread (32.02 dB), its octaves ignored (39.19 dB); the
        // generator argument of f_noise_generator ignored (35.42 dB); f_ridge's part octave
        // dropped (36.24 dB)
        SceneMistake{"function_noise", "3.1, 8, 0.7, 0.8, 2", "3.1, 8, 0.8, 0.8, 2",
                     "ridgedOffsetOff"},
        SceneMistake{"function_noise", "0.1, 3.1, 8,", "0.1, 3.1, 1,", "ridgedOctavesIgnored"},
        SceneMistake{"function_noise", "z * 4, 1)", "z * 4, 2)", "noiseGeneratorIgnored"},
        SceneMistake{"function_noise", "2.2, 3.5, 0.5", "2.2, 3, 0.5", "ridgePartOctaveDropped"},
        // noise_generator 3 drawn as 2, as before (22.16 dB); a pattern's own generator
        // ignored for the scene's (38.71 dB)
        SceneMistake{"noise_perlin", "noise_generator 3 }", "noise_generator 2 }",
                     "perlinDrawnAsGenerator2"},
        SceneMistake{"noise_perlin", "bozo noise_generator 1", "bozo", "ownGeneratorIgnored"},
        // the repeat's flip ignored (20.12 dB)
        SceneMistake{"warps", "offset <0.4, 0, 0> flip x", "offset <0, 0, 0.4>",
                     "repeatFlipIgnored"},
        // the repeat's offset ignored (19.56 dB)
        SceneMistake{"warps", "offset <0.4, 0, 0> flip x", "flip x", "repeatOffsetIgnored"},
        // a warp applied after the transforms written after it (21.04 dB)
        SceneMistake{"warps",
                     "scale 1.3 warp { repeat x*1.5 offset <0.4, 0, 0> flip x } rotate y*15",
                     "scale 1.3 rotate y*15 warp { repeat x*1.5 offset <0.4, 0, 0> flip x }",
                     "warpOrderIgnored"},
        // the turbulence warp's own octaves, omega and lambda ignored (29.50 dB)
        SceneMistake{"warps", " octaves 4 omega 0.6 lambda 2.5 }", " }",
                     "warpTurbulenceParamsIgnored"},
        // the warp of an average's entries left out (33.32 dB)
        SceneMistake{"warps", "warp { repeat x*0.6 offset y*0.2 } translate 2.3*x",
                     "translate 2.3*x", "averageWarpIgnored"},
        // one arm too few (20.95 dB)
        SceneMistake{"spirals", "spiral1 5", "spiral1 4", "spiralArmsOff"},
        // spiral2 drawn as spiral1 (29.68 dB)
        SceneMistake{"spirals", "spiral2 3", "spiral1 3", "spiral2AsSpiral1"},
        // the ramp wave instead of the spirals' default triangle wave (18.73 dB)
        SceneMistake{"spirals", "spiral1 5 color_map", "spiral1 5 ramp_wave color_map",
                     "spiralWaveRamp"},
        // the classic turbulence taken once (as a warp), not also added to the value (30.47 dB)
        SceneMistake{"spirals", "turbulence 0.6 octaves 4", "warp { turbulence 0.6 octaves 4 }",
                     "spiralTurbulenceOnce"},
        // the spiral normal drawn flat (40.21 dB)
        SceneMistake{"spirals", "normal { spiral1 6 bump_size 0.5 scale 0.5 }", "",
                     "spiralNormalFlat"},
        // quilted's control0 defaulting to 0, not povray's 1 (37.00 dB); both controls ignored
        // (41.62 dB); control1 ignored (38.08 dB); the normal drawn as another special normal,
        // bumps (29.23 dB)
        SceneMistake{"quilted", "normal { quilted 1.2 scale 0.3 }",
                     "normal { quilted 1.2 control0 0 scale 0.3 }", "quiltedDefaultControl0"},
        SceneMistake{"quilted", " control0 0.3 control1 0.7 scale 0.4", " scale 0.4",
                     "quiltedNormalControlsIgnored"},
        SceneMistake{"quilted", "control0 -0.5 control1 1.5 scale 0.35", "control0 -0.5 scale 0.35",
                     "quiltedControl1Ignored"},
        SceneMistake{"quilted", "normal { quilted 1.2 scale 0.3 }",
                     "normal { bumps 1.2 scale 0.3 }", "quiltedNormalAsBumps"},
        // a declared map in a run of equal entries taken as two, the second blending in the
        // inner map's first entry, as drawn before (20.35 dB); the terrain's maps swapped
        // (18.33 dB)
        SceneMistake{"texture_map_nested", "[0 T] [1 T]",
                     "[0 T] [1 pigment { rgb <0.1, 0.1, 0.4> } finish { Lit }]",
                     "nestedRunBlendedAsFirstEntry"},
        SceneMistake{"texture_map_nested", "[0 Low] [0.6 Low] [0.6 High] [1 High]",
                     "[0 High] [0.6 High] [0.6 Low] [1 Low]", "terrainMapsSwapped"},
        // slope's range ignored (30.91 dB), its altitude ignored (29.32 dB), point_at read as a
        // plain vector (43.76 dB), the slope vector turned with its pigment (36.37 dB), the
        // weights taken as equal whatever the vectors' lengths (32.18 dB)
        SceneMistake{"slope", "slope { x, 0.25, 0.75 }", "slope { x }", "slopeRangeIgnored"},
        SceneMistake{"slope", "slope { -y*3, 0, 0.5 altitude y, -0.8, 0.9 }",
                     "slope { -y*3, 0, 0.5 }", "altitudeIgnored"},
        SceneMistake{"slope", "slope { point_at <6, 6, -4> }", "slope { <6, 6, -4> }",
                     "pointAtAsVector"},
        SceneMistake{"slope", "slope y color_map { Map } rotate z*40",
                     "slope <-0.6428, 0.766, 0> color_map { Map } rotate z*40",
                     "slopeTurnedWithPigment"},
        SceneMistake{"slope", "slope { -y*3, 0, 0.5 altitude y", "slope { -y, 0, 0.5 altitude y",
                     "slopeWeightsEqual"},
        // julia's exponent ignored (22.30 dB), mandel's interior type ignored (26.72 dB), magnet
        // 2 drawn as magnet 1 (24.64 dB), the mandel normal drawn as a flat bumps (32.70 dB)
        SceneMistake{"fractals", "30 exponent 3 exterior", "30 exterior", "juliaExponentIgnored"},
        // number_of_waves ignored (19.30 dB), the phase ignored (19.81 dB), waves drawn as ripples
        // (23.30 dB)
        SceneMistake{"ripples", " number_of_waves 5", "", "waveCountIgnored"},
        // uv_mapping ignored on the mesh2 (18.23 dB), its uv_indices ignored (17.49 dB), a
        // triangle without uv_vectors read as if it had some (30.17 dB)
        SceneMistake{"uv_mapping", "texture { uv_mapping pigment { image_map",
                     "texture { pigment { image_map", "uvMappingIgnored"},
        SceneMistake{"uv_mapping", "uv_indices { 2, <1, 2, 3>, <1, 3, 0> }", "",
                     "uvIndicesIgnored"},
        SceneMistake{"uv_mapping", "<1, 0.01, 0.2>, <0, 0.01, 1.2> }",
                     "<1, 0.01, 0.2>, <0, 0.01, 1.2> uv_vectors <0, 0>, <1, 0>, <0, 1> }",
                     "missingUvNotAtOrigin"},
        SceneMistake{"ripples", " phase 0.3", "", "wavePhaseIgnored"},
        SceneMistake{"ripples", "waves triangle_wave", "ripples triangle_wave", "wavesAsRipples"},
        SceneMistake{"fractals", "interior 1, 2 color_map", "color_map", "mandelInteriorIgnored"},
        SceneMistake{"fractals", "magnet 2 julia <1.7", "magnet 1 julia <1.7", "magnet2AsMagnet1"},
        SceneMistake{"fractals", "normal { mandel 30 0.8", "normal { bumps 0", "mandelNormalFlat"},
        // the black hole's falloff ignored (26.37 dB)
        SceneMistake{"warps_mapping", "falloff 1.5 strength", "strength",
                     "blackHoleFalloffIgnored"},
        // the spherical warp's orientation ignored (26.15 dB)
        SceneMistake{"warps_mapping", "spherical orientation y dist_exp 1", "spherical dist_exp 1",
                     "warpOrientationIgnored"},
        // dist_exp ignored (25.93 dB)
        SceneMistake{"warps_mapping", "spherical orientation y dist_exp 1",
                     "spherical orientation y", "distExpIgnored"},
        // the toroidal warp's major radius ignored (23.95 dB)
        SceneMistake{"warps_mapping", "toroidal major_radius 0.8", "toroidal",
                     "majorRadiusIgnored"},
        // the picture's rows read from the bottom (14.19 dB)
        SceneMistake{"image_map", "rotate x*90 scale 3", "scale <1, -1, 1> rotate x*90 scale 3",
                     "imageRowsFlipped"},
        // `once` ignored: the picture repeated along the cylinder (26.78 dB)
        SceneMistake{"image_map", "map_type 2 once", "map_type 2", "imageOnceIgnored"},
        // interpolation ignored (21.33 dB)
        SceneMistake{"image_map", "png \"image_rgb.png\" interpolate 2 } rotate",
                     "png \"image_rgb.png\" } rotate", "imageInterpolationIgnored"},
        // the spherical mapping taken for the planar one (26.37 dB)
        SceneMistake{"image_map", "map_type 1 } rotate y*40", "map_type 0 } rotate y*40",
                     "imageSphericalAsPlanar"},
        // transmit all ignored (30.37 dB)
        SceneMistake{"image_map", " transmit all 0.2", "", "imageTransmitAllIgnored"},
        // a function of an image's channel inverted (29.26 dB)
        SceneMistake{"image_map", "Picture(x, y, z).green", "1 - Picture(x, y, z).green",
                     "imageFunctionInverted"},
        // the checker's two textures swapped (19.86 dB)
        SceneMistake{
            "texture_checker", "checker texture { Striped } texture { pigment { rgb 0.8 } }",
            "checker texture { pigment { rgb 0.8 } } texture { Striped }", "textureEntriesSwapped"},
        // the see-through sphere's inside drawn with its outside's texture (21.13 dB)
        SceneMistake{"interior_texture", "  interior_texture { pigment { rgb <1, 0.6, 0.1> } }\n",
                     "", "seeThroughInsideIgnored"},
        // the clipped sphere's interior texture read as a layer over its outside (33.80 dB)
        SceneMistake{"interior_texture", "  interior_texture { pigment { gradient y",
                     "  texture { pigment { gradient y", "clippedInsideIgnored"},
        // a GIF height field read as another picture (24.19 dB)
        SceneMistake{"image_formats", "gif \"image_formats.gif\" smooth",
                     "png \"image_rgb.png\" smooth", "gifHeightsIgnored"},
        // a POT file read as a plain GIF: its two halves side by side (22.26 dB)
        SceneMistake{"image_formats", "pot \"mtmand.pot\"", "gif \"mtmand.pot\"",
                     "potHalvesIgnored"},
        // the PPM's linear values read as another file's sRGB ones (27.18 dB)
        SceneMistake{"image_formats", "ppm \"image_formats.ppm\"", "tga \"image_formats.tga\"",
                     "ppmReadAsTarga"},
        // a palette's `transmit all` added to the clear entry's alpha, not set (35.94 dB)
        SceneMistake{"palette_entries", "transmit all 0.2 transmit 1, 0.9",
                     "transmit all 0.2 transmit 0, 1.2 transmit 1, 0.9", "paletteAllAddedToAlpha"},
        // the assignments taken in the wrong order: `all` last (24.21 dB)
        SceneMistake{"palette_entries", "transmit all 0.2 transmit 1, 0.9",
                     "transmit 1, 0.9 transmit all 0.2", "paletteAssignmentsReordered"},
        // the entries' filters ignored (29.10 dB)
        SceneMistake{"palette_entries", " filter 2, 0.8 filter 3, 0.5", "",
                     "paletteFiltersIgnored"},
        // the entries' own transmits ignored (23.16 dB)
        SceneMistake{"palette_entries", "transmit 1, 0.9 transmit 4, 0.6", "",
                     "paletteTransmitsIgnored"},
        // a material_map's first two textures swapped (20.16 dB)
        SceneMistake{"material_map",
                     "png \"image_palette.png\" texture { T_Red } texture { T_Blue }",
                     "png \"image_palette.png\" texture { T_Blue } texture { T_Red }",
                     "materialEntriesSwapped"},
        // the sphere's material_map not turned with its texture (22.69 dB)
        SceneMistake{"material_map", "} rotate y*30 } }", "} } }", "materialMapNotMoved"},
        // the floor's picture read by its decoded red, which picks the first texture
        // everywhere (12.31 dB)
        SceneMistake{"material_map",
                     "texture { T_Red } texture { T_Blue } texture { T_Check }\n"
                     "            texture { pigment { rgb 0.8 } } }",
                     "texture { T_Red } }", "materialDecodedRed"},
        // pigment_pattern's inner pigment without its own transforms (34.15 dB)
        SceneMistake{"pigment_pattern", "scale 0.4 rotate y*30 ", "", "innerPigmentNotMoved"},
        // a pigment_pattern normal left flat (34.11 dB)
        SceneMistake{"pigment_pattern", "normal { pigment_pattern { Mixed } 4 }", "",
                     "pigmentPatternNormalFlat"},
        // the outer frequency not applied to the grey (37.04 dB)
        SceneMistake{"pigment_pattern", "frequency 2", "", "greyFrequencyIgnored"},
        // the outer turbulence not moving the inner pigment (35.95 dB)
        SceneMistake{"pigment_pattern", "turbulence 0.3", "", "innerPigmentNotWarped"},
        // a function of a pigment_pattern pigment read as a constant (33.59 dB)
        SceneMistake{"pigment_pattern", "Grey(x, y, z).red * 0.7", "0.5",
                     "pigmentPatternFunctionConstant"},
        // tiles read as checker reads its textures: the tiles swapped (11.06 dB)
        SceneMistake{
            "texture_tiles", "texture { Marble } tile2 texture { Granite } texture { Stripes }",
            "texture { Granite } texture { Stripes } tile2 texture { Marble }", "tilesSwapped"},
        // a tile's second texture not layered (21.70 dB)
        SceneMistake{"texture_tiles", "texture { Granite } texture { Stripes }",
                     "texture { Granite }", "tileLayerIgnored"},
        // the tiles' transform ignored (13.58 dB)
        SceneMistake{"texture_tiles", "scale <1.5, 1, 1.5> rotate y*20", "",
                     "tilesTransformIgnored"},
        // the checker's own transform ignored (25.21 dB)
        SceneMistake{"texture_checker", "scale 0.5 rotate <20, 30, 0>", "",
                     "textureCheckerTransformIgnored"},
        // a layered entry drawn with its bottom layer only (29.31 dB)
        SceneMistake{"texture_checker", "texture { Layered }",
                     "texture { pigment { rgb <0.2, 0.6, 0.2> } }", "entryLayerIgnored"},
        // one finish for the whole map (the shiny entries without their highlight) (36.27 dB)
        SceneMistake{"texture_map", "finish { phong 0.9 phong_size 60 }", "",
                     "mapEntryFinishIgnored"},
        // the map's transform moves its pattern only, not its entries (40.40 dB)
        SceneMistake{"texture_map", "[0.45 Striped]", "[0.45 Striped scale 2]",
                     "mapEntriesNotMoved"},
        // a sharp boundary (two entries at one value) drawn as a blend (40.49 dB)
        SceneMistake{"texture_map", "[0.5 Dull]", "[0.58 Dull]", "sharpBoundaryBlended"},
        // an average's weights ignored (38.43 dB)
        SceneMistake{"texture_map", "[3 pigment { rgb <0.2, 0.4, 1> }] [2 Striped]",
                     "[1 pigment { rgb <0.2, 0.4, 1> }] [1 Striped]",
                     "textureAverageWeightsIgnored"},
        // a map inside a map drawn as its first entry (29.28 dB)
        SceneMistake{"texture_map", "[0.45 Inner]", "[0.45 Shiny]", "innerMapAsFirstEntry"},
        // the hexagon's first two textures swapped (20.90 dB)
        SceneMistake{"texture_map", "texture { pigment { rgb 0.85 } } texture { Dull }",
                     "texture { Dull } texture { pigment { rgb 0.85 } }", "hexagonCellsSwapped"}),
    mistakeName);

} // namespace
