// SPDX-License-Identifier: MIT
#pragma once

#include <glm/vec3.hpp>

namespace osgPov::scene
{

/// A POV-Ray colour: RGB in the scene's working space (numbers as written), plus filter and
/// transmit (shared/docs/pov-model.md conventions).
struct Color
{
    glm::dvec3 rgb{0.0};
    double filter = 0.0;
    double transmit = 0.0;

    /// 1 − f − t: how much of the surface itself is seen.
    double opacity() const { return 1.0 - filter - transmit; }
    /// Per-channel see-through factor: rgb·f + t.
    glm::dvec3 rgbTransm() const { return rgb * filter + glm::dvec3(transmit); }
    /// POV-Ray's grey of the colour (`.gray`, pigment_pattern, height fields' pigments).
    double grey() const { return 0.297 * rgb.r + 0.589 * rgb.g + 0.114 * rgb.b; }

    bool operator==(const Color& o) const
    {
        return rgb == o.rgb && filter == o.filter && transmit == o.transmit;
    }
};

} // namespace osgPov::scene
