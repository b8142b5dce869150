// SPDX-License-Identifier: MIT
#include "CameraExport.h"

#include "SdlText.h"

#include <cmath>

namespace osgPov::writer
{

namespace
{

/// The world point at normalised device coordinates (x, y, z).
osg::Vec3d unproject(const osg::Matrixd& inverseViewProjection, double x, double y, double z)
{
    const osg::Vec4d h = osg::Vec4d(x, y, z, 1.0) * inverseViewProjection;
    return osg::Vec3d(h.x(), h.y(), h.z()) / h.w();
}

/// Twelve significant digits: what inverting the matrices leaves past them is rounding noise
/// (a look-at from <2, -20, 3> comes back as 2.0000000000000004).
osg::Vec3d tidy(const osg::Vec3d& v)
{
    const auto round = [](double x)
    {
        if (x == 0.0 || !std::isfinite(x))
        {
            return x;
        }
        const double scale = std::pow(10.0, 11 - std::floor(std::log10(std::abs(x))));
        return std::round(x * scale) / scale;
    };
    return {round(v.x()), round(v.y()), round(v.z())};
}

} // namespace

std::string cameraText(const osg::Matrixd& view, const osg::Matrixd& projection,
                       const osg::Matrixd& toPov, bool& offCentre)
{
    const osg::Matrixd inverse = osg::Matrixd::inverse(view * projection);
    const bool perspective = projection(3, 3) == 0.0;
    offCentre = std::abs(projection(2, 0)) > 1e-9 || std::abs(projection(2, 1)) > 1e-9;
    // POV-Ray's ray through NDC (x, y) is direction + x/2 · right + y/2 · up: read the three
    // off a plane of constant depth, where NDC is affine in the world.
    const double depth = perspective ? 0.0 : -1.0;
    const osg::Vec3d centre = unproject(inverse, 0.0, 0.0, depth);
    const osg::Vec3d right = (unproject(inverse, 1.0, 0.0, depth) - centre) * 2.0;
    const osg::Vec3d up = (unproject(inverse, 0.0, 1.0, depth) - centre) * 2.0;
    osg::Vec3d location;
    osg::Vec3d direction;
    if (perspective)
    {
        location = osg::Matrixd::inverse(view).getTrans();
        direction = centre - location;
    }
    else
    {
        location = centre;
        direction = unproject(inverse, 0.0, 0.0, 1.0) - centre;
        direction.normalize();
    }
    // Directions go through the 3×3 part only.
    const auto v = [&](const osg::Vec3d& d) { return osg::Matrixd::transform3x3(d, toPov); };
    return std::string("camera { ") + (perspective ? "perspective" : "orthographic") +
           "\n  location " + vec3(tidy(location * toPov)) + "\n  direction " +
           vec3(tidy(v(direction))) + "\n  right " + vec3(tidy(v(right))) + "\n  up " +
           vec3(tidy(v(up))) + "\n}\n";
}

} // namespace osgPov::writer
