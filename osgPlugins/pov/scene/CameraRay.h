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
/// A camera's `normal { }` tilts the direction (then of unit length) at the projection's lens
/// coordinates: POV-Ray's x0, y0 (perspective: −0.5 .. 0.5 across the image; fisheye: the angle
/// around the centre and from the axis; ...), z 0.
std::optional<Ray> primaryRay(const CameraRays& camera, int column, int row, int width, int height);

} // namespace osgPov::scene
