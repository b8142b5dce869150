// SPDX-License-Identifier: MIT
#include "UserFunction.h"

#include "BuiltinFunctions.h"

#include <cmath>

namespace osgPov::sdl
{

namespace
{

/// In a function body a name is a parameter, a constant, a built-in or another user function.
std::unique_ptr<FloatNode> readFunctionName(FloatExpressionParser& p,
                                            const std::vector<std::string>& parameters)
{
    const Token& t = p.at();
    for (std::size_t i = 0; i < parameters.size(); ++i)
    {
        if (t.text == parameters[i])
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
        return n;
    }
    p.fail("'" + std::string(t.text) + "' is not supported in functions yet");
}

double evaluateNode(const FloatNode& n, const std::vector<double>& args,
                    const UserFunction::Environment& env, int depth)
{
    if (depth > 200) // recursion between user functions
    {
        throw UserFunctionError(n.loc, "function calls nested more than 200 deep");
    }
    auto child = [&](std::size_t i) { return evaluateNode(*n.children[i], args, env, depth); };
    auto values = [&]
    {
        std::vector<double> v;
        for (std::size_t i = 0; i < n.children.size(); ++i)
        {
            v.push_back(child(i));
        }
        return v;
    };
    switch (n.kind)
    {
    case FloatNode::Kind::Number:
        return n.number;
    case FloatNode::Kind::Parameter:
        return n.parameter < args.size() ? args[n.parameter] : 0.0;
    case FloatNode::Kind::Symbol:
        break; // function bodies have no symbols: declared floats were put in as numbers
    case FloatNode::Kind::Negate:
        return -child(0);
    case FloatNode::Kind::Not:
        return child(0) == 0.0 ? 1.0 : 0.0;
    case FloatNode::Kind::Binary:
    {
        const double a = child(0);
        const double b = child(1);
        // As POV-Ray's function VM: a zero divisor gives inf or nan, no error.
        return n.op == '/' ? a / b : applyFloatOperator(n.op, a, b);
    }
    case FloatNode::Kind::Builtin:
    {
        const std::vector<double> arguments = values();
        try
        {
            return env.builtin(n.keyword, arguments);
        }
        catch (const std::exception& e)
        {
            throw UserFunctionError(n.loc, n.name + ": " + e.what());
        }
    }
    case FloatNode::Kind::UserCall:
    {
        const std::shared_ptr<const UserFunction> f = env.function(n.name);
        if (!f)
        {
            throw UserFunctionError(n.loc, "'" + n.name + "' is not a function here");
        }
        return f->evaluate(values(), env, depth + 1);
    }
    }
    return 0.0;
}

} // namespace

UserFunction::UserFunction(const std::vector<Token>& tokens, std::vector<std::string> parameters)
    : _parameters(std::move(parameters))
{
    if (_parameters.empty())
    {
        _parameters = {"x", "y", "z"};
    }
    FloatExpressionParser parser(tokens, 0, tokens.size(), 256,
                                 [this](FloatExpressionParser& p)
                                 { return readFunctionName(p, _parameters); });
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

double UserFunction::evaluate(const std::vector<double>& args, const Environment& env,
                              int depth) const
{
    return evaluateNode(*_root, args, env, depth);
}

} // namespace osgPov::sdl
