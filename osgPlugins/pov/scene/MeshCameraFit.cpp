// SPDX-License-Identifier: MIT
#include "MeshCameraFit.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>

namespace osgPov::scene
{

namespace
{

/// How far a fitted ray may stray, in pixels. A pinhole mesh's rays leave its faces' centroids
/// along their normals, which pass the sphere's centre by the centroid's distance from the
/// circumcentre, and the sphere squeezes its faces more toward the edges: up to 0.31 pixels
/// from the best plane camera at 320×240 (camera/mesh_camera/meshcam_persp_compare.pov), 0.73
/// in the corners of ess/ess-persp-camera.pov's tilted faces. A cube, which reads exact
/// directions, blurs every pixel instead: that scene measures 35.95 dB drawn as the plane
/// camera, 17.11 through a cube.
constexpr double fitPixels = 1.0;

/// Pixel (column, row)'s centre as POV-Ray's planar cameras read it: x0, y0 in (−0.5, 0.5).
glm::dvec2 pixelCentre(int column, int row, int width, int height)
{
    return {(column + 0.5) / width - 0.5, 0.5 - (row + 0.5) / height};
}

/// Least squares of v ≈ a + b·x0 + c·y0 over samples (x0, y0, v), two values at once; the
/// largest residual in `worst`. False when the samples do not span a plane.
bool fitAffine(const std::vector<glm::dvec2>& at, const std::vector<glm::dvec2>& value,
               glm::dmat3x2& coefficients, double& worst)
{
    glm::dmat3 normal(0.0);
    glm::dmat3x2 rhs(0.0);
    for (std::size_t i = 0; i < at.size(); ++i)
    {
        const glm::dvec3 basis(1.0, at[i].x, at[i].y);
        normal += glm::outerProduct(basis, basis);
        for (int k = 0; k < 3; ++k)
        {
            rhs[k] += basis[k] * value[i];
        }
    }
    if (!(std::abs(glm::determinant(normal)) > 1e-300))
    {
        return false;
    }
    const glm::dmat3 inverse = glm::inverse(normal);
    for (int k = 0; k < 3; ++k)
    {
        coefficients[k] = inverse[0][k] * rhs[0] + inverse[1][k] * rhs[1] + inverse[2][k] * rhs[2];
    }
    worst = 0.0;
    for (std::size_t i = 0; i < at.size(); ++i)
    {
        const glm::dvec2 fitted =
            coefficients[0] + at[i].x * coefficients[1] + at[i].y * coefficients[2];
        worst = std::max(worst, glm::length(fitted - value[i]));
    }
    return true;
}

/// What an affine fit across the axis gives a plane camera: the offset of the image's centre, the
/// right and up vectors, a pixel's size along them and the largest residual.
struct PlaneFit
{
    glm::dvec3 offset{0.0};
    glm::dvec3 right{0.0};
    glm::dvec3 up{0.0};
    double pixel = 0.0;
    double worst = 0.0;
};

std::optional<PlaneFit> fitPlane(const std::vector<glm::dvec2>& at,
                                 const std::vector<glm::dvec2>& value, const glm::dvec3& e1,
                                 const glm::dvec3& e2, int width, int height)
{
    glm::dmat3x2 fit;
    PlaneFit out;
    if (!fitAffine(at, value, fit, out.worst))
    {
        return std::nullopt;
    }
    out.offset = fit[0].x * e1 + fit[0].y * e2;
    out.right = fit[1].x * e1 + fit[1].y * e2;
    out.up = fit[2].x * e1 + fit[2].y * e2;
    out.pixel = std::min(glm::length(out.right) / width, glm::length(out.up) / height);
    return out;
}

} // namespace

void frameAround(const glm::dvec3& d, glm::dvec3& e1, glm::dvec3& e2)
{
    const glm::dvec3 helper = std::abs(d.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    e1 = glm::normalize(glm::cross(helper, d));
    e2 = glm::cross(d, e1);
}

std::optional<RayCentre> rayCentre(const std::vector<Ray>& rays)
{
    // Σ (I − d dᵀ) c = Σ (I − d dᵀ) o: the point with the least summed squared distance.
    glm::dmat3 a(0.0);
    glm::dvec3 b(0.0);
    for (const Ray& ray : rays)
    {
        const glm::dmat3 across = glm::dmat3(1.0) - glm::outerProduct(ray.direction, ray.direction);
        a += across;
        b += across * ray.origin;
    }
    // Parallel lines leave a singular system: its smallest eigenvalue is near zero, which the
    // determinant shows against the trace's scale.
    const double trace = a[0][0] + a[1][1] + a[2][2];
    if (rays.empty() || !(std::abs(glm::determinant(a)) > 1e-9 * trace * trace * trace))
    {
        return std::nullopt;
    }
    RayCentre out;
    out.point = glm::inverse(a) * b;
    for (const Ray& ray : rays)
    {
        const glm::dvec3 off = out.point - ray.origin;
        out.miss =
            std::max(out.miss, glm::length(off - glm::dot(off, ray.direction) * ray.direction));
    }
    return out;
}

std::optional<CameraRays> planarCameraOf(const MeshCameraRays& rays, int width, int height,
                                         double nearest)
{
    if (width < 2 || height < 2)
    {
        return std::nullopt;
    }
    std::vector<Ray> all;
    std::vector<glm::dvec2> at;
    all.reserve(static_cast<std::size_t>(width) * height);
    glm::dvec3 mean(0.0);
    // Row 0 casts row 1's rays again, and distribution 3 reads the last column half a pixel
    // short (POV-Ray's rounding, MeshCameraRays::ray): they are left out of the fit, and the
    // plane camera draws its own rays there.
    for (int row = 1; row < height; ++row)
    {
        for (int column = 0; column + 1 < width; ++column)
        {
            // Several rays a pixel (a supersampling mesh camera's) count as their mean.
            Ray pixel;
            pixel.direction = glm::dvec3(0.0);
            int cast = 0;
            for (int k = 0; k < rays.raysPerPixel(); ++k)
            {
                if (const std::optional<Ray> ray = rays.ray(column, row, k))
                {
                    pixel.origin = cast == 0 ? ray->origin : pixel.origin + ray->origin;
                    pixel.direction += ray->direction;
                    ++cast;
                }
            }
            if (cast == 0 || !(glm::length(pixel.direction) > 0.0))
            {
                return std::nullopt; // a black pixel: no plane camera leaves one
            }
            pixel.origin /= double(cast);
            pixel.direction = glm::normalize(pixel.direction);
            all.push_back(pixel);
            at.push_back(pixelCentre(column, row, width, height));
            mean += pixel.direction;
        }
    }
    const glm::dvec3 axis = glm::normalize(mean);
    glm::dvec3 e1, e2;
    frameAround(axis, e1, e2);
    std::vector<glm::dvec2> value(all.size());
    CameraRays out;

    const bool parallel =
        std::all_of(all.begin(), all.end(),
                    [&](const Ray& r) { return glm::dot(r.direction, axis) > 1.0 - 1e-12; });
    if (parallel)
    {
        // Orthographic: the origins across the axis are affine in the pixel's centre.
        double nearest = std::numeric_limits<double>::infinity();
        double farthest = -nearest;
        for (std::size_t i = 0; i < all.size(); ++i)
        {
            const glm::dvec3 o = all[i].origin - all.front().origin;
            value[i] = {glm::dot(o, e1), glm::dot(o, e2)};
            nearest = std::min(nearest, glm::dot(o, axis));
            farthest = std::max(farthest, glm::dot(o, axis));
        }
        const std::optional<PlaneFit> fit = fitPlane(at, value, e1, e2, width, height);
        // The origins must lie in one plane across the axis as well.
        if (!fit || !(fit->worst <= fitPixels * fit->pixel) ||
            !(farthest - nearest <= fitPixels * fit->pixel))
        {
            return std::nullopt;
        }
        out.type = Camera::Type::Orthographic;
        out.location = all.front().origin + fit->offset + 0.5 * (nearest + farthest) * axis;
        out.direction = axis;
        out.right = fit->right;
        out.up = fit->up;
    }
    else
    {
        // Perspective: every ray through one point, met by a plane at unit distance along the
        // axis at points affine in the pixel's centre.
        const std::optional<RayCentre> centre = rayCentre(all);
        if (!centre)
        {
            return std::nullopt;
        }
        double reach = 0.0;
        for (std::size_t i = 0; i < all.size(); ++i)
        {
            const double along = glm::dot(all[i].direction, axis);
            if (!(along > 0.05))
            {
                return std::nullopt; // wider than a plane image holds
            }
            const glm::dvec3 q = all[i].direction / along;
            value[i] = {glm::dot(q, e1), glm::dot(q, e2)};
            reach = std::max(reach, glm::length(all[i].origin - centre->point));
        }
        const std::optional<PlaneFit> fit = fitPlane(at, value, e1, e2, width, height);
        // A miss of the centre is an angle of miss / distance; where the nearest object is (or
        // at the faces, if that is farther) it must stay within the same share of a pixel.
        const double distance = std::max(reach, std::isfinite(nearest) ? nearest : reach);
        if (!fit || !(fit->worst <= fitPixels * fit->pixel) ||
            !(centre->miss <= fitPixels * fit->pixel * distance))
        {
            return std::nullopt;
        }
        out.type = Camera::Type::Perspective;
        out.location = centre->point;
        out.direction = axis + fit->offset;
        out.right = fit->right;
        out.up = fit->up;
    }
    if (!(std::abs(glm::determinant(glm::dmat3(out.right, out.up, out.direction))) > 0.0))
    {
        return std::nullopt;
    }
    return out;
}

} // namespace osgPov::scene
