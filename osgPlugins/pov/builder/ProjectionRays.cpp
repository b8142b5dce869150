// SPDX-License-Identifier: MIT
#include "ProjectionRays.h"

#include "scene/CameraRay.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace osgPov::builder
{

namespace
{

double angleBetween(const glm::dvec3& a, const glm::dvec3& b)
{
    return std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0));
}

/// The median of the angles that are not 0 (cylinder 3 and 4 repeat a ray along their axis; 10^-6
/// is far below any pixel), or 0 when there is none.
double median(std::vector<double>& angles)
{
    angles.erase(std::remove_if(angles.begin(), angles.end(), [](double a) { return !(a > 1e-6); }),
                 angles.end());
    if (angles.empty())
    {
        return 0.0;
    }
    std::nth_element(angles.begin(), angles.begin() + angles.size() / 2, angles.end());
    return angles[angles.size() / 2];
}

} // namespace

ProjectionRays projectionRays(const scene::CameraRays& camera, int width, int height,
                              double texelsPerPixel)
{
    const RayDirection direction = [&](int column, int row, int) -> std::optional<glm::dvec3>
    {
        const std::optional<scene::Ray> ray = scene::primaryRay(camera, column, row, width, height);
        const double length = ray ? glm::length(ray->direction) : 0.0;
        if (!(length > 0.0) || !std::isfinite(length))
        {
            return std::nullopt;
        }
        return ray->direction / length;
    };
    return projectionRays(direction, 1, width, height, texelsPerPixel);
}

ProjectionRays projectionRays(const RayDirection& direction, int raysPerPixel, int width,
                              int height, double texelsPerPixel, const PixelOwned& owned)
{
    ProjectionRays out;
    out.raysPerPixel = std::max(raysPerPixel, 1);
    out.image = new osg::Image;
    out.image->allocateImage(width, height * out.raysPerPixel, 1, GL_RGBA, GL_FLOAT);
    out.image->setInternalTextureFormat(GL_RGBA32F_ARB);
    auto* texels = reinterpret_cast<float*>(out.image->data());
    const auto texelOf = [&](int column, int row, int k)
    {
        const std::size_t layerRow = static_cast<std::size_t>(k) * height + (height - 1 - row);
        return texels + (layerRow * width + column) * 4;
    };
    // The directions of the row above (zero where it casts none), for the vertical spacing.
    std::vector<glm::dvec3> above(static_cast<std::size_t>(width), glm::dvec3(0.0));
    std::vector<double> across; // angles between horizontal neighbours' rays
    std::vector<double> along;  // and between vertical ones
    for (int row = 0; row < height; ++row)
    {
        glm::dvec3 left(0.0);
        bool leftTraced = false;
        for (int column = 0; column < width; ++column)
        {
            if (owned && !owned(column, row))
            {
                for (int k = 0; k < out.raysPerPixel; ++k)
                {
                    float* texel = texelOf(column, row, k);
                    std::fill(texel, texel + 3, 0.0f);
                    texel[3] = -1.0f;
                }
                above[static_cast<std::size_t>(column)] = glm::dvec3(0.0);
                leftTraced = false;
                continue;
            }
            std::optional<glm::dvec3> first;
            for (int k = 0; k < out.raysPerPixel; ++k)
            {
                float* texel = texelOf(column, row, k);
                const std::optional<glm::dvec3> ray = direction(column, row, k);
                if (k == 0)
                {
                    first = ray;
                }
                if (!ray)
                {
                    std::fill(texel, texel + 4, 0.0f);
                    continue;
                }
                texel[0] = static_cast<float>(ray->x);
                texel[1] = static_cast<float>(ray->y);
                texel[2] = static_cast<float>(ray->z);
                texel[3] = 1.0f;
            }
            // The spacing is measured on each pixel's first ray.
            if (!first)
            {
                above[static_cast<std::size_t>(column)] = glm::dvec3(0.0);
                leftTraced = false;
                continue;
            }
            const glm::dvec3 d = *first;
            if (leftTraced)
            {
                across.push_back(angleBetween(d, left));
            }
            glm::dvec3& up = above[static_cast<std::size_t>(column)];
            if (up != glm::dvec3(0.0))
            {
                along.push_back(angleBetween(d, up));
            }
            up = d;
            left = d;
            leftTraced = true;
        }
    }
    // A face's centre texel spans 2 / size radians; where the rays spread unevenly (a
    // cylinder's axis against its arc) the geometric mean of the two spacings sets the size.
    const double a = median(across);
    const double b = median(along);
    const double spacing = a > 0.0 && b > 0.0 ? std::sqrt(a * b) : std::max(a, b);
    const double size = spacing > 0.0 ? std::ceil(2.0 * texelsPerPixel / spacing) : 2048.0;
    out.faceSize = static_cast<int>(std::clamp(size, 16.0, 2048.0));
    return out;
}

} // namespace osgPov::builder
