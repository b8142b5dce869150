// SPDX-License-Identifier: MIT
#include "Parser.h"

namespace osgPov::sdl
{

Value Parser::parseItemForDeclare()
{
    const Token& t = peek();
    if (t.is(Keyword::Pigment))
    {
        return parsePigment(_defaultTexture.pigment);
    }
    if (t.is(Keyword::Finish))
    {
        return parseFinish(_defaultTexture.finish);
    }
    if (t.is(Keyword::Texture))
    {
        return parseTexture();
    }
    unexpected(t, "#declare (a value or item was expected)");
}

} // namespace osgPov::sdl
