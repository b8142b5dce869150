// SPDX-License-Identifier: MIT
// osgPovMaterial::CubeMirror: six passes, one per face of a float cube map, seen from its
// centre with 90° views along the axes; the reflecting object hidden from its own passes only.
#include <osgPovMaterial/CubeMirror>

#include <osg/Geode>

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using osgPovMaterial::CubeMirror;

TEST(CubeMirror, SixSquarePassesLookAlongTheAxesFromTheCentre)
{
    const osg::Vec3d centre(1.0, 2.0, 3.0);
    osg::ref_ptr<CubeMirror> cube = new CubeMirror(centre, 0.25, 1e7, 128);
    ASSERT_EQ(cube->cameras().size(), 6u);
    EXPECT_EQ(cube->passes()->getNumChildren(), 6u);
    EXPECT_EQ(cube->texture()->getTextureWidth(), 128);
    EXPECT_EQ(cube->texture()->getInternalFormat(), GL_RGBA16F_ARB);
    std::set<std::string> axes;
    for (const osg::ref_ptr<osg::Camera>& camera : cube->cameras())
    {
        EXPECT_EQ(camera->getRenderOrder(), osg::Camera::PRE_RENDER);
        EXPECT_EQ(camera->getViewport()->width(), 128);
        osg::Vec3d eye, target, up;
        camera->getViewMatrixAsLookAt(eye, target, up);
        EXPECT_NEAR((eye - centre).length(), 0.0, 1e-9);
        osg::Vec3d axis = target - eye;
        axis.normalize();
        // Exactly one axis, either way.
        const int along = (std::abs(axis.x()) > 0.999) + (std::abs(axis.y()) > 0.999) +
                          (std::abs(axis.z()) > 0.999);
        EXPECT_EQ(along, 1);
        axes.insert(std::to_string(int(std::round(axis.x()))) +
                    std::to_string(int(std::round(axis.y()))) +
                    std::to_string(int(std::round(axis.z()))));
        double fovy = 0, aspect = 0, zNear = 0, zFar = 0;
        ASSERT_TRUE(camera->getProjectionMatrixAsPerspective(fovy, aspect, zNear, zFar));
        EXPECT_NEAR(fovy, 90.0, 1e-9);
        EXPECT_NEAR(aspect, 1.0, 1e-12);
        EXPECT_NEAR(zNear, 0.25, 1e-6);
    }
    EXPECT_EQ(axes.size(), 6u) << "one pass per face";
}

TEST(CubeMirror, RendersOnceUnlessDynamic)
{
    osg::ref_ptr<CubeMirror> cube = new CubeMirror(osg::Vec3d(), 0.1, 100.0, 64);
    EXPECT_NE(cube->passes()->getCullCallback(), nullptr);
    cube->setDynamic(true);
    EXPECT_EQ(cube->passes()->getCullCallback(), nullptr);
    cube->setDynamic(false);
    EXPECT_NE(cube->passes()->getCullCallback(), nullptr);
}

TEST(CubeMirror, HidesItsObjectFromItsOwnPasses)
{
    osg::ref_ptr<CubeMirror> cube = new CubeMirror(osg::Vec3d(), 0.1, 100.0, 64);
    osg::ref_ptr<osg::Geode> object = new osg::Geode;
    EXPECT_EQ(object->getCullCallback(), nullptr);
    cube->hideInThisMirror(*object);
    EXPECT_NE(object->getCullCallback(), nullptr);
}
