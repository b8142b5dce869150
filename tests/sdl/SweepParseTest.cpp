// SPDX-License-Identifier: MIT
// sphere_sweep and parametric into the scene model: their splines, spheres, functions of u and
// v, ranges and containers, and POV-Ray's parse errors for them.
#include "TestScene.h"
#include "scene/Intersect.h"
#include "scene/SphereSweep.h"

#include <gtest/gtest.h>

using namespace osgPov;
using sdltest::TestScene;

TEST(SphereSweepParse, SplinesSpheresAndTolerance)
{
    const TestScene t("sphere_sweep { linear_spline 3, <0, 0, 0>, 0.5, <1, 0, 0>, 0.25\n"
                      "  <2, 1, 0> 0.1 tolerance 0.01 }\n"
                      "sphere_sweep { b_spline 4, 0, 1, x, 1, y, 1, z, 1 }\n"
                      "sphere_sweep { cubic_spline 5, 0, 1, x, 1, y, 1, z, 1, 2*x, 2 }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const auto& linear = std::get<scene::SphereSweep>(t.object(0).shape);
    EXPECT_EQ(linear.spline, scene::SweepSpline::Linear);
    ASSERT_EQ(linear.spheres.size(), 3u);
    EXPECT_EQ(linear.spheres[2], glm::dvec4(2, 1, 0, 0.1)); // commas are optional, as in POV-Ray
    EXPECT_DOUBLE_EQ(linear.tolerance, 0.01);
    EXPECT_EQ(scene::sphereSweepSegments(linear).size(), 2u);
    const auto& b = std::get<scene::SphereSweep>(t.object(1).shape);
    EXPECT_EQ(b.spline, scene::SweepSpline::BSpline);
    EXPECT_EQ(scene::sphereSweepSegments(b).size(), 1u);
    const auto& cubic = std::get<scene::SphereSweep>(t.object(2).shape);
    EXPECT_EQ(cubic.spline, scene::SweepSpline::CubicSpline);
    EXPECT_EQ(scene::sphereSweepSegments(cubic).size(), 2u);
    EXPECT_TRUE(t.sink.diagnostics().empty()) << t.diagnostics();
}

TEST(SphereSweepParse, ErrorsAsPovRayGivesThem)
{
    // povray: "Invalid type of interpolation." and "Too few modeling spheres".
    TestScene("sphere_sweep { 2, 0, 1, x, 1 }")
        .expectFirstError("1:16", "needs linear_spline, b_spline or cubic_spline");
    TestScene("sphere_sweep { linear_spline 1, 0, 1 }")
        .expectFirstError("1:30", "at least 2 spheres");
    TestScene("sphere_sweep { b_spline 3, 0, 1, x, 1, y, 1 }")
        .expectFirstError("1:25", "at least 4 spheres");
}

TEST(SphereSweepShape, CatmullRomPassesThroughTheInnerSpheresAndBSplineNearThem)
{
    scene::SphereSweep sweep;
    sweep.spline = scene::SweepSpline::CubicSpline;
    sweep.spheres = {{0, 0, 0, 1}, {1, 0, 0, 0.5}, {2, 1, 0, 0.25}, {3, 0, 0, 1}};
    const std::vector<scene::SweepSegment> segments = scene::sphereSweepSegments(sweep);
    ASSERT_EQ(segments.size(), 1u);
    EXPECT_EQ(segments[0].at(0.0), sweep.spheres[1]);
    EXPECT_EQ(segments[0].at(1.0), sweep.spheres[2]);
    // Its tangent at the start is half the chord from the first sphere to the third.
    EXPECT_EQ(segments[0].derivative(0.0), 0.5 * (sweep.spheres[2] - sweep.spheres[0]));
    sweep.spline = scene::SweepSpline::BSpline;
    const glm::dvec4 start = scene::sphereSweepSegments(sweep)[0].at(0.0);
    const glm::dvec4 expected =
        (sweep.spheres[0] + 4.0 * sweep.spheres[1] + sweep.spheres[2]) / 6.0;
    EXPECT_NEAR(glm::length(start - expected), 0.0, 1e-15);
}

TEST(SphereSweepShape, InsideIsInsideSomeSphereOfTheSweep)
{
    scene::SphereSweep sweep;
    sweep.spheres = {{0, 0, 0, 1}, {4, 0, 0, 0.5}};
    // Inside the cone between the spheres (radius 0.75 at x = 2), outside just beyond it.
    EXPECT_TRUE(scene::insideSphereSweep(sweep, {2, 0.74, 0}));
    EXPECT_FALSE(scene::insideSphereSweep(sweep, {2, 0.78, 0}));
    EXPECT_TRUE(scene::insideSphereSweep(sweep, {-0.99, 0, 0}));
    EXPECT_FALSE(scene::insideSphereSweep(sweep, {4.51, 0, 0}));
    scene::Object object;
    object.shape = sweep;
    const scene::Bounds bounds = scene::worldBounds(object);
    EXPECT_NEAR(bounds.min.x, -1.0, 1e-12);
    EXPECT_NEAR(bounds.max.x, 4.5, 1e-12);
    EXPECT_NEAR(bounds.max.y, 1.0, 1e-12);
}

TEST(ParametricParse, FunctionsOfUAndVRangeAndContainer)
{
    const TestScene t(
        "#declare R = 2;\n"
        "parametric { function { R * u }, function { v * v }, function { u + v }\n"
        "  <0, -1>, <1, 2> contained_by { sphere { <0, 1, 0>, 3 } }\n"
        "  max_gradient 2 accuracy 0.005 precompute 15 x, y, z }\n"
        "parametric { function { u } function { v } function { 0 } <0, 0>, <1, 1> }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const auto& p = std::get<scene::Parametric>(t.object(0).shape);
    ASSERT_TRUE(p.unsupported.empty()) << p.unsupported;
    EXPECT_EQ(p.at(0.5, 3.0), glm::dvec3(1.0, 9.0, 3.5));
    EXPECT_EQ(p.uvMin, glm::dvec2(0.0, -1.0));
    EXPECT_EQ(p.uvMax, glm::dvec2(1.0, 2.0));
    EXPECT_TRUE(p.container.sphere);
    EXPECT_EQ(p.container.center, glm::dvec3(0.0, 1.0, 0.0));
    EXPECT_DOUBLE_EQ(p.container.radius, 3.0);
    EXPECT_DOUBLE_EQ(p.maxGradient, 2.0);
    EXPECT_DOUBLE_EQ(p.accuracy, 0.005);
    // POV-Ray's default container: the box from -1 to 1.
    const auto& plain = std::get<scene::Parametric>(t.object(1).shape);
    EXPECT_FALSE(plain.container.sphere);
    EXPECT_EQ(plain.container.lo, glm::dvec3(-1.0));
    EXPECT_EQ(plain.container.hi, glm::dvec3(1.0));
    EXPECT_TRUE(plain.container.contains({1.0, -1.0, 0.5}));
    EXPECT_FALSE(plain.container.contains({1.01, 0.0, 0.0}));
    TestScene("parametric { function { u }, sphere { 0, 1 } }")
        .expectFirstError("1:30", "'function' expected for the parametric's y");
    TestScene("parametric { function { u } function { v } function { 0 } 0, 1 accuracy -1 }")
        .expectFirstError("1:64", "accuracy must be positive");
}
