// SPDX-License-Identifier: MIT
#pragma once

#include "Scene.h"

namespace osgPov::scene
{

/// How a working-space value becomes an output value (pov-model.md §3, §11): with gamma handling
/// on, out = sRGB(v^workingGamma); off (legacy scenes without assumed_gamma), out = v.
struct OutputEncoding
{
    bool gammaHandling = true;
    double workingGamma = 1.0;
    /// `assumed_gamma srgb`: working and file curves are both sRGB, so output is neutral.
    bool workingIsSrgb = false;
    /// Layer attenuation by transparency uses the pre-3.7 formula (§1.2).
    bool legacyTransparency = false;

    /// The power applied before the sRGB curve: workingGamma, or exactly 1 where POV-Ray treats
    /// the power law as neutral (within 1 % of linear).
    double powerBeforeSrgb() const;
    /// Encodes one channel to [0,1] (clipped), as the file writer does before quantising.
    double encode(double v) const;
    /// The 8-bit value POV-Ray writes: floor(255·clip(encode(v)) + 0.5).
    int encode8(double v) const;
};

/// The encoding POV-Ray 3.7 would apply to this scene with its default (sRGB) File_Gamma.
OutputEncoding outputEncodingFor(const Scene& scene);

} // namespace osgPov::scene
