// SPDX-License-Identifier: MIT
#pragma once

#include "Camera.h"

#include <glm/vec3.hpp>

#include <optional>

namespace osgPov::scene
{

struct Ray
{
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0.0, 0.0, 1.0}; ///< not normalised: POV-Ray's own length
};

/// The ray POV-Ray casts through the centre of pixel (column, row) of a width × height image,
/// row 0 at the top, for every projection (docs/cameras.md); nothing where the projection
/// casts none (outside a fisheye's or an omnimax's circle): such a pixel stays black.
std::optional<Ray> primaryRay(const CameraRays& camera, int column, int row, int width, int height);

} // namespace osgPov::scene
