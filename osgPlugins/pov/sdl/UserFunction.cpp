// SPDX-License-Identifier: MIT
#include "UserFunction.h"

#include "BuiltinFunctions.h"

#include "scene/InternalFunctions.h"
#include "scene/Math.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace osgPov::sdl
{

namespace
{

/// In a function body a name is a parameter, a constant, a built-in or another user function.
std::unique_ptr<FloatNode> readFunctionName(FloatExpressionParser& p,
                                            const std::vector<std::string>& parameters,
                                            bool defaultParameters)
{
    const Token& t = p.at();
    for (std::size_t i = 0; i < parameters.size(); ++i)
    {
        // With the default parameters u and v name x and y, as in POV-Ray (a parametric's
        // functions of u and v are written so; checked with #debug).
        const bool alias =
            defaultParameters && ((i == 0 && t.text == "u") || (i == 1 && t.text == "v"));
        if (t.text == parameters[i] || alias)
        {
            auto n = p.make(FloatNode::Kind::Parameter);
            n->parameter = i;
            p.take();
            return n;
        }
    }
    if (t.is(Keyword::Pi) || t.is(Keyword::True) || t.is(Keyword::Yes) || t.is(Keyword::On) ||
        t.is(Keyword::False) || t.is(Keyword::No) || t.is(Keyword::Off))
    {
        auto n = p.make(FloatNode::Kind::Number);
        n->number = t.is(Keyword::Pi)                                                  ? M_PI
                    : (t.is(Keyword::True) || t.is(Keyword::Yes) || t.is(Keyword::On)) ? 1.0
                                                                                       : 0.0;
        p.take();
        return n;
    }
    if (t.is(Keyword::Internal))
    {
        // internal(N): POV-Ray's internal function N (functions.inc declares them so).
        auto n = p.make(FloatNode::Kind::Builtin);
        n->keyword = Keyword::Internal;
        n->name = std::string(p.take().text);
        const auto args = p.arguments();
        if (args.size() != 1 || args[0]->kind != FloatNode::Kind::Number)
        {
            p.fail("internal() takes one number");
        }
        n->number = args[0]->number;
        if (scene::internalFunctionArity(scene::x86Int(n->number)) < 0)
        {
            const std::string_view known = scene::internalFunctionName(scene::x86Int(n->number));
            p.fail("internal function " + std::to_string(scene::x86Int(n->number)) +
                   (known.empty() ? std::string(" is none of POV-Ray's")
                                  : " (" + std::string(known) + ") is not implemented"));
        }
        return n;
    }
    if (t.kind == TokenKind::Keyword && isBuiltinFunction(t.keyword))
    {
        auto n = p.make(FloatNode::Kind::Builtin);
        n->keyword = t.keyword;
        n->name = std::string(p.take().text);
        n->children = p.arguments();
        return n;
    }
    if (t.kind == TokenKind::Identifier)
    {
        auto n = p.make(FloatNode::Kind::UserCall);
        n->name = std::string(p.take().text);
        n->children = p.arguments();
        if (p.at().is(TokenKind::Dot))
        {
            // F(x, y, z).red: a channel of a pigment function's colour (op '.', number).
            p.take();
            const std::string member(p.take().text);
            static const std::pair<const char*, int> channels[] = {
                {"x", 0},        {"u", 0},    {"red", 0},  {"y", 1}, {"v", 1},
                {"green", 1},    {"z", 2},    {"blue", 2}, {"t", 3}, {"filter", 3},
                {"transmit", 4}, {"gray", 5}, {"grey", 5}};
            const auto found = std::find_if(std::begin(channels), std::end(channels),
                                            [&](const auto& c) { return member == c.first; });
            if (found == std::end(channels))
            {
                p.fail("'." + member +
                       "' is no colour channel (x, y, z, red, green, blue, "
                       "filter, transmit, gray)");
            }
            n->op = '.';
            n->number = found->second;
        }
        return n;
    }
    p.fail("'" + std::string(t.text) + "' is not supported in functions yet");
}

/// The float functions of function bodies, by their keyword.
std::optional<scene::MathFunction> mathFunctionOf(Keyword keyword)
{
    using M = scene::MathFunction;
    switch (keyword)
    {
    case Keyword::Abs:
        return M::Abs;
    case Keyword::Acos:
        return M::Acos;
    case Keyword::Acosh:
        return M::Acosh;
    case Keyword::Asin:
        return M::Asin;
    case Keyword::Asinh:
        return M::Asinh;
    case Keyword::Atan:
        return M::Atan;
    case Keyword::Atan2:
        return M::Atan2;
    case Keyword::Atanh:
        return M::Atanh;
    case Keyword::Ceil:
        return M::Ceil;
    case Keyword::Cos:
        return M::Cos;
    case Keyword::Cosh:
        return M::Cosh;
    case Keyword::Degrees:
        return M::Degrees;
    case Keyword::Exp:
        return M::Exp;
    case Keyword::Floor:
        return M::Floor;
    case Keyword::Int:
        return M::Int;
    case Keyword::Ln:
        return M::Ln;
    case Keyword::Log:
        return M::Log;
    case Keyword::Max:
        return M::Max;
    case Keyword::Min:
        return M::Min;
    case Keyword::Mod:
        return M::Mod;
    case Keyword::Pow:
        return M::Pow;
    case Keyword::Radians:
        return M::Radians;
    case Keyword::Select:
        return M::Select;
    case Keyword::Sin:
        return M::Sin;
    case Keyword::Sinh:
        return M::Sinh;
    case Keyword::Sqrt:
        return M::Sqrt;
    case Keyword::Tan:
        return M::Tan;
    case Keyword::Tanh:
        return M::Tanh;
    default:
        return std::nullopt;
    }
}

/// The arguments a math function takes: least and most (-1: any).
std::pair<int, int> mathArity(scene::MathFunction f)
{
    using M = scene::MathFunction;
    switch (f)
    {
    case M::Atan2:
    case M::Mod:
    case M::Pow:
        return {2, 2};
    case M::Max:
    case M::Min:
        return {2, -1};
    case M::Select:
        return {3, 4};
    default:
        return {1, 1};
    }
}

/// `internal(N)`'s N, when `n` is that call.
std::optional<int> internalIndex(const FloatNode& n)
{
    if (n.kind != FloatNode::Kind::Builtin || n.keyword != Keyword::Internal)
    {
        return std::nullopt;
    }
    return scene::x86Int(n.number);
}

using Op = scene::FunctionCode::Op;

void emit(scene::FunctionCode& code, Op op, std::uint16_t count = 0, std::uint32_t index = 0,
          double number = 0.0)
{
    code.push({op, count, index, number});
}

Op binaryOp(char op)
{
    switch (op)
    {
    case '+':
        return Op::Add;
    case '-':
        return Op::Subtract;
    case '*':
        return Op::Multiply;
    case '/':
        return Op::Divide;
    case '<':
        return Op::Less;
    case '>':
        return Op::Greater;
    case 'l':
        return Op::LessEqual;
    case 'g':
        return Op::GreaterEqual;
    case '=':
        return Op::Equal;
    case 'n':
        return Op::NotEqual;
    case '&':
        return Op::And;
    default:
        return Op::Or;
    }
}

std::string argumentCount(std::size_t n)
{
    return std::to_string(n) + (n == 1 ? " argument" : " arguments");
}

void compileNode(const FloatNode& n, const UserFunction::Resolve& resolve,
                 scene::FunctionCode& code)
{
    for (const auto& child : n.children)
    {
        compileNode(*child, resolve, code);
    }
    const auto count = static_cast<std::uint16_t>(n.children.size());
    switch (n.kind)
    {
    case FloatNode::Kind::Number:
        emit(code, Op::Number, 0, 0, n.number);
        break;
    case FloatNode::Kind::Parameter:
        emit(code, Op::Parameter, 0, static_cast<std::uint32_t>(n.parameter));
        break;
    case FloatNode::Kind::Symbol: // function bodies have none: declared floats are numbers
        throw UserFunctionError(n.loc, "'" + n.name + "' is not known in functions");
    case FloatNode::Kind::Negate:
        emit(code, Op::Negate);
        break;
    case FloatNode::Kind::Not:
        emit(code, Op::Not);
        break;
    case FloatNode::Kind::Binary:
        emit(code, binaryOp(n.op));
        break;
    case FloatNode::Kind::Builtin:
    {
        if (internalIndex(n))
        {
            throw UserFunctionError(n.loc, "internal() must be a function's whole body");
        }
        const std::optional<scene::MathFunction> f = mathFunctionOf(n.keyword);
        if (!f)
        {
            throw UserFunctionError(n.loc, n.name + "() is not supported in functions");
        }
        const auto [least, most] = mathArity(*f);
        if (count < least || (most >= 0 && count > most))
        {
            throw UserFunctionError(n.loc, n.name + "() does not take " + argumentCount(count));
        }
        emit(code, Op::Math, count, static_cast<std::uint32_t>(*f));
        break;
    }
    case FloatNode::Kind::UserCall:
    {
        std::shared_ptr<const scene::FunctionCode> callee = resolve(n.name, n.loc);
        if (!callee)
        {
            throw UserFunctionError(n.loc, "'" + n.name + "' is not a function here");
        }
        if (callee->parameterCount() != count)
        {
            throw UserFunctionError(n.loc, "function '" + n.name + "' takes " +
                                               argumentCount(callee->parameterCount()) + ", not " +
                                               std::to_string(count));
        }
        const bool compound = callee->isColor() || callee->isVector();
        if (compound != (n.op == '.'))
        {
            throw UserFunctionError(
                n.loc, callee->isColor() ? "'" + n.name +
                                               "' gives a colour: take a channel of it "
                                               "(.red, .gray ...)"
                       : callee->isVector() ? "'" + n.name +
                                                  "' gives a vector: take a component of it "
                                                  "(.x, .y, .z)"
                                            : "'" + n.name + "' gives a float, not a colour");
        }
        if (callee->isVector() && n.number > 2)
        {
            throw UserFunctionError(n.loc, "'" + n.name + "' gives a vector: .x, .y or .z");
        }
        emit(code, Op::Call, count, code.addCallee(std::move(callee)), n.number);
        break;
    }
    }
}

} // namespace

UserFunction::UserFunction(const std::vector<Token>& tokens, std::vector<std::string> parameters)
    : _parameters(std::move(parameters))
{
    const bool defaultParameters = _parameters.empty();
    if (defaultParameters)
    {
        _parameters = {"x", "y", "z"};
    }
    FloatExpressionParser parser(tokens, 0, tokens.size(), 256,
                                 [this, defaultParameters](FloatExpressionParser& p)
                                 { return readFunctionName(p, _parameters, defaultParameters); });
    _root = parser.parse();
    if (parser.at().is(TokenKind::Question))
    {
        parser.fail("'?' is no operator in functions (POV-Ray's functions use select())");
    }
    if (!parser.at().is(TokenKind::End))
    {
        parser.fail("unexpected " + describeToken(parser.at()) + " in function");
    }
}

std::size_t UserFunction::parameterCount() const
{
    const std::optional<int> internal = internalIndex(*_root);
    return internal ? static_cast<std::size_t>(scene::internalFunctionArity(*internal))
                    : _parameters.size();
}

std::shared_ptr<const scene::FunctionCode> UserFunction::compile(const Resolve& resolve,
                                                                 int noiseGenerator) const
{
    auto code = std::make_shared<scene::FunctionCode>();
    constexpr int noise3d = 76;
    constexpr int noiseWithGenerator = 78;
    if (internalIndex(*_root) == noise3d && noiseGenerator != 2)
    {
        // f_noise3d reads the scene's noise generator: f_noise_generator with it.
        for (std::uint32_t i = 0; i < 3; ++i)
        {
            emit(*code, Op::Parameter, 0, i);
        }
        emit(*code, Op::Number, 0, 0, noiseGenerator);
        emit(*code, Op::Internal, 4, noiseWithGenerator);
    }
    else if (const std::optional<int> internal = internalIndex(*_root))
    {
        const int arity = scene::internalFunctionArity(*internal);
        for (int i = 0; i < arity; ++i)
        {
            emit(*code, Op::Parameter, 0, static_cast<std::uint32_t>(i));
        }
        emit(*code, Op::Internal, static_cast<std::uint16_t>(arity),
             static_cast<std::uint32_t>(*internal));
    }
    else
    {
        compileNode(*_root, resolve, *code);
    }
    std::string why;
    if (!code->finish(static_cast<int>(parameterCount()), why))
    {
        throw UserFunctionError(_root->loc, why);
    }
    return code;
}

} // namespace osgPov::sdl
