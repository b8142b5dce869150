// SPDX-License-Identifier: MIT
#pragma once

#include "HeadlessContext.h"
#include "sdl/ParseLimits.h"

#include <string>
#include <utility>
#include <vector>

namespace osgPov::povview
{

/// povview's command line, in its own spelling and in POV-Ray's (+W320 +H240 +Oout.png +Ldir
/// Declare=NAME=VALUE +Iscene.pov).
struct PovviewOptions
{
    std::string scene;
    std::string output = "povview.png";
    int width = 320;
    int height = 240;
    int frames = 10;
    std::string statsPath;
    std::vector<std::pair<std::string, double>> declares;
    std::vector<std::string> libraryPaths;
    headless::Backend backend = headless::Backend::OSMesa;
    /// Parse and build the scene model only (no GL): print counts and parse_ms.
    bool parseOnly = false;
    sdl::ParseLimits limits;
    double csgSeconds = 30.0;        ///< --limit csg_seconds=N: the builder's CSG time limit
    bool shadows = true;             ///< --shadows on|off|dynamic
    bool shadowsEveryFrame = false;  ///< --shadows dynamic: maps rendered every frame (benchmarks)
    unsigned shadowMapSize = 2048;   ///< --shadow-map-size N: the largest shadow map edge
    unsigned shadowAreaSamples = 64; ///< --shadow-area-samples N: exact area grids up to N
    unsigned radiosityProbes = 8;    ///< --radiosity-probes N: radiosity gathered at up to N
    bool shadowAreaFiltered = false; ///< --shadow-area-method grid|filtered
    double tessellationTolerance = 0.01; ///< --tessellation-tolerance PX (BuildOptions)
    double projectionTexels = 2.0;       ///< --projection-texels N (BuildOptions)
    bool sphereImpostors = true;         ///< --sphere-impostors on|off (BuildOptions)
    /// --raw: the same triangles (spheres' rays cast) with one trivial program and no shadows,
    /// the raster cost that the shading is measured against (povbench --table3).
    bool raw = false;
    /// --float-check: the working colour, neither clamped nor encoded, into a 32-bit float
    /// target; --stats reports its non-finite values and range (numerical-stability tests).
    bool floatCheck = false;
    /// --uber: every finish term and light type compiled into every program (the uniforms keep
    /// the results), the "uber-shader" that per-scene variants are measured against.
    bool uber = false;
    bool help = false;
};

/// Parses argv; false with `error` set on a usage error.
bool parsePovviewOptions(const std::vector<std::string>& args, PovviewOptions& options,
                         std::string& error);

const char* povviewUsage();

} // namespace osgPov::povview
