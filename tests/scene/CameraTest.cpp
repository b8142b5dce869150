// SPDX-License-Identifier: MIT
// resolveCamera(): POV-Ray's camera vector set-up (pov-model.md §2.4, §7.1).
#include "scene/Camera.h"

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

} // namespace

TEST(Camera, DefaultCameraVectors)
{
    bool skyParallel = true;
    const scene::CameraRays rays = scene::resolveCamera(scene::Camera{}, &skyParallel);
    EXPECT_FALSE(skyParallel);
    EXPECT_EQ(rays.type, scene::Camera::Type::Perspective);
    expectVecNear(rays.location, {0, 0, 0});
    expectVecNear(rays.direction, {0, 0, 1});
    expectVecNear(rays.right, {1.33, 0, 0});
    expectVecNear(rays.up, {0, 1, 0});
    // pov-model.md §2.4: the default horizontal FOV is 2·atan(0.665) = 67.25°, the vertical
    // 2·atan(0.5) = 53.13°, because the stored angle 90 is not applied.
    const double hfov =
        2.0 * std::atan(glm::length(rays.right) / (2.0 * glm::length(rays.direction)));
    const double vfov = 2.0 * std::atan(glm::length(rays.up) / (2.0 * glm::length(rays.direction)));
    EXPECT_NEAR(glm::degrees(hfov), 67.25, 0.01);
    EXPECT_NEAR(glm::degrees(vfov), 53.13, 0.01);
}

TEST(Camera, AngleSetsDirectionLengthFromRight)
{
    for (const double angle : {30.0, 60.0, 90.0, 120.0, 170.0})
    {
        scene::Camera c;
        c.angle = angle;
        c.direction = {0, 0, 7}; // only the direction's orientation is kept
        const scene::CameraRays rays = scene::resolveCamera(c);
        const double expected = 1.33 / (2.0 * std::tan(glm::radians(angle) / 2.0));
        EXPECT_NEAR(glm::length(rays.direction), expected, 1e-12) << "angle " << angle;
        expectVecNear(glm::normalize(rays.direction), {0, 0, 1});
        expectVecNear(rays.right, {1.33, 0, 0});
        expectVecNear(rays.up, {0, 1, 0});
    }
    // With a wider right vector the same angle gives a longer direction.
    scene::Camera wide;
    wide.angle = 60.0;
    wide.right = {16.0 / 9.0, 0, 0};
    EXPECT_NEAR(glm::length(scene::resolveCamera(wide).direction),
                (16.0 / 9.0) / (2.0 * std::tan(glm::radians(30.0))), 1e-12);
}

TEST(Camera, LookAtBuildsOrthogonalBasisFromSky)
{
    scene::Camera c;
    c.location = {1, 2, -5};
    c.lookAt = glm::dvec3(0.3, 0.5, 0);
    c.right = {1.6, 0, 0};
    c.up = {0, 1.2, 0};
    c.direction = {0, 0, 1.5};
    bool skyParallel = true;
    const scene::CameraRays rays = scene::resolveCamera(c, &skyParallel);
    EXPECT_FALSE(skyParallel);

    const glm::dvec3 d = glm::normalize(*c.lookAt - c.location);
    const glm::dvec3 r = glm::normalize(glm::cross(c.sky, d));
    const glm::dvec3 u = glm::cross(d, r);
    expectVecNear(rays.direction, d * 1.5);
    expectVecNear(rays.right, r * 1.6);
    expectVecNear(rays.up, u * 1.2);
    expectVecNear(rays.location, c.location);

    EXPECT_NEAR(glm::dot(rays.direction, rays.right), 0.0, eps);
    EXPECT_NEAR(glm::dot(rays.direction, rays.up), 0.0, eps);
    EXPECT_NEAR(glm::dot(rays.right, rays.up), 0.0, eps);
    // Left-handed: R × U points along D.
    EXPECT_GT(glm::dot(glm::cross(rays.right, rays.up), rays.direction), 0.0);
    // The image centre looks at the target.
    const glm::dvec3 toTarget = *c.lookAt - c.location;
    expectVecNear(glm::normalize(rays.direction), glm::normalize(toTarget));
}

TEST(Camera, LookAtUsesTiltedSky)
{
    scene::Camera c;
    c.location = {0, 0, -4};
    c.lookAt = glm::dvec3(0, 0, 0);
    c.sky = {1, 1, 0}; // rolled 45° to the left
    const scene::CameraRays rays = scene::resolveCamera(c);
    const glm::dvec3 d{0, 0, 1};
    const glm::dvec3 r = glm::normalize(glm::cross(c.sky, d));
    expectVecNear(rays.right, r * 1.33);
    expectVecNear(rays.up, glm::cross(d, r));
    EXPECT_NEAR(rays.up.x, std::sqrt(0.5), eps);
    EXPECT_NEAR(rays.up.y, std::sqrt(0.5), eps);
}

TEST(Camera, NegativeRightGivesMirroredCamera)
{
    scene::Camera c;
    c.location = {2, 1, -3};
    c.lookAt = glm::dvec3(0, 0, 1);
    c.right = {-1.33, 0, 0};
    const scene::CameraRays rays = scene::resolveCamera(c);
    const glm::dvec3 d = glm::normalize(*c.lookAt - c.location);
    const glm::dvec3 r = glm::normalize(glm::cross(c.sky, d));
    expectVecNear(rays.right, -1.33 * r);
    expectVecNear(rays.up, glm::cross(d, r));
    // Right-handed now: R × U points away from D.
    EXPECT_LT(glm::dot(glm::cross(rays.right, rays.up), rays.direction), 0.0);

    // The same camera with the default right is the unmirrored one.
    c.right = {1.33, 0, 0};
    expectVecNear(scene::resolveCamera(c).right, 1.33 * r);
}

TEST(Camera, MirroredWithoutLookAtKeepsRight)
{
    scene::Camera c;
    c.right = {-1.33, 0, 0};
    const scene::CameraRays rays = scene::resolveCamera(c);
    expectVecNear(rays.right, {-1.33, 0, 0});
    expectVecNear(rays.direction, {0, 0, 1});
}

TEST(Camera, SkyParallelToDirectionSetsFlagAndKeepsRight)
{
    scene::Camera c;
    c.location = {0, 0, 0};
    c.lookAt = glm::dvec3(0, 5, 0); // looking straight up, sky is <0,1,0>
    c.right = {1.5, 0, 0};
    c.direction = {0, 0, 2};
    bool skyParallel = false;
    const scene::CameraRays rays = scene::resolveCamera(c, &skyParallel);
    EXPECT_TRUE(skyParallel);
    expectVecNear(rays.right, {1.5, 0, 0});
    // The direction still turns to the target and keeps its length; up is made square to both.
    expectVecNear(rays.direction, {0, 2, 0});
    expectVecNear(rays.up, {0, 0, -1});

    // The handedness of the vectors as written still decides right's sign: an up written along
    // the direction (so no handedness) flips it, as povray's image shows (mirrored left to right).
    scene::Camera down = c;
    down.lookAt = glm::dvec3(0, -10, 0);
    down.up = {0, 0, 3};
    const scene::CameraRays flipped = scene::resolveCamera(down);
    expectVecNear(flipped.right, {-1.5, 0, 0});
    expectVecNear(flipped.up, {0, 0, 3});

    // Anti-parallel counts too.
    c.lookAt = glm::dvec3(0, -3, 0);
    skyParallel = false;
    scene::resolveCamera(c, &skyParallel);
    EXPECT_TRUE(skyParallel);

    // Works without the flag pointer.
    expectVecNear(scene::resolveCamera(c).right, {1.5, 0, 0});
}

TEST(Camera, OrthographicDefaultsRescaleToLookAtDistance)
{
    scene::Camera c;
    c.type = scene::Camera::Type::Orthographic;
    c.location = {0, 0, -5};
    c.lookAt = glm::dvec3(0, 0, 0);
    const scene::CameraRays rays = scene::resolveCamera(c);
    EXPECT_EQ(rays.type, scene::Camera::Type::Orthographic);
    // Verified with povray: width 6.65 (= 1.33·5), height 5.0.
    EXPECT_NEAR(glm::length(rays.right), 6.65, 1e-12);
    EXPECT_NEAR(glm::length(rays.up), 5.0, 1e-12);
    expectVecNear(rays.right, {6.65, 0, 0});
    expectVecNear(rays.up, {0, 5, 0});
}

TEST(Camera, OrthographicWithAngleRescales)
{
    scene::Camera c;
    c.type = scene::Camera::Type::Orthographic;
    c.location = {0, 0, -5};
    c.lookAt = glm::dvec3(0, 0, 0);
    c.angle = 60.0;
    const scene::CameraRays rays = scene::resolveCamera(c);
    // Verified with povray: width 5.7736 (= 2·5·tan30°); the height keeps the 1.33 aspect.
    const double width = 2.0 * 5.0 * std::tan(glm::radians(30.0));
    EXPECT_NEAR(glm::length(rays.right), width, 1e-12);
    EXPECT_NEAR(glm::length(rays.right), 5.7736, 1e-4);
    EXPECT_NEAR(glm::length(rays.up), width / 1.33, 1e-12);

    // angle rescales even when right and up were written.
    c.right = {4, 0, 0};
    c.up = {0, 3, 0};
    c.rightGiven = true;
    c.upGiven = true;
    const scene::CameraRays given = scene::resolveCamera(c);
    const double givenWidth = 2.0 * 5.0 * std::tan(glm::radians(30.0));
    EXPECT_NEAR(glm::length(given.right), givenWidth, 1e-12);
    EXPECT_NEAR(glm::length(given.up), givenWidth * 3.0 / 4.0, 1e-12);
}

TEST(Camera, OrthographicWithRightAndUpKeepsThem)
{
    for (const bool both : {true, false})
    {
        scene::Camera c;
        c.type = scene::Camera::Type::Orthographic;
        c.location = {0, 0, -5};
        c.lookAt = glm::dvec3(0, 0, 0);
        c.right = {4, 0, 0};
        c.rightGiven = true;
        if (both)
        {
            c.up = {0, 3, 0};
            c.upGiven = true;
        }
        // Either one written is enough to switch the rescale off (§7.1 step 4).
        const scene::CameraRays rays = scene::resolveCamera(c);
        EXPECT_NEAR(glm::length(rays.right), 4.0, 1e-12);
        EXPECT_NEAR(glm::length(rays.up), both ? 3.0 : 1.0, 1e-12);
    }
}

TEST(Camera, PerspectiveIsNotRescaled)
{
    scene::Camera c;
    c.location = {0, 0, -5};
    c.lookAt = glm::dvec3(0, 0, 0);
    const scene::CameraRays rays = scene::resolveCamera(c);
    EXPECT_NEAR(glm::length(rays.right), 1.33, 1e-12);
    EXPECT_NEAR(glm::length(rays.up), 1.0, 1e-12);
    EXPECT_NEAR(glm::length(rays.direction), 1.0, 1e-12);
}

TEST(Camera, OwnTransformsApplyLast)
{
    scene::Camera c;
    c.location = {0, 0, -5};
    c.lookAt = glm::dvec3(0, 0, 0);
    c.transform = scene::rotation({0, 90, 0});
    c.transform.append(scene::translation({0, 1, 0}));
    const scene::CameraRays rays = scene::resolveCamera(c);
    // Location as a point: <0,0,-5> rotate y*90 → <-5,0,0>, then up by 1.
    expectVecNear(rays.location, {-5, 1, 0});
    // Vectors as directions: the translation does not move them.
    expectVecNear(rays.direction, {1, 0, 0});
    expectVecNear(rays.right, {0, 0, -1.33});
    expectVecNear(rays.up, {0, 1, 0});
}
