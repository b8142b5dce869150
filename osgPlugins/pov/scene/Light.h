// SPDX-License-Identifier: MIT
#pragma once

#include "SourceManager.h"

#include <glm/vec3.hpp>

namespace osgPov::scene
{

/// `light_source { <position>, colour ... }` (pov-model.md §4; defaults §2.3).
/// The colour is a plain multiplier; values above 1 and below 0 are allowed.
struct LightSource
{
    enum class Type
    {
        Point,
        Spot,
        Cylinder
    };

    Type type = Type::Point;
    glm::dvec3 position{0.0};
    glm::dvec3 color{0.0}; // no colour written parses as black
    glm::dvec3 pointAt{0.0, 0.0, 1.0};
    bool parallel = false;
    bool shadowless = false;
    double fadeDistance = 0.0;
    double fadePower = 0.0;
    SourceLoc loc;
};

} // namespace osgPov::scene
