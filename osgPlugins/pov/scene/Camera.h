// SPDX-License-Identifier: MIT
#pragma once

#include "Math.h"
#include "SourceManager.h"

#include <glm/vec3.hpp>

#include <optional>

namespace osgPov::scene
{

/// `camera { ... }` as written (pov-model.md §7.1, defaults §2.4). resolveCamera() turns it into
/// the four vectors POV-Ray traces with.
struct Camera
{
    /// POV-Ray's projections (docs/cameras.md). Orthographic and cylinder 3 and 4 shift the
    /// ray's origin across the image; the others cast every ray from `location`.
    enum class Type
    {
        Perspective,
        Orthographic,
        Fisheye,
        UltraWideAngle,
        Omnimax,
        Panoramic,
        Cylinder1, ///< axis along up
        Cylinder2, ///< axis along right
        Cylinder3, ///< axis along up, orthographic along it
        Cylinder4, ///< axis along right, orthographic along it
        Spherical
    };

    Type type = Type::Perspective;
    glm::dvec3 location{0.0};
    glm::dvec3 direction{0.0, 0.0, 1.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
    glm::dvec3 right{1.33, 0.0, 0.0};
    glm::dvec3 sky{0.0, 1.0, 0.0};
    std::optional<glm::dvec3> lookAt;
    std::optional<double> angle;         // degrees, horizontal along `right`
    std::optional<double> verticalAngle; // degrees: `angle H, V` of a spherical camera
    bool upGiven = false;
    bool rightGiven = false;
    Transform transform; // the camera's own transforms, applied last
    SourceLoc loc;
};

/// The camera ready to cast rays: pixel (i, j) of W×H sees
/// dir = D + ((i+.5)/W − .5)·R + (.5 − (j+.5)/H)·U from `location` (perspective).
/// The other projections read `angle` as written (perspective and orthographic turn it into
/// the direction's length): its default is 90 degrees, a spherical camera's 360 by 180.
struct CameraRays
{
    Camera::Type type = Camera::Type::Perspective;
    glm::dvec3 location{0.0};
    glm::dvec3 direction{0.0, 0.0, 1.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
    glm::dvec3 right{1.33, 0.0, 0.0};
    double angle = 90.0;          ///< degrees; a spherical camera's horizontal angle
    double verticalAngle = 180.0; ///< degrees; a spherical camera's only
};

/// Perspective and orthographic cameras form a plane image, which a projection matrix draws.
bool isPlanarProjection(Camera::Type type);
/// Whether every ray of the camera leaves `location` (all but orthographic, cylinder 3 and 4).
bool raysShareOneOrigin(Camera::Type type);

/// POV-Ray's fixed set-up order: angle, look_at (sky), orthographic rescale, own transforms.
/// `skyParallel` is set when sky ∥ direction (POV-Ray warns and keeps the old right vector).
CameraRays resolveCamera(const Camera& camera, bool* skyParallel = nullptr);

} // namespace osgPov::scene
