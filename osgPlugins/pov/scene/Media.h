// SPDX-License-Identifier: MIT
#pragma once

#include "GenericItem.h"
#include "Texture.h"

#include <glm/vec3.hpp>

#include <vector>

namespace osgPov::scene
{

/// One `media { ... }` of an interior: what a ray crossing the object meets inside it. The
/// light it sends along the ray and the share it lets through follow POV-Ray 3.7's model: at a
/// point p of density d(p) (a colour), the medium emits d·emission, scatters d·scattering of
/// each light towards the eye (times the phase of `scatteringType`) and takes
/// d·(absorption + extinction·scattering) out of the ray per unit of length.
struct Media
{
    /// POV-Ray's scattering types: 1 isotropic, 2 Mie hazy, 3 Mie murky, 4 Rayleigh,
    /// 5 Henyey-Greenstein (with `eccentricity`).
    enum class Scattering
    {
        Isotropic = 1,
        MieHazy = 2,
        MieMurky = 3,
        Rayleigh = 4,
        HenyeyGreenstein = 5,
    };
    glm::dvec3 absorption{0.0};
    glm::dvec3 emission{0.0};
    glm::dvec3 scattering{0.0};
    Scattering scatteringType = Scattering::Isotropic;
    double eccentricity = 0.0;
    /// The share of `scattering` that also leaves the ray (`extinction`, default 1).
    double extinction = 1.0;
    /// POV-Ray's sampling (`intervals`, `samples` min, max, `method`): how finely POV-Ray
    /// samples; a renderer that integrates finer needs none of them.
    int intervals = 10;
    int minSamples = 1;
    int maxSamples = 1;
    int method = 1;
    /// The densities, multiplied channel by channel (none: 1 everywhere). Each pattern's
    /// transform maps pattern space to the object's own space: the density's transforms, then
    /// the media's written after it.
    std::vector<Pigment> densities;
    /// Parts of a density that have no typed form (density_file, ...): the media is then
    /// drawn with the other densities only.
    GenericItemRef unrendered;

    /// What it takes out of a ray per unit of length at density 1.
    glm::dvec3 extinctionCoefficient() const { return absorption + extinction * scattering; }
    /// Whether anything happens in it at all.
    bool acts() const
    {
        return absorption != glm::dvec3(0.0) || emission != glm::dvec3(0.0) ||
               scattering != glm::dvec3(0.0);
    }
};

/// The media of a `media { ... }` block (a declared one first, then what follows changes it,
/// as POV-Ray copies the declared media, then parses on), added to `out`.
void addMedia(const GenericItem& block, std::vector<Media>& out);

} // namespace osgPov::scene
