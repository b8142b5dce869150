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
    _tokens.onPop = [this](TokenStream::FrameKind kind) { onFramePopped(kind); };
}

void Parser::parseFile(std::uint32_t fileId)
{
    Lexer lexer(_sources, fileId, _diagnostics);
    auto tokens = std::make_shared<const std::vector<Token>>(lexer.tokenize());
    _fileTokens[_sources.name(fileId)] = tokens;
    _tokens.pushFile(tokens, TokenStream::FrameKind::File, {});
    while (!peek().is(TokenKind::End))
    {
        parseStatement();
    }
    if (!_controls.empty())
    {
        fail(_controls.back().loc, "this directive has no matching #end");
    }
    _sink.setVersion(_version);
    _sink.setGlobalSettings(_globals);
}

const Token& Parser::peek()
{
    for (;;)
    {
        const Token& t = _tokens.peek();
        if (t.kind != TokenKind::Hash && t.kind != TokenKind::Identifier)
        {
            return t; // the common case: nothing to run or expand
        }
        if (t.is(TokenKind::Hash) && directivesAllowed())
        {
            runDirective();
        }
        else if (t.is(TokenKind::Identifier) && directivesAllowed() && isMacroCall())
        {
            invokeMacro();
        }
        else
        {
            return t;
        }
    }
}

const Token& Parser::next()
{
    peek();
    const Token& t = _tokens.next();
    if (t.is(TokenKind::LBrace))
    {
        ++_braceDepth;
    }
    else if (t.is(TokenKind::RBrace))
    {
        --_braceDepth;
    }
    return t;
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
