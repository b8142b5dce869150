// SPDX-License-Identifier: MIT
#pragma once

#include <glm/vec3.hpp>

namespace osgPov::scene
{

/// A ray from `origin` along `direction` (any length but zero), in world space. A camera's
/// primary ray keeps POV-Ray's own length (CameraRay.h).
struct Ray
{
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0.0, 0.0, 1.0};
};

} // namespace osgPov::scene
