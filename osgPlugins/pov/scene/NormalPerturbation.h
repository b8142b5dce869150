// SPDX-License-Identifier: MIT
#pragma once

#include "Noise.h"
#include "Texture.h"

#include <glm/vec3.hpp>

namespace osgPov::scene
{

/// POV-Ray's Perturb_Normal on the CPU, as shaders/pov_normal.frag does it per pixel: `normal`
/// (a unit vector in the pattern's parent space) taken into the pattern's space, tilted by the
/// pattern at `point` (its own formulas for bumps, dents, wrinkles, quilted, ripples and
/// waves; the slope of its value at four points `accuracy` apart for any other), taken back
/// and normalised. A camera's `normal { }` tilts each ray's direction by it at the ray's lens
/// coordinates (scene::primaryRay).
glm::dvec3 perturbedNormal(const NormalPattern& pattern, const glm::dvec3& normal,
                           const glm::dvec3& point, NoiseGenerator sceneGenerator,
                           int waveCount = 10);

} // namespace osgPov::scene
