// SPDX-License-Identifier: MIT
#include "CameraMatrices.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>

namespace osgPov::builder
{

namespace
{
/// Keeps points at infinity (w = 0, infinite planes) just inside the far clip plane.
constexpr double infiniteFarEpsilon = 1e-6;
} // namespace

CameraMatrices cameraMatrices(const scene::CameraRays& camera, double nearDistance,
                              double farDistance)
{
    CameraMatrices out;
    out.nearDistance = nearDistance;
    // e = C⁻¹ (p − location) with C = [R | U | D]: e = (a, b, c) means p = loc + aR + bU + cD.
    const glm::dmat3 c(camera.right, camera.up, camera.direction);
    const glm::dmat3 inv = glm::inverse(c);
    const glm::dvec3 t = -(inv * camera.location);
    // OSG's row-vector matrix: element (row i, column j) is the column-vector form's (j, i).
    out.view.set(inv[0][0], inv[0][1], inv[0][2], 0.0, //
                 inv[1][0], inv[1][1], inv[1][2], 0.0, //
                 inv[2][0], inv[2][1], inv[2][2], 0.0, //
                 t.x, t.y, t.z, 1.0);

    // c is depth along D in units of |D|.
    const double lengthD = glm::length(camera.direction);
    const double n = nearDistance / lengthD;
    if (camera.type == scene::Camera::Type::Orthographic)
    {
        // x_ndc = 2a, y_ndc = 2b: pixel centres land on x0, y0 of pov-model.md §7.2.
        const double f = std::max(farDistance / lengthD, n * 2.0);
        const double alpha = 2.0 / (f - n);
        const double beta = -(f + n) / (f - n);
        out.projection.set(2.0, 0.0, 0.0, 0.0,   //
                           0.0, 2.0, 0.0, 0.0,   //
                           0.0, 0.0, alpha, 0.0, //
                           0.0, 0.0, beta, 1.0);
    }
    else
    {
        // clip = (2a, 2b, αc + β, c): x_ndc = 2a/c = 2·x0. Far plane at infinity.
        const double alpha = 1.0 - infiniteFarEpsilon;
        const double beta = -(2.0 - infiniteFarEpsilon) * n;
        out.projection.set(2.0, 0.0, 0.0, 0.0,   //
                           0.0, 2.0, 0.0, 0.0,   //
                           0.0, 0.0, alpha, 1.0, //
                           0.0, 0.0, beta, 0.0);
    }
    return out;
}

double chooseNearDistance(const scene::CameraRays& camera, const glm::dvec3& center, double radius)
{
    const double size = std::max(radius, 1e-6);
    const double gap = glm::length(center - camera.location) - radius;
    return std::max(0.5 * gap, 1e-4 * size);
}

} // namespace osgPov::builder
