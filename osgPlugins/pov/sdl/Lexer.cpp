// SPDX-License-Identifier: MIT
#include "Lexer.h"

#include "scene/NumberText.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cstdlib>
#include <sstream>
#include <unordered_map>

namespace osgPov::sdl
{

namespace
{

struct KeywordEntry
{
    Keyword keyword;
    std::string_view spelling;
};

constexpr KeywordEntry keywordTable[] = {
#define OSGPOV_KEYWORD(name, spelling) {Keyword::name, spelling},
#include "Keywords.def"
#undef OSGPOV_KEYWORD
};

const std::unordered_map<std::string_view, Keyword>& keywordMap()
{
    static const std::unordered_map<std::string_view, Keyword> map = []
    {
        std::unordered_map<std::string_view, Keyword> m;
        for (const KeywordEntry& e : keywordTable)
        {
            m.emplace(e.spelling, e.keyword);
        }
        return m;
    }();
    return map;
}

bool isWordStart(char c)
{
    return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}

bool isWordChar(char c)
{
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

bool isDigit(char c)
{
    return c >= '0' && c <= '9';
}

} // namespace

std::string_view keywordSpelling(Keyword keyword)
{
    for (const KeywordEntry& e : keywordTable)
    {
        if (e.keyword == keyword)
        {
            return e.spelling;
        }
    }
    return {};
}

Keyword lookupKeyword(std::string_view text)
{
    const auto& map = keywordMap();
    const auto it = map.find(text);
    return it == map.end() ? Keyword::None : it->second;
}

std::string describeToken(const Token& token)
{
    switch (token.kind)
    {
    case TokenKind::End:
        return "end of file";
    case TokenKind::String:
        return "string \"" + std::string(token.string) + "\"";
    default:
        return "'" + std::string(token.text) + "'";
    }
}

Lexer::Lexer(scene::SourceManager& sources, std::uint32_t fileId, scene::DiagnosticSink& sink)
    : _sources(sources), _text(sources.text(fileId)), _fileId(fileId), _sink(sink)
{
}

std::vector<Token> Lexer::tokenize()
{
    std::vector<Token> tokens;
    // At most about one token per two characters; untouched reserve costs no memory.
    tokens.reserve(_text.size() / 2 + 16);
    for (;;)
    {
        tokens.push_back(next());
        if (tokens.back().kind == TokenKind::End)
        {
            return tokens;
        }
    }
}

scene::SourceLoc Lexer::here() const
{
    return scene::SourceLoc{_fileId, _line, _column};
}

char Lexer::peek(std::size_t ahead) const
{
    return _pos + ahead < _text.size() ? _text[_pos + ahead] : '\0';
}

void Lexer::advance()
{
    if (_pos >= _text.size())
    {
        return;
    }
    if (_text[_pos] == '\n')
    {
        ++_line;
        _column = 1;
    }
    else
    {
        ++_column;
    }
    ++_pos;
}

void Lexer::error(const scene::SourceLoc& loc, std::string message)
{
    _sink.report(scene::Diagnostic{scene::Severity::Error, loc, std::move(message), {}});
}

void Lexer::skipSpaceAndComments()
{
    for (;;)
    {
        const char c = peek();
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v')
        {
            advance();
        }
        else if (c == '/' && peek(1) == '/')
        {
            while (_pos < _text.size() && peek() != '\n')
            {
                advance();
            }
        }
        else if (c == '/' && peek(1) == '*')
        {
            // POV-Ray's block comments nest.
            const scene::SourceLoc start = here();
            int depth = 0;
            do
            {
                if (peek() == '/' && peek(1) == '*')
                {
                    ++depth;
                    advance();
                    advance();
                }
                else if (peek() == '*' && peek(1) == '/')
                {
                    --depth;
                    advance();
                    advance();
                }
                else
                {
                    advance();
                }
            } while (depth > 0 && _pos < _text.size());
            if (depth > 0)
            {
                error(start, "unterminated comment");
            }
        }
        else
        {
            return;
        }
    }
}

Token Lexer::make(TokenKind kind, std::size_t begin)
{
    Token t;
    t.kind = kind;
    t.text = _text.substr(begin, _pos - begin);
    t.loc = _tokenStart;
    return t;
}

Token Lexer::next()
{
    skipSpaceAndComments();
    _tokenStart = here();
    const std::size_t begin = _pos;
    if (_pos >= _text.size())
    {
        return make(TokenKind::End, begin);
    }
    const char c = peek();
    if (isDigit(c) || (c == '.' && isDigit(peek(1))))
    {
        return lexNumber();
    }
    if (isWordStart(c))
    {
        return lexWord();
    }
    if (c == '"')
    {
        return lexString();
    }
    auto single = [&](TokenKind kind)
    {
        advance();
        return make(kind, begin);
    };
    auto pair = [&](char second, TokenKind two, TokenKind one)
    {
        advance();
        if (peek() == second)
        {
            advance();
            return make(two, begin);
        }
        return make(one, begin);
    };
    switch (c)
    {
    case '#':
        return single(TokenKind::Hash);
    case '{':
        return single(TokenKind::LBrace);
    case '}':
        return single(TokenKind::RBrace);
    case '(':
        return single(TokenKind::LParen);
    case ')':
        return single(TokenKind::RParen);
    case '[':
        return single(TokenKind::LBracket);
    case ']':
        return single(TokenKind::RBracket);
    case '<':
        return pair('=', TokenKind::LessEq, TokenKind::Less);
    case '>':
        return pair('=', TokenKind::GreaterEq, TokenKind::Greater);
    case '!':
        return pair('=', TokenKind::NotEqual, TokenKind::Bang);
    case '=':
        return single(TokenKind::Equal);
    case ',':
        return single(TokenKind::Comma);
    case ';':
        return single(TokenKind::Semicolon);
    case '+':
        return single(TokenKind::Plus);
    case '-':
        return single(TokenKind::Minus);
    case '*':
        return single(TokenKind::Star);
    case '/':
        return single(TokenKind::Slash);
    case '?':
        return single(TokenKind::Question);
    case ':':
        return single(TokenKind::Colon);
    case '.':
        return single(TokenKind::Dot);
    case '&':
        return single(TokenKind::Amp);
    case '|':
        return single(TokenKind::Pipe);
    default:
        break;
    }
    advance();
    Token bad = make(TokenKind::Invalid, begin);
    const unsigned code = static_cast<unsigned char>(c);
    std::ostringstream msg;
    if (std::isprint(static_cast<int>(code)))
    {
        msg << "unexpected character '" << c << "'";
    }
    else
    {
        msg << "unexpected character with code " << code;
    }
    error(bad.loc, msg.str());
    return bad;
}

Token Lexer::lexNumber()
{
    const std::size_t begin = _pos;
    while (isDigit(peek()))
    {
        advance();
    }
    if (peek() == '.')
    {
        advance();
        while (isDigit(peek()))
        {
            advance();
        }
    }
    // An exponent only when digits follow: "2e" is the number 2 followed by the word "e".
    if ((peek() == 'e' || peek() == 'E') &&
        (isDigit(peek(1)) || ((peek(1) == '+' || peek(1) == '-') && isDigit(peek(2)))))
    {
        advance();
        if (peek() == '+' || peek() == '-')
        {
            advance();
        }
        while (isDigit(peek()))
        {
            advance();
        }
    }
    Token t = make(TokenKind::Number, begin);
    scene::parseNumber(t.text, t.number); // the lexer matched only digits, '.' and exponent
    return t;
}

Token Lexer::lexWord()
{
    const std::size_t begin = _pos;
    while (isWordChar(peek()))
    {
        advance();
    }
    Token t = make(TokenKind::Identifier, begin);
    const Keyword k = lookupKeyword(t.text);
    if (k != Keyword::None)
    {
        t.kind = TokenKind::Keyword;
        t.keyword = k;
    }
    return t;
}

Token Lexer::lexString()
{
    const std::size_t begin = _pos;
    advance(); // opening quote
    std::string value;
    bool closed = false;
    while (_pos < _text.size())
    {
        const char c = peek();
        if (c == '"')
        {
            advance();
            closed = true;
            break;
        }
        if (c == '\n')
        {
            break;
        }
        if (c == '\\')
        {
            const scene::SourceLoc escapeLoc = here();
            advance();
            const char e = peek();
            advance();
            switch (e)
            {
            case 'n':
                value += '\n';
                break;
            case 't':
                value += '\t';
                break;
            case 'r':
                value += '\r';
                break;
            case 'a':
                value += '\a';
                break;
            case 'b':
                value += '\b';
                break;
            case 'f':
                value += '\f';
                break;
            case 'v':
                value += '\v';
                break;
            case '\\':
                value += '\\';
                break;
            case '"':
                value += '"';
                break;
            case '\'':
                value += '\'';
                break;
            default:
                // POV-Ray keeps unknown escapes as written (Windows paths) and warns.
                _sink.report(scene::Diagnostic{scene::Severity::Warning,
                                               escapeLoc,
                                               std::string("unknown escape '\\") + e + "' kept",
                                               {}});
                value += '\\';
                value += e;
                break;
            }
            continue;
        }
        value += c;
        advance();
    }
    Token t = make(TokenKind::String, begin);
    // Without escapes the value is the text between the quotes: no copy.
    const std::string_view inner = t.text.substr(1, t.text.size() - (closed ? 2 : 1));
    t.string = inner == value ? inner : _sources.keep(std::move(value));
    if (!closed)
    {
        error(t.loc, "unterminated string");
    }
    return t;
}

} // namespace osgPov::sdl
