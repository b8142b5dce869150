// SPDX-License-Identifier: MIT
#pragma once

#include "Token.h"
#include "scene/Diagnostics.h"

#include <vector>

namespace osgPov::sdl
{

/// Turns one file's text into tokens, once: replaying loops and macros is then a jump by index.
/// Skips whitespace, `//` comments and nested `/* */` comments. Reports bad characters,
/// unterminated comments and strings to the sink and goes on.
class Lexer
{
public:
    Lexer(scene::SourceManager& sources, std::uint32_t fileId, scene::DiagnosticSink& sink);

    /// All tokens of the file; the last one is TokenKind::End.
    std::vector<Token> tokenize();

private:
    Token next();
    void skipSpaceAndComments();
    Token lexNumber();
    Token lexWord();
    Token lexString();
    Token make(TokenKind kind, std::size_t begin);
    scene::SourceLoc here() const;
    char peek(std::size_t ahead = 0) const;
    void advance();
    void error(const scene::SourceLoc& loc, std::string message);

    scene::SourceManager& _sources;
    std::string_view _text;
    std::uint32_t _fileId;
    scene::DiagnosticSink& _sink;
    std::size_t _pos = 0;
    std::uint32_t _line = 1;
    std::uint32_t _column = 1;
    scene::SourceLoc _tokenStart;
};

} // namespace osgPov::sdl
