// SPDX-License-Identifier: MIT
#pragma once

#include "GenericItem.h"
#include "Media.h"

#include <glm/vec3.hpp>

#include <optional>
#include <vector>

namespace osgPov::scene
{

struct Object;

/// An object's `interior { ior fade_distance fade_power fade_colour ... }` (pov-model.md
/// §1.11): what a transmitted ray meets inside it. Read from the object's untyped
/// `interior {}` (or `material { interior {} }`) block, declared interiors included.
struct Interior
{
    double ior = 1.0;
    double fadeDistance = 0.0; ///< 0: no fade
    double fadePower = 0.0;
    glm::dvec3 fadeColor{0.0};
    /// Its media, in the order written (POV-Ray sums what each gives along a ray).
    std::vector<Media> media;
    /// What it has that is not drawn (dispersion, caustics).
    bool dispersion = false;
    bool caustics = false;

    /// Whether some media of it does anything.
    bool mediaAct() const
    {
        for (const Media& m : media)
        {
            if (m.acts())
            {
                return true;
            }
        }
        return false;
    }
    /// Whether a transmitted ray bends at the surface.
    bool refracts() const { return ior != 1.0; }
    /// The share of light left after `distance` inside (POV-Ray's fade; 1 without one).
    glm::dvec3 fade(double distance) const;
};

/// The interior of `object`, from its own `interior {}` or its `material {}`'s; none when it
/// has neither.
std::optional<Interior> interiorOf(const Object& object);

} // namespace osgPov::scene
