// SPDX-License-Identifier: MIT
#pragma once

#include "scene/Camera.h"

#include <osg/Matrixd>

namespace osgPov::builder
{

/// OSG view and projection that make pixel (i, j) of a W×H viewport see exactly POV-Ray's ray
/// for that pixel (shared/docs/pov-model.md §7.4), in the exact general form that also holds for
/// non-orthogonal right/up/direction. Eye space is left-handed with +z forward: set
/// DO_NOT_COMPUTE_NEAR_FAR on cameras that use it.
struct CameraMatrices
{
    osg::Matrixd view;
    osg::Matrixd projection;
    double nearDistance = 0.0; ///< in scene units along the viewing direction
};

/// `nearDistance`: POV-Ray has no near plane; the caller picks one (see chooseNearDistance).
/// Perspective projections put the far plane at infinity, so infinite planes reach the horizon.
/// `farDistance` bounds orthographic projections only.
CameraMatrices cameraMatrices(const scene::CameraRays& camera, double nearDistance,
                              double farDistance);

/// A near distance for a scene whose finite objects lie within the sphere (center, radius):
/// half the distance to that sphere, but at least 1e-4 of the scene's size so that depth
/// precision holds when the camera sits inside it.
double chooseNearDistance(const scene::CameraRays& camera, const glm::dvec3& center, double radius);

} // namespace osgPov::builder
