// SPDX-License-Identifier: MIT
#pragma once

// A julia_fractal as POV-Ray 3.7 computes it, in its own space: the orbit of the 4D point
// (x, y, z, w) — w from the slice — under z → f(z) + c in quaternion or hypercomplex algebra,
// the inside test (the orbit stays within the bailout for max_iteration steps), POV-Ray's
// normals (the derivative of the orbit, per algebra and function) and its ray march (distance
// estimates, at least `step` long, then bisection). trace()/inside() and the builder's mesh
// share these.

#include "Object.h"

#include <glm/vec3.hpp>

#include <vector>

namespace osgPov::scene
{

/// The radius of POV-Ray's bounding sphere about the origin (also its box's half size).
double juliaBoundRadius(const JuliaFractal& julia);

/// POV-Ray's inside test.
bool insideJulia(const JuliaFractal& julia, const glm::dvec3& p);

/// A field negative inside the set and positive outside, continuous across its surface (the
/// log of the largest squared orbit norm over the bailout, up to the escape), for meshing. A
/// complex function's z is read as z here (see insideJulia's slip in the .cpp).
double juliaField(const JuliaFractal& julia, const glm::dvec3& p);

/// POV-Ray's normal at `p` (not normalised, may be zero): its formula for a point inside,
/// applied near the surface from either side (the orbit run to the end past the bailout), on
/// the same orbit as juliaField.
glm::dvec3 juliaNormal(const JuliaFractal& julia, const glm::dvec3& p);

struct JuliaHit
{
    double t = 0.0;
    glm::dvec3 normal{0.0}; ///< in the fractal's own space, not normalised
};

/// The surface crossings of the ray o + t·d (own space, d not normalised, t in units of |d|)
/// as POV-Ray's march finds them within the bounding sphere.
std::vector<JuliaHit> juliaHits(const JuliaFractal& julia, const glm::dvec3& o,
                                const glm::dvec3& d);

} // namespace osgPov::scene
