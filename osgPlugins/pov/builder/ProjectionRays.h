// SPDX-License-Identifier: MIT
#pragma once

#include "scene/Camera.h"

#include <osg/Image>
#include <osg/ref_ptr>

namespace osgPov::builder
{

/// What a ProjectionCube needs from a camera whose rays share one origin but form no plane
/// image: every pixel's ray as POV-Ray casts it (scene::primaryRay), the cube faces they read
/// and the faces' size.
struct ProjectionRays
{
    /// width × height RGBA float, row 0 the image's bottom: unit direction, alpha 1 where a
    /// ray is cast, else 0.
    osg::ref_ptr<osg::Image> image;
    unsigned faces = 0; ///< bit k: some ray reads cube face k (GL's order +x, −x, +y, ...)
    int faceSize = 0;   ///< texels along a face's edge
};

/// `texelsPerPixel`: how many cube texels span the angle between neighbouring pixels' rays
/// (the geometric mean of the medians across and along the image), at a face's centre; the
/// size is kept within 16 .. 2048.
ProjectionRays projectionRays(const scene::CameraRays& camera, int width, int height,
                              double texelsPerPixel);

} // namespace osgPov::builder
