// SPDX-License-Identifier: MIT
#pragma once

// An ovus's geometry as POV-Ray 3.7 builds it, in its own space: two spheres on the y axis and
// the "lemon" between them, the inner part of a spindle torus whose circle (twice the larger
// radius) touches both spheres from outside. In a profile plane (h = distance from the y axis,
// y) the outline is three circular arcs that meet with one tangent. The builder's mesh and
// trace()/inside() share these.

#include "Object.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <vector>

namespace osgPov::scene
{

/// The outline in the profile plane (h, y).
struct OvusProfile
{
    double connectingRadius = 0.0;    ///< twice the larger of the two radii
    glm::dvec2 connectingCentre{0.0}; ///< (−h, y): across the axis from the lemon it turns
    glm::dvec2 bottomJoint{0.0};      ///< where the lemon touches the bottom sphere
    glm::dvec2 topJoint{0.0};         ///< where it touches the top sphere
};

/// The profile; `ovus.topRadius` below twice `ovus.bottomRadius`, both ≥ 0 (the parser's
/// checks).
OvusProfile ovusProfile(const Ovus& ovus);

/// Inside one sphere or the lemon, strictly, as POV-Ray's test.
bool insideOvus(const Ovus& ovus, const glm::dvec3& p);

struct OvusHit
{
    double t = 0.0;
    glm::dvec3 normal{0.0}; ///< in the ovus's own space, unit length
};

/// Every crossing of the line o + t·d (own space, any t) with the outline: the bottom sphere
/// below its joint, the top sphere above its joint, the lemon between them.
std::vector<OvusHit> ovusHits(const Ovus& ovus, const glm::dvec3& o, const glm::dvec3& d);

} // namespace osgPov::scene
