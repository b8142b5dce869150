// SPDX-License-Identifier: MIT
// mesh_camera: its rays, as POV-Ray casts them (scene::MeshCameraRays), drawn by the plane
// camera they make up when they make one up, else read from cubes around the point they meet.
#include "SceneBuilder.h"

#include "Convert.h"
#include "scene/MeshCameraFit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace osgPov::builder
{

namespace
{

/// How far (in pixels' angle) a ray's line may pass from the cube's centre before the image is
/// said to be drawn approximately.
constexpr double missPixels = 0.5;

/// The rays of the given meshes (all when `mesh` is negative): every pixel's, or every n-th
/// pixel's where there would be more than 2^20 of them (ess-ortho-camera.pov casts 100 a
/// pixel), which is plenty to find where they meet.
std::vector<scene::Ray> raysOf(const scene::MeshCameraRays& rays, int width, int height, int mesh)
{
    const std::size_t all = static_cast<std::size_t>(width) * height * rays.raysPerPixel();
    const std::size_t stride = std::max<std::size_t>(1, (all + (1u << 20) - 1) >> 20);
    std::vector<scene::Ray> out;
    for (std::size_t pixel = 0; pixel < static_cast<std::size_t>(width) * height; pixel += stride)
    {
        const int row = static_cast<int>(pixel / width);
        const int column = static_cast<int>(pixel % width);
        {
            for (int k = 0; k < rays.raysPerPixel(); ++k)
            {
                int from = -1;
                if (const std::optional<scene::Ray> ray = rays.ray(column, row, k, &from))
                {
                    if (mesh < 0 || from == mesh)
                    {
                        out.push_back(*ray);
                    }
                }
            }
        }
    }
    return out;
}

/// The perspective view that holds `rays` (their mean direction, and right and up vectors
/// spanning where they meet a plane across it), for what is aimed by the camera's view (the
/// radiosity's gathering point); false when they spread over a half space or more.
bool enclosingView(const std::vector<scene::Ray>& rays, scene::CameraRays& view)
{
    glm::dvec3 mean(0.0);
    for (const scene::Ray& ray : rays)
    {
        mean += ray.direction;
    }
    if (!(glm::length(mean) > 0.0))
    {
        return false;
    }
    const glm::dvec3 axis = glm::normalize(mean);
    glm::dvec3 e1, e2;
    scene::frameAround(axis, e1, e2);
    glm::dvec2 lo(std::numeric_limits<double>::infinity());
    glm::dvec2 hi(-std::numeric_limits<double>::infinity());
    for (const scene::Ray& ray : rays)
    {
        const double along = glm::dot(ray.direction, axis);
        if (!(along > 0.05))
        {
            return false;
        }
        const glm::dvec2 q(glm::dot(ray.direction, e1) / along,
                           glm::dot(ray.direction, e2) / along);
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
    }
    const glm::dvec2 middle = 0.5 * (lo + hi);
    view.direction = axis + middle.x * e1 + middle.y * e2;
    view.right = (hi.x - lo.x) * e1;
    view.up = (hi.y - lo.y) * e2;
    return true;
}

} // namespace

void SceneBuilder::resolveMeshCamera(const scene::Scene& scene)
{
    _meshRays.reset();
    if (!scene.camera || scene.camera->type != scene::Camera::Type::Mesh || !scene.camera->mesh)
    {
        return;
    }
    const scene::Camera& camera = *scene.camera;
    const scene::MeshCamera& mesh = *camera.mesh;
    const int width = _options.imageWidth;
    const int height = _options.imageHeight;
    auto rays = std::make_shared<scene::MeshCameraRays>(mesh, _rays, width, height);
    if (mesh.maxDistance > 0.0)
    {
        warnNotRendered("camera mesh_camera max distance (rays go as far as any other)",
                        camera.loc);
    }
    const std::vector<scene::Ray> all = raysOf(*rays, width, height, -1);
    const std::optional<scene::RayCentre> centre = scene::rayCentre(all);
    const double nearest = centre ? nearestObjectFrom(scene, centre->point) : 0.0;
    _meshNearest = nearest;
    if (const std::optional<scene::CameraRays> planar =
            scene::planarCameraOf(*rays, width, height, nearest))
    {
        _rays = *planar; // a pinhole or orthographic mesh: that camera, drawn exactly
        if (mesh.raysPerPixel > 1)
        {
            warnNotRendered("camera mesh_camera's " + std::to_string(mesh.raysPerPixel) +
                                " rays a pixel (drawn as their mean ray)",
                            camera.loc);
        }
        return;
    }
    if (!centre)
    {
        warnNotRendered("camera mesh_camera whose rays meet in no point (drawn as a perspective "
                        "camera)",
                        camera.loc);
        _rays.type = scene::Camera::Type::Perspective;
        return;
    }
    if (mesh.raysPerPixel > 16)
    {
        warnNotRendered("camera mesh_camera rays after the 16th of a pixel", camera.loc);
    }
    _meshRays = rays;
    _rays.type = scene::Camera::Type::Mesh;
    _rays.location = centre->point; // what the near plane and the eye's mirror images start from
    enclosingView(all, _rays);      // and the radiosity's aim
}

void SceneBuilder::projectMeshCamera(BuildResult& result,
                                     const std::vector<osg::ref_ptr<osg::Node>>& viewed,
                                     const scene::SourceLoc& loc)
{
    const scene::MeshCameraRays& rays = *_meshRays;
    const int width = _options.imageWidth;
    const int height = _options.imageHeight;
    // Distribution 2 sets cameras side by side, each its own point of view: one cube each.
    // Any other distribution reads one cube around the point all rays meet.
    const int views = rays.distribution() == 2 ? rays.meshCount() : 1;
    double worstMiss = 0.0; // in pixels' angle where the nearest object is
    for (int view = 0; view < views; ++view)
    {
        const int only = views > 1 ? view : -1;
        const std::vector<scene::Ray> own = raysOf(rays, width, height, only);
        const std::optional<scene::RayCentre> centre = scene::rayCentre(own);
        if (own.empty())
        {
            continue;
        }
        const glm::dvec3 eye = centre ? centre->point : _rays.location;
        const auto direction = [&](int column, int row, int k) -> std::optional<glm::dvec3>
        {
            const std::optional<scene::Ray> ray = rays.ray(column, row, k);
            return ray ? std::optional<glm::dvec3>(ray->direction) : std::nullopt;
        };
        const auto owned = [&](int column, int row)
        {
            int from = -1;
            rays.ray(column, row, 0, &from);
            return only < 0 || from == only || (from < 0 && view == 0);
        };
        const ProjectionRays projection = projectionRays(
            direction, rays.raysPerPixel(), width, height, _options.projectionTexelsPerPixel,
            views > 1 ? PixelOwned(owned) : PixelOwned());
        addProjectionCube(result, viewed, eye, projection);
        if (centre)
        {
            // The angle a miss makes, against the pixels' own spacing.
            double reach = 0.0;
            for (const scene::Ray& ray : own)
            {
                reach = std::max(reach, glm::length(ray.origin - eye));
            }
            const double pixelAngle =
                2.0 / std::max(projection.faceSize, 1) * _options.projectionTexelsPerPixel;
            // A miss makes an angle of miss / distance where the nearest object is (or at the
            // faces, if they are farther).
            const double distance =
                std::max(reach, std::isfinite(_meshNearest) ? _meshNearest : reach);
            if (distance > 0.0)
            {
                worstMiss = std::max(worstMiss, centre->miss / distance / pixelAngle);
            }
        }
    }
    if (worstMiss > missPixels)
    {
        std::ostringstream text;
        text.precision(2);
        text << "camera mesh_camera rays that do not meet in one point (read from the point "
                "nearest them all: up to "
             << worstMiss << " pixels off at the nearest object)";
        warnNotRendered(text.str(), loc);
    }
}

} // namespace osgPov::builder
