// SPDX-License-Identifier: MIT
// quadric, cubic, quartic, poly and polynomial into scene::Polynomial (each coefficient in
// POV-Ray's term order), and clipped_by / bounded_by into the objects' own coordinates.
#include "TestScene.h"
#include "scene/Intersect.h"
#include "scene/PolynomialShape.h"

#include <gtest/gtest.h>

using namespace osgPov;
using sdltest::TestScene;

namespace
{

const scene::Polynomial& polynomialOf(const scene::Object& object)
{
    return std::get<scene::Polynomial>(object.shape);
}

/// The coefficient of x^i y^j z^k.
double term(const scene::Polynomial& p, int i, int j, int k)
{
    return p.coefficients[static_cast<std::size_t>(scene::polynomialTermIndex(p.order, i, j, k))];
}

} // namespace

TEST(PolynomialParse, EverySpellingGivesTheSameTerms)
{
    // The same surface four ways: x² + 2y² + 3z² + 4xy + 5xz + 6yz + 7x + 8y + 9z − 10.
    const TestScene t(
        "quadric { <1, 2, 3>, <4, 5, 6>, <7, 8, 9>, -10 }\n"
        "poly { 2, <1, 4, 5, 7, 2, 6, 8, 3, 9, -10> }\n"
        // No comma after the order, as objects/primitiv.pov writes it: not a comparison.
        "poly { 2 <1, 4, 5, 7, 2, 6, 8, 3, 9, -10> }\n"
        "polynomial { 2, xyz(2,0,0):1, xyz(0,2,0):2, xyz(0,0,2):3, xyz(1,1,0):4, xyz(1,0,1):5,\n"
        "  xyz(0,1,1):6, xyz(1,0,0):7, xyz(0,1,0):8, xyz(0,0,1):9, xyz(0,0,0):-10 }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    for (int n = 0; n < 4; ++n)
    {
        const scene::Polynomial& p = polynomialOf(t.object(n));
        ASSERT_EQ(p.order, 2);
        EXPECT_EQ(term(p, 2, 0, 0), 1.0) << n;
        EXPECT_EQ(term(p, 0, 2, 0), 2.0) << n;
        EXPECT_EQ(term(p, 0, 0, 2), 3.0) << n;
        EXPECT_EQ(term(p, 1, 1, 0), 4.0) << n;
        EXPECT_EQ(term(p, 1, 0, 1), 5.0) << n;
        EXPECT_EQ(term(p, 0, 1, 1), 6.0) << n;
        EXPECT_EQ(term(p, 1, 0, 0), 7.0) << n;
        EXPECT_EQ(term(p, 0, 1, 0), 8.0) << n;
        EXPECT_EQ(term(p, 0, 0, 1), 9.0) << n;
        EXPECT_EQ(term(p, 0, 0, 0), -10.0) << n;
    }
    EXPECT_EQ(std::string(scene::shapeKeyword(t.object(0).shape)), "quadric");
}

TEST(PolynomialParse, QuarticTermsAsShapesqIncWritesTheHelix)
{
    // shapesq.inc's Helix: −x z³/6 + x z + y z²/2 − y, with the commas left out where the
    // numbers run on to the next line, as hyptorus.pov writes them.
    // (a minus sign after a number without a comma subtracts, in POV-Ray as here).
    const TestScene t("quartic { < 0 0 0 0 0 0 0 0 0 0\n"
                      "  0 0 0 0 0 0, -0.1666 0 1 0\n"
                      "  0 0 0 0 0 0 0 0.5 0, -1\n"
                      "  0 0 0 0 0 > sturm }\n"
                      "cubic { <0,0,0,0,0,0,0,0,0,0, 0,0,0,0,0,0,0,1,0,-1> }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const scene::Polynomial& helix = polynomialOf(t.object(0));
    EXPECT_EQ(helix.order, 4);
    EXPECT_EQ(term(helix, 1, 0, 3), -0.1666);
    EXPECT_EQ(term(helix, 1, 0, 1), 1.0);
    EXPECT_EQ(term(helix, 0, 1, 2), 0.5);
    EXPECT_EQ(term(helix, 0, 1, 0), -1.0);
    const scene::Polynomial& cubic = polynomialOf(t.object(1));
    EXPECT_EQ(cubic.order, 3);
    EXPECT_EQ(term(cubic, 0, 0, 2), 1.0); // z² − 1
    EXPECT_EQ(term(cubic, 0, 0, 0), -1.0);
}

TEST(PolynomialParse, BadCoefficientsAreErrorsWithTheirPlace)
{
    TestScene("quartic { <1, 2, 3> }").expectFirstError("1:11", "quartic takes 35 coefficients");
    TestScene("cubic { <1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1> }")
        .expectFirstError("1:50", "cubic takes 20 coefficients");
    TestScene("poly { 1.5, <1> }").expectFirstError("1:8", "order must be a whole number");
    TestScene("poly { 40, <1> }").expectFirstError("1:8", "order must be a whole number");
    TestScene("polynomial { 3, xyz(2,2,0): 1 }").expectFirstError("1:17", "above the polynomial");
}

TEST(PolynomialParse, ClipsAreKeptInTheObjectsOwnCoordinates)
{
    // The transform before clipped_by does not move the clip, the one after does: the clip box
    // ends at world x = 10.5 + 2, and keeps the lower half of the sphere.
    const TestScene t(
        "sphere { 0, 1 translate 10*x clipped_by { box { <9.5, -1, -1>, <10.5, 0, 1> } }\n"
        "  translate 2*x }\n"
        "sphere { 0, 1 clipped_by { box { -0.5, 0.5 } } bounded_by { clipped_by } }\n"
        "sphere { 0, 1 bounded_by { sphere { 0, 2 } } clipped_by { bounded_by } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const scene::Object& moved = t.object(0);
    ASSERT_TRUE(moved.clippedBy);
    ASSERT_EQ(moved.clippedBy->size(), 1u);
    const glm::dvec3 corner =
        moved.transform.point(moved.clippedBy->front().transform.point(glm::dvec3(10.5, 0, 1)));
    EXPECT_NEAR(corner.x, 12.5, 1e-12);
    EXPECT_FALSE(moved.boundedBy);
    EXPECT_EQ(t.object(1).boundedBy, t.object(1).clippedBy);
    EXPECT_EQ(t.object(2).clippedBy, t.object(2).boundedBy);
    EXPECT_TRUE(scene::inside(moved, glm::dvec3(12.0, -0.5, 0.0)));
    EXPECT_FALSE(scene::inside(moved, glm::dvec3(12.0, 0.5, 0.0))); // in the sphere, not the clip
    TestScene("sphere { 0, 1 clipped_by { bounded_by } }")
        .expectFirstError("1:15", "needs a bounded_by written before it");
    TestScene("sphere { 0, 1 clipped_by { pigment { rgb 1 } } }")
        .expectFirstError("1:28", "an object was expected");
}

TEST(BlobParse, ComponentsInEverySyntaxInTheBlobsCoordinates)
{
    // A component written after the blob's translate is not moved by it (POV-Ray transforms
    // the components read so far).
    const TestScene t("blob { threshold 0.6\n"
                      "  sphere { <1, 0, 0>, 0.5, strength 2 scale 2 }\n"
                      "  cylinder { 0, y, 0.3, -1 pigment { rgb 1 } }\n"
                      "  translate x\n"
                      "  component 1.5, 0.8, <0, 0, 2>\n"
                      "  hierarchy off sturm\n"
                      "  pigment { rgb <1, 0, 0> } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const scene::Object& o = t.object(0);
    const auto& blob = std::get<scene::Blob>(o.shape);
    EXPECT_EQ(blob.threshold, 0.6);
    ASSERT_EQ(blob.components.size(), 3u);
    EXPECT_FALSE(blob.components[0].cylinder);
    EXPECT_EQ(blob.components[0].strength, 2.0);
    EXPECT_EQ(blob.components[0].transform.point(blob.components[0].a), glm::dvec3(2, 0, 0));
    EXPECT_TRUE(blob.components[1].cylinder);
    EXPECT_EQ(blob.components[1].b, glm::dvec3(0, 1, 0));
    EXPECT_EQ(blob.components[1].strength, -1.0);
    EXPECT_TRUE(blob.components[1].textured);
    const scene::Blob::Component& late = blob.components[2];
    EXPECT_EQ(late.radius, 0.8);
    EXPECT_EQ(o.transform.point(late.transform.point(late.a)), glm::dvec3(0, 0, 2));
    EXPECT_TRUE(o.textured);
    TestScene("blob { sphere { 0, 0, 1 } }").expectFirstError("1:20", "radius must be positive");
    TestScene("blob { sphere { 0, 1, 1 } box { 0, 1 } }").expectFirstError("1:27", "blob");
}

TEST(LatheParse, SplineTypesCountsAndPoints)
{
    const TestScene t("lathe { 3, <0, 0>, <1, 1>, <0.5, 2> }\n"
                      "lathe { bezier_spline 4, <0, 0> <1, 0> <1, 1> <0, 1> sturm }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const auto& linear = std::get<scene::Lathe>(t.object(0).shape);
    EXPECT_EQ(linear.spline, scene::SplineType::Linear);
    ASSERT_EQ(linear.points.size(), 3u);
    EXPECT_EQ(linear.points[2], glm::dvec2(0.5, 2));
    EXPECT_EQ(std::get<scene::Lathe>(t.object(1).shape).spline, scene::SplineType::Bezier);
    TestScene("lathe { cubic_spline 3, <0, 0>, <1, 1>, <0, 2> }")
        .expectFirstError("1:22", "cubic splines must have at least 4 points");
    TestScene("lathe { bezier_spline 5, 0, 0, 0, 0, 0 }")
        .expectFirstError("1:23", "four points per segment");
    TestScene("lathe { 2, <0, 0>, <-1, 1> }").expectFirstError("1:20", "incorrect point in lathe");
}

TEST(PrismParse, CurvesCloseAsPovRaySplitsThem)
{
    // Two linear squares (the second a hole), a quadratic curve steered by its first point, and
    // a linear one left open, which POV-Ray closes with a warning.
    const TestScene t("prism { -1, 1, 10, <-2, -2>, <2, -2>, <2, 2>, <-2, 2>, <-2, -2>,\n"
                      "  <-1, -1>, <1, -1>, <1, 1>, <-1, 1>, <-1, -1> }\n"
                      "prism { quadratic_spline conic_sweep 0, 1, 6, <0, 1>, <1, 0>, <0, -1>,\n"
                      "  <-1, 0>, <0, 1>, <1, 0> open }\n"
                      "prism { 0, 1, 3, <0, 0>, <1, 0>, <0, 1> }\n"
                      "prism { -0.5, 0.5, 4 <-1, -0.3>, <1, 0>, <-1, 0.3>, <-1, -0.3> }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    // atten2.pov's count without a comma before the first point.
    EXPECT_EQ(std::get<scene::Prism>(t.object(3).shape).points.size(), 4u);
    const auto& squares = std::get<scene::Prism>(t.object(0).shape);
    bool closed = false;
    const auto curves = scene::prismCurves(squares.spline, squares.points, closed);
    EXPECT_TRUE(closed);
    ASSERT_EQ(curves.size(), 2u);
    EXPECT_EQ(curves[0].size(), 4u);
    EXPECT_EQ(curves[1].size(), 4u);
    const auto& round = std::get<scene::Prism>(t.object(1).shape);
    EXPECT_TRUE(round.conic);
    EXPECT_TRUE(round.open);
    EXPECT_EQ(round.spline, scene::SplineType::Quadratic);
    const auto quadratic = scene::prismCurves(round.spline, round.points, closed);
    EXPECT_TRUE(closed);
    ASSERT_EQ(quadratic.size(), 1u);
    EXPECT_EQ(quadratic[0].size(), 4u);
    EXPECT_EQ(quadratic[0][0].at(0.0), glm::dvec2(1, 0)); // the first point only steers
    EXPECT_NE(t.diagnostics().find("5:1: warning: linear prism not closed"), std::string::npos)
        << t.diagnostics();
    const auto open = scene::prismCurves(scene::SplineType::Linear,
                                         std::get<scene::Prism>(t.object(2).shape).points, closed);
    ASSERT_EQ(open.size(), 1u);
    EXPECT_EQ(open[0].size(), 3u); // closed by a third side
    TestScene("prism { 0, 1, 2, <0, 0>, <1, 0> }").expectFirstError("1:15", "at least 3 points");
}

TEST(SorParse, PointsAndPovRaysChecks)
{
    const TestScene t("sor { 4, <0, 0>, <1, 0.5>, <0.5, 1>, <0, 2> open }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const auto& sor = std::get<scene::Sor>(t.object(0).shape);
    EXPECT_TRUE(sor.open);
    ASSERT_EQ(sor.points.size(), 4u);
    TestScene("sor { 3, <0, 0>, <1, 1>, <0, 2> }").expectFirstError("1:7", "at least four points");
    TestScene("sor { 4, <0, 0>, <1, 1>, <1, 0.5>, <0, 2> }")
        .expectFirstError("1:26", "incorrect point in surface of revolution");
    TestScene("sor { 4, <0, 0>, <-1, 1>, <1, 1.5>, <0, 2> }")
        .expectFirstError("1:18", "incorrect point in surface of revolution");
}

TEST(PolygonParse, LoopsCloseAndAnOpenLastLoopIsClosed)
{
    // A square with a square hole, then an open triangle (POV-Ray: "Polygon not closed.
    // Closing it.").
    const TestScene t("polygon { 10, <0, 0>, <4, 0>, <4, 4>, <0, 4>, <0, 0>,\n"
                      "  <1, 1>, <3, 1>, <3, 3>, <1, 3>, <1, 1> }\n"
                      "polygon { 3, <0, 0, 0>, <1, 0, 0>, <0, 0, 1> }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    scene::PolygonPlane plane;
    ASSERT_TRUE(scene::polygonPlane(std::get<scene::Polygon>(t.object(0).shape), plane));
    EXPECT_EQ(plane.loops.size(), 2u);
    EXPECT_FALSE(plane.closedByUs);
    EXPECT_NEAR(std::abs(plane.normal.z), 1.0, 1e-12);
    ASSERT_TRUE(scene::polygonPlane(std::get<scene::Polygon>(t.object(1).shape), plane));
    EXPECT_TRUE(plane.closedByUs);
    EXPECT_NE(t.diagnostics().find("3:1: warning: polygon not closed"), std::string::npos)
        << t.diagnostics();
    TestScene("polygon { 2, <0, 0>, <1, 0> }").expectFirstError("1:11", "at least three points");
}

TEST(IsosurfaceParse, ContainerThresholdOpenAndTheCompiledFunction)
{
    const TestScene t("#declare R = 0.75;\n"
                      "#declare F = function(a, b, c) { a*a + b*b + c*c }\n"
                      "isosurface { function { sqrt(F(x, y, z)) - R } threshold 0.1\n"
                      "  contained_by { sphere { <0, 1, 0>, -2 } } max_gradient 2.5\n"
                      "  accuracy 0.01 evaluate 1, 1.2, 0.95 max_trace 3 open }\n"
                      "#declare R = 9;\n"
                      "isosurface { function { y } all_intersections }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const auto& iso = std::get<scene::Isosurface>(t.object(0).shape);
    ASSERT_TRUE(iso.function);
    // R is read when the function is written, as POV-Ray reads it.
    EXPECT_DOUBLE_EQ(iso.function->at({0.0, 3.0, 4.0}), 5.0 - 0.75);
    EXPECT_DOUBLE_EQ(iso.threshold, 0.1);
    EXPECT_TRUE(iso.container.sphere);
    EXPECT_EQ(iso.container.center, glm::dvec3(0.0, 1.0, 0.0));
    EXPECT_DOUBLE_EQ(iso.container.radius, 2.0);
    EXPECT_DOUBLE_EQ(iso.maxGradient, 2.5);
    EXPECT_DOUBLE_EQ(iso.accuracy, 0.01);
    EXPECT_EQ(iso.maxTrace, 3);
    EXPECT_TRUE(iso.open);
    const auto& plain = std::get<scene::Isosurface>(t.object(1).shape);
    // POV-Ray's defaults: the box from -1 to 1, closed, threshold 0.
    EXPECT_FALSE(plain.container.sphere);
    EXPECT_EQ(plain.container.lo, glm::dvec3(-1.0));
    EXPECT_EQ(plain.container.hi, glm::dvec3(1.0));
    EXPECT_FALSE(plain.open);
    EXPECT_TRUE(plain.allIntersections);
    EXPECT_DOUBLE_EQ(plain.threshold, 0.0);
}

TEST(IsosurfaceParse, FunctionsNotCompiledYetLeaveItUnrenderedWithTheReason)
{
    const TestScene t("#declare F = function { pattern { cells } }\n"
                      "isosurface { function { F(x, y, z) } }\n"
                      "isosurface { function(a, b) { a + b } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const auto& cells = std::get<scene::Isosurface>(t.object(0).shape);
    EXPECT_FALSE(cells.function);
    EXPECT_NE(cells.unsupported.find("no typed form yet"), std::string::npos) << cells.unsupported;
    const auto& two = std::get<scene::Isosurface>(t.object(1).shape);
    EXPECT_FALSE(two.function);
    EXPECT_NE(two.unsupported.find("takes 2 parameters"), std::string::npos) << two.unsupported;
    TestScene("isosurface { function { x } contained_by { cone { 0, 1, y, 0 } } }")
        .expectFirstError("1:44", "contained_by takes a box or a sphere");
    TestScene("isosurface { sphere { 0, 1 } }").expectFirstError("1:14", "'function' expected");
    TestScene("isosurface { function { x } accuracy 0 }")
        .expectFirstError("1:29", "accuracy must be positive");
}

TEST(HeightFieldParse, ImagesFunctionsAndTheirModifiers)
{
    const TestScene t("height_field { png \"plasma2.png\" gamma 1.0 smooth water_level 0.25 }\n"
                      "height_field { \"plasma3.png\" hierarchy off }\n"
                      "height_field { function 4, 3 { x } smooth off }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const auto& png = std::get<scene::HeightField>(t.object(0).shape);
    ASSERT_TRUE(png.grid);
    EXPECT_EQ(png.grid->width, 100);
    EXPECT_EQ(png.grid->depth, 100);
    EXPECT_TRUE(png.smooth);
    EXPECT_DOUBLE_EQ(png.waterLevel, 0.25);
    // No kind written: the extension says PNG.
    EXPECT_TRUE(std::get<scene::HeightField>(t.object(1).shape).grid);
    const auto& f = std::get<scene::HeightField>(t.object(2).shape);
    ASSERT_TRUE(f.grid);
    EXPECT_FALSE(f.smooth);
    EXPECT_EQ(f.grid->width, 4);
    EXPECT_EQ(f.grid->depth, 3);
    // Sample (i, j) of the function is stored in row z = depth − 1 − j: x grows along a row.
    EXPECT_EQ(f.grid->at(0, 0), 0);
    EXPECT_EQ(f.grid->at(3, 2), 65535);
    EXPECT_EQ(f.grid->at(1, 1), static_cast<std::uint16_t>(65535.0 / 3.0));
}

TEST(HeightFieldParse, UnreadImagesAreUnrenderedAndMissingOnesAreErrors)
{
    const TestScene t("height_field { iff \"plasma2.png\" }\n"
                      "height_field { function 8, 8 { pattern { tiling 3 } } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const auto& iff = std::get<scene::HeightField>(t.object(0).shape);
    EXPECT_FALSE(iff.grid);
    EXPECT_NE(iff.unsupported.find("iff images"), std::string::npos) << iff.unsupported;
    // A file that is not of the kind named is an error where it is named.
    TestScene("height_field { tga \"plasma2.png\" }").expectFirstError("1:20", "is no Targa image");
    EXPECT_FALSE(std::get<scene::HeightField>(t.object(1).shape).grid);
    TestScene("height_field { png \"no_such_file.png\" }")
        .expectFirstError("1:20", "cannot find height field image");
    TestScene("height_field { function 1, 8 { x } }").expectFirstError("1:25", "size must be 2");
}

TEST(JuliaFractalParse, ParametersInAnyOrderAndPovRaysDefaultsAndChecks)
{
    const TestScene t("#declare J = julia_fractal { <-0.083, 0, -0.83, -0.025> max_iteration 8.7\n"
                      "  precision 15 quaternion cube slice <0, 0, 3, 4>, 0.5 translate x }\n"
                      "object { J }\n"
                      "julia_fractal { 0.5 hypercomplex pwr(2.5, -1) precision 0.2 max_iteration "
                      "-3 }\n"
                      "julia_fractal { <0.2, 0.1, 0.59, -0.2> hypercomplex atanh }\n"
                      "julia_fractal { <1, 0, 0, 0> }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const auto& a = std::get<scene::JuliaFractal>(t.object(0).shape);
    EXPECT_EQ(a.parameter, glm::dvec4(-0.083, 0.0, -0.83, -0.025));
    EXPECT_FALSE(a.hypercomplex);
    EXPECT_EQ(a.function, scene::JuliaFunction::Cube);
    EXPECT_EQ(a.maxIteration, 8); // POV-Ray floors it
    EXPECT_DOUBLE_EQ(a.step, 1.0 / 15.0);
    EXPECT_EQ(a.slice, glm::dvec4(0.0, 0.0, 0.6, 0.8)); // normalised
    EXPECT_DOUBLE_EQ(a.sliceDistance, 0.5);
    EXPECT_EQ(t.object(0).transform.matrix[3][0], 1.0);
    const auto& b = std::get<scene::JuliaFractal>(t.object(1).shape);
    EXPECT_EQ(b.parameter, glm::dvec4(0.5)); // a float is promoted
    EXPECT_TRUE(b.hypercomplex);
    EXPECT_EQ(b.function, scene::JuliaFunction::Pwr);
    EXPECT_EQ(b.exponent, glm::dvec2(2.5, -1.0));
    EXPECT_DOUBLE_EQ(b.step, 1.0); // precision below 1 is 1
    EXPECT_EQ(b.maxIteration, 1);
    EXPECT_EQ(std::get<scene::JuliaFractal>(t.object(2).shape).function,
              scene::JuliaFunction::Atanh);
    // POV-Ray's defaults: quaternion z², 20 iterations, precision 20, the slice w = 0.
    const auto& d = std::get<scene::JuliaFractal>(t.object(3).shape);
    EXPECT_FALSE(d.hypercomplex);
    EXPECT_EQ(d.function, scene::JuliaFunction::Sqr);
    EXPECT_EQ(d.maxIteration, 20);
    EXPECT_DOUBLE_EQ(d.step, 1.0 / 20.0);
    EXPECT_EQ(d.slice, glm::dvec4(0.0, 0.0, 0.0, 1.0));
    EXPECT_DOUBLE_EQ(d.sliceDistance, 0.0);
    // povray rejects these three.
    TestScene("julia_fractal { <1, 0, 0, 0> quaternion exp }")
        .expectFirstError("1:17", "quaternion only supports sqr and cube");
    TestScene("julia_fractal { <1, 0, 0, 0> slice <1, 0, 0, 0>, 0 }")
        .expectFirstError("1:36", "Slice t component is zero");
    TestScene("julia_fractal { <1, 0, 0, 0> slice 0, 0 }")
        .expectFirstError("1:36", "Slice vector is zero");
}

TEST(JuliaFractalParse, HugeIterationCountsAreBoundedWithAWarning)
{
    const TestScene t("julia_fractal { <0, 0, 0, 0> max_iteration 1e8 }\n"
                      "isosurface { function { x } max_trace 1e300 }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    EXPECT_EQ(std::get<scene::JuliaFractal>(t.object(0).shape).maxIteration, 1000);
    EXPECT_NE(t.diagnostics().find("1:44: warning: julia_fractal max_iteration 100000000 is "
                                   "drawn as 1000"),
              std::string::npos)
        << t.diagnostics();
    EXPECT_EQ(std::get<scene::Isosurface>(t.object(1).shape).maxTrace, 1);
}
