// SPDX-License-Identifier: MIT
#include "Parser.h"

#include "Lexer.h"

namespace osgPov::sdl
{

Parser::Parser(scene::SourceManager& sources, scene::DiagnosticSink& diagnostics,
               scene::SceneSink& sink, const ParseOptions& options)
    : _sources(sources), _diagnostics(diagnostics), _sink(sink), _options(options)
{
    for (const auto& [name, value] : _options.declares)
    {
        _symbols.declare(name, value);
    }
}

void Parser::parseFile(std::uint32_t fileId)
{
    Lexer lexer(_sources, fileId, _diagnostics);
    auto tokens = std::make_shared<const std::vector<Token>>(lexer.tokenize());
    _tokens.push(tokens);
    while (!peek().is(TokenKind::End))
    {
        parseStatement();
    }
    _sink.setVersion(_version);
    _sink.setGlobalSettings(_globals);
}

const Token& Parser::peek()
{
    // Directives run wherever they appear, even inside a statement. Inside a directive's own
    // expression a '#' is left for that directive to reject.
    while (_directiveDepth == 0 && _tokens.peek().is(TokenKind::Hash))
    {
        runDirective();
    }
    return _tokens.peek();
}

Token Parser::next()
{
    peek();
    return _tokens.next();
}

bool Parser::accept(TokenKind kind)
{
    if (peek().is(kind))
    {
        next();
        return true;
    }
    return false;
}

bool Parser::accept(Keyword keyword)
{
    if (peek().is(keyword))
    {
        next();
        return true;
    }
    return false;
}

Token Parser::expect(TokenKind kind, const char* what)
{
    if (!peek().is(kind))
    {
        fail(peek().loc, std::string(what) + " expected, found " + describeToken(peek()));
    }
    return next();
}

void Parser::fail(const scene::SourceLoc& loc, const std::string& message)
{
    throw scene::FatalError(
        scene::Diagnostic{scene::Severity::Error, loc, message, _tokens.trail()});
}

void Parser::unexpected(const Token& token, const std::string& context)
{
    fail(token.loc, "unexpected " + describeToken(token) + " in " + context);
}

void Parser::warn(const scene::SourceLoc& loc, const std::string& message)
{
    _diagnostics.report(scene::Diagnostic{scene::Severity::Warning, loc, message, _tokens.trail()});
}

} // namespace osgPov::sdl
