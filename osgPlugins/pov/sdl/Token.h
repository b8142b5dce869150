// SPDX-License-Identifier: MIT
#pragma once

#include "scene/SourceManager.h"

#include <string>
#include <string_view>

namespace osgPov::sdl
{

/// POV-Ray's reserved words, generated from Keywords.def.
enum class Keyword
{
    None,
#define OSGPOV_KEYWORD(name, spelling) name,
#include "Keywords.def"
#undef OSGPOV_KEYWORD
};

enum class TokenKind
{
    End, ///< end of the file
    Identifier,
    Keyword,
    Number,
    String,
    Hash,      // #
    LBrace,    // {
    RBrace,    // }
    LParen,    // (
    RParen,    // )
    LBracket,  // [
    RBracket,  // ]
    Less,      // <
    Greater,   // >
    LessEq,    // <=
    GreaterEq, // >=
    Equal,     // =
    NotEqual,  // !=
    Comma,     // ,
    Semicolon, // ;
    Plus,      // +
    Minus,     // -
    Star,      // *
    Slash,     // /
    Question,  // ?
    Colon,     // :
    Bang,      // !
    Dot,       // .
    Amp,       // &
    Pipe,      // |
    Invalid    ///< a character the language does not use; the lexer reports it
};

/// One token with its place. `text` views the SourceManager's copy of the file.
struct Token
{
    TokenKind kind = TokenKind::End;
    Keyword keyword = Keyword::None;
    std::string_view text;
    double number = 0.0;
    /// A string literal's value, escapes resolved: a view of the source text, or of a copy the
    /// SourceManager keeps when escapes changed it.
    std::string_view string;
    scene::SourceLoc loc;

    bool is(TokenKind k) const { return kind == k; }
    bool is(Keyword k) const { return kind == TokenKind::Keyword && keyword == k; }
};

/// The spelling of a keyword ("light_source"); "" for Keyword::None.
std::string_view keywordSpelling(Keyword keyword);
/// The keyword spelled `text`, or Keyword::None.
Keyword lookupKeyword(std::string_view text);
/// How a token reads in a message: 'sphere', 'Name', '12.5', '{', end of file.
std::string describeToken(const Token& token);

} // namespace osgPov::sdl
