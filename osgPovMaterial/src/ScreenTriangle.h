// SPDX-License-Identifier: MIT
#pragma once

#include <osg/Geometry>
#include <osg/ref_ptr>

namespace osgPovMaterial
{

/// One triangle over the whole viewport, its vertices in clip coordinates ((-1, -1), (3, -1),
/// (-1, 3) at z 0): what the sky and the projection's screen pass draw. It has no place in the
/// scene: no culling, and an empty bound that keeps it out of near/far.
osg::ref_ptr<osg::Geometry> createScreenTriangle();

} // namespace osgPovMaterial
