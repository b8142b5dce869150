// SPDX-License-Identifier: MIT
// Shape mask tests (geometry #4): POV-Ray and osgPov render each shape of tests/image/shapes/
// flat white on black at 320×240; the share of pixels covered in one image and not in the other
// must stay under a bound. Each bound is the share measured on the project's machine (llvmpipe,
// POV-Ray 3.7.0.10) with a margin, written next to it. The Mistake tests render a shape with
// one geometric mistake (a radius 5 % off, a wrong rotation order ...) and must exceed it.

#include "Comparison.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace osgPov::compare;

namespace
{

const std::string shapeDir = std::string(OSGPOV_SOURCE_DIR) + "/tests/image/shapes/";

struct MaskResult
{
    bool ok = false;
    std::string error;
    double share = 1.0;
};

MaskResult compareMasks(const std::string& scene, const std::string& name,
                        const std::string& osgScene = {},
                        const std::vector<std::string>& povviewArgs = {})
{
    ComparisonRequest r;
    r.scene = shapeDir + scene;
    r.osgScene = osgScene;
    r.width = 320;
    r.height = 240;
    r.frames = 1;
    r.outDir = std::string(OSGPOV_BINARY_DIR) + "/tests/image/shapes/" + name;
    r.libraryPaths = {shapeDir};
    r.povviewExecutable = OSGPOV_POVVIEW;
    r.povviewArgs = povviewArgs;
    const ComparisonReport report = runComparison(r);
    MaskResult out;
    if (!report.ok)
    {
        out.error = report.error;
        return out;
    }
    out.ok = true;
    out.share = report.coverageDifference;
    std::cout << scene << ": coverage differs on " << out.share * 100.0 << " % of pixels\n";
    return out;
}

struct Shape
{
    const char* scene;
    /// Measured share of differing pixels (the bound is measured × 1.5 + 0.02 %: silhouette
    /// pixels flip with the tessellation's chords, a few per hundred thousand).
    double measured;
    /// Spheres tessellated instead of ray-cast (--sphere-impostors off).
    bool sphereMeshes = false;
};

void PrintTo(const Shape& s, std::ostream* os)
{
    *os << s.scene << (s.sphereMeshes ? " (sphere meshes)" : "");
}

MaskResult compareShape(const Shape& s)
{
    const std::string stem = std::filesystem::path(s.scene).stem().string();
    if (s.sphereMeshes)
    {
        return compareMasks(s.scene, stem + "-meshes", {}, {"--sphere-impostors", "off"});
    }
    return compareMasks(s.scene, stem);
}

double boundOf(const Shape& s)
{
    return s.measured * 1.5 + 0.0002;
}

class ShapeMask : public testing::TestWithParam<Shape>
{
};

TEST_P(ShapeMask, CoverageMatchesPovRay)
{
    const Shape& s = GetParam();
    const MaskResult r = compareShape(s);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_LE(r.share, boundOf(s)) << s.scene;
}

// Measured with `build/bin/osgPov_image_tests --gtest_filter='Shapes/ShapeMask.*'` (the
// figures it prints), 96 segments per circle.
const Shape shapes[] = {{"sphere.pov", 0.0},
                        {"sphere.pov", 0.000299, true},
                        {"box.pov", 0.0},
                        {"cylinder.pov", 0.000039},
                        {"cylinder_open.pov", 0.000208},
                        {"cone.pov", 0.000091},
                        {"cone_open.pov", 0.000117},
                        {"torus.pov", 0.000534},
                        {"disc.pov", 0.000365},
                        {"triangle.pov", 0.000013},
                        {"smooth_triangle.pov", 0.0},
                        {"plane.pov", 0.0},
                        {"union.pov", 0.000013},
                        {"merge.pov", 0.0},
                        {"intersection.pov", 0.000234},
                        {"difference.pov", 0.000482},
                        {"halfspace.pov", 0.000156},
                        {"inverse.pov", 0.000391},
                        {"nested.pov", 0.000026},
                        {"matrix.pov", 0.000013},
                        {"mesh.pov", 0.0},
                        {"mesh2.pov", 0.000026},
                        {"text.pov", 0.000091},
                        {"quartic.pov", 0.000065},
                        {"quadric.pov", 0.000026},
                        {"clipped.pov", 0.000195},
                        {"superellipsoid.pov", 0.000143},
                        {"blob.pov", 0.000182},
                        {"lathe.pov", 0.000365},
                        {"prism.pov", 0.000208},
                        {"sor.pov", 0.000352},
                        {"polygon.pov", 0.0},
                        {"clipped_plane.pov", 0.0},
                        {"isosurface.pov", 0.000326},
                        {"isosurface_thin.pov", 0.000807}, // before thin boxes: 0.0574
                        {"height_field.pov", 0.000026},
                        {"bicubic_patch.pov", 0.000052},
                        {"julia.pov", 0.001159},
                        {"sphere_sweep.pov", 0.000078},
                        {"parametric.pov", 0.000742},
                        {"csg_touching.pov", 0.000052},
                        {"ovus.pov", 0.000247},
                        {"csg_infinite.pov", 0.0},
                        {"clipped_csg.pov", 0.000104}};

INSTANTIATE_TEST_SUITE_P(Shapes, ShapeMask, testing::ValuesIn(shapes));

struct Mistake
{
    const char* scene;
    const char* from;
    const char* to;
    const char* what; // the geometric mistake this stands for; its measured share
};

void PrintTo(const Mistake& m, std::ostream* os)
{
    *os << m.what;
}

class MaskCatches : public testing::TestWithParam<Mistake>
{
};

TEST_P(MaskCatches, WrongGeometry)
{
    const Mistake& m = GetParam();
    std::ifstream in(shapeDir + m.scene);
    std::stringstream text;
    text << in.rdbuf();
    std::string source = text.str();
    const std::size_t at = source.find(m.from);
    ASSERT_NE(at, std::string::npos) << "'" << m.from << "' not in " << m.scene;
    source.replace(at, std::string(m.from).size(), m.to);
    const std::string dir = std::string(OSGPOV_BINARY_DIR) + "/tests/image/shapes/wrong-" + m.what;
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/mutated.pov") << source;
    const MaskResult r =
        compareMasks(m.scene, std::string("wrong-") + m.what, dir + "/mutated.pov");
    ASSERT_TRUE(r.ok) << r.error;
    for (const Shape& s : shapes)
    {
        if (std::string(s.scene) == m.scene)
        {
            EXPECT_GT(r.share, boundOf(s)) << m.what;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(
    Shapes, MaskCatches,
    testing::Values(
        Mistake{"torus.pov", "1.2, 0.35", "1.2, 0.37", "torusMinorRadius"},
        Mistake{"box.pov", "rotate <20, 35, 0>", "rotate 35*y rotate 20*x", "rotationOrder"},
        Mistake{"cone.pov", "1.2, <0, 1.1, 0>, 0", "1.14, <0, 1.1, 0>, 0", "coneRadius"},
        // A radius 0.4 % short, a third of a pixel: past the ray-cast sphere's bound and the
        // tessellated one's.
        Mistake{"sphere.pov", "<0.2, 0.1, 0>, 1.2", "<0.2, 0.1, 0>, 1.195", "sphereRadiusOff"},
        Mistake{"difference.pov", "sphere { 0, 1.25 }", "sphere { 0, 1.2 }", "cutRadius"},
        Mistake{"halfspace.pov", "<1, 1, -0.5>, 0.3", "<1, 1, -0.5>, 0.2", "planeDistance"},
        Mistake{"disc.pov", "1.5, 0.6", "1.5", "holeIgnored"},
        Mistake{"text.pov", "<0.05, 0.02, 0>", "0", "textOffsetIgnored"},
        Mistake{"inverse.pov", "1.2 inverse", "1.2", "inverseIgnored"},
        Mistake{"mesh2.pov", "<6, 7, 8> }", "<6, 7, 5> }", "mesh2FaceIndex"},
        Mistake{"quartic.pov", "1, 0, 2 * K - 4 * R2", "1, 0, 2 * K - 3.6 * R2",
                "quarticCoefficient"},
        Mistake{"quadric.pov", "<4, 1, 2.25>", "<4, 2.25, 1>", "quadricOrder"},
        Mistake{"clipped.pov",
                "clipped_by { box { <-2, -2, -2>, <2, 0.7, 0.2> } }\n"
                "    rotate <-30, 20, 0>\n    translate <-1.1, 0, 0>",
                "rotate <-30, 20, 0>\n    translate <-1.1, 0, 0>\n"
                "    clipped_by { box { <-2, -2, -2>, <2, 0.7, 0.2> } }",
                "clipNotMovedByLaterTransforms"},
        Mistake{"clipped.pov", "-0.1666, 0, 1, 0", "0, 0, 1, 0", "polyCoefficientOrder"},
        Mistake{"superellipsoid.pov", "<2.2, 1.6>", "<1.6, 2.2>", "superellipsoidExponentsSwapped"},
        Mistake{"blob.pov", "threshold 0.5", "threshold 0.45", "blobThresholdOff"},
        Mistake{"blob.pov", "0.6, -1 }", "0.6, 0 }", "blobNegativeComponentIgnored"},
        Mistake{"lathe.pov", "quadratic_spline 5", "linear_spline 5", "latheQuadraticAsLinear"},
        Mistake{"lathe.pov", "cubic_spline 6", "quadratic_spline 6", "latheCubicAsQuadratic"},
        Mistake{"prism.pov", "<0.3, -0.3>, <0.3, 0.3>", "<0.38, -0.3>, <0.38, 0.3>",
                "prismHoleWider"},
        Mistake{"prism.pov", "conic_sweep cubic_spline", "cubic_spline", "prismConicSweepIgnored"},
        Mistake{"sor.pov", "<0.6, 0>, <0.3, 0.5>", "<0.6, 0>, <0.36, 0.5>", "sorRadiusOff"},
        Mistake{"polygon.pov", "<0.4, -0.3>, <0.3, 0.4>, <-0.4, 0.3>",
                "<-0.3, -0.4>, <-0.3, -0.4>, <-0.3, -0.4>", "polygonHoleFilled"},
        Mistake{"clipped_plane.pov", "0.4 inverse", "0.4", "planeClipInverseIgnored"},
        // 0.76 %, 1.68 %, 1.35 %, 1.44 % of the pixels
        Mistake{"isosurface.pov", "threshold 0.1", "threshold 0.13", "isosurfaceThresholdOff"},
        Mistake{"isosurface.pov", "    open\n", "\n", "isosurfaceOpenIgnored"},
        Mistake{"isosurface.pov", "sphere { 0, 0.75 }", "box { -0.75, 0.75 }",
                "isosurfaceSphereContainerAsBox"},
        Mistake{"isosurface.pov", "0.15, 0.6, 0.5, 0.5", "0.3, 0.6, 0.5, 0.5",
                "internalFunctionParameterOff"},
        Mistake{"height_field.pov", "cos(y * 5)", "cos((1 - y) * 5)", "heightFieldRowsFlipped"},
        Mistake{"height_field.pov", "water_level 0.35", "water_level 0", "waterLevelIgnored"},
        Mistake{"bicubic_patch.pov", "u_steps 3 v_steps 2", "u_steps 0 v_steps 0",
                "patchStepsIgnored"},
        Mistake{"bicubic_patch.pov", "<3, 0, 3>", "<3, 0.8, 3>", "patchCornerOff"},
        // 0.46 %, 2.36 % of the pixels
        Mistake{"julia.pov", "-0.83, -0.025", "-0.78, -0.025", "juliaParameterOff"},
        Mistake{"julia.pov", "quaternion cube", "quaternion sqr", "juliaCubeAsSqr"},
        Mistake{"sphere_sweep.pov", "b_spline 5", "cubic_spline 5", "sweepBSplineAsCubic"},
        Mistake{"sphere_sweep.pov", "<-0.9, -0.2, 0.3>, 0.3", "<-0.9, -0.2, 0.3>, 0.27",
                "sweepRadiusOff"},
        Mistake{"parametric.pov", "contained_by { sphere { <0.2, 0, 0>, 0.95 } }", "",
                "parametricContainerIgnored"},
        Mistake{"parametric.pov", "<0, 0>, <2 * pi, 2 * pi>", "<0, 0>, <1.9 * pi, 2 * pi>",
                "parametricRangeOff"},
        Mistake{"csg_touching.pov", "<-1, 0.5, -1>, <0, 2, 0>", "<-1, 0.6, -1>, <0, 2, 0>",
                "classifiedCutMoved"},
        Mistake{"ovus.pov", "ovus { 0.35, 0.55", "ovus { 0.55, 0.35", "ovusRadiiSwapped"},
        Mistake{"ovus.pov", "ovus { 1.0, 0.65 scale",
                "union { sphere { 0, 1 } sphere { <0, 1, 0>, 0.65 } scale", "ovusLemonLeftOut"},
        Mistake{"csg_infinite.pov", "rotate z * 30 translate", "rotate z * 27 translate",
                "planePyramidSlopeOff"},
        Mistake{"csg_infinite.pov", "scale <1, 0.45, 0.45> inverse", "scale <1, 0.5, 0.5> inverse",
                "quadricPipeInnerRadiusOff"},
        Mistake{"csg_infinite.pov", "-0.0625 }", "-0.08 }", "quadricHoleRadiusOff"},
        Mistake{"clipped_csg.pov", "<0.3, 1, 0>, 0.15", "<0.3, 1, 0>, 0.2", "unionClipPlaneOff"},
        Mistake{"clipped_csg.pov", "clipped_by { sphere { 0, 0.75 } }", "",
                "differenceClipIgnored"},
        Mistake{"clipped_csg.pov", "clipped_by { sphere { <0.6, 0.6, 0>, 0.4 inverse } }", "",
                "meshClipIgnored"}));

} // namespace
