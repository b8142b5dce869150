// SPDX-License-Identifier: MIT
// Normal image tests (issue #5): normal { } patterns tilting the shading normal as POV-Ray's
// do, rendered by POV-Ray and by osgPov at 160×120: the normal-only patterns (bumps, dents,
// wrinkles, ripples, waves) and patterns that tilt it by the slope of their value (granite,
// bozo, gradient, marble, onion), with amounts, bump_size, accuracy, turbulence and transforms.
// Each bound is the PSNR measured on the project's machine (llvmpipe, POV-Ray 3.7.0.10) less
// 1.5 dB; NormalBoundCatches renders each scene as a wrong implementation would, and the PSNR
// must fall below the bound.

#include "ImageCompare.h"

#include <gtest/gtest.h>

using namespace osgPov::compare;
using namespace osgPov::imagetest;

namespace
{

struct NormalScene
{
    const char* name;
    double bound; // measured PSNR − 1.5 dB
};

void PrintTo(const NormalScene& s, std::ostream* os)
{
    *os << s.name;
}

// Measured with `build/bin/povcompare tests/image/normals/X.pov -W 160 -H 120`: what is left
// lies on silhouettes and where a highlight's edge falls between float and double.
const NormalScene normalScenes[] = {
    {"bumps", 38.3},  // 39.82 dB
    {"slopes", 37.5}, // 39.04 dB
};

class NormalImage : public testing::TestWithParam<NormalScene>
{
};

TEST_P(NormalImage, MatchesPovRay)
{
    const NormalScene& s = GetParam();
    const ComparisonReport r =
        compare(std::string("normals/") + s.name + ".pov", std::string("normal-") + s.name);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_GE(r.metrics.psnr, s.bound);
}

INSTANTIATE_TEST_SUITE_P(ImageTest, NormalImage, testing::ValuesIn(normalScenes),
                         [](const testing::TestParamInfo<NormalScene>& info)
                         { return std::string(info.param.name); });

double boundOf(const std::string& name)
{
    for (const NormalScene& s : normalScenes)
    {
        if (name == s.name)
        {
            return s.bound;
        }
    }
    ADD_FAILURE() << name;
    return 0.0;
}

struct NormalMistake
{
    const char* scene;
    const char* from; // osgPov renders the scene with `from` replaced by `to`
    const char* to;
    const char* what; // the mistake this stands for; measured PSNR of the mistake
};

void PrintTo(const NormalMistake& m, std::ostream* os)
{
    *os << m.what;
}

class NormalBoundCatches : public testing::TestWithParam<NormalMistake>
{
};

TEST_P(NormalBoundCatches, WrongNormal)
{
    const NormalMistake& m = GetParam();
    const std::string scene = std::string("normals/") + m.scene + ".pov";
    const ComparisonReport r =
        compareMutated(scene, m.from, m.to, std::string("normal-wrong-") + m.what);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_LT(r.metrics.psnr, boundOf(m.scene)) << m.what;
}

INSTANTIATE_TEST_SUITE_P(
    ImageTest, NormalBoundCatches,
    testing::Values(
        // no normal at all (31.39 dB)
        NormalMistake{"bumps", "normal { bumps 1.6 scale 0.2 }", "", "bumpsIgnored"},
        // the amount after the pattern word ignored: the default 0.5 (34.05 dB)
        NormalMistake{"bumps", "bumps 1.6 scale 0.2", "bumps scale 0.2", "amountIgnored"},
        // the normal's own scale dropped (30.25 dB)
        NormalMistake{"bumps", "bumps 1.6 scale 0.2", "bumps 1.6", "normalScaleDropped"},
        // bump_size ignored (38.07 dB)
        NormalMistake{"bumps", "dents bump_size 2", "dents", "bumpSizeIgnored"},
        // the normal's rotation ignored (33.49 dB)
        NormalMistake{"bumps", "scale 0.5 rotate z*30", "scale 0.5", "normalRotationIgnored"},
        // ripples' frequency ignored (25.56 dB)
        NormalMistake{"bumps", "ripples 0.6 frequency 3", "ripples 0.6", "frequencyIgnored"},
        // the turbulence warp of a normal ignored (35.86 dB)
        NormalMistake{"bumps", "scale 0.15 turbulence 1.2", "scale 0.15", "turbulenceIgnored"},
        // a slope pattern's amount doubled (31.75 dB)
        NormalMistake{"slopes", "granite 0.4 accuracy", "granite 0.8 accuracy", "slopeAmount"},
        // accuracy ignored: the default 0.02 (27.85 dB)
        NormalMistake{"slopes", "granite 0.4 accuracy 0.08", "granite 0.4", "accuracyIgnored"},
        // the texture's scale not moving its normal (32.76 dB)
        NormalMistake{"slopes", "finish { phong 0.7 } scale 1.5", "finish { phong 0.7 }",
                      "textureScaleIgnored"},
        // the wave read as a ramp (27.13 dB)
        NormalMistake{"slopes", "frequency 4 sine_wave", "frequency 4", "waveIgnored"}),
    [](const testing::TestParamInfo<NormalMistake>& info) { return std::string(info.param.what); });

} // namespace
