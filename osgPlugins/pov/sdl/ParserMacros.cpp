// SPDX-License-Identifier: MIT
// Identifiers: plain values, array elements and macro calls. A macro call substitutes the
// macro's body tokens in a new scope (POV-Ray's macros are token substitution with dynamic
// scoping), so a body can be an expression, statements or both.
#include "Parser.h"

#include <cmath>
#include <cstdio>

namespace osgPov::sdl
{

namespace
{
bool isWord(const Token& t, std::string_view word)
{
    return (t.kind == TokenKind::Keyword || t.kind == TokenKind::Identifier) && t.text == word;
}
} // namespace

Value Parser::parseIdentifierValue(const Token& name)
{
    const std::string key(name.text);
    if (_macros.count(key) && _tokens.peek().is(TokenKind::LParen))
    {
        invokeMacroAfterName(name);
        return parsePrimary(); // the body's tokens continue the expression
    }
    const Value* v = _symbols.find(key);
    if (!v)
    {
        if (_macros.count(key))
        {
            fail(name.loc, "macro '" + key + "' called without its argument list '( )'");
        }
        fail(name.loc, "undeclared identifier '" + key + "'");
    }
    // Copied before looking at the next token: that look may close the macro or include
    // whose scope holds the value (`#macro M() #local A = ...; A #end`).
    const Value value = *v;
    if (const ItemRef* item = std::get_if<ItemRef>(&value);
        item && *item && (*item)->keyword == "function" && _tokens.peek().is(TokenKind::LParen))
    {
        return parseUserFunctionCall(name, *item);
    }
    const ArrayRef* array = std::get_if<ArrayRef>(&value);
    if (!array || !*array || !_tokens.peek().is(TokenKind::LBracket))
    {
        return value;
    }
    const ArrayRef keep = *array; // the element read may run code that redeclares the name
    const std::size_t index = parseArrayIndex(*keep);
    if (!keep->elements[index])
    {
        fail(name.loc, "array element of '" + key + "' used before it was given a value");
    }
    return *keep->elements[index];
}

std::size_t Parser::parseArrayIndex(const ArrayValue& array)
{
    std::size_t flat = 0;
    for (std::size_t d = 0; d < array.dimensions.size(); ++d)
    {
        expect(TokenKind::LBracket, "'[' (one index per array dimension)");
        const scene::SourceLoc at = peek().loc;
        const double i = parseFloat();
        expect(TokenKind::RBracket, "']'");
        if (!(i >= 0.0) || i >= static_cast<double>(array.dimensions[d]))
        {
            // Formatted as a float: an infinite or huge index has no integer form.
            char index[64];
            std::snprintf(index, sizeof(index), "%.15g", std::isfinite(i) ? std::trunc(i) : i);
            fail(at, std::string("array index ") + index + " out of range 0.." +
                         std::to_string(array.dimensions[d] - 1));
        }
        flat = flat * array.dimensions[d] + static_cast<std::size_t>(i);
    }
    return flat;
}

/// array '[' N ']' { '[' M ']' } [ '{' ELEMENT { ',' ELEMENT } '}' ]   (nested per dimension)
Value Parser::parseArrayLiteral()
{
    const Token word = next();
    auto array = std::make_shared<ArrayValue>();
    std::size_t total = 1;
    while (peek().is(TokenKind::LBracket))
    {
        next();
        const scene::SourceLoc at = peek().loc;
        const double n = parseFloat();
        expect(TokenKind::RBracket, "']'");
        if (!(n >= 1.0) || n > static_cast<double>(_options.limits.arrayElements))
        {
            fail(at,
                 "array size must be from 1 to " + std::to_string(_options.limits.arrayElements));
        }
        array->dimensions.push_back(static_cast<std::size_t>(n));
        total *= array->dimensions.back();
        if (total > _options.limits.arrayElements)
        {
            fail(word.loc, "array of more than " + std::to_string(_options.limits.arrayElements) +
                               " elements (raise limit array_elements)");
        }
    }
    if (array->dimensions.empty())
    {
        fail(word.loc, "array needs its size: array[N]");
    }
    array->elements.resize(total);
    if (peek().is(TokenKind::LBrace))
    {
        std::size_t nextElement = 0;
        parseArrayInitializer(*array, 0, nextElement);
    }
    return array;
}

void Parser::parseArrayInitializer(ArrayValue& array, std::size_t dimension, std::size_t& next)
{
    const Token open = expect(TokenKind::LBrace, "'{' of an array initializer");
    const std::size_t count = array.dimensions[dimension];
    for (std::size_t i = 0; i < count; ++i)
    {
        if (i > 0)
        {
            accept(TokenKind::Comma); // optional, as between POV-Ray's other values
        }
        if (dimension + 1 < array.dimensions.size())
        {
            parseArrayInitializer(array, dimension + 1, next);
        }
        else
        {
            array.elements[next++] = parseDeclarableValue();
        }
    }
    accept(TokenKind::Comma);
    if (!peek().is(TokenKind::RBrace))
    {
        fail(peek().loc, "'}' expected: the initializer has more elements than the array's " +
                             std::to_string(count) + " (opened at line " +
                             std::to_string(open.loc.line) + ")");
    }
    this->next();
}

bool Parser::isMacroCall()
{
    const Token& t = _tokens.peek();
    return !_macros.empty() && _macros.find(t.text) != _macros.end() &&
           _tokens.peekSecond().is(TokenKind::LParen);
}

/// #macro NAME ( [optional] PARAM { , [optional] PARAM } ) BODY #end
void Parser::parseMacroDirective(const Token& hash)
{
    const Token name = _tokens.next();
    if (!name.is(TokenKind::Identifier))
    {
        fail(name.loc, "macro name expected after #macro, found " + describeToken(name));
    }
    Macro macro;
    macro.loc = name.loc;
    const Token open = _tokens.next();
    if (!open.is(TokenKind::LParen))
    {
        fail(open.loc, "'(' expected after the macro name, found " + describeToken(open));
    }
    if (!_tokens.peek().is(TokenKind::RParen))
    {
        for (;;)
        {
            Token p = _tokens.next();
            Macro::Parameter parameter;
            if (isWord(p, "optional"))
            {
                parameter.optional = true;
                p = _tokens.next();
            }
            if (!p.is(TokenKind::Identifier))
            {
                fail(p.loc, "parameter name expected, found " + describeToken(p));
            }
            parameter.name = std::string(p.text);
            macro.parameters.push_back(parameter);
            const Token sep = _tokens.next();
            if (sep.is(TokenKind::RParen))
            {
                break;
            }
            if (!sep.is(TokenKind::Comma))
            {
                fail(sep.loc,
                     "',' or ')' expected in the parameter list, found " + describeToken(sep));
            }
        }
    }
    else
    {
        _tokens.next();
    }
    macro.tokens = _tokens.topTokensShared();
    macro.bodyBegin = _tokens.position();
    skipToDirective({}, 1, hash.loc, "#macro");
    macro.bodyEnd = _tokens.position() - 2; // the '#' of its #end
    _macros[std::string(name.text)] = std::move(macro);
}

void Parser::invokeMacro()
{
    invokeMacroAfterName(_tokens.next());
}

void Parser::invokeMacroAfterName(const Token& name)
{
    _tokens.next();                                         // '('
    const Macro macro = _macros.at(std::string(name.text)); // arguments may redefine it
    std::vector<std::optional<Value>> args;
    std::vector<std::string> byReference; // per argument: the identifier it is, or ""
    if (!peek().is(TokenKind::RParen))
    {
        for (;;)
        {
            const Token& t = peek();
            if (t.is(TokenKind::Comma) || t.is(TokenKind::RParen))
            {
                args.emplace_back(); // an omitted optional argument
                byReference.emplace_back();
            }
            else
            {
                const Token& after = _tokens.peekSecond();
                const bool bare = t.is(TokenKind::Identifier) &&
                                  (after.is(TokenKind::Comma) || after.is(TokenKind::RParen)) &&
                                  _symbols.find(std::string(t.text)) != nullptr;
                byReference.push_back(bare ? std::string(t.text) : std::string());
                args.emplace_back(parseDeclarableValue());
            }
            if (!accept(TokenKind::Comma))
            {
                // After an object (or another item) the comma may be left out, as POV-Ray
                // reads `Align_Object(Center_Object(T, x) -y, 0)` (incdemo/shapes.pov); after a
                // number the next token would have continued its expression.
                const bool item = args.back() && !std::holds_alternative<double>(*args.back()) &&
                                  !std::holds_alternative<Vector>(*args.back()) &&
                                  !std::holds_alternative<std::string>(*args.back());
                if (item && !peek().is(TokenKind::RParen) && !peek().is(TokenKind::End))
                {
                    continue;
                }
                break;
            }
        }
    }
    expect(TokenKind::RParen, "')' to close the macro's arguments");
    if (args.size() > macro.parameters.size())
    {
        fail(name.loc, "macro '" + std::string(name.text) + "' takes " +
                           std::to_string(macro.parameters.size()) + " arguments, not " +
                           std::to_string(args.size()));
    }
    for (std::size_t i = 0; i < macro.parameters.size(); ++i)
    {
        if ((i >= args.size() || !args[i]) && !macro.parameters[i].optional)
        {
            fail(name.loc, "macro '" + std::string(name.text) + "' needs its argument '" +
                               macro.parameters[i].name + "'");
        }
    }
    if (_macroDepth >= _options.limits.macroDepth)
    {
        fail(name.loc, "macro calls nested more than " +
                           std::to_string(_options.limits.macroDepth) +
                           " deep (runaway recursion? raise limit macro_depth)");
    }
    _symbols.pushFrame();
    std::vector<std::pair<std::string, std::string>> references;
    for (std::size_t i = 0; i < args.size(); ++i)
    {
        if (args[i])
        {
            _symbols.local(macro.parameters[i].name, std::move(*args[i]));
            if (!byReference[i].empty())
            {
                references.emplace_back(macro.parameters[i].name, byReference[i]);
            }
        }
    }
    _macroReferences.push_back(std::move(references));
    ++_macroDepth;
    _tokens.push(macro.tokens, macro.bodyBegin, macro.bodyEnd, TokenStream::FrameKind::Macro,
                 name.loc);
}

} // namespace osgPov::sdl
