// SPDX-License-Identifier: MIT
#include "NumberText.h"

#include <locale>
#include <sstream>
#include <string>

namespace osgPov::scene
{

bool parseNumber(std::string_view text, double& value)
{
    std::istringstream in{std::string(text)};
    in.imbue(std::locale::classic());
    in >> value;
    return !in.fail() && in.peek() == std::char_traits<char>::eof();
}

} // namespace osgPov::scene
