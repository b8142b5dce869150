// SPDX-License-Identifier: MIT
#include "Parser.h"

#include "DepthCounter.h"

#include <cmath>

namespace osgPov::sdl
{

/// directive := '#' ( version F [;] | declare NAME = VALUE [;] | local NAME = VALUE [;] |
///                     undef NAME )
void Parser::runDirective()
{
    const DepthCounter directive(_directiveDepth);
    const Token hash = _tokens.next();
    const Token word = _tokens.next();
    if (word.is(Keyword::Version))
    {
        parseVersionDirective();
    }
    else if (word.is(Keyword::Declare) || word.is(Keyword::Local))
    {
        parseDeclareDirective(word.is(Keyword::Local));
    }
    else if (word.is(Keyword::Undef))
    {
        const Token name = _tokens.next();
        if (!name.is(TokenKind::Identifier))
        {
            fail(name.loc, "identifier expected after #undef, found " + describeToken(name));
        }
        if (!_symbols.undef(std::string(name.text)))
        {
            warn(name.loc, "#undef of '" + std::string(name.text) + "', which is not declared");
        }
    }
    else if (word.kind == TokenKind::Keyword)
    {
        // TODO(sdl): the remaining directives arrive with the SDL front end (#3).
        fail(hash.loc, "directive '#" + std::string(word.text) + "' is not supported yet");
    }
    else
    {
        fail(hash.loc, "directive name expected after '#', found " + describeToken(word));
    }
}

/// #version F [;]   sets the language version (POV-Ray keeps it ×100: 3.7 → 370)
void Parser::parseVersionDirective()
{
    const scene::SourceLoc loc = _tokens.peek().loc;
    const double v = parseFloat();
    if (!(v >= 1.0 && v < 100.0))
    {
        fail(loc, "#version expects a POV-Ray version such as 3.7");
    }
    _version.value = static_cast<int>(std::lround(v * 100.0));
    _version.set = true;
    accept(TokenKind::Semicolon);
}

/// #declare NAME = ( EXPRESSION | pigment {...} | finish {...} | texture {...} ) [;]
/// #local   NAME = ...
void Parser::parseDeclareDirective(bool local)
{
    const Token name = _tokens.next();
    if (name.kind == TokenKind::Keyword)
    {
        fail(name.loc, "cannot declare '" + std::string(name.text) + "': it is a reserved word");
    }
    if (!name.is(TokenKind::Identifier))
    {
        fail(name.loc, "identifier expected after #declare, found " + describeToken(name));
    }
    expect(TokenKind::Equal, "'='");
    const Value value = startsExpression(peek()) ? parseExpression() : parseItemForDeclare();
    accept(TokenKind::Semicolon);
    const std::string key(name.text);
    if (local)
    {
        _symbols.local(key, value);
    }
    else
    {
        _symbols.declare(key, value);
    }
}

} // namespace osgPov::sdl
