// SPDX-License-Identifier: MIT
#pragma once

#include "ParseOptions.h"
#include "Token.h"
#include "Value.h"

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace osgPov::sdl
{

/// A call the built-in could not evaluate. `argument` is the 0-based argument at fault, or -1
/// when the call as a whole is; the parser reports the message there.
class BuiltinError : public std::runtime_error
{
public:
    BuiltinError(int argument, const std::string& message)
        : std::runtime_error(message), argument(argument)
    {
    }

    int argument;
};

/// What the built-ins read or change outside their arguments.
struct BuiltinContext
{
    const ParseOptions& options;
    /// One state per seed() call; a seed value is an index here (POV-Ray's stream handle).
    std::vector<std::uint32_t>& randomStreams;
    /// file_exists(): whether the parser's include search finds the file.
    std::function<bool(const std::string&)> fileExists;
    /// Warnings the call produced (argument index or -1, message), for the parser to report.
    std::vector<std::pair<int, std::string>> warnings;
};

/// The keywords that take a parenthesised argument list and that callBuiltin() evaluates:
/// float, vector and string functions of POV-Ray 3.7's expressions (abs ... vstr, rand, seed).
bool isBuiltinFunction(Keyword keyword);

/// The fewest and most arguments `keyword` takes; most is -1 when unbounded (max, concat...).
std::pair<int, int> builtinArity(Keyword keyword);

/// Evaluates built-in function `keyword` on `args` (already checked against builtinArity).
/// Throws BuiltinError for a wrong argument type or a domain error POV-Ray rejects.
Value callBuiltin(Keyword keyword, const std::vector<Value>& args, BuiltinContext& context);

/// The keywords that read as a value on their own: pi, true, yes, on, false, no, off, clock,
/// clock_on, now, image_width, image_height.
bool isBuiltinConstant(Keyword keyword);
Value builtinConstant(Keyword keyword, const ParseOptions& options);

/// str(F, L, P) as POV-Ray writes it: printf's "%Lf" (L > 0), "%0-Lf" zero-padded (L < 0),
/// P decimals (6 when P < 0), and %g when the fixed form would pass 255 characters.
std::string formatStr(double value, int width, int precision);

/// C's (int) conversion as POV-Ray's x86 builds do it: truncation, and INT_MIN when the value is
/// out of range or NaN.
int truncateToInt(double value);

} // namespace osgPov::sdl
