// SPDX-License-Identifier: MIT
#include "builder/CameraMatrices.h"
#include "scene/Camera.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

using namespace osgPov;

namespace
{

/// The window position (pixels, GL's bottom-left origin) where the matrices put world point p.
osg::Vec3d project(const builder::CameraMatrices& m, const glm::dvec3& p, int w, int h)
{
    const osg::Vec4d clip = osg::Vec4d(p.x, p.y, p.z, 1.0) * m.view * m.projection;
    return osg::Vec3d((clip.x() / clip.w() + 1.0) * 0.5 * w, (clip.y() / clip.w() + 1.0) * 0.5 * h,
                      clip.z() / clip.w());
}

/// POV-Ray's ray for pixel (i, j), j counted from the top (pov-model.md §7.2).
glm::dvec3 rayDirection(const scene::CameraRays& c, int i, int j, int w, int h)
{
    const double x0 = (i + 0.5) / w - 0.5;
    const double y0 = 0.5 - (j + 0.5) / h;
    return glm::normalize(c.direction + x0 * c.right + y0 * c.up);
}

void expectPixelCentresMatch(const scene::CameraRays& rays, int w, int h)
{
    const builder::CameraMatrices m = builder::cameraMatrices(rays, 0.01, 1000.0);
    for (int j = 0; j < h; j += 7)
    {
        for (int i = 0; i < w; i += 11)
        {
            const glm::dvec3 origin = rays.type == scene::Camera::Type::Orthographic
                                          ? rays.location + ((i + 0.5) / w - 0.5) * rays.right +
                                                (0.5 - (j + 0.5) / h) * rays.up
                                          : rays.location;
            const glm::dvec3 d = rays.type == scene::Camera::Type::Orthographic
                                     ? glm::normalize(rays.direction)
                                     : rayDirection(rays, i, j, w, h);
            const osg::Vec3d win = project(m, origin + 3.7 * d, w, h);
            ASSERT_NEAR(win.x(), i + 0.5, 1e-6) << "pixel " << i << "," << j;
            ASSERT_NEAR(win.y(), h - j - 0.5, 1e-6)
                << "pixel " << i << "," << j; // GL: bottom row 0
            ASSERT_GT(win.z(), -1.0);
            ASSERT_LT(win.z(), 1.0);
        }
    }
}

} // namespace

TEST(CameraMatrices, PixelCentresSeePovRaysForLookAtCamera)
{
    scene::Camera c;
    c.location = {1, 2, -5};
    c.lookAt = glm::dvec3(0.3, 0.5, 0);
    c.angle = 50.0;
    c.right = {4.0 / 3.0, 0, 0};
    expectPixelCentresMatch(scene::resolveCamera(c), 160, 120);
}

TEST(CameraMatrices, PixelCentresSeePovRaysForNonOrthogonalVectors)
{
    // No look_at: the written vectors stay as they are, skewed and non-square.
    scene::CameraRays rays;
    rays.location = {0.5, -1, -3};
    rays.direction = {0.1, 0.2, 1.5};
    rays.right = {1.6, 0.3, 0.0};
    rays.up = {-0.2, 0.9, 0.1};
    expectPixelCentresMatch(rays, 97, 61);
}

TEST(CameraMatrices, PixelCentresSeePovRaysForOrthographicCamera)
{
    scene::Camera c;
    c.type = scene::Camera::Type::Orthographic;
    c.location = {0, 3, -5};
    c.lookAt = glm::dvec3(0, 0, 0);
    expectPixelCentresMatch(scene::resolveCamera(c), 80, 40);
}

TEST(CameraMatrices, PointsAtInfinityInFrontStayInsideTheDepthRange)
{
    scene::Camera c;
    c.location = {0, 1, -5};
    c.lookAt = glm::dvec3(0, 0, 0);
    const builder::CameraMatrices m = builder::cameraMatrices(scene::resolveCamera(c), 0.01, 100.0);
    // The horizon direction of a ground plane: w = 0.
    const osg::Vec4d clip = osg::Vec4d(0.0, 0.0, 1.0, 0.0) * m.view * m.projection;
    EXPECT_GT(clip.w(), 0.0);
    EXPECT_LT(clip.z() / clip.w(), 1.0);
    EXPECT_GT(clip.z() / clip.w(), 0.99);
}

TEST(CameraMatrices, NearPlaneMapsToDepthMinusOne)
{
    scene::Camera c;
    c.lookAt = glm::dvec3(0, 0, 1);
    const scene::CameraRays rays = scene::resolveCamera(c);
    const builder::CameraMatrices m = builder::cameraMatrices(rays, 0.25, 100.0);
    const osg::Vec4d clip = osg::Vec4d(0.0, 0.0, 0.25, 1.0) * m.view * m.projection;
    EXPECT_NEAR(clip.z() / clip.w(), -1.0, 1e-9);
}

TEST(CameraMatrices, NearDistanceIsHalfTheGapToTheScene)
{
    scene::CameraRays rays;
    rays.location = {0, 0, -10};
    EXPECT_NEAR(builder::chooseNearDistance(rays, {0, 0, 0}, 2.0), 4.0, 1e-12);
    // Inside the scene's sphere: a small fraction of its size, never zero.
    EXPECT_NEAR(builder::chooseNearDistance(rays, {0, 0, 0}, 100.0), 1e-2, 1e-12);
}
