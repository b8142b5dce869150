// SPDX-License-Identifier: MIT
#include "Camera.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

namespace osgPov::scene
{

bool isPlanarProjection(Camera::Type type)
{
    return type == Camera::Type::Perspective || type == Camera::Type::Orthographic;
}

bool raysShareOneOrigin(Camera::Type type)
{
    return type != Camera::Type::Orthographic && type != Camera::Type::Cylinder3 &&
           type != Camera::Type::Cylinder4 && type != Camera::Type::Mesh;
}

CameraRays resolveCamera(const Camera& camera, bool* skyParallel)
{
    CameraRays rays;
    rays.type = camera.type;
    rays.location = camera.location;
    rays.normal = camera.normal;
    glm::dvec3 direction = camera.direction;
    glm::dvec3 up = camera.up;
    glm::dvec3 right = camera.right;
    if (skyParallel)
    {
        *skyParallel = false;
    }

    if (camera.type == Camera::Type::Spherical)
    {
        rays.angle = camera.angle.value_or(360.0);
        rays.verticalAngle = camera.verticalAngle.value_or(0.5 * rays.angle);
    }
    else if (camera.angle)
    {
        rays.angle = *camera.angle;
    }

    if (camera.angle && isPlanarProjection(camera.type))
    {
        const double lengthD = glm::length(direction);
        const glm::dvec3 unitD = lengthD > 0.0 ? direction / lengthD : glm::dvec3(0, 0, 1);
        direction =
            unitD * (glm::length(right) / (2.0 * std::tan(glm::radians(*camera.angle) / 2.0)));
    }

    if (camera.lookAt)
    {
        const double lengthD = glm::length(direction);
        const double lengthU = glm::length(up);
        const double lengthR = glm::length(right);
        // The handedness of the written vectors decides the sign of the new right vector.
        const double handedness = glm::dot(glm::cross(up, direction), right);
        const glm::dvec3 toTarget = *camera.lookAt - camera.location;
        const glm::dvec3 d =
            glm::length(toTarget) > 0.0 ? glm::normalize(toTarget) : glm::normalize(direction);
        glm::dvec3 r = glm::cross(camera.sky, d);
        if (!(glm::length(r) > 1e-12))
        {
            // A sky along the view: POV-Ray keeps the written right vector's direction (and
            // warns); up and the handedness rule follow as usual.
            r = right;
            if (skyParallel)
            {
                *skyParallel = true;
            }
        }
        direction = d * lengthD;
        if (glm::length(r) > 0.0)
        {
            r = glm::normalize(r);
            up = glm::cross(d, r) * lengthU;
            right = r * lengthR * (handedness > 0.0 ? 1.0 : -1.0);
        }
    }

    if (camera.type == Camera::Type::Orthographic &&
        ((!camera.upGiven && !camera.rightGiven) || camera.angle))
    {
        // Without look_at, POV-Ray uses its stored default look_at <0,0,1>.
        const glm::dvec3 lookAt = camera.lookAt.value_or(glm::dvec3(0.0, 0.0, 1.0));
        const double target = glm::length(lookAt - camera.location);
        const double scale = target / glm::length(direction);
        if (std::isfinite(scale) && scale > 0.0)
        {
            right *= scale;
            up *= scale;
        }
    }

    rays.location = camera.transform.point(rays.location);
    rays.direction = camera.transform.direction(direction);
    rays.up = camera.transform.direction(up);
    rays.right = camera.transform.direction(right);
    return rays;
}

} // namespace osgPov::scene
