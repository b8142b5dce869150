// SPDX-License-Identifier: MIT
// Image tests: POV-Ray (the oracle) and osgPov render the same scene at 160×120 and the PSNR of
// osgPov's image against POV-Ray's must reach a bound. Each bound is the PSNR measured on the
// project's machine (llvmpipe, POV-Ray 3.7.0.10) less a margin, written next to it. The
// BoundCatches* tests prove each bound is tight: osgPov renders the scene with one formula-level
// mistake (the kind a wrong shader would make) and the PSNR must fall below the bound.

#include "ImageCompare.h"

#include <gtest/gtest.h>

using namespace osgPov::compare;

namespace
{

ComparisonReport compareScene(const std::string& scene, const std::string& name)
{
    return osgPov::imagetest::compare("scenes/" + scene, name);
}

ComparisonReport compareSceneMutated(const std::string& scene, const std::string& from,
                                     const std::string& to, const std::string& name)
{
    return osgPov::imagetest::compareMutated("scenes/" + scene, from, to, name);
}

// Measured with `build/bin/povcompare tests/image/scenes/X.pov -W 160 -H 120`:
//   ambient.pov 100 dB (the same image: its spheres are ray-cast), lit.pov 55.08 dB,
//   camera.pov 50.02 dB; >8/255 at most 0.14 %. The errors left in lit and camera (whose light
// sits at the eye) are shadow-map texels along the terminator, and the box's silhouette.
// Margin: 2 dB.
constexpr double ambientBound = 98.0;
constexpr double litBound = 53.0;
constexpr double cameraBound = 47.7;
// csg_lit.pov 41.85 dB, >8/255 0.10 %: the silhouettes of tessellated curves and CSG cuts.
constexpr double csgLitBound = 39.5;
// polynomial_lit.pov 54.04 dB, >8/255 0.02 %: marching-tetrahedra silhouettes.
constexpr double polynomialLitBound = 52.5;
// superellipsoid_lit.pov 52.80 dB, >8/255 0.06 %.
constexpr double superellipsoidLitBound = 51.3;
// isosurface_lit.pov 48.51 dB, >8/255 0.11 %: creases where containers cap the surface.
constexpr double isosurfaceLitBound = 47.0;
// crackle_lit.pov 69.12 dB, >8/255 0.04 %: crackle in four pigments and a normal.
constexpr double crackleLitBound = 67.6;
// height_field_lit.pov 55.34 dB, >8/255 0.01 %.
constexpr double heightFieldLitBound = 53.8;
// impostor_lit.pov 41.45 dB, >8/255 0.38 %: ray-cast spheres; what is left lies on the
// shadows' edges (shadow-map texels) and the horizon.
constexpr double impostorLitBound = 39.9;
// irid_lit.pov 51.28 dB, >8/255 0.11 %: thin films on three spheres and a reflecting floor.
constexpr double iridLitBound = 49.8;
constexpr double maxShareOver8 = 0.005;

} // namespace

/// One scene against its POV-Ray render: its PSNR bound, and what it checks (the test's name).
struct Bounded
{
    const char* scene;
    double bound;
    const char* what;
};

void PrintTo(const Bounded& b, std::ostream* os)
{
    *os << b.scene;
}

class ImageTest : public testing::TestWithParam<Bounded>
{
};

TEST_P(ImageTest, MatchesPovRay)
{
    const Bounded& b = GetParam();
    const std::string stem = std::string(b.scene).substr(0, std::string(b.scene).rfind('.'));
    const ComparisonReport r = compareScene(b.scene, stem);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_GE(r.metrics.psnr, b.bound);
    EXPECT_LE(r.metrics.shareOver8, maxShareOver8);
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, ImageTest,
    testing::Values(Bounded{"ambient.pov", ambientBound, "AmbientOnly"},
                    Bounded{"lit.pov", litBound, "PointLightWithPhongAndSpecular"},
                    Bounded{"camera.pov", cameraBound, "CameraWithRightUpSkyAndAngle"},
                    Bounded{"csg_lit.pov", csgLitBound, "LitShapesAndCsgNormals"},
                    Bounded{"polynomial_lit.pov", polynomialLitBound,
                            "LitPolynomialsAndTheirGradientNormals"},
                    Bounded{"superellipsoid_lit.pov", superellipsoidLitBound, "LitSuperellipsoids"},
                    Bounded{"height_field_lit.pov", heightFieldLitBound, "LitHeightFields"},
                    Bounded{"isosurface_lit.pov", isosurfaceLitBound, "LitIsosurfaces"},
                    Bounded{"crackle_lit.pov", crackleLitBound, "LitCrackle"},
                    Bounded{"impostor_lit.pov", impostorLitBound, "RayCastSpheres"},
                    Bounded{"irid_lit.pov", iridLitBound, "IridescentFilms"}),
    [](const testing::TestParamInfo<Bounded>& info) { return std::string(info.param.what); });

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
        compareSceneMutated(m.scene, m.from, m.to, std::string("wrong-") + m.what);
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
        // irid at the wavelengths POV-Ray's comment names, not its default (21.80 dB)
        Mistake{"irid_lit.pov", "max_trace_level 3 }",
                "max_trace_level 3 irid_wavelength <0.25, 0.18, 0.14> }", iridLitBound,
                "iridOldWavelengths"},
        // the film's thickness not varied by its turbulence (31.77 dB)
        Mistake{"irid_lit.pov", " turbulence 0.7", "", iridLitBound, "iridTurbulenceIgnored"},
        // the floor's film ignored, its reflection and diffuse untinted (26.51 dB)
        Mistake{"irid_lit.pov", "reflection 0.35 irid { 0.5 thickness 0.4 }", "reflection 0.35",
                iridLitBound, "iridReflectionUntinted"},
        // the amount doubled (30.20 dB)
        Mistake{"irid_lit.pov", "irid { 0.6 thickness 0.8 }", "irid { 1.2 thickness 0.8 }",
                iridLitBound, "iridAmountDoubled"},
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
        Mistake{"camera.pov", "up       y*1.1", "up       y*1.2", cameraBound, "aspectCorrected"},
        Mistake{"polynomial_lit.pov", "0, 0, 1, 0, 0 >", "0, 0, 1.3, 0, 0 >", polynomialLitBound,
                "quarticTermOff"},
        Mistake{"polynomial_lit.pov", "<1, 4, 2>, <0, 0, 0>", "<1, 4, 2>, <0.3, 0, 0>",
                polynomialLitBound, "quadricCrossTermOff"},
        Mistake{"superellipsoid_lit.pov", "<1, 0.5>", "<1, 0.55>", superellipsoidLitBound,
                "superellipsoidExponentOff"},
        // f_torus's minor radius 8 % off (35.06 dB), the noise's second sine along y (33.65 dB)
        Mistake{"isosurface_lit.pov", "0.6, 0.25)", "0.6, 0.27)", isosurfaceLitBound,
                "isosurfaceTorusThicker"},
        Mistake{"isosurface_lit.pov", "0.06 * sin(9*x)", "0.06 * sin(9*y)", isosurfaceLitBound,
                "isosurfaceFunctionTermOff"},
        Mistake{"height_field_lit.pov", "    smooth\n", "\n", heightFieldLitBound,
                "heightFieldSmoothIgnored"},
        Mistake{"height_field_lit.pov", "    water_level 0.3\n", "    water_level 0.3 smooth\n",
                heightFieldLitBound, "heightFieldFlatNormalsSmoothed"},
        // crackle's second distance taken for the nearest, as a wrong sort does (30.42 dB),
        // and Manhattan distances drawn as Euclidean ones (30.43 dB)
        Mistake{"crackle_lit.pov", "form <1, 0, 0>", "form <0, 1, 0>", crackleLitBound,
                "crackleNearestDistanceOff"},
        Mistake{"crackle_lit.pov", "metric 1 offset", "metric 2 offset", crackleLitBound,
                "crackleMetricIgnored"},
        // a ray-cast ellipsoid's last rotation left out (27.33 dB), a sphere's radius 5 % short
        // (34.22 dB)
        Mistake{"impostor_lit.pov", "rotate <0, 35, 20>", "rotate <0, 35, 0>", impostorLitBound,
                "ellipsoidTurnIgnored"},
        Mistake{"impostor_lit.pov", "<-0.6, 0.9, -0.2>, 0.6", "<-0.6, 0.9, -0.2>, 0.57",
                impostorLitBound, "impostorRadiusShort"}),
    [](const testing::TestParamInfo<Mistake>& info) { return std::string(info.param.what); });
