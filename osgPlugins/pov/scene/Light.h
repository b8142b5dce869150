// SPDX-License-Identifier: MIT
#pragma once

#include "Math.h"
#include "SourceManager.h"

#include <glm/vec3.hpp>

namespace osgPov::scene
{

/// `area_light <A1>, <A2>, n1, n2 ...` (pov-model.md §4.7): the sample grid spans ±A/2 about
/// the light's location, corners included.
struct AreaLight
{
    glm::dvec3 axis1{0.0};
    glm::dvec3 axis2{0.0};
    int size1 = 1;
    int size2 = 1;
    /// POV-Ray subdivides while the level is below `adaptive` or the corners differ; the default
    /// 100 means every sample is traced.
    int adaptive = 100;
    bool jitter = false;
    bool circular = false;
    bool orient = false;
    bool areaIllumination = false;
};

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
    /// `media_interaction`: whether media scatter this light towards the eye.
    bool mediaInteraction = true;
    /// `media_attenuation`: whether the media and fog on its way dim it.
    bool mediaAttenuation = false;
    double fadeDistance = 0.0;
    double fadePower = 0.0;
    /// Spotlight: the hotspot and falloff half-angles in degrees (defaults 30 and 45).
    /// Cylinder: the hotspot and falloff radii in scene units (defaults 0.75 and 1).
    double radius = 0.0;
    double falloff = 0.0;
    double tightness = 0.0;
    /// Absent (size 1×1, zero axes) for a point-like light.
    AreaLight area;
    bool isArea = false;
    SourceLoc loc;
};

/// Moves the light's points by `transform` and turns its area axes (pov-model.md §4).
inline void transformLight(LightSource& light, const Transform& transform)
{
    light.position = transform.point(light.position);
    light.pointAt = transform.point(light.pointAt);
    light.area.axis1 = transform.direction(light.area.axis1);
    light.area.axis2 = transform.direction(light.area.axis2);
}

} // namespace osgPov::scene
