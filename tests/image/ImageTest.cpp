// SPDX-License-Identifier: MIT
// Image tests: POV-Ray (the oracle) and osgPov render the same scene at 160×120 and the PSNR of
// osgPov's image against POV-Ray's must reach a bound. Each bound is the PSNR measured on the
// project's machine (llvmpipe, POV-Ray 3.7.0.10) less a margin, written next to it. The
// BoundCatches* tests prove each bound is tight: osgPov renders the scene with one formula-level
// mistake (the kind a wrong shader would make) and the PSNR must fall below the bound.

#include "Comparison.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace osgPov::compare;

namespace
{

const std::string sceneDir = std::string(OSGPOV_SOURCE_DIR) + "/tests/image/scenes/";

std::string outDir(const std::string& name)
{
    return std::string(OSGPOV_BINARY_DIR) + "/tests/image/" + name;
}

ComparisonReport compare(const std::string& scene, const std::string& name,
                         const std::string& osgScene = {})
{
    ComparisonRequest r;
    r.scene = sceneDir + scene;
    r.osgScene = osgScene;
    r.width = 160;
    r.height = 120;
    r.frames = 1;
    r.outDir = outDir(name);
    r.povviewExecutable = OSGPOV_POVVIEW;
    ComparisonReport report = runComparison(r);
    if (report.ok)
    {
        std::cout << summaryLine(r, report) << '\n';
    }
    return report;
}

/// osgPov renders `scene` with `from` replaced by `to`; POV-Ray renders the scene as written.
ComparisonReport compareMutated(const std::string& scene, const std::string& from,
                                const std::string& to, const std::string& name)
{
    std::ifstream in(sceneDir + scene);
    std::stringstream text;
    text << in.rdbuf();
    std::string source = text.str();
    const std::size_t at = source.find(from);
    EXPECT_NE(at, std::string::npos) << "'" << from << "' not in " << scene;
    if (at != std::string::npos)
    {
        source.replace(at, from.size(), to);
    }
    std::filesystem::create_directories(outDir(name));
    const std::string mutated = outDir(name) + "/mutated.pov";
    std::ofstream(mutated) << source;
    return compare(scene, name, mutated);
}

// Measured with `build/bin/povcompare tests/image/scenes/X.pov -W 160 -H 120`:
//   ambient.pov 54.32 dB, lit.pov 49.54 dB, camera.pov 55.88 dB; >8/255 at most 0.02 %.
// The errors left are silhouette pixels of tessellated spheres. Margin: 2 dB.
constexpr double ambientBound = 52.0;
constexpr double litBound = 47.5;
constexpr double cameraBound = 53.5;
// csg_lit.pov 41.85 dB, >8/255 0.10 %: the silhouettes of tessellated curves and CSG cuts.
constexpr double csgLitBound = 39.5;
constexpr double maxShareOver8 = 0.002;

} // namespace

TEST(ImageTest, AmbientOnly)
{
    const ComparisonReport r = compare("ambient.pov", "ambient");
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_GE(r.metrics.psnr, ambientBound);
    EXPECT_LE(r.metrics.shareOver8, maxShareOver8);
}

TEST(ImageTest, PointLightWithPhongAndSpecular)
{
    const ComparisonReport r = compare("lit.pov", "lit");
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_GE(r.metrics.psnr, litBound);
    EXPECT_LE(r.metrics.shareOver8, maxShareOver8);
}

TEST(ImageTest, CameraWithRightUpSkyAndAngle)
{
    const ComparisonReport r = compare("camera.pov", "camera");
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_GE(r.metrics.psnr, cameraBound);
    EXPECT_LE(r.metrics.shareOver8, maxShareOver8);
}

TEST(ImageTest, LitShapesAndCsgNormals)
{
    const ComparisonReport r = compare("csg_lit.pov", "csg_lit");
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_GE(r.metrics.psnr, csgLitBound);
    EXPECT_LE(r.metrics.shareOver8, maxShareOver8);
}

struct Mistake
{
    const char* scene;
    const char* from;
    const char* to;
    double bound;
    const char* what; // the formula mistake this stands for; measured PSNR of the mistake
};

void PrintTo(const Mistake& m, std::ostream* os)
{
    *os << m.what;
}

class BoundCatches : public testing::TestWithParam<Mistake>
{
};

TEST_P(BoundCatches, WrongFormula)
{
    const Mistake& m = GetParam();
    const ComparisonReport r =
        compareMutated(m.scene, m.from, m.to, std::string("wrong-") + m.what);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_LT(r.metrics.psnr, m.bound) << m.what;
}

INSTANTIATE_TEST_SUITE_P(
    ImageTest, BoundCatches,
    testing::Values(
        // ambient not multiplied by ambient_light (31.95 dB)
        Mistake{"ambient.pov", "ambient_light rgb <1, 0.9, 0.8>", "ambient_light rgb 1",
                ambientBound, "ambientLightIgnored"},
        // emission dropped (39.18 dB)
        Mistake{"ambient.pov", "emission 0.1", "", ambientBound, "emissionDropped"},
        // output as a 2.2 power of the wrong working gamma (10.85 dB)
        Mistake{"ambient.pov", "assumed_gamma 1.0", "assumed_gamma 2.2", ambientBound,
                "wrongGamma"},
        // phong exponent halved, e.g. Blinn's half-angle exponent used for phong (39.83 dB)
        Mistake{"lit.pov", "phong_size 40", "phong_size 20", litBound, "phongExponentHalved"},
        // roughness taken as twice the exponent's inverse (38.04 dB)
        Mistake{"lit.pov", "roughness 0.03", "roughness 0.06", litBound, "specularExponent"},
        // brilliance ignored (33.44 dB)
        Mistake{"lit.pov", "brilliance 2", "brilliance 1", litBound, "brillianceIgnored"},
        // angle taken 4° off, as a vertical-FOV mix-up does at this aspect (27.72 dB)
        Mistake{"camera.pov", "angle    64", "angle    60", cameraBound, "angleOff"},
        // sky ignored (23.08 dB)
        Mistake{"camera.pov", "sky      <0.3, 1, 0>", "sky      <0, 1, 0>", cameraBound,
                "skyIgnored"},
        // |up| replaced by the image aspect W/H, i.e. aspect correction POV-Ray does not do
        // (29.57 dB)
        Mistake{"camera.pov", "up       y*1.1", "up       y*1.2", cameraBound, "aspectCorrected"}),
    [](const testing::TestParamInfo<Mistake>& info) { return std::string(info.param.what); });
