// SPDX-License-Identifier: MIT
#pragma once

#include "scene/Texture.h"

#include <array>
#include <string>
#include <variant>

namespace osgPov::sdl
{

/// A vector of 2 to 5 components; colours are 5-component vectors (r, g, b, filter, transmit)
/// marked `isColor`, as POV-Ray's expressions treat them.
struct Vector
{
    std::array<double, 5> c{0, 0, 0, 0, 0};
    int size = 3;
    bool isColor = false;

    double operator[](int i) const { return c[static_cast<std::size_t>(i)]; }
    double& operator[](int i) { return c[static_cast<std::size_t>(i)]; }
};

/// Everything an SDL identifier or expression can hold so far.
using Value =
    std::variant<double, Vector, std::string, scene::Pigment, scene::Finish, scene::Texture>;

/// "float", "vector", "colour", "string", "pigment", ... for messages.
const char* valueKindName(const Value& value);

} // namespace osgPov::sdl
