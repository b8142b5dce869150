// SPDX-License-Identifier: MIT
#pragma once
// A view and projection as POV-Ray's camera: location, direction, right and up read back
// from the matrices themselves, so any camera OSG draws (left- or right-handed, any aspect
// and field of view, rolled) is the camera POV-Ray traces.

#include <osg/Matrixd>

#include <string>

namespace osgPov::writer
{

/// `camera { … }`: perspective where the projection divides by depth, else orthographic.
/// `toPov` takes OSG's world to POV-Ray's (identity, or the mapping of a Z-up graph).
/// Off-centre projections cannot be said in POV-Ray; `offCentre` tells the caller.
std::string cameraText(const osg::Matrixd& view, const osg::Matrixd& projection,
                       const osg::Matrixd& toPov, bool& offCentre);

} // namespace osgPov::writer
