// SPDX-License-Identifier: MIT
#pragma once

#include "scene/Camera.h"

#include <glm/vec3.hpp>
#include <osg/Image>
#include <osg/ref_ptr>

#include <functional>
#include <optional>

namespace osgPov::builder
{

/// What a ProjectionCube needs from a camera whose rays share one origin but form no plane
/// image: every pixel's ray as POV-Ray casts it (scene::primaryRay) and the faces' size.
struct ProjectionRays
{
    /// width × (height · raysPerPixel) RGBA float, one width × height layer per ray of a
    /// pixel, row 0 the image's bottom: unit direction, alpha 1 where a ray is cast, 0 where
    /// none is, −1 where another pass draws the pixel.
    osg::ref_ptr<osg::Image> image;
    int raysPerPixel = 1;
    int faceSize = 0; ///< texels along a face's edge
};

/// `texelsPerPixel`: how many cube texels span the angle between neighbouring pixels' rays
/// (the geometric mean of the medians across and along the image), at a face's centre; the
/// size is kept within 16 .. 2048.
ProjectionRays projectionRays(const scene::CameraRays& camera, int width, int height,
                              double texelsPerPixel);

/// Ray k of pixel (column, row), row 0 at the top: its unit direction, or nothing where none is
/// cast.
using RayDirection = std::function<std::optional<glm::dvec3>(int column, int row, int k)>;
/// Whether this pass draws pixel (column, row).
using PixelOwned = std::function<bool(int column, int row)>;

/// The same for any rays (a mesh camera's): up to `raysPerPixel` a pixel, averaged by the
/// screen pass; `owned` (when given) says which pixels this pass draws.
ProjectionRays projectionRays(const RayDirection& direction, int raysPerPixel, int width,
                              int height, double texelsPerPixel, const PixelOwned& owned = {});

} // namespace osgPov::builder
