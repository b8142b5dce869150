// SPDX-License-Identifier: MIT
#pragma once

#include "BenchRun.h"

#include <string>

namespace osgPov::bench
{

/// The benchmark scene of the paper's Table 3: a mesh2 of about `triangles` triangles over a
/// floor, one omnidirectional light, in three variants. Level 0 has no light (ambient only),
/// level 1 the light with shadows, level 2 also a reflective floor with max_trace_level 5.
/// Writes DIR/table3_mesh.inc and DIR/level0.pov … level2.pov; returns the triangle count.
int writeTable3Scenes(const std::string& dir, int triangles);

/// `povbench --table3`: renders the three levels with POV-Ray and osgPov, and the same
/// triangles with povview --raw (the raster cost without shading), and prints the table beside
/// the paper's figures; also writes OUT/table3.json and OUT/table3.md. Returns the exit code.
int runTable3(const BenchSettings& settings, int triangles);

} // namespace osgPov::bench
