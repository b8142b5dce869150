// SPDX-License-Identifier: MIT
#pragma once

#include <osgPovMaterial/MaterialParams>

#include <string>

namespace osgPovMaterial
{

/// The GLSL that pov_pattern.frag's pigment map (under `prefix`) calls: PREFIX +
/// "PigmentMapBlend" (two entries, weighted) and, for `average`, PREFIX + "PigmentMapAverage"
/// (every entry weighted by its value). Each patterned entry i is evaluated by its own renamed
/// copy of the pattern code, PREFIX + "P<i>", at this pattern's point taken into the entry's
/// space; a solid entry's colour is the map's own. Each entry's code appears once: Mesa inlines
/// every call, and a blend written as two calls of one dispatcher made textures/pigments/
/// pigmap.pov compile for minutes.
std::string pigmentMapDispatcher(const PatternParams& pattern, const std::string& prefix);

} // namespace osgPovMaterial
