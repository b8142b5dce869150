// SPDX-License-Identifier: MIT
// The algebra of polynomial shapes: term order, values, gradients and the polynomial along a ray.
#include "scene/PolynomialShape.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace osgPov::scene;

namespace
{

/// A polynomial of `order` with made-up, all different coefficients.
Polynomial sample(int order)
{
    Polynomial p;
    p.order = order;
    const int n = polynomialTermCount(order);
    for (int i = 0; i < n; ++i)
    {
        p.coefficients.push_back(std::sin(1.0 + 0.7 * i));
    }
    return p;
}

double slowEvaluate(const Polynomial& p, const glm::dvec3& x)
{
    double sum = 0.0;
    const auto terms = polynomialTerms(p.order);
    for (std::size_t c = 0; c < terms.size(); ++c)
    {
        sum += p.coefficients[c] * std::pow(x.x, terms[c][0]) * std::pow(x.y, terms[c][1]) *
               std::pow(x.z, terms[c][2]);
    }
    return sum;
}

} // namespace

TEST(PolynomialShape, TermOrderIsPovRays)
{
    // POV-Ray's manual: poly 2 is x², xy, xz, x, y², yz, y, z², z, 1.
    const std::vector<std::array<int, 3>> expected = {{2, 0, 0}, {1, 1, 0}, {1, 0, 1}, {1, 0, 0},
                                                      {0, 2, 0}, {0, 1, 1}, {0, 1, 0}, {0, 0, 2},
                                                      {0, 0, 1}, {0, 0, 0}};
    EXPECT_EQ(polynomialTerms(2), expected);
    for (int order = 2; order <= 7; ++order)
    {
        const auto terms = polynomialTerms(order);
        ASSERT_EQ(static_cast<int>(terms.size()), polynomialTermCount(order));
        for (std::size_t c = 0; c < terms.size(); ++c)
        {
            EXPECT_EQ(polynomialTermIndex(order, terms[c][0], terms[c][1], terms[c][2]),
                      static_cast<int>(c));
        }
    }
    EXPECT_EQ(polynomialTermCount(4), 35);
    EXPECT_EQ(polynomialTermIndex(4, 3, 1, 1), -1);
    EXPECT_EQ(polynomialTermIndex(4, -1, 0, 0), -1);
}

TEST(PolynomialShape, GradientAndRayAgreeWithTheValue)
{
    for (int order = 2; order <= 6; ++order)
    {
        const Polynomial p = sample(order);
        const glm::dvec3 x(0.3, -0.7, 1.1);
        EXPECT_NEAR(evaluate(p, x), slowEvaluate(p, x), 1e-12);
        const double h = 1e-6;
        const glm::dvec3 g = gradient(p, x);
        for (int a = 0; a < 3; ++a)
        {
            glm::dvec3 d(0.0);
            d[a] = h;
            EXPECT_NEAR(g[a], (evaluate(p, x + d) - evaluate(p, x - d)) / (2.0 * h), 1e-6);
        }
        const glm::dvec3 origin(-0.4, 0.2, 0.9);
        const glm::dvec3 direction(0.6, -0.3, 0.5);
        const std::vector<double> c = alongRay(p, origin, direction);
        ASSERT_EQ(static_cast<int>(c.size()), order + 1);
        for (double t : {-1.5, 0.0, 0.8, 2.0})
        {
            double value = 0.0;
            for (std::size_t e = c.size(); e-- > 0;)
            {
                value = value * t + c[e];
            }
            EXPECT_NEAR(value, evaluate(p, origin + t * direction), 1e-9) << order << " " << t;
        }
    }
}
