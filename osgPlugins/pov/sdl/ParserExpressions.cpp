// SPDX-License-Identifier: MIT
#include "Parser.h"

#include "ColorKeywords.h"
#include "DepthCounter.h"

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
        if (!isRelational)
        {
            return left;
        }
        next();
        const double a = toFloat(left, loc, "operand of a comparison");
        const double b = toFloat(parseAdditive(), loc, "operand of a comparison");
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
///            x | y | z | t | u | v | pi | true | false | yes | no | on | off | clock |
///            image_width | image_height | version | (rgb | rgbf | rgbt | rgbft | srgb) additive |
///            FUNCTION '(' arguments ')'
Value Parser::parsePrimary()
{
    const Token t = next();
    switch (t.kind)
    {
    case TokenKind::Number:
        return t.number;
    case TokenKind::String:
        return t.string;
    case TokenKind::LParen:
    {
        Value v = parseExpression();
        expect(TokenKind::RParen, "')'");
        return v;
    }
    case TokenKind::Less:
        return parseVectorLiteral(t.loc);
    case TokenKind::Identifier:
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
    case Keyword::Pi:
        return M_PI;
    case Keyword::True:
    case Keyword::Yes:
    case Keyword::On:
        return 1.0;
    case Keyword::False:
    case Keyword::No:
    case Keyword::Off:
        return 0.0;
    case Keyword::Clock:
        return _options.clock;
    case Keyword::ImageWidth:
        return static_cast<double>(_options.imageWidth);
    case Keyword::ImageHeight:
        return static_cast<double>(_options.imageHeight);
    case Keyword::Version:
        // Reads 3.7 until a #version sets it (pov-model.md §3.3).
        return _version.set ? _version.value / 100.0 : 3.7;
    default:
        break;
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
    } while (accept(TokenKind::Comma));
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

/// FUNCTION := abs | cos | sin | tan | sqrt | pow | min | max | radians | degrees | vlength |
///             vnormalize | vdot | vcross
Value Parser::parseFunctionCall(const Token& name)
{
    const Keyword k = name.keyword;
    const bool known = k == Keyword::Abs || k == Keyword::Cos || k == Keyword::Sin ||
                       k == Keyword::Tan || k == Keyword::Sqrt || k == Keyword::Pow ||
                       k == Keyword::Min || k == Keyword::Max || k == Keyword::Radians ||
                       k == Keyword::Degrees || k == Keyword::VLength || k == Keyword::VNormalize ||
                       k == Keyword::VDot || k == Keyword::VCross;
    if (!known)
    {
        fail(name.loc, "expression expected, found " + describeToken(name));
    }
    expect(TokenKind::LParen, "'(' after a function name");
    std::vector<std::pair<Value, scene::SourceLoc>> args;
    if (!peek().is(TokenKind::RParen))
    {
        do
        {
            const scene::SourceLoc loc = peek().loc;
            args.emplace_back(parseExpression(), loc);
        } while (accept(TokenKind::Comma));
    }
    expect(TokenKind::RParen, "')' to close the function call");
    const std::string fname(name.text);
    auto need = [&](std::size_t n)
    {
        if (args.size() != n && !((k == Keyword::Min || k == Keyword::Max) && args.size() >= 2))
        {
            fail(name.loc, fname + " takes " + std::to_string(n) + " argument" +
                               (n == 1 ? "" : "s") + ", not " + std::to_string(args.size()));
        }
    };
    auto f = [&](std::size_t i) { return toFloat(args[i].first, args[i].second, "argument"); };
    auto vec3 = [&](std::size_t i)
    {
        const Vector v = toVector(args[i].first, 3, args[i].second, "argument");
        return glm::dvec3(v[0], v[1], v[2]);
    };
    switch (k)
    {
    case Keyword::Abs:
        need(1);
        return std::abs(f(0));
    case Keyword::Cos:
        need(1);
        return std::cos(f(0));
    case Keyword::Sin:
        need(1);
        return std::sin(f(0));
    case Keyword::Tan:
        need(1);
        return std::tan(f(0));
    case Keyword::Sqrt:
    {
        need(1);
        const double a = f(0);
        if (a < 0.0)
        {
            fail(args[0].second, "sqrt of a negative number");
        }
        return std::sqrt(a);
    }
    case Keyword::Pow:
        need(2);
        return std::pow(f(0), f(1));
    case Keyword::Min:
    case Keyword::Max:
    {
        need(2);
        double r = f(0);
        for (std::size_t i = 1; i < args.size(); ++i)
        {
            r = k == Keyword::Min ? std::min(r, f(i)) : std::max(r, f(i));
        }
        return r;
    }
    case Keyword::Radians:
        need(1);
        return f(0) * M_PI / 180.0;
    case Keyword::Degrees:
        need(1);
        return f(0) * 180.0 / M_PI;
    case Keyword::VLength:
        need(1);
        return glm::length(vec3(0));
    case Keyword::VNormalize:
    {
        need(1);
        const glm::dvec3 a = vec3(0);
        const double len = glm::length(a);
        if (len == 0.0)
        {
            warn(args[0].second, "vnormalize of a zero vector gives <0,0,0>");
            return makeVector(0, 0, 0);
        }
        return makeVector(a.x / len, a.y / len, a.z / len);
    }
    case Keyword::VDot:
        need(2);
        return glm::dot(vec3(0), vec3(1));
    default:
    {
        need(2);
        const glm::dvec3 c = glm::cross(vec3(0), vec3(1));
        return makeVector(c.x, c.y, c.z);
    }
    }
}

double Parser::parseFloat()
{
    const scene::SourceLoc loc = peek().loc;
    return toFloat(parseExpression(), loc, "float");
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
        return !v || isNumeric(*v) || std::holds_alternative<std::string>(*v);
    }
    case TokenKind::Keyword:
        break;
    default:
        return false;
    }
    if (isColorKeyword(token.keyword))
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
    case Keyword::Pi:
    case Keyword::True:
    case Keyword::False:
    case Keyword::Yes:
    case Keyword::No:
    case Keyword::On:
    case Keyword::Off:
    case Keyword::Clock:
    case Keyword::ImageWidth:
    case Keyword::ImageHeight:
    case Keyword::Version:
    case Keyword::Abs:
    case Keyword::Cos:
    case Keyword::Sin:
    case Keyword::Tan:
    case Keyword::Sqrt:
    case Keyword::Pow:
    case Keyword::Min:
    case Keyword::Max:
    case Keyword::Radians:
    case Keyword::Degrees:
    case Keyword::VLength:
    case Keyword::VNormalize:
    case Keyword::VDot:
    case Keyword::VCross:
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
