// SPDX-License-Identifier: MIT
#pragma once

#include "BenchRun.h"

#include <string>
#include <vector>

namespace osgPov::bench
{

/// Draws the report's plots with gnuplot (Debian's gnuplot-nox) into OUT: error against osgPov
/// frame time per scene (PSNR and FLIP), and for each knob the curve of error against frame time
/// over its values, a line per scene. Data and scripts stay in OUT/plots. Returns the PNG names
/// relative to OUT; `warning` says why there are none when gnuplot is missing or fails.
std::vector<std::string> drawPlots(const std::vector<BenchRun>& runs, const BenchSettings& settings,
                                   std::string& warning);

} // namespace osgPov::bench
