// SPDX-License-Identifier: MIT
#include "Parser.h"

namespace osgPov::sdl
{

Value Parser::parseIdentifierValue(const Token& name)
{
    const Value* v = _symbols.find(std::string(name.text));
    if (!v)
    {
        fail(name.loc, "undeclared identifier '" + std::string(name.text) + "'");
    }
    return *v;
}

} // namespace osgPov::sdl
