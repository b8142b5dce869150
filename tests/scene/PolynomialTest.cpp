// SPDX-License-Identifier: MIT
// The root finders of scene/Polynomial.h that the torus intersection relies on.
#include "scene/Polynomial.h"

#include <gtest/gtest.h>

using namespace osgPov;

TEST(Polynomial, QuadraticRootsAscendWithoutCancellation)
{
    double r[2] = {0, 0};
    ASSERT_EQ(scene::solveQuadratic(1, -3, 2, r), 2);
    EXPECT_DOUBLE_EQ(r[0], 1.0);
    EXPECT_DOUBLE_EQ(r[1], 2.0);
    // x² - 1e8 x + 1 = 0: the small root 1e-8 is lost by the textbook formula
    ASSERT_EQ(scene::solveQuadratic(1, -1e8, 1, r), 2);
    EXPECT_NEAR(r[0], 1e-8, 1e-22);
    EXPECT_EQ(scene::solveQuadratic(1, 0, 1, r), 0);
    ASSERT_EQ(scene::solveQuadratic(0, 2, -4, r), 1);
    EXPECT_DOUBLE_EQ(r[0], 2.0);
    EXPECT_EQ(scene::solveQuadratic(0, 0, 1, r), 0);
}

TEST(Polynomial, QuarticRootsInAnInterval)
{
    // (x + 3)(x + 1)(x - 0.5)(x - 2) = x⁴ + 1.5x³ - 6x² - 3.5x + 3
    const std::vector<double> c{3, -3.5, -6, 1.5, 1};
    const std::vector<double> all = scene::realRootsIn(c, -10, 10);
    ASSERT_EQ(all.size(), 4u);
    EXPECT_NEAR(all[0], -3.0, 1e-12);
    EXPECT_NEAR(all[1], -1.0, 1e-12);
    EXPECT_NEAR(all[2], 0.5, 1e-12);
    EXPECT_NEAR(all[3], 2.0, 1e-12);
    const std::vector<double> some = scene::realRootsIn(c, 0, 1);
    ASSERT_EQ(some.size(), 1u);
    EXPECT_NEAR(some[0], 0.5, 1e-12);
    // x⁴ + 1 has none
    EXPECT_TRUE(scene::realRootsIn({1, 0, 0, 0, 1}, -10, 10).empty());
    // two roots 1e-7 apart are both found, as well as their conditioning allows (the
    // polynomial is only ~1e-14 between them): (x - 1)(x - 1.0000001)(x² + 1)
    const double a = 1.0, b = 1.0000001;
    const std::vector<double> close{a * b, -(a + b), 1 + a * b, -(a + b), 1};
    const std::vector<double> pair = scene::realRootsIn(close, -5, 5);
    ASSERT_EQ(pair.size(), 2u);
    EXPECT_NEAR(pair[0], a, 1e-8);
    EXPECT_NEAR(pair[1], b, 1e-8);
    EXPECT_LT(pair[0], pair[1]);
}
