// SPDX-License-Identifier: MIT
#include "Parser.h"

#include "BuiltinFunctions.h"
#include "ColorKeywords.h"
#include "DepthCounter.h"
#include "scene/Noise.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace osgPov::sdl
{

namespace
{

Vector promote(const Value& v, int size)
{
    if (const double* f = std::get_if<double>(&v))
    {
        Vector out;
        out.size = size;
        out.c.fill(*f);
        return out;
    }
    Vector out = std::get<Vector>(v);
    for (int i = out.size; i < 5; ++i)
    {
        out[i] = 0.0;
    }
    out.size = std::max(out.size, size);
    return out;
}

bool isNumeric(const Value& v)
{
    return std::holds_alternative<double>(v) || std::holds_alternative<Vector>(v);
}

int sizeOf(const Value& v)
{
    const Vector* vec = std::get_if<Vector>(&v);
    return vec ? vec->size : 1;
}

template <typename Op> Value componentwise(const Value& a, const Value& b, Op op)
{
    if (std::holds_alternative<double>(a) && std::holds_alternative<double>(b))
    {
        return op(std::get<double>(a), std::get<double>(b));
    }
    const int size = std::max(sizeOf(a), sizeOf(b));
    const Vector va = promote(a, size);
    const Vector vb = promote(b, size);
    Vector out;
    out.size = size;
    out.isColor = (std::holds_alternative<Vector>(a) && va.isColor) ||
                  (std::holds_alternative<Vector>(b) && vb.isColor);
    for (int i = 0; i < 5; ++i)
    {
        out[i] = op(va[i], vb[i]);
    }
    return out;
}

Vector makeVector(double x, double y, double z)
{
    Vector v;
    v.c = {x, y, z, 0, 0};
    v.size = 3;
    return v;
}

/// Nesting levels (ternaries and unary operands) allowed before a parse fails: deeper input
/// would overflow the stack. Each '(' costs two levels.
constexpr int maxExpressionDepth = 512;

const char* const tooDeepMessage = "expression nested too deeply";

} // namespace

Value Parser::parseExpression()
{
    if (const std::optional<double> cached = cachedFloat())
    {
        return *cached;
    }
    return parseTernary(true);
}

/// ternary := or [ '?' ternary ':' ternary ]
/// Inside '<...>' a bare '>' closes the vector, so there comparisons need parentheses.
Value Parser::parseTernary(bool allowGreater)
{
    const scene::SourceLoc loc = peek().loc;
    const DepthCounter nesting(_expressionDepth);
    if (nesting.depth() > maxExpressionDepth)
    {
        fail(loc, tooDeepMessage);
    }
    Value condition = parseOr(allowGreater);
    if (!accept(TokenKind::Question))
    {
        return condition;
    }
    const double c = toFloat(condition, loc, "condition of '?'");
    Value whenTrue = parseTernary(allowGreater);
    expect(TokenKind::Colon, "':' of the '?' operator");
    Value whenFalse = parseTernary(allowGreater);
    return c != 0.0 ? whenTrue : whenFalse;
}

/// or := and { '|' and }
Value Parser::parseOr(bool allowGreater)
{
    const scene::SourceLoc loc = peek().loc;
    Value left = parseAnd(allowGreater);
    while (accept(TokenKind::Pipe))
    {
        const double a = toFloat(left, loc, "operand of '|'");
        const double b = toFloat(parseAnd(allowGreater), loc, "operand of '|'");
        left = (a != 0.0 || b != 0.0) ? 1.0 : 0.0;
    }
    return left;
}

/// and := relational { '&' relational }
Value Parser::parseAnd(bool allowGreater)
{
    const scene::SourceLoc loc = peek().loc;
    Value left = parseRelational(allowGreater);
    while (accept(TokenKind::Amp))
    {
        const double a = toFloat(left, loc, "operand of '&'");
        const double b = toFloat(parseRelational(allowGreater), loc, "operand of '&'");
        left = (a != 0.0 && b != 0.0) ? 1.0 : 0.0;
    }
    return left;
}

/// relational := additive { ('<' | '<=' | '=' | '!=' | '>=' | '>') additive }
/// Two strings compare as C's strcmp orders them (POV-Ray 3.7: `"a" < "b"` is 1); a string and
/// a number do not compare.
Value Parser::parseRelational(bool allowGreater)
{
    const scene::SourceLoc loc = peek().loc;
    Value left = parseAdditive();
    for (;;)
    {
        const TokenKind k = peek().kind;
        const bool isRelational = k == TokenKind::Less || k == TokenKind::LessEq ||
                                  k == TokenKind::Equal || k == TokenKind::NotEqual ||
                                  k == TokenKind::GreaterEq ||
                                  (k == TokenKind::Greater && allowGreater);
        // Comparisons take floats (and strings): after a vector, '<' begins the next value,
        // as in an array of vectors written without commas (POV-Ray reads those).
        if (!isRelational || std::holds_alternative<Vector>(left))
        {
            return left;
        }
        next();
        const scene::SourceLoc rightLoc = peek().loc;
        const Value right = parseAdditive();
        double a = 0.0;
        double b = 0.0;
        const std::string* leftText = std::get_if<std::string>(&left);
        const std::string* rightText = std::get_if<std::string>(&right);
        if (leftText || rightText)
        {
            if (!leftText || !rightText)
            {
                fail(leftText ? rightLoc : loc,
                     std::string("a string compares only with a string, not a ") +
                         valueKindName(leftText ? right : left));
            }
            BuiltinContext context{_options, _randomStreams, {}, {}};
            a = std::get<double>(callBuiltin(Keyword::Strcmp, {left, right}, context));
        }
        else
        {
            a = toFloat(left, loc, "operand of a comparison");
            b = toFloat(right, rightLoc, "operand of a comparison");
        }
        bool r = false;
        switch (k)
        {
        case TokenKind::Less:
            r = a < b;
            break;
        case TokenKind::LessEq:
            r = a <= b;
            break;
        case TokenKind::Equal:
            r = a == b;
            break;
        case TokenKind::NotEqual:
            r = a != b;
            break;
        case TokenKind::GreaterEq:
            r = a >= b;
            break;
        default:
            r = a > b;
            break;
        }
        left = r ? 1.0 : 0.0;
    }
}

/// additive := multiplicative { ('+' | '-') multiplicative }
Value Parser::parseAdditive()
{
    Value left = parseMultiplicative();
    for (;;)
    {
        const Token& op = peek();
        if (!op.is(TokenKind::Plus) && !op.is(TokenKind::Minus))
        {
            return left;
        }
        const bool plus = next().is(TokenKind::Plus);
        const scene::SourceLoc loc = peek().loc;
        Value right = parseMultiplicative();
        if (!isNumeric(left) || !isNumeric(right))
        {
            fail(loc, std::string("'") + (plus ? "+" : "-") + "' needs numbers, not " +
                          valueKindName(isNumeric(left) ? right : left));
        }
        left = plus ? componentwise(left, right, [](double a, double b) { return a + b; })
                    : componentwise(left, right, [](double a, double b) { return a - b; });
    }
}

/// multiplicative := unary { ('*' | '/') unary }
Value Parser::parseMultiplicative()
{
    Value left = parseUnary();
    for (;;)
    {
        const Token& op = peek();
        if (!op.is(TokenKind::Star) && !op.is(TokenKind::Slash))
        {
            return left;
        }
        const Token opToken = next();
        const bool times = opToken.is(TokenKind::Star);
        const scene::SourceLoc loc = peek().loc;
        Value right = parseUnary();
        if (!isNumeric(left) || !isNumeric(right))
        {
            fail(loc, std::string("'") + (times ? "*" : "/") + "' needs numbers, not " +
                          valueKindName(isNumeric(left) ? right : left));
        }
        if (times)
        {
            left = componentwise(left, right, [](double a, double b) { return a * b; });
            continue;
        }
        const Vector divisor = promote(right, std::max(sizeOf(left), sizeOf(right)));
        for (int i = 0; i < divisor.size; ++i)
        {
            if (divisor[i] == 0.0)
            {
                fail(opToken.loc, "division by zero");
            }
        }
        left =
            componentwise(left, right, [](double a, double b) { return b == 0.0 ? 0.0 : a / b; });
    }
}

/// unary := ('-' | '+' | '!') unary | postfix
Value Parser::parseUnary()
{
    const Token& t = peek();
    const DepthCounter nesting(_expressionDepth);
    if (nesting.depth() > maxExpressionDepth)
    {
        fail(t.loc, tooDeepMessage);
    }
    if (t.is(TokenKind::Minus) || t.is(TokenKind::Plus))
    {
        const bool minus = next().is(TokenKind::Minus);
        const scene::SourceLoc loc = peek().loc;
        Value v = parseUnary();
        if (!isNumeric(v))
        {
            fail(loc, std::string("unary '-' needs a number, not ") + valueKindName(v));
        }
        return minus ? componentwise(0.0, v, [](double a, double b) { return a - b; }) : v;
    }
    if (t.is(TokenKind::Bang))
    {
        const scene::SourceLoc loc = next().loc;
        return toFloat(parseUnary(), loc, "operand of '!'") == 0.0 ? 1.0 : 0.0;
    }
    return parsePostfix();
}

/// postfix := primary { '.' (x | y | z | t | u | v | red | green | blue | filter | transmit |
///            gray) }
Value Parser::parsePostfix()
{
    Value v = parsePrimary();
    while (peek().is(TokenKind::Dot))
    {
        next();
        const Token member = next();
        const Vector* vec = std::get_if<Vector>(&v);
        if (!vec)
        {
            fail(member.loc, std::string("'.' needs a vector or colour, not ") + valueKindName(v));
        }
        int index = -1;
        switch (member.keyword)
        {
        case Keyword::X:
        case Keyword::U:
        case Keyword::Red:
            index = 0;
            break;
        case Keyword::Y:
        case Keyword::V:
        case Keyword::Green:
            index = 1;
            break;
        case Keyword::Z:
        case Keyword::Blue:
            index = 2;
            break;
        case Keyword::T:
        case Keyword::Filter:
            index = 3;
            break;
        case Keyword::Transmit:
            index = 4;
            break;
        case Keyword::Gray:
            v = 0.297 * (*vec)[0] + 0.589 * (*vec)[1] + 0.114 * (*vec)[2];
            continue;
        default:
            fail(member.loc, "vector member expected after '.', found " + describeToken(member));
        }
        if (index >= vec->size && !vec->isColor)
        {
            fail(member.loc, "the vector has no component '" + std::string(member.text) + "'");
        }
        v = (*vec)[index];
    }
    return v;
}

/// primary := NUMBER | STRING | IDENTIFIER | '(' expression ')' | '<' vector '>' |
///            x | y | z | t | u | v | version | CONSTANT | PREDECLARED |
///            (rgb | rgbf | rgbt | rgbft | srgb) additive | FUNCTION
/// CONSTANT := pi | true | false | yes | no | on | off | clock | clock_on | now | image_width |
///             image_height
/// PREDECLARED := clock_delta | frame_number | initial_frame | final_frame | initial_clock |
///                final_clock | input_file_name | tau   (identifiers until a scene declares them)
Value Parser::parsePrimary()
{
    const Token t = next();
    switch (t.kind)
    {
    case TokenKind::Number:
        return t.number;
    case TokenKind::String:
        return std::string(t.string);
    case TokenKind::LParen:
    {
        Value v = parseExpression();
        expect(TokenKind::RParen, "')'");
        return v;
    }
    case TokenKind::Less:
        return parseVectorLiteral(t.loc);
    case TokenKind::Identifier:
        if (!_symbols.find(std::string(t.text)) && _macros.count(std::string(t.text)) == 0)
        {
            if (std::optional<Value> v = predeclaredValue(t.text, t.loc))
            {
                return *v;
            }
        }
        return parseIdentifierValue(t);
    case TokenKind::Keyword:
        break;
    default:
        fail(t.loc, "expression expected, found " + describeToken(t));
    }

    if (isColorKeyword(t.keyword))
    {
        const scene::SourceLoc loc = peek().loc;
        const int arity = colorKeywordArity(t.keyword);
        const Value operand = parseAdditive();
        if (const Vector* vec = std::get_if<Vector>(&operand); vec && vec->size < arity)
        {
            fail(loc, std::string(keywordSpelling(t.keyword)) + " needs a vector of " +
                          std::to_string(arity) + " components");
        }
        const double workingGamma = _globals.assumedGamma.value_or(1.0);
        return makeColorFromKeyword(t.keyword, toVector(operand, arity, loc, "colour"),
                                    workingGamma);
    }
    switch (t.keyword)
    {
    case Keyword::X:
        return makeVector(1, 0, 0);
    case Keyword::Y:
        return makeVector(0, 1, 0);
    case Keyword::Z:
        return makeVector(0, 0, 1);
    case Keyword::U:
    {
        Vector v = makeVector(1, 0, 0);
        v.size = 2;
        return v;
    }
    case Keyword::V:
    {
        Vector v = makeVector(0, 1, 0);
        v.size = 2;
        return v;
    }
    case Keyword::T:
    {
        Vector v = makeVector(0, 0, 0);
        v.size = 4;
        v[3] = 1.0;
        return v;
    }
    case Keyword::Version:
        // Reads 3.7 until a #version sets it (pov-model.md §3.3).
        return _version.set ? _version.value / 100.0 : 3.7;
    default:
        break;
    }
    if (isBuiltinConstant(t.keyword))
    {
        return builtinConstant(t.keyword, _options);
    }
    return parseFunctionCall(t);
}

/// vector := '<' ternary { ',' ternary } '>'   with 2 to 5 components
Value Parser::parseVectorLiteral(const scene::SourceLoc& open)
{
    Vector v;
    v.size = 0;
    do
    {
        if (v.size == 5)
        {
            fail(peek().loc, "a vector has at most 5 components");
        }
        const scene::SourceLoc loc = peek().loc;
        v[v.size++] = toFloat(parseTernary(false), loc, "vector component");
        // Commas between components are optional in POV-Ray: `< -1 0 0 >` is a vector.
        // ... and a trailing one is allowed: `rgb <0.2, 0.1, 0.5,>`.
    } while ((accept(TokenKind::Comma) || startsExpression(peek())) &&
             !peek().is(TokenKind::Greater));
    if (!peek().is(TokenKind::Greater))
    {
        fail(peek().loc, "'>' expected to close the vector, found " + describeToken(peek()));
    }
    next();
    if (v.size < 2)
    {
        fail(open, "a vector needs at least 2 components");
    }
    return v;
}

/// FUNCTION := BUILTIN '(' [ expression { ',' expression } ] ')'   (BuiltinFunctions.h)
///           | defined '(' IDENTIFIER [ '[' i ']' ... ] ')'
///           | dimensions '(' ARRAY ')' | dimension_size '(' ARRAY ',' N ')'
///           | trace | inside | min_extent | max_extent '(' OBJECT ... ')'  (ParserGeometry.cpp)
Value Parser::parseFunctionCall(const Token& name)
{
    const Keyword k = name.keyword;
    // The name as text, made only for messages.
    auto fnameText = [&] { return std::string(name.text); };
    switch (k)
    {
    case Keyword::Defined:
        return parseDefinedCall(name);
    case Keyword::Dimensions:
    case Keyword::DimensionSize:
        return parseArrayQuery(name);
    case Keyword::Inside:
    case Keyword::Trace:
    case Keyword::MinExtent:
    case Keyword::MaxExtent:
        return parseGeometryQuery(name);
    case Keyword::VTurbulence:
        return parseVTurbulenceCall();
    default:
        break;
    }
    if (!isBuiltinFunction(k))
    {
        fail(name.loc, "expression expected, found " + describeToken(name));
    }
    // Messages are built only on failure: calls run in the innermost loops of scenes.
    if (!accept(TokenKind::LParen))
    {
        fail(peek().loc, "'(' after " + fnameText() + " expected, found " + describeToken(peek()));
    }
    std::vector<Value> args;
    std::vector<scene::SourceLoc> locs;
    args.reserve(4);
    locs.reserve(4);
    if (!peek().is(TokenKind::RParen))
    {
        do
        {
            locs.push_back(peek().loc);
            args.push_back(parseExpression());
        } while (accept(TokenKind::Comma));
    }
    if (!accept(TokenKind::RParen))
    {
        fail(peek().loc,
             "')' to close " + fnameText() + "( expected, found " + describeToken(peek()));
    }
    const auto [least, most] = builtinArity(k);
    const int count = static_cast<int>(args.size());
    if (count < least || (most >= 0 && count > most))
    {
        const std::string wanted = most < 0 ? std::to_string(least) + " or more"
                                   : least == most
                                       ? std::to_string(least)
                                       : std::to_string(least) + " or " + std::to_string(most);
        fail(name.loc, fnameText() + " takes " + wanted + " argument" + (most == 1 ? "" : "s") +
                           ", not " + std::to_string(count));
    }
    BuiltinContext context{_options,
                           _randomStreams,
                           [this, &name](const std::string& file)
                           { return !findIncludeFile(file, name.loc.fileId).empty(); },
                           {}};
    auto placeOf = [&](int argument)
    { return argument >= 0 && argument < count ? locs[argument] : name.loc; };
    try
    {
        Value result = callBuiltin(k, args, context);
        for (const auto& [argument, message] : context.warnings)
        {
            warn(placeOf(argument), message);
        }
        return result;
    }
    catch (const BuiltinError& e)
    {
        fail(placeOf(e.argument), e.what());
    }
}

/// defined '(' IDENTIFIER [ '[' i ']' ... ] ')'   1 when the identifier (or the array element)
/// has a value or names a macro; reserved words are never defined.
Value Parser::parseDefinedCall(const Token& name)
{
    expect(TokenKind::LParen, "'(' after defined");
    const Token id = next();
    if (!id.is(TokenKind::Identifier) && !id.is(TokenKind::Keyword))
    {
        fail(id.loc, "identifier expected in defined(), found " + describeToken(id));
    }
    double result = 0.0;
    if (id.is(TokenKind::Identifier))
    {
        const std::string key(id.text);
        const Value* v = _symbols.find(key);
        result = v || _macros.count(key) > 0 ? 1.0 : 0.0;
        const ArrayRef* array = v ? std::get_if<ArrayRef>(v) : nullptr;
        if (array && *array && peek().is(TokenKind::LBracket))
        {
            const ArrayRef keep = *array;
            result = keep->elements[parseArrayIndex(*keep)].has_value() ? 1.0 : 0.0;
        }
    }
    expect(TokenKind::RParen, "')' to close defined(");
    (void)name;
    return result;
}

/// dimensions '(' ARRAY ')'            the number of dimensions
/// dimension_size '(' ARRAY ',' N ')'  the size of dimension N (from 1); 0 when there is none
Value Parser::parseArrayQuery(const Token& name)
{
    const std::string fname(name.text);
    expect(TokenKind::LParen, ("'(' after " + fname).c_str());
    const scene::SourceLoc at = peek().loc;
    const Value v = parseExpression();
    const ArrayRef* array = std::get_if<ArrayRef>(&v);
    if (!array || !*array)
    {
        fail(at, fname + " needs an array, not a " + valueKindName(v));
    }
    double result = static_cast<double>((*array)->dimensions.size());
    if (name.is(Keyword::DimensionSize))
    {
        expect(TokenKind::Comma, "',' before the dimension of dimension_size");
        const int d = truncateToInt(parseFloat());
        const std::size_t count = (*array)->dimensions.size();
        result = d >= 1 && static_cast<std::size_t>(d) <= count
                     ? static_cast<double>((*array)->dimensions[static_cast<std::size_t>(d - 1)])
                     : 0.0;
    }
    expect(TokenKind::RParen, ("')' to close " + fname + "(").c_str());
    return result;
}

std::optional<Value> Parser::predeclaredValue(std::string_view name, const scene::SourceLoc& loc)
{
    if (name == "clock_delta")
    {
        return _options.clockDelta;
    }
    if (name == "frame_number")
    {
        return static_cast<double>(_options.frameNumber);
    }
    if (name == "initial_frame")
    {
        return static_cast<double>(_options.initialFrame);
    }
    if (name == "final_frame")
    {
        return static_cast<double>(_options.finalFrame);
    }
    if (name == "initial_clock")
    {
        return _options.initialClock;
    }
    if (name == "final_clock")
    {
        return _options.finalClock;
    }
    if (name == "tau")
    {
        return 2.0 * M_PI;
    }
    if (name == "input_file_name")
    {
        if (!_options.inputFileName.empty())
        {
            return _options.inputFileName;
        }
        // The scene file: where the outermost include or macro call was written, if any.
        const std::vector<scene::SourceLoc> trail = _tokens.trail();
        return _sources.name(trail.empty() ? loc.fileId : trail.back().fileId);
    }
    return std::nullopt;
}

double Parser::parseFloat()
{
    const scene::SourceLoc loc = peek().loc;
    return toFloat(parseExpression(), loc, "float");
}

/// vturbulence(LAMBDA, OMEGA, OCTAVES, POINT): POV-Ray's vector turbulence at POINT.
Value Parser::parseVTurbulenceCall()
{
    expect(TokenKind::LParen, "'(' after vturbulence");
    scene::TurbulenceParams t;
    t.lambda = parseFloat();
    expect(TokenKind::Comma, "',' after vturbulence's lambda");
    t.omega = parseFloat();
    expect(TokenKind::Comma, "',' after vturbulence's omega");
    const scene::SourceLoc octavesLoc = peek().loc;
    const double octaves = parseFloat();
    if (!(octaves >= 1.0 && octaves <= 1e6))
    {
        fail(octavesLoc, "vturbulence's octaves must be at least 1");
    }
    // POV-Ray truncates the octaves here without the 1..10 clamp of the turbulence keyword;
    // past 64 octaves nothing changes in double precision.
    t.octaves = std::min(static_cast<int>(octaves), 64);
    expect(TokenKind::Comma, "',' after vturbulence's octaves");
    const glm::dvec3 p = parseVector3();
    expect(TokenKind::RParen, "')' to close vturbulence");
    const glm::dvec3 r = scene::dturbulence(p, scene::storedTurbulence(t));
    Vector v;
    v.c = {r.x, r.y, r.z, 0.0, 0.0};
    return v;
}

glm::dvec3 Parser::parseVector3()
{
    const scene::SourceLoc loc = peek().loc;
    const Vector v = toVector(parseExpression(), 3, loc, "vector");
    return {v[0], v[1], v[2]};
}

bool Parser::parseOptionalBool()
{
    return startsExpression(peek()) ? parseFloat() != 0.0 : true;
}

bool Parser::startsExpression(const Token& token)
{
    switch (token.kind)
    {
    case TokenKind::Number:
    case TokenKind::String:
    case TokenKind::LParen:
    case TokenKind::Less:
    case TokenKind::Plus:
    case TokenKind::Minus:
    case TokenKind::Bang:
        return true;
    case TokenKind::Identifier:
    {
        const Value* v = _symbols.find(std::string(token.text));
        // An array starts an expression: its element does (`color Colours[i]`).
        return !v || isNumeric(*v) || std::holds_alternative<std::string>(*v) ||
               std::holds_alternative<ArrayRef>(*v);
    }
    case TokenKind::Keyword:
        break;
    default:
        return false;
    }
    if (isColorKeyword(token.keyword) || isBuiltinFunction(token.keyword) ||
        isBuiltinConstant(token.keyword))
    {
        return true;
    }
    switch (token.keyword)
    {
    case Keyword::X:
    case Keyword::Y:
    case Keyword::Z:
    case Keyword::T:
    case Keyword::U:
    case Keyword::V:
    case Keyword::Version:
    case Keyword::Defined:
    case Keyword::Dimensions:
    case Keyword::DimensionSize:
    case Keyword::Inside:
    case Keyword::Trace:
    case Keyword::MinExtent:
    case Keyword::MaxExtent:
    case Keyword::VTurbulence:
        return true;
    default:
        return false;
    }
}

double Parser::toFloat(const Value& value, const scene::SourceLoc& loc, const char* what)
{
    if (const double* f = std::get_if<double>(&value))
    {
        return *f;
    }
    fail(loc, std::string(what) + " expected, found a " + valueKindName(value));
}

Vector Parser::toVector(const Value& value, int size, const scene::SourceLoc& loc, const char* what)
{
    if (!isNumeric(value))
    {
        fail(loc, std::string(what) + " expected, found a " + valueKindName(value));
    }
    return promote(value, size);
}

scene::Color Parser::toColor(const Value& value, const scene::SourceLoc& loc)
{
    const Vector v = toVector(value, 3, loc, "colour");
    scene::Color c;
    c.rgb = {v[0], v[1], v[2]};
    if (std::holds_alternative<Vector>(value))
    {
        // A plain 4-vector is rgbf and a 5-vector rgbft, as in `color <1,0,0,0.5>`.
        c.filter = v.size >= 4 || v.isColor ? v[3] : 0.0;
        c.transmit = v.size >= 5 || v.isColor ? v[4] : 0.0;
    }
    return c;
}

} // namespace osgPov::sdl
