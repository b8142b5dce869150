// SPDX-License-Identifier: MIT
#include "ParseLimits.h"

#include <algorithm>
#include <cmath>

namespace osgPov::sdl
{

bool setParseLimit(ParseLimits& limits, const std::string& name, double value)
{
    if (!(value >= 1.0) || !std::isfinite(value))
    {
        return false;
    }
    const double capped = std::min(value, 1e15);
    if (name == "loop_iterations")
        limits.loopIterations = static_cast<std::size_t>(capped);
    else if (name == "macro_depth")
        limits.macroDepth = static_cast<int>(std::min(capped, 1e6));
    else if (name == "include_depth")
        limits.includeDepth = static_cast<int>(std::min(capped, 1e6));
    else if (name == "array_elements")
        limits.arrayElements = static_cast<std::size_t>(capped);
    else if (name == "parse_seconds")
        limits.seconds = capped;
    else
        return false;
    return true;
}

const char* parseLimitNames()
{
    return "loop_iterations, macro_depth, include_depth, array_elements, parse_seconds";
}

} // namespace osgPov::sdl
