// SPDX-License-Identifier: MIT
#pragma once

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
};

} // namespace osgPov::sdl
