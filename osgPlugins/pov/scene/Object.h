// SPDX-License-Identifier: MIT
#pragma once

#include "Math.h"
#include "SourceManager.h"
#include "Texture.h"

#include <glm/vec3.hpp>

#include <variant>

namespace osgPov::scene
{

/// `sphere { <center>, radius }`
struct Sphere
{
    glm::dvec3 center{0.0};
    double radius = 1.0;
};

/// `box { <corner1>, <corner2> }`: corners in any order.
struct Box
{
    glm::dvec3 corner1{0.0};
    glm::dvec3 corner2{1.0};
};

/// `plane { <n>, d }`: the points p with p·n = d. Stored as POV-Ray stores it: the normal made
/// unit length and the distance divided by |n|, so p·normal = distance.
struct Plane
{
    glm::dvec3 normal{0.0, 1.0, 0.0};
    double distance = 0.0;
};

/// The closed set of shapes: std::visit makes every layer handle each one.
using Shape = std::variant<Sphere, Box, Plane>;

/// A finite or infinite object with its texture and transform, in POV-Ray's coordinates.
struct Object
{
    Shape shape;
    Texture texture;
    /// Object space → world space, in the order the modifiers were written.
    Transform transform;
    bool noShadow = false;
    bool doubleIlluminate = false;
    SourceLoc loc;
};

} // namespace osgPov::scene
