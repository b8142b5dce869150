// SPDX-License-Identifier: MIT
// POV-Ray's area light grid and its hierarchical weights (pov-model.md §4.7, each row there
// measured with povray by blocking single samples).
#include <osgShadowExt/ShadowLight>

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

using namespace osgShadowExt;

namespace
{

void expectWeights(int n, const std::vector<double>& expected)
{
    const std::vector<double> w = areaLightWeights(n);
    ASSERT_EQ(w.size(), expected.size()) << "n = " << n;
    for (std::size_t i = 0; i < w.size(); ++i)
    {
        EXPECT_DOUBLE_EQ(w[i], expected[i]) << "n = " << n << ", sample " << i;
    }
}

} // namespace

TEST(AreaSamples, WeightsOfPovRaysSubdivision)
{
    expectWeights(1, {1.0});
    expectWeights(2, {0.5, 0.5});
    expectWeights(3, {0.25, 0.5, 0.25});
    expectWeights(4, {0.25, 0.25, 0.25, 0.25});
    expectWeights(5, {0.125, 0.25, 0.25, 0.25, 0.125});
    expectWeights(6, {0.125, 0.25, 0.125, 0.125, 0.25, 0.125});
    expectWeights(7, {0.125, 0.125, 0.125, 0.25, 0.125, 0.125, 0.125});
    expectWeights(9, {0.0625, 0.125, 0.125, 0.125, 0.125, 0.125, 0.125, 0.125, 0.0625});
    for (int n = 1; n <= 40; ++n)
    {
        const std::vector<double> w = areaLightWeights(n);
        EXPECT_NEAR(std::accumulate(w.begin(), w.end(), 0.0), 1.0, 1e-12) << n;
    }
}

TEST(AreaSamples, GridSpansTheAxesCornersIncluded)
{
    const auto s = areaLightSamples({4, 0, 0}, {0, 0, 2}, 3, 2, false);
    ASSERT_EQ(s.size(), 6u);
    EXPECT_DOUBLE_EQ(s[0].x(), -2.0);
    EXPECT_DOUBLE_EQ(s[0].z(), -1.0);
    EXPECT_DOUBLE_EQ(s[1].x(), 0.0);
    EXPECT_DOUBLE_EQ(s[2].x(), 2.0);
    EXPECT_DOUBLE_EQ(s[5].z(), 1.0);
    // The 2-D weight is the product of the 1-D ones: the centre of a 3×2 row is 1/2 · 1/2.
    EXPECT_DOUBLE_EQ(s[1].w(), 0.25);
    EXPECT_DOUBLE_EQ(s[0].w(), 0.125);
}

TEST(AreaSamples, CircularMapsSquaresOntoCircles)
{
    const auto s = areaLightSamples({2, 0, 0}, {0, 2, 0}, 5, 5, true);
    ASSERT_EQ(s.size(), 25u);
    // The corner (u', v') = (−0.499, −0.499) moves onto the circle of radius 0.499.
    const double r = std::hypot(s[0].x(), s[0].y()) / 2.0;
    EXPECT_NEAR(r, 0.499, 1e-9);
    // An edge midpoint (0.001, −0.499) moves onto the same circle, nearly in place.
    const double scale = 0.499 / std::hypot(0.001, 0.499);
    EXPECT_NEAR(s[2].x(), 2.0 * 0.001 * scale, 1e-12);
    EXPECT_NEAR(s[2].y(), 2.0 * -0.499 * scale, 1e-12);
}

TEST(AreaSamples, LargeGridsShrinkToTheBudget)
{
    ShadowLight light;
    light.axis1 = {4, 0, 0};
    light.axis2 = {0, 0, 4};
    light.size1 = 10;
    light.size2 = 5;
    EXPECT_EQ(shadowSamples(light, 100).size(), 50u);
    const auto coarse = shadowSamples(light, 16);
    ASSERT_LE(coarse.size(), 16u);
    EXPECT_GE(coarse.size(), 12u);
    // The coarse grid spans the same area.
    EXPECT_DOUBLE_EQ(coarse.front().x(), -2.0);
    double total = 0.0;
    for (const osg::Vec4d& s : coarse)
    {
        total += s.w();
    }
    EXPECT_NEAR(total, 1.0, 1e-12);
    EXPECT_EQ(shadowSamples(ShadowLight{}, 64).size(), 1u);
}

TEST(AreaSamples, OrientFacesTheGivenDirectionWithBothAxesAsLongAsTheFirst)
{
    osg::Vec3d a1;
    osg::Vec3d a2;
    orientedAxes({1, -1, 0}, 3.0, a1, a2);
    EXPECT_NEAR(a1.length(), 3.0, 1e-12);
    EXPECT_NEAR(a2.length(), 3.0, 1e-12);
    EXPECT_NEAR(a1 * osg::Vec3d(1, -1, 0), 0.0, 1e-12);
    EXPECT_NEAR(a2 * osg::Vec3d(1, -1, 0), 0.0, 1e-12);
    EXPECT_NEAR(a1 * a2, 0.0, 1e-12);
    // Along ±z, POV-Ray crosses with y instead of z.
    orientedAxes({0, 0, -2}, 1.0, a1, a2);
    EXPECT_NEAR(a1.length(), 1.0, 1e-12);
    EXPECT_NEAR(a1.z(), 0.0, 1e-12);
    EXPECT_NEAR(a2.z(), 0.0, 1e-12);
}
