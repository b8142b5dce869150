// SPDX-License-Identifier: MIT
#pragma once

#include <algorithm>
#include <cstddef>

namespace osgPov::sdl
{

/// Bounds that stop runaway scenes with a clear error instead of a hang or a crash. The
/// defaults let every sample scene of povray-examples through; options can raise them.
struct ParseLimits
{
    /// Iterations of one #while or #for loop.
    std::size_t loopIterations = 10'000'000;
    /// Nested macro calls (recursion included).
    int macroDepth = 200;
    /// Nested #include files.
    int includeDepth = 100;
    /// Elements of one array.
    std::size_t arrayElements = 50'000'000;
    /// Wall-clock seconds for the whole parse.
    double seconds = 600.0;
};

} // namespace osgPov::sdl

#include <string>

namespace osgPov::sdl
{

/// Sets one limit by name: loop_iterations, macro_depth, include_depth, array_elements,
/// parse_seconds. False (and nothing changed) for an unknown name or a value below 1.
bool setParseLimit(ParseLimits& limits, const std::string& name, double value);

/// The names setParseLimit knows, for usage texts.
const char* parseLimitNames();

} // namespace osgPov::sdl
