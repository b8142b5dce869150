// SPDX-License-Identifier: MIT
// POV-Ray's transform conventions as scene/Math.h implements them (pov-model.md §6).
#include "scene/Math.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace osgPov;

namespace
{

constexpr double eps = 1e-12;

void expectVecNear(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance = eps)
{
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

void expectMatNear(const glm::dmat4& actual, const glm::dmat4& expected, double tolerance = eps)
{
    for (int c = 0; c < 4; ++c)
    {
        for (int r = 0; r < 4; ++r)
        {
            EXPECT_NEAR(actual[c][r], expected[c][r], tolerance) << "column " << c << " row " << r;
        }
    }
}

/// `translate a rotate b scale c` with a non-uniform scale and a shear matrix: nothing in it is
/// orthogonal, so inverse and normal mistakes show.
scene::Transform mixedTransform()
{
    scene::Transform t = scene::translation({1, -2, 3});
    t.append(scene::rotation({30, -45, 60}));
    t.append(scene::scaling({2, 0.5, 3}));
    t.append(scene::povMatrix({1, 0.5, 0, 0, 1, 0.25, 0.3, 0, 1, -1, 2, 0.5}));
    return t;
}

} // namespace

TEST(Transform, DefaultIsIdentity)
{
    const scene::Transform t;
    EXPECT_TRUE(t.isIdentity());
    expectVecNear(t.point({1, 2, 3}), {1, 2, 3});
    EXPECT_FALSE(scene::translation({0, 1, 0}).isIdentity());
}

TEST(Transform, RotateYAxisNinetyAboutXGivesZ)
{
    // pov-model.md §6: OSG's rotate(90°, X_AXIS) gives the same numbers, <0,0,1>.
    expectVecNear(scene::rotation({90, 0, 0}).point({0, 1, 0}), {0, 0, 1});
}

TEST(Transform, RotationFormulasPerAxis)
{
    const double a = glm::radians(25.0);
    const double c = std::cos(a);
    const double s = std::sin(a);
    const glm::dvec3 p{0.3, -1.2, 2.5};
    // X: y' = y cos − z sin, z' = y sin + z cos
    expectVecNear(scene::rotation({25, 0, 0}).point(p),
                  {p.x, p.y * c - p.z * s, p.y * s + p.z * c});
    // Y: x' = x cos + z sin, z' = −x sin + z cos
    expectVecNear(scene::rotation({0, 25, 0}).point(p),
                  {p.x * c + p.z * s, p.y, -p.x * s + p.z * c});
    // Z: x' = x cos − y sin, y' = x sin + y cos
    expectVecNear(scene::rotation({0, 0, 25}).point(p),
                  {p.x * c - p.y * s, p.x * s + p.y * c, p.z});
}

TEST(Transform, AppliesInTheOrderWritten)
{
    // `<1,0,0> scale 2 translate y` → <2,1,0>
    scene::Transform scaleThenTranslate = scene::scaling({2, 2, 2});
    scaleThenTranslate.append(scene::translation({0, 1, 0}));
    expectVecNear(scaleThenTranslate.point({1, 0, 0}), {2, 1, 0});

    // `<1,0,0> translate y scale 2` → <2,2,0>
    scene::Transform translateThenScale = scene::translation({0, 1, 0});
    translateThenScale.append(scene::scaling({2, 2, 2}));
    expectVecNear(translateThenScale.point({1, 0, 0}), {2, 2, 0});
}

TEST(Transform, RotateVectorAppliesXThenYThenZ)
{
    // `<0,2,0> rotate <90,90,0>` → <2,0,0> (verified with povray)
    expectVecNear(scene::rotation({90, 90, 0}).point({0, 2, 0}), {2, 0, 0});

    // The same as two statements, x first.
    scene::Transform xThenY = scene::rotation({90, 0, 0});
    xThenY.append(scene::rotation({0, 90, 0}));
    expectVecNear(xThenY.point({0, 2, 0}), {2, 0, 0});

    // `<0,2,0> rotate y*90 rotate x*90` → <0,0,2>: the other order gives another point.
    scene::Transform yThenX = scene::rotation({0, 90, 0});
    yThenX.append(scene::rotation({90, 0, 0}));
    expectVecNear(yThenX.point({0, 2, 0}), {0, 0, 2});

    // A three-axis rotation equals its three single-axis rotations in x, y, z order.
    scene::Transform chained = scene::rotation({10, 0, 0});
    chained.append(scene::rotation({0, 20, 0}));
    chained.append(scene::rotation({0, 0, 30}));
    expectMatNear(scene::rotation({10, 20, 30}).matrix, chained.matrix);
}

TEST(Transform, RotateZNinetyIsCounterClockwiseOnScreen)
{
    // `<2,0,0> rotate z*90` → <0,2,0>
    expectVecNear(scene::rotation({0, 0, 90}).point({2, 0, 0}), {0, 2, 0});
    // `<0,0,2> rotate y*90` → <2,0,0>
    expectVecNear(scene::rotation({0, 90, 0}).point({0, 0, 2}), {2, 0, 0});
}

TEST(Transform, PovMatrixRowsMapAsRowVectors)
{
    bool invertible = false;
    const scene::Transform shear =
        scene::povMatrix({1, 1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, &invertible);
    EXPECT_TRUE(invertible);
    expectVecNear(shear.point({1, 0, 0}), {1, 1, 0});
    expectVecNear(shear.point({0, 1, 0}), {0, 1, 0});

    // x' = a·x + d·y + g·z + j, y' = b·x + e·y + h·z + k, z' = c·x + f·y + i·z + l
    const std::array<double, 12> m{2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37};
    const glm::dvec3 p{0.5, -1.5, 2.0};
    const scene::Transform t = scene::povMatrix(m, &invertible);
    EXPECT_TRUE(invertible);
    expectVecNear(t.point(p),
                  {m[0] * p.x + m[3] * p.y + m[6] * p.z + m[9],
                   m[1] * p.x + m[4] * p.y + m[7] * p.z + m[10],
                   m[2] * p.x + m[5] * p.y + m[8] * p.z + m[11]},
                  1e-9);
    // Directions ignore the translation row.
    expectVecNear(t.direction({1, 0, 0}), {m[0], m[1], m[2]});
}

TEST(Transform, SingularPovMatrixIsReported)
{
    bool invertible = true;
    // The third row is the sum of the first two: rank 2.
    const scene::Transform t = scene::povMatrix({1, 2, 3, 4, 5, 6, 5, 7, 9, 1, 1, 1}, &invertible);
    EXPECT_FALSE(invertible);
    expectMatNear(t.inverse, glm::dmat4(1.0), 0.0);

    invertible = true;
    scene::povMatrix({0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 2, 3}, &invertible);
    EXPECT_FALSE(invertible);

    // Without the flag pointer the call must still be safe.
    const scene::Transform unflagged = scene::povMatrix({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
    expectMatNear(unflagged.inverse, glm::dmat4(1.0), 0.0);
}

TEST(Transform, ScaleByZeroComponentBecomesOne)
{
    const scene::Transform t = scene::scaling({0, 2, 3});
    expectVecNear(t.point({1, 1, 1}), {1, 2, 3});
    expectVecNear(t.inverse * glm::dvec4(1, 2, 3, 1), {1, 1, 1});

    const scene::Transform all = scene::scaling({0, 0, 0});
    EXPECT_TRUE(all.isIdentity());
}

TEST(Transform, InverseUndoesEveryKind)
{
    const scene::Transform kinds[] = {
        scene::translation({1, -2, 3}),
        scene::scaling({2, -0.5, 4}),
        scene::rotation({12, 34, 56}),
        scene::povMatrix({1, 0.5, 0, 0, 1, 0.25, 0.3, 0, 1, -1, 2, 0.5}),
        mixedTransform(),
    };
    for (const scene::Transform& t : kinds)
    {
        expectMatNear(t.matrix * t.inverse, glm::dmat4(1.0), 1e-12);
        expectMatNear(t.inverse * t.matrix, glm::dmat4(1.0), 1e-12);
    }
}

TEST(Transform, AppendKeepsInverseConsistent)
{
    const scene::Transform t = mixedTransform();
    const glm::dvec3 p{0.7, -0.2, 1.9};
    const glm::dvec3 world = t.point(p);
    expectVecNear(glm::dvec3(t.inverse * glm::dvec4(world, 1.0)), p, 1e-12);
}

TEST(Transform, NormalStaysPerpendicularToTransformedSurface)
{
    const scene::Transform t = mixedTransform();
    // A surface through the origin with normal n, spanned by the tangents a and b.
    const glm::dvec3 n = glm::normalize(glm::dvec3(1, 2, -0.5));
    const glm::dvec3 a = glm::normalize(glm::cross(n, glm::dvec3(0, 0, 1)));
    const glm::dvec3 b = glm::cross(n, a);
    const glm::dvec3 tn = t.normal(n);
    EXPECT_NEAR(glm::dot(tn, t.direction(a)), 0.0, 1e-12);
    EXPECT_NEAR(glm::dot(tn, t.direction(b)), 0.0, 1e-12);
    // The normal still points to the same side: n·n > 0 maps to tn·T(n) > 0.
    EXPECT_GT(glm::dot(tn, t.direction(n)), 0.0);
    // A non-uniform scale changes a normal differently from a direction.
    const scene::Transform s = scene::scaling({1, 4, 1});
    const glm::dvec3 diagonal{1, 1, 0};
    expectVecNear(s.direction(diagonal), {1, 4, 0});
    expectVecNear(s.normal(diagonal), {1, 0.25, 0});
}

TEST(Transform, DirectionIgnoresTranslation)
{
    scene::Transform t = scene::translation({5, 6, 7});
    t.append(scene::scaling({2, 2, 2}));
    expectVecNear(t.direction({1, 0, 0}), {2, 0, 0});
    expectVecNear(t.normal({1, 0, 0}), {0.5, 0, 0});
    expectVecNear(t.point({0, 0, 0}), {10, 12, 14});
}
