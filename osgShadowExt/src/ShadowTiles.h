// SPDX-License-Identifier: MIT
#pragma once
// The geometry of the shadow maps (no GL): which maps a light gets, their cameras, and the
// values pov_shadow.frag reads them with. ShadowAtlas turns these into cameras and uniforms.

#include <osgShadowExt/ShadowLight>

#include <osg/BoundingBox>
#include <osg/Matrixd>
#include <osg/Vec2>
#include <osg/Vec4>

#include <vector>

namespace osgShadowExt
{

/// One map of the atlas: the camera that renders it.
/// One map's camera. Its eye sits `reach` units ahead of the light sample along the map's axis,
/// near the casters, and the projection moves it back: eye coordinates stay small, so a sun
/// 10^5 units away keeps distances exact to float precision of the scene's size rather than of
/// the light's distance (advanced/landscape.pov). pov_shadow_caster.frag stores distances less
/// `reach`, as the receiver computes them.
struct ShadowTile
{
    osg::Matrixd view;
    osg::Matrixd projection;
    bool orthographic = false;
    float reach = 0.0f;
};

/// One light's maps and the values of its uniforms in pov_shadow.frag.
struct LightMaps
{
    /// povShadowLight: kind (0 no map, 1 cube, 2 perspective, 3 orthographic), first sample,
    /// sample count, first tile.
    osg::Vec4 info;
    osg::Vec4 right;   ///< perspective/orthographic frame; w: tan of the half-angle or half extent
    osg::Vec4 up;      ///< w: as right's
    osg::Vec4 forward; ///< w: the shadow tolerance
    /// povShadowSample's position and povShadowReach, per sample: the point `reach` units
    /// along the axis from the sample that its map's distances are relative to (for an
    /// orthographic map, from the centre of its window on the light's plane).
    std::vector<osg::Vec4d> origins;
    std::vector<ShadowTile> tiles;
};

/// The maps of `light` for these samples (offsets and weights, shadowSamples()), fitted to the
/// casters' box: a cube per sample, or one perspective map per sample when one cone holds the
/// casters (or the spotlight's cone is narrower), or one orthographic map for a parallel or
/// cylinder light. `tileEdge` is the maps' edge in texels (each has a one-texel border), and
/// the receiver reads sample `firstSample` … and tile `firstTile` … of the atlas.
LightMaps planLightMaps(const ShadowLight& light, const std::vector<osg::Vec4d>& samples,
                        const osg::BoundingBox& casters, unsigned tileEdge, float tolerance,
                        unsigned firstSample, unsigned firstTile);

/// How many levels POV-Ray's subdivision of n samples takes until every sample is a corner:
/// 0 for n ≤ 2, else one more than for the larger half. An `adaptive` at least this deep
/// traces every sample.
int subdivisionDepth(int n);

} // namespace osgShadowExt
