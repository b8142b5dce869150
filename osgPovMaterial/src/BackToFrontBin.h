// SPDX-License-Identifier: MIT
#pragma once

namespace osgPovMaterial
{

/// The name of a render bin that draws its drawables from the farthest to the nearest by their
/// bounds' centres, whatever way the eye space's z axis points: OSG's DepthSortedBin sorts by
/// eye-space −z and so draws back to front only for OSG's right-handed eye, while POV-Ray's
/// camera (left-handed, +z forward) is kept as it is (ARCHITECTURE.md). Registers the bin's
/// prototype on first use.
const char* backToFrontBinName();

} // namespace osgPovMaterial
