// SPDX-License-Identifier: MIT
#pragma once

#include "ParseLimits.h"

#include <string>
#include <utility>
#include <vector>

namespace osgPov::sdl
{

/// What a parse needs from outside the scene text; filled from osgDB::Options or a command line.
struct ParseOptions
{
    /// Folders searched for #include after the scene's own (POV-Ray's +L / Library_Path).
    std::vector<std::string> libraryPaths;
    /// `Declare=NAME=VALUE` / `-D NAME=VALUE`: floats declared before the scene runs.
    std::vector<std::pair<std::string, double>> declares;
    /// What image_width / image_height read (the output size).
    int imageWidth = 320;
    int imageHeight = 240;
    double clock = 0.0;
    /// Bounds on loops, recursion, includes, arrays and time.
    ParseLimits limits;
    /// The folder of the scene file (searched for #include after the including file's own).
    std::string sceneFolder;
    /// POV-Ray's standard include folder (povray-includes), searched last.
    std::string systemIncludeFolder = "/usr/share/povray-3.7/include";
};

} // namespace osgPov::sdl
