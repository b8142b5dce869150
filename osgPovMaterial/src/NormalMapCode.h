// SPDX-License-Identifier: MIT
#pragma once

#include <osgPovMaterial/MaterialParams>

#include <string>

namespace osgPovMaterial
{

/// The prefix of a normal map's entry i: its copies of the pattern and tilt code, its uniforms.
std::string normalMapEntryPrefix(std::size_t i);

/// The GLSL that pov_normal.frag's normal map calls: povNNormalMapped(p, n), the unit normal n
/// of the map pattern's space tilted at its point p by the entries the pattern's value picks
/// (every entry, for average), blended by their weights. Entry i's code is its own renamed
/// copies of pov_pattern.frag and pov_normal_tilt.frag (normalMapEntryPrefix), reached through
/// its matrix from this pattern's space; each appears once, for Mesa inlines every call.
std::string normalMapDispatcher(const NormalParams& normal);

} // namespace osgPovMaterial
