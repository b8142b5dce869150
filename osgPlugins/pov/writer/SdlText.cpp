// SPDX-License-Identifier: MIT
#include "SdlText.h"

#include <charconv>
#include <cmath>

namespace osgPov::writer
{

std::string number(double v)
{
    if (!std::isfinite(v))
    {
        return "0"; // POV-Ray has no spelling for them; callers warn before they get here
    }
    if (v == 0.0)
    {
        return "0";
    }
    char buffer[32];
    // Most values come from OSG's float arrays and uniforms: their shortest float spelling
    // ("0.9", not "0.8999999761581421") is the value that was meant.
    const auto asFloat = static_cast<float>(v);
    const auto result = static_cast<double>(asFloat) == v
                            ? std::to_chars(buffer, buffer + sizeof buffer, asFloat)
                            : std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, result.ptr);
}

std::string vec2(const osg::Vec2d& v)
{
    return "<" + number(v.x()) + ", " + number(v.y()) + ">";
}

std::string vec3(const osg::Vec3d& v)
{
    return "<" + number(v.x()) + ", " + number(v.y()) + ", " + number(v.z()) + ">";
}

std::string matrix(const osg::Matrixd& m)
{
    std::string text = "matrix <";
    for (int row = 0; row < 4; ++row)
    {
        for (int column = 0; column < 3; ++column)
        {
            text += number(m(row, column));
            if (row != 3 || column != 2)
            {
                text += ", ";
            }
        }
    }
    return text + ">";
}

std::string colour(const osg::Vec3d& rgb, double filter, double transmit)
{
    if (filter == 0.0 && transmit == 0.0)
    {
        return "rgb " + vec3(rgb);
    }
    return "rgbft <" + number(rgb.x()) + ", " + number(rgb.y()) + ", " + number(rgb.z()) + ", " +
           number(filter) + ", " + number(transmit) + ">";
}

double srgbToLinear(double v)
{
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

osg::Vec3d srgbToLinear(const osg::Vec3d& v)
{
    return {srgbToLinear(v.x()), srgbToLinear(v.y()), srgbToLinear(v.z())};
}

} // namespace osgPov::writer
