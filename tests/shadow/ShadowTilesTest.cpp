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

TEST(ShadowTiles, FarLightsMapMeasuresFromNearItsCasters)
{
    // A sun 10^5 units off: the map's eye sits at the casters, the projection takes it back.
    const osg::Vec3d sun(2e4, 1e5, -3e4);
    const LightMaps m = planLightMaps(lightAt(sun), centre, unitBox, 256, 1e-3f, 0, 0);
    ASSERT_EQ(m.tiles.size(), 1u);
    ASSERT_EQ(m.origins.size(), 1u);
    const ShadowTile& t = m.tiles[0];
    EXPECT_NEAR(t.reach, sun.length(), 0.02);
    EXPECT_FLOAT_EQ(float(m.origins[0].w()), t.reach);
    const osg::Vec3d origin(m.origins[0].x(), m.origins[0].y(), m.origins[0].z());
    EXPECT_LT(origin.length(), 0.02);
    // The eye's own coordinates are small: the origin is its eye point.
    EXPECT_LT((osg::Vec3d(0, 0, 0) * t.view).length(), 0.02);
    // Seen from the light: distances and the perspective divide are the sample's.
    for (const osg::Vec3d& p : {osg::Vec3d(1, 1, 1), osg::Vec3d(-1, 0.5, -1)})
    {
        const osg::Vec4d clip = osg::Vec4d(p, 1.0) * t.view * t.projection;
        const osg::Vec4d eye = osg::Vec4d(p, 1.0) * t.view;
        // Eye distance from the sample, by the way pov_shadow_distance.glsl takes it.
        const osg::Vec3d e(eye.x(), eye.y(), eye.z());
        const double fromSample = (e - osg::Vec3d(0, 0, t.reach)).length();
        EXPECT_NEAR(fromSample, (p - sun).length(), 1e-6);
        EXPECT_NEAR(clip.w(), -(e.z() - t.reach), 1e-6);
    }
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
    // Distances are measured from the window's centre on the casters' depth.
    ASSERT_EQ(m.origins.size(), 1u);
    EXPECT_NEAR(
        (osg::Vec3d(m.origins[0].x(), m.origins[0].y(), m.origins[0].z()) - osg::Vec3d(0, 0, 0))
            .length(),
        0.0, 1e-6);
    EXPECT_NEAR(m.origins[0].w(), 10.0, 1e-6);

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
