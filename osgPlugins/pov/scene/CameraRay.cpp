// SPDX-License-Identifier: MIT
#include "CameraRay.h"

#include "NormalPerturbation.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <algorithm>
#include <cmath>

namespace osgPov::scene
{

namespace
{

constexpr double pi = 3.141592653589793;

glm::dvec3 unit(const glm::dvec3& v)
{
    const double length = glm::length(v);
    return length > 0.0 ? v / length : v;
}

/// `v` turned by `angle` radians around `axis` (Rodrigues).
glm::dvec3 turned(const glm::dvec3& v, const glm::dvec3& axis, double angle)
{
    const glm::dvec3 a = unit(axis);
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    return v * c + glm::cross(a, v) * s + a * glm::dot(a, v) * (1.0 - c);
}

/// The angle around the image centre of (x, y) on a circle of radius `radius` > 0, from the
/// right axis, as POV-Ray computes it (asin of the height, mirrored on the left half).
double aroundCentre(double x, double y, double radius)
{
    const double phi = std::asin(std::clamp(y / radius, -1.0, 1.0));
    return x < 0.0 ? pi - phi : phi;
}

/// The ray without the camera's normal, and POV-Ray's lens coordinates x0, y0 of the pixel.
std::optional<Ray> projectedRay(const CameraRays& camera, int column, int row, int width,
                                int height, glm::dvec2& lens)
{
    using Type = Camera::Type;
    const double w = width;
    const double h = height;
    // POV-Ray's pixel centre: its x moves half a pixel right, its y half a pixel up from the row.
    const double x = column + 0.5;
    const double y = row - 0.5;
    const double centredX = x / w - 0.5;               // -0.5 .. 0.5, left to right
    const double centredY = ((h - 1.0) - y) / h - 0.5; // -0.5 .. 0.5, bottom to top

    const double lengthRight = glm::length(camera.right);
    const double lengthUp = glm::length(camera.up);
    // The wide projections use unit vectors and keep the lengths' ratio as an aspect.
    const bool unitVectors = camera.type != Type::Perspective &&
                             camera.type != Type::Orthographic && camera.type != Type::Panoramic &&
                             camera.type != Type::Spherical;
    const glm::dvec3 right = unitVectors ? unit(camera.right) : camera.right;
    const glm::dvec3 up = unitVectors ? unit(camera.up) : camera.up;
    const glm::dvec3 direction = unitVectors ? unit(camera.direction) : camera.direction;
    const double degrees = pi / 180.0;

    Ray ray;
    ray.origin = camera.location;
    switch (camera.type)
    {
    case Type::Perspective:
        ray.direction = direction + centredX * right + centredY * up;
        lens = {centredX, centredY};
        return ray;
    case Type::Orthographic:
        ray.direction = direction;
        ray.origin += centredX * right + centredY * up;
        lens = {centredX, centredY};
        return ray;
    case Type::Fisheye:
    case Type::Omnimax:
    {
        double px = 2.0 * centredX;
        double py = 2.0 * centredY;
        double polar = 0.0; // the ray's angle from the direction
        if (camera.type == Type::Fisheye)
        {
            px *= lengthRight;
            py *= lengthUp;
        }
        else
        {
            // The dome's frame: 1.283458 wide for its height, resting on the image's top.
            const double aspect = lengthRight / lengthUp;
            constexpr double dome = 1.283458;
            if (aspect > dome)
            {
                px *= aspect / dome;
                py = (py - 1.0) / dome + 1.0;
            }
            else if (aspect > 1.0)
            {
                py = (py - 1.0) / aspect + 1.0;
            }
            else
            {
                py /= aspect;
            }
        }
        const double radius = std::sqrt(px * px + py * py);
        if (radius > 1.0)
        {
            return std::nullopt;
        }
        const double around = radius == 0.0 ? 0.0 : aroundCentre(px, py, radius);
        polar =
            camera.type == Type::Fisheye
                ? radius * camera.angle * degrees / 2.0
                : radius * (1.411269 + radius * radius * (-0.09439 + 0.25674 * radius * radius));
        const double sinPolar = std::sin(polar);
        if (camera.type == Type::Omnimax && std::sin(around) * sinPolar < -std::cos(polar))
        {
            return std::nullopt; // more than 45 degrees below the dome's axis
        }
        ray.direction = std::cos(around) * sinPolar * right + std::sin(around) * sinPolar * up +
                        std::cos(polar) * direction;
        lens = {around, polar};
        return ray;
    }
    case Type::Panoramic:
    {
        const double longitude = (1.0 - x / w) * pi;
        const double latitude = pi * centredY;
        double height = std::tan(latitude);
        if (std::abs(pi / 2.0 - std::abs(latitude)) < 1e-10)
        {
            height = latitude > 0.0 ? 2e10 : -2e10; // POV-Ray's huge bound at the poles
        }
        ray.direction = std::cos(longitude) * right + height * up + std::sin(longitude) * direction;
        lens = {longitude, latitude};
        return ray;
    }
    case Type::UltraWideAngle:
    {
        const double across = centredX * camera.angle * degrees;
        const double along = centredY * camera.angle * (lengthUp / lengthRight) * degrees;
        ray.direction = std::sin(across) * right + std::sin(along) * up +
                        std::cos(across) * std::cos(along) * direction;
        lens = {across, along};
        return ray;
    }
    case Type::Cylinder1:
    case Type::Cylinder2:
    case Type::Cylinder3:
    case Type::Cylinder4:
    {
        // The arc turns across the image (1, 3: around up) or along it (2, 4: around right);
        // the axis's offset bends the ray (1, 2) or moves its origin (3, 4).
        const bool aroundUp = camera.type == Type::Cylinder1 || camera.type == Type::Cylinder3;
        const bool movesOrigin = camera.type == Type::Cylinder3 || camera.type == Type::Cylinder4;
        const double arc = (aroundUp ? centredX : centredY) * camera.angle * degrees;
        const double offset = aroundUp ? centredY * lengthUp : centredX * lengthRight;
        ray.direction = std::sin(arc) * (aroundUp ? right : up) + std::cos(arc) * direction;
        (movesOrigin ? ray.origin : ray.direction) += offset * (aroundUp ? up : right);
        lens = aroundUp ? glm::dvec2(arc, offset) : glm::dvec2(offset, arc);
        return ray;
    }
    case Type::Spherical:
    {
        const double latitude = centredY * camera.verticalAngle * degrees;
        const double longitude = centredX * camera.angle * degrees;
        ray.direction = turned(turned(direction, right, -latitude), up, longitude);
        lens = {longitude, latitude};
        return ray;
    }
    case Type::Mesh:
        return std::nullopt; // its rays come from its faces (MeshCameraRays)
    }
    return ray;
}

} // namespace

std::optional<Ray> primaryRay(const CameraRays& camera, int column, int row, int width, int height)
{
    glm::dvec2 lens(0.0);
    std::optional<Ray> ray = projectedRay(camera, column, row, width, height, lens);
    if (ray && camera.normal)
    {
        // POV-Ray tilts the unit direction as a surface's normal, at <x0, y0, 0>.
        ray->direction =
            perturbedNormal(*camera.normal, unit(ray->direction), glm::dvec3(lens, 0.0),
                            static_cast<NoiseGenerator>(camera.noiseGenerator), camera.waveCount);
    }
    return ray;
}

} // namespace osgPov::scene
