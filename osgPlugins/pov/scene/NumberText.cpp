// SPDX-License-Identifier: MIT
#include "NumberText.h"

#include <charconv>

namespace osgPov::scene
{

bool parseNumber(std::string_view text, double& value)
{
    // std::from_chars never looks at the locale, and is the fastest reader there is: the
    // lexer reads every number of a scene through it.
    const char* begin = text.data();
    const char* end = begin + text.size();
    if (begin != end && *begin == '+')
    {
        ++begin; // from_chars takes no plus sign; POV-Ray's options may have one
    }
    const std::from_chars_result r = std::from_chars(begin, end, value);
    return r.ec == std::errc() && r.ptr == end && begin != end;
}

} // namespace osgPov::scene
