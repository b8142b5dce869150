// SPDX-License-Identifier: MIT
// Shadow image tests (issue #6): each light type with shadows, two lights at once, an area light,
// transparent casters, and the scene at 10^6, 10^-2 and 10^-4 of its size, rendered by POV-Ray and
// by osgPov at 160×120. Each bound is the PSNR measured on the project's machine (llvmpipe, POV-Ray
// 3.7.0.10) less a margin, written next to it. ShadowBoundCatches proves each bound tight: osgPov
// renders the scene as a wrong implementation would, and the PSNR must fall below the bound.

#include "ImageCompare.h"

#include <gtest/gtest.h>

using namespace osgPov::compare;
using namespace osgPov::imagetest;

namespace
{

struct ShadowScene
{
    const char* name;
    double bound; // measured PSNR − 1.5 dB
};

void PrintTo(const ShadowScene& s, std::ostream* os)
{
    *os << s.name;
}

// Measured with `build/bin/povcompare tests/image/shadows/X.pov -W 160 -H 120`. The error left is
// shadow-edge texels (maps of 4 texels per pixel, 2×2 filtered) and sphere silhouettes.
const ShadowScene shadowScenes[] = {
    {"point", 43.9},         // 45.40 dB; without shadows 21.61 dB
    {"inside", 42.8},        // 44.36 dB: the light amid its casters, a cube of maps; 18.28 without
    {"spot", 45.2},          // 46.77 dB
    {"parallel", 46.0},      // 47.55 dB
    {"cylinder", 68.6},      // 70.18 dB
    {"two_lights", 49.1},    // 50.65 dB
    {"area", 51.8},          // 53.39 dB: 5×5 grid, one exact map per sample; 23.15 dB without
    {"area_large", 46.9},    // 48.49 dB: the 9×9 grid by an 8×8 (81 exact maps: 48.31 dB)
    {"area_adaptive", 46.5}, // 48.04 dB: adaptive 0 skips the sample only a tiny sphere blocks
    {"huge", 38.6},          // 40.10 dB: coordinates to 10^7, POV-Ray's 10^7 ray length
    {"small", 43.9},         // 45.40 dB
    {"tiny", 32.5},          // 34.09 dB: no shadow at all, in POV-Ray as here
    {"transparent", 39.0},   // 40.49 dB: shadows filtered by each transparent surface crossed
    {"far_light", 41.0},     // 42.51 dB: a light 1400 units from its casters (20.46 without
                             // shadows, which its map's depth range from 10^-3 units gave)
    {"planes", 36.8},        // 38.35 dB: infinite planes cast, a see-through one by its pattern
    {"sun", 44.1},           // 45.64 dB: a light 4·10^5 units off (22.84 dB while its maps
                             // measured from the light: acne over the terrain and sphere)
};

class ShadowImage : public testing::TestWithParam<ShadowScene>
{
};

TEST_P(ShadowImage, MatchesPovRay)
{
    const ShadowScene& s = GetParam();
    const ComparisonReport r =
        compare(std::string("shadows/") + s.name + ".pov", std::string("shadow-") + s.name);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_GE(r.metrics.psnr, s.bound);
    EXPECT_LE(r.metrics.shareOver8, 0.015);
}

INSTANTIATE_TEST_SUITE_P(ImageTest, ShadowImage, testing::ValuesIn(shadowScenes),
                         [](const testing::TestParamInfo<ShadowScene>& info)
                         { return std::string(info.param.name); });

// The large-area alternative: one map at the light's centre with percentage-closer soft shadows.
// 32.07 dB at 8.3 ms a frame against the 8×8 grid's 46.35 dB at 53.5 ms (160×120, llvmpipe;
// the point-light image, no softness at all, measures 23.11 dB): the grid is the default.
TEST(ShadowImage, FilteredLargeAreaLight)
{
    const ComparisonReport r = compare("shadows/area_large.pov", "shadow-area_large-filtered", {},
                                       {"--shadow-area-method", "filtered"});
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_GE(r.metrics.psnr, 30.5);
}

double boundOf(const std::string& name)
{
    for (const ShadowScene& s : shadowScenes)
    {
        if (name == s.name)
        {
            return s.bound;
        }
    }
    ADD_FAILURE() << name;
    return 0.0;
}

struct ShadowMistake
{
    const char* scene;
    const char* from; // osgPov renders the scene with `from` replaced by `to` ...
    const char* to;
    const char* option; // ... or with this povview option (its value follows a space)
    const char* what;   // the mistake this stands for; measured PSNR of the mistake
};

void PrintTo(const ShadowMistake& m, std::ostream* os)
{
    *os << m.what;
}

class ShadowBoundCatches : public testing::TestWithParam<ShadowMistake>
{
};

TEST_P(ShadowBoundCatches, WrongShadows)
{
    const ShadowMistake& m = GetParam();
    const std::string scene = std::string("shadows/") + m.scene + ".pov";
    const std::string name = std::string("shadow-wrong-") + m.what;
    ComparisonReport r;
    if (m.option)
    {
        const std::string option = m.option;
        const std::size_t space = option.find(' ');
        r = compare(scene, name, {}, {option.substr(0, space), option.substr(space + 1)});
    }
    else
    {
        r = compareMutated(scene, m.from, m.to, name);
    }
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_LT(r.metrics.psnr, boundOf(m.scene)) << m.what;
}

INSTANTIATE_TEST_SUITE_P(
    ImageTest, ShadowBoundCatches,
    testing::Values(
        // no shadows at all (21.61 dB)
        ShadowMistake{"point", nullptr, nullptr, "--shadows off", "shadowsDropped"},
        // the area light's grid too coarse: 2×2 maps for the 5×5 grid (34.47 dB)
        ShadowMistake{"area", nullptr, nullptr, "--shadow-area-samples 4", "areaGridTooCoarse"},
        // an area light drawn as a point light: hard shadows (31.64 dB)
        ShadowMistake{"area", "area_light <3, 0, 0>, <0, 0, 3>, 5, 5", "", nullptr,
                      "areaLightAsPoint"},
        // adaptive ignored: every sample traced, the tiny sphere's shadow shows (37.87 dB)
        ShadowMistake{"area_adaptive", "3, 3 adaptive 0", "3, 3 adaptive 100", nullptr,
                      "adaptiveIgnored"},
        // the no_shadow box casting anyway (26.05 dB)
        ShadowMistake{"two_lights", "diffuse 0.6 } no_shadow", "diffuse 0.6 }", nullptr,
                      "noShadowIgnored"},
        // the parallel light's rays from its location instead (19.11 dB)
        ShadowMistake{"parallel", "parallel point_at <0, 0, 0>", "", nullptr, "parallelAsPoint"},
        // the spotlight's tightness dropped (26.94 dB)
        ShadowMistake{"spot", "tightness 5", "", nullptr, "spotTightnessDropped"},
        // the cylinder's falloff edge taken at its radius (31.14 dB)
        ShadowMistake{"cylinder", "falloff 2.4", "falloff 1.6", nullptr, "cylinderFalloffIgnored"},
        // POV-Ray's 1e-3 shadow tolerance not applied: shadows in the tiny scene (21.44 dB)
        ShadowMistake{"tiny", "#declare S = 1e-4;", "#declare S = 1;", nullptr, "toleranceIgnored"},
        // a filtering sphere casting an opaque shadow (30.72 dB)
        ShadowMistake{"transparent", "rgbf <1, 0.5, 0.25, 0.6>", "rgb <1, 0.5, 0.25>", nullptr,
                      "filterIgnored"},
        // a transmitting disc casting an opaque shadow (25.41 dB)
        ShadowMistake{"transparent", "rgbt <0.2, 0.6, 1, 0.5>", "rgb <0.2, 0.6, 1>", nullptr,
                      "transmitIgnored"},
        // POV-Ray's 10^7 ray length not applied: the plane reaches the horizon (18.29 dB)
        ShadowMistake{"huge", "#declare S = 1e6;", "#declare S = 1;", nullptr,
                      "rayLengthUnlimited"},
        // the far light's shadows lost (20.46 dB)
        ShadowMistake{"far_light", nullptr, nullptr, "--shadows off", "farLightShadowsLost"},
        // the sun's shadows lost (29.43 dB)
        ShadowMistake{"sun", nullptr, nullptr, "--shadows off", "sunShadowsLost"},
        // a see-through plane filtering by one colour for all its cells (its stand-in)
        ShadowMistake{"planes", "rgbf <0.6, 0.8, 1, 0.5>", "rgbt <0.6, 0.8, 1, 1>", nullptr,
                      "planePatternIgnored"},
        // the plane casting nothing, as infinite objects did
        ShadowMistake{"planes", "plane { y, 6 hollow", "plane { y, 6 hollow no_shadow", nullptr,
                      "planeCastsNothing"}),
    [](const testing::TestParamInfo<ShadowMistake>& info) { return std::string(info.param.what); });

} // namespace
