// SPDX-License-Identifier: MIT
// Which maps a light gets and how they are fitted (osgShadowExt's ShadowTiles, no GL).
#include "ShadowTiles.h"

#include <gtest/gtest.h>

using namespace osgShadowExt;

namespace
{

const osg::BoundingBox unitBox(-1, -1, -1, 1, 1, 1);
const std::vector<osg::Vec4d> centre{osg::Vec4d(0, 0, 0, 1)};

ShadowLight lightAt(const osg::Vec3d& p, ShadowLight::Kind kind = ShadowLight::Kind::Point)
{
    ShadowLight l;
    l.kind = kind;
    l.position = p;
    l.direction = osg::Vec3d(0, -1, 0);
    return l;
}

} // namespace

TEST(ShadowTiles, PointLightOutsideItsCastersGetsOneMapAimedAtThem)
{
    const LightMaps m = planLightMaps(lightAt({0, 10, 0}), centre, unitBox, 256, 1e-3f, 0, 0);
    ASSERT_EQ(m.tiles.size(), 1u);
    EXPECT_EQ(m.info.x(), 2.0f);
    EXPECT_NEAR(m.forward.y(), -1.0f, 1e-6);
    // The cone holds the box's bounding sphere (radius √3 at distance 10), with 1 % to spare.
    const double half = std::asin(std::sqrt(3.0) / 10.0) * 1.01;
    EXPECT_NEAR(m.right.w(), std::tan(half), 1e-4);
    EXPECT_EQ(m.forward.w(), 1e-3f);
}

TEST(ShadowTiles, PointLightAmidItsCastersGetsACube)
{
    const LightMaps m = planLightMaps(lightAt({0, 0.5, 0}), centre, unitBox, 256, 1e-3f, 3, 7);
    EXPECT_EQ(m.tiles.size(), 6u);
    EXPECT_EQ(m.info, osg::Vec4(1.0f, 3.0f, 1.0f, 7.0f));
}

TEST(ShadowTiles, ParallelLightWindowFitsTheCastersAndTheCylinder)
{
    const LightMaps m = planLightMaps(lightAt({0, 10, 0}, ShadowLight::Kind::Parallel), centre,
                                      unitBox, 256, 1e-3f, 0, 0);
    ASSERT_EQ(m.tiles.size(), 1u);
    EXPECT_TRUE(m.tiles[0].orthographic);
    EXPECT_EQ(m.info.x(), 3.0f);
    EXPECT_NEAR(m.right.w(), 1.001f, 1e-5);
    EXPECT_NEAR(m.centre.x(), 0.0f, 1e-6);

    ShadowLight cylinder = lightAt({0.25, 10, 0}, ShadowLight::Kind::Parallel);
    cylinder.cylinderRadius = 0.5;
    const LightMaps c = planLightMaps(cylinder, centre, unitBox, 256, 1e-3f, 0, 0);
    EXPECT_NEAR(c.right.w(), 0.5f * 1.001f, 1e-5);
}

TEST(ShadowTiles, CastersBehindAParallelLightGetNoMap)
{
    const LightMaps m = planLightMaps(lightAt({0, -5, 0}, ShadowLight::Kind::Parallel), centre,
                                      unitBox, 256, 1e-3f, 0, 0);
    EXPECT_TRUE(m.tiles.empty());
    EXPECT_EQ(m.info.x(), 0.0f);
}

TEST(ShadowTiles, NarrowSpotlightUsesItsOwnCone)
{
    ShadowLight spot = lightAt({0, 10, 0}, ShadowLight::Kind::Spot);
    spot.spotHalfAngle = 5.0;
    const LightMaps m = planLightMaps(spot, centre, unitBox, 256, 1e-3f, 0, 0);
    ASSERT_EQ(m.tiles.size(), 1u);
    EXPECT_NEAR(m.right.w(), std::tan(5.0 * 3.141592653589793 / 180.0), 1e-6);
}

TEST(ShadowTiles, SpotlightAwayFromEveryCasterGetsNoMap)
{
    ShadowLight spot = lightAt({0, 10, 0}, ShadowLight::Kind::Spot);
    spot.spotHalfAngle = 30.0;
    spot.direction = osg::Vec3d(1, 0, 0); // the box lies 90° off the axis
    const LightMaps m = planLightMaps(spot, centre, unitBox, 256, 1e-3f, 0, 0);
    EXPECT_TRUE(m.tiles.empty());
    EXPECT_EQ(m.info.x(), 0.0f);
    spot.direction = osg::Vec3d(0.5, -1, 0); // 26.6° off: the cone reaches the box
    EXPECT_EQ(planLightMaps(spot, centre, unitBox, 256, 1e-3f, 0, 0).tiles.size(), 1u);
}

TEST(ShadowTiles, SubdivisionDepth)
{
    EXPECT_EQ(subdivisionDepth(1), 0);
    EXPECT_EQ(subdivisionDepth(2), 0);
    EXPECT_EQ(subdivisionDepth(3), 1);
    EXPECT_EQ(subdivisionDepth(4), 1);
    EXPECT_EQ(subdivisionDepth(5), 2);
    EXPECT_EQ(subdivisionDepth(9), 3);
}
