// SPDX-License-Identifier: MIT
#pragma once
// How the writer spells numbers, vectors, colours and matrices in SDL: shortest text that
// reads back to the same double (so a scene read and written again keeps its values).

#include <osg/Matrixd>
#include <osg/Vec2d>
#include <osg/Vec3d>

#include <string>

namespace osgPov::writer
{

std::string number(double v);
std::string vec2(const osg::Vec2d& v);
std::string vec3(const osg::Vec3d& v);
/// `matrix <…>` for an affine OSG matrix (row vectors, as POV-Ray's own convention).
std::string matrix(const osg::Matrixd& m);
/// `rgb <…>`, or `rgbft <…>` when filter or transmit is non-zero.
std::string colour(const osg::Vec3d& rgb, double filter = 0.0, double transmit = 0.0);
/// The linear value of an 8-bit-style display value (the sRGB curve), for what OSG's fixed
/// function shades in display values and POV-Ray, at assumed_gamma 1, in linear ones.
double srgbToLinear(double v);
osg::Vec3d srgbToLinear(const osg::Vec3d& v);

} // namespace osgPov::writer
