// SPDX-License-Identifier: MIT
// Control-flow directives. Branches not taken are skipped token by token (the tokens of a file
// exist once); loops jump back by index within their own frame.
#include "Parser.h"

#include <algorithm>
#include <cmath>

namespace osgPov::sdl
{

namespace
{

bool opensBlock(std::string_view directive)
{
    return directive == "if" || directive == "ifdef" || directive == "ifndef" ||
           directive == "while" || directive == "for" || directive == "switch" ||
           directive == "macro";
}

bool isDirectiveName(const Token& t)
{
    return t.kind == TokenKind::Keyword || t.kind == TokenKind::Identifier;
}

} // namespace

Parser::Control& Parser::openControl(Control::Kind kind, const scene::SourceLoc& loc)
{
    Control c;
    c.kind = kind;
    c.frameDepth = _tokens.depth();
    c.loc = loc;
    _controls.push_back(c);
    return _controls.back();
}

std::string Parser::skipToDirective(std::initializer_list<const char*> stops, int levels,
                                    const scene::SourceLoc& from, const char* what)
{
    const std::vector<Token>& tokens = _tokens.topTokens();
    const std::size_t end = _tokens.topEnd();
    int depth = levels;
    for (std::size_t i = _tokens.position(); i < end; ++i)
    {
        if (!tokens[i].is(TokenKind::Hash) || i + 1 >= end || !isDirectiveName(tokens[i + 1]))
        {
            continue;
        }
        const std::string_view word = tokens[i + 1].text;
        if (opensBlock(word))
        {
            ++depth;
        }
        else if (word == "end")
        {
            if (--depth == 0)
            {
                _tokens.seek(i + 2);
                return "end";
            }
        }
        else if (depth == 1 &&
                 std::any_of(stops.begin(), stops.end(), [&](const char* s) { return word == s; }))
        {
            _tokens.seek(i + 2);
            return std::string(word);
        }
        ++i; // past the directive name
    }
    fail(from, std::string(what) + " has no matching #end");
}

bool Parser::parseCondition(const char* directive)
{
    return parseDirectiveFloat(directive) != 0.0;
}

double Parser::parseDirectiveFloat(const char* directive)
{
    // `#if (A) <1, 2>`: the parentheses end the value, as POV-Ray reads a directive's argument;
    // whatever follows belongs to the block.
    const scene::SourceLoc loc = peek().loc;
    Value v;
    if (accept(TokenKind::LParen))
    {
        v = parseExpression();
        expect(TokenKind::RParen, ("')' to close the value of " + std::string(directive)).c_str());
    }
    else
    {
        v = parseExpression();
    }
    return toFloat(v, loc, (std::string("value of ") + directive).c_str());
}

void Parser::enterIfBranch(bool condition, const scene::SourceLoc& loc)
{
    while (!condition)
    {
        const std::string stop = skipToDirective({"else", "elseif"}, 1, loc, "#if");
        if (stop == "end")
        {
            return;
        }
        condition = stop == "else" || parseCondition("#elseif");
    }
    openControl(Control::Kind::If, loc);
}

/// #if (CONDITION) ... [#elseif (CONDITION) ...] [#else ...] #end
void Parser::parseIfDirective(const Token& hash)
{
    enterIfBranch(parseCondition("#if"), hash.loc);
}

/// #ifdef (NAME) ... | #ifndef (NAME) ...   NAME may be an array element, NAME[i]
void Parser::parseIfdefDirective(const Token& hash, bool wantDefined)
{
    const Token open = _tokens.next();
    if (!open.is(TokenKind::LParen))
    {
        fail(open.loc, "'(' expected after #ifdef, found " + describeToken(open));
    }
    const Token name = _tokens.next();
    if (!isDirectiveName(name))
    {
        fail(name.loc, "identifier expected in #ifdef, found " + describeToken(name));
    }
    const std::string key(name.text);
    bool defined = _macros.count(key) > 0;
    const Value* v = _symbols.find(key);
    if (v && _tokens.peek().is(TokenKind::LBracket))
    {
        const ArrayRef* array = std::get_if<ArrayRef>(v);
        if (!array || !*array)
        {
            fail(name.loc, "'" + key + "' is not an array");
        }
        defined = (*array)->elements[parseArrayIndex(**array)].has_value();
    }
    else
    {
        defined = defined || v != nullptr;
    }
    expect(TokenKind::RParen, "')' to close #ifdef");
    enterIfBranch(defined == wantDefined, hash.loc);
}

/// #else / #elseif reached at the end of a taken branch: skip to the #end.
/// Inside a #switch clause, #else is a label that execution falls through.
void Parser::parseElseDirective(const Token& hash, const Token& word)
{
    if (_controls.empty() || _controls.back().frameDepth != _tokens.depth())
    {
        fail(hash.loc, "#" + std::string(word.text) + " without #if");
    }
    Control& top = _controls.back();
    if (top.kind == Control::Kind::Switch && word.text == "else")
    {
        return;
    }
    if (top.kind != Control::Kind::If)
    {
        fail(hash.loc, "#" + std::string(word.text) + " without #if");
    }
    const scene::SourceLoc loc = top.loc;
    _controls.pop_back();
    skipToDirective({}, 1, loc, "#if");
}

/// #end: closes an #if or #switch, or runs the next round of a #while or #for.
void Parser::parseEndDirective(const Token& hash)
{
    if (_controls.empty() || _controls.back().frameDepth != _tokens.depth())
    {
        fail(hash.loc, "#end without an open #if, #while, #for, #switch or #macro");
    }
    Control& c = _controls.back();
    if (c.kind == Control::Kind::If || c.kind == Control::Kind::Switch)
    {
        _controls.pop_back();
        return;
    }
    if (++c.iterations > _options.limits.loopIterations)
    {
        fail(c.loc, "loop ran more than " + std::to_string(_options.limits.loopIterations) +
                        " times (raise limit loop_iterations)");
    }
    if (c.kind == Control::Kind::While)
    {
        _tokens.seek(c.resumeAt);
        const scene::SourceLoc loc = c.loc;
        if (!parseCondition("#while"))
        {
            _controls.pop_back();
            skipToDirective({}, 1, loc, "#while");
        }
        return;
    }
    // #for: the variable's current value plus the step, as POV-Ray reads it back each round.
    const Value* v = _symbols.find(c.forName);
    const double* current = v ? std::get_if<double>(v) : nullptr;
    if (!current)
    {
        fail(c.loc, "#for variable '" + c.forName + "' is no longer a float");
    }
    const double value = *current + c.forStep;
    _symbols.local(c.forName, value);
    const bool more = c.forStep > 0.0 ? value <= c.forEnd : value >= c.forEnd;
    if (more)
    {
        _tokens.seek(c.resumeAt);
    }
    else
    {
        _controls.pop_back();
    }
}

/// #while (CONDITION) ... #end
void Parser::parseWhileDirective(const Token& hash)
{
    const std::size_t conditionAt = _tokens.position();
    if (parseCondition("#while"))
    {
        Control& c = openControl(Control::Kind::While, hash.loc);
        c.resumeAt = conditionAt;
    }
    else
    {
        skipToDirective({}, 1, hash.loc, "#while");
    }
}

/// #for (NAME, START, END [, STEP]) ... #end   NAME runs from START while ≤ END (≥ for a
/// negative STEP), a local of the current scope.
void Parser::parseForDirective(const Token& hash)
{
    expect(TokenKind::LParen, "'(' after #for");
    const Token name = _tokens.next();
    if (!name.is(TokenKind::Identifier))
    {
        fail(name.loc, "identifier expected in #for, found " + describeToken(name));
    }
    expect(TokenKind::Comma, "',' after the #for variable");
    const double start = parseFloat();
    expect(TokenKind::Comma, "',' after the #for start");
    const double end = parseFloat();
    double step = 1.0;
    if (accept(TokenKind::Comma))
    {
        const scene::SourceLoc stepLoc = peek().loc;
        step = parseFloat();
        if (step == 0.0 || !std::isfinite(step))
        {
            fail(stepLoc, "#for step must be a non-zero number");
        }
    }
    expect(TokenKind::RParen, "')' to close #for");
    const std::string key(name.text);
    _symbols.local(key, start);
    if (step > 0.0 ? start <= end : start >= end)
    {
        Control& c = openControl(Control::Kind::For, hash.loc);
        c.resumeAt = _tokens.position();
        c.forName = key;
        c.forEnd = end;
        c.forStep = step;
    }
    else
    {
        skipToDirective({}, 1, hash.loc, "#for");
    }
}

/// #switch (VALUE) { #case (V) ... [#break] | #range (LO, HI) ... [#break] } [#else ...] #end
/// A clause without #break falls through into the next one, as in POV-Ray.
void Parser::parseSwitchDirective(const Token& hash)
{
    const double value = parseDirectiveFloat("#switch");
    Control& c = openControl(Control::Kind::Switch, hash.loc);
    c.switchValue = value;
    seekSwitchClause();
}

void Parser::seekSwitchClause()
{
    const Control c = _controls.back();
    for (;;)
    {
        const std::string stop = skipToDirective({"case", "range", "else"}, 1, c.loc, "#switch");
        if (stop == "end")
        {
            _controls.pop_back();
            return;
        }
        if (stop == "else")
        {
            return;
        }
        if (stop == "case")
        {
            if (parseDirectiveFloat("#case") == c.switchValue)
            {
                return;
            }
            continue;
        }
        expect(TokenKind::LParen, "'(' after #range");
        const double lo = parseFloat();
        expect(TokenKind::Comma, "',' in #range");
        const double hi = parseFloat();
        expect(TokenKind::RParen, "')' to close #range");
        if (lo <= c.switchValue && c.switchValue <= hi)
        {
            return;
        }
    }
}

/// #case / #range met while running a clause: fall through (the label is not tested).
void Parser::parseCaseDirective(const Token& hash, const Token& word)
{
    if (_controls.empty() || _controls.back().kind != Control::Kind::Switch ||
        _controls.back().frameDepth != _tokens.depth())
    {
        fail(hash.loc, "#" + std::string(word.text) + " outside #switch");
    }
    // The label is not tested when falling through, but it is read.
    if (word.text == "range")
    {
        expect(TokenKind::LParen, "'(' after #range");
        parseFloat();
        expect(TokenKind::Comma, "',' in #range");
        parseFloat();
        expect(TokenKind::RParen, "')' to close #range");
    }
    else
    {
        parseDirectiveFloat("#case");
    }
}

/// #break: leaves the innermost #switch, #while or #for (and any #if open inside it).
void Parser::parseBreakDirective(const Token& hash)
{
    int levels = 0;
    for (std::size_t i = _controls.size(); i-- > 0;)
    {
        const Control& c = _controls[i];
        if (c.frameDepth != _tokens.depth())
        {
            break;
        }
        ++levels;
        if (c.kind != Control::Kind::If)
        {
            const scene::SourceLoc loc = c.loc;
            _controls.resize(i);
            skipToDirective({}, levels, loc, "#break's block");
            return;
        }
    }
    fail(hash.loc, "#break outside #switch, #while or #for");
}

} // namespace osgPov::sdl
