// SPDX-License-Identifier: MIT
#pragma once

#include "Camera.h"
#include "Ray.h"

#include <optional>

namespace osgPov::scene
{

/// The ray (its direction not normalised: POV-Ray's own length) POV-Ray casts through the centre of
/// pixel (column, row) of a width × height image, row 0 at the top, for every projection
/// (docs/cameras.md); nothing where the projection casts none (outside a fisheye's or an omnimax's
/// circle): such a pixel stays black. A mesh camera's rays come from its faces instead
/// (MeshCameraRays): nothing here.
std::optional<Ray> primaryRay(const CameraRays& camera, int column, int row, int width, int height);

} // namespace osgPov::scene
