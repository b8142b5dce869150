// SPDX-License-Identifier: MIT
#pragma once

#include "MeshCameraRays.h"

#include <optional>
#include <vector>

namespace osgPov::scene
{

/// A mesh camera that is a perspective or orthographic camera in disguise (the demo scenes'
/// pinhole and orthographic meshes are): every pixel cast, and each pixel's ray (the mean of
/// its rays, when it has several) within a pixel of that camera's — perspective rays all
/// through one point along D + x0·R + y0·U, or orthographic ones parallel from location + x0·R +
/// y0·U (pov-model.md §7). A projection matrix then draws it exactly but for its top row, which
/// POV-Ray fills with the second row's rays again; nothing when no such camera fits.
/// `nearest`: how far the nearest object is from the rays' meeting point; a ray that misses the
/// point by m is off by the angle m / nearest there (never taken nearer than its own face).
std::optional<CameraRays> planarCameraOf(const MeshCameraRays& rays, int width, int height,
                                         double nearest);

/// The point nearest all the rays' lines (least squares) and the farthest any line passes from
/// it; nothing when there is no such point (parallel rays, or none).
struct RayCentre
{
    glm::dvec3 point{0.0};
    double miss = 0.0;
};
std::optional<RayCentre> rayCentre(const std::vector<Ray>& rays);

/// Two unit vectors that make a right-handed frame with the unit vector `d`.
void frameAround(const glm::dvec3& d, glm::dvec3& e1, glm::dvec3& e2);

} // namespace osgPov::scene
