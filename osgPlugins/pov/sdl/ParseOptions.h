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
    /// What `clock` reads (+K).
    double clock = 0.0;
    /// Animation (+KFI/+KFF/+KI/+KF): what clock_on, clock_delta, frame_number, initial_frame,
    /// final_frame, initial_clock and final_clock read. POV-Ray reads 0 for all of them when it
    /// renders a single frame, and so do these defaults.
    bool clockOn = false;
    double clockDelta = 0.0;
    int frameNumber = 0;
    int initialFrame = 0;
    int finalFrame = 0;
    double initialClock = 0.0;
    double finalClock = 0.0;
    /// What input_file_name reads; empty: the name of the scene file being parsed.
    std::string inputFileName;
    /// Bounds on loops, recursion, includes, arrays and time.
    ParseLimits limits;
    /// The folder of the scene file (searched for #include after the including file's own).
    std::string sceneFolder;
    /// POV-Ray's standard include folder (povray-includes), searched last.
    std::string systemIncludeFolder = "/usr/share/povray-3.7/include";
};

} // namespace osgPov::sdl
