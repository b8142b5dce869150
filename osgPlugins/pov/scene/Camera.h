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
    enum class Type
    {
        Perspective,
        Orthographic
    };

    Type type = Type::Perspective;
    glm::dvec3 location{0.0};
    glm::dvec3 direction{0.0, 0.0, 1.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
    glm::dvec3 right{1.33, 0.0, 0.0};
    glm::dvec3 sky{0.0, 1.0, 0.0};
    std::optional<glm::dvec3> lookAt;
    std::optional<double> angle; // degrees, horizontal along `right`
    bool upGiven = false;
    bool rightGiven = false;
    Transform transform; // the camera's own transforms, applied last
    SourceLoc loc;
};

/// The camera ready to cast rays: pixel (i, j) of W×H sees
/// dir = D + ((i+.5)/W − .5)·R + (.5 − (j+.5)/H)·U from `location` (perspective).
struct CameraRays
{
    Camera::Type type = Camera::Type::Perspective;
    glm::dvec3 location{0.0};
    glm::dvec3 direction{0.0, 0.0, 1.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
    glm::dvec3 right{1.33, 0.0, 0.0};
};

/// POV-Ray's fixed set-up order: angle, look_at (sky), orthographic rescale, own transforms.
/// `skyParallel` is set when sky ∥ direction (POV-Ray warns and keeps the old right vector).
CameraRays resolveCamera(const Camera& camera, bool* skyParallel = nullptr);

} // namespace osgPov::scene
