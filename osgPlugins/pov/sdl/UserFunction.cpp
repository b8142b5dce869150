// SPDX-License-Identifier: MIT
#include "UserFunction.h"

#include "BuiltinFunctions.h"

#include <cmath>

namespace osgPov::sdl
{

/// One node of the expression tree.
struct UserFunction::Node
{
    enum class Kind
    {
        Number,
        Parameter,
        Unary,    ///< op: '-', '!'
        Binary,   ///< op: + - * / < > l(<=) g(>=) = n(!=) & |
        Builtin,  ///< keyword, children: arguments
        UserCall, ///< name, children: arguments
    };
    Kind kind = Kind::Number;
    double number = 0.0;
    std::size_t parameter = 0;
    char op = 0;
    Keyword keyword = Keyword::None;
    std::string name;
    scene::SourceLoc loc;
    std::vector<std::unique_ptr<Node>> children;
};

namespace
{

using Node = UserFunction::Node;

/// Recursive descent over the body's tokens, POV-Ray's precedence: | & comparisons + * unary.
class FunctionParser
{
public:
    FunctionParser(const std::vector<Token>& tokens, const std::vector<std::string>& parameters)
        : _tokens(tokens), _parameters(parameters)
    {
    }

    std::unique_ptr<Node> parseAll()
    {
        auto root = expression();
        if (!at().is(TokenKind::End))
        {
            fail("unexpected " + describeToken(at()) + " in function");
        }
        return root;
    }

private:
    const Token& at() const { return _tokens[std::min(_index, _tokens.size() - 1)]; }
    const Token& take() { return _tokens[std::min(_index++, _tokens.size() - 1)]; }
    bool accept(TokenKind k)
    {
        if (at().is(k))
        {
            ++_index;
            return true;
        }
        return false;
    }
    [[noreturn]] void fail(const std::string& message) const
    {
        throw UserFunctionError(at().loc, message);
    }
    std::unique_ptr<Node> make(Node::Kind kind)
    {
        auto n = std::make_unique<Node>();
        n->kind = kind;
        n->loc = at().loc;
        return n;
    }
    std::unique_ptr<Node> binary(char op, std::unique_ptr<Node> a, std::unique_ptr<Node> b)
    {
        auto n = make(Node::Kind::Binary);
        n->op = op;
        n->children.push_back(std::move(a));
        n->children.push_back(std::move(b));
        return n;
    }

    std::unique_ptr<Node> expression()
    {
        if (++_depth > 256)
        {
            fail("function nested too deeply");
        }
        auto c = logicalOr();
        if (at().is(TokenKind::Question))
        {
            fail("'?' is no operator in functions (POV-Ray's functions use select())");
        }
        --_depth;
        return c;
    }
    std::unique_ptr<Node> logicalOr()
    {
        auto a = logicalAnd();
        while (accept(TokenKind::Pipe))
        {
            a = binary('|', std::move(a), logicalAnd());
        }
        return a;
    }
    std::unique_ptr<Node> logicalAnd()
    {
        auto a = relational();
        while (accept(TokenKind::Amp))
        {
            a = binary('&', std::move(a), relational());
        }
        return a;
    }
    std::unique_ptr<Node> relational()
    {
        auto a = additive();
        for (;;)
        {
            char op = 0;
            switch (at().kind)
            {
            case TokenKind::Less:
                op = '<';
                break;
            case TokenKind::Greater:
                op = '>';
                break;
            case TokenKind::LessEq:
                op = 'l';
                break;
            case TokenKind::GreaterEq:
                op = 'g';
                break;
            case TokenKind::Equal:
                op = '=';
                break;
            case TokenKind::NotEqual:
                op = 'n';
                break;
            default:
                return a;
            }
            ++_index;
            a = binary(op, std::move(a), additive());
        }
    }
    std::unique_ptr<Node> additive()
    {
        auto a = multiplicative();
        while (at().is(TokenKind::Plus) || at().is(TokenKind::Minus))
        {
            const char op = take().is(TokenKind::Plus) ? '+' : '-';
            a = binary(op, std::move(a), multiplicative());
        }
        return a;
    }
    std::unique_ptr<Node> multiplicative()
    {
        auto a = unary();
        while (at().is(TokenKind::Star) || at().is(TokenKind::Slash))
        {
            const char op = take().is(TokenKind::Star) ? '*' : '/';
            a = binary(op, std::move(a), unary());
        }
        return a;
    }
    std::unique_ptr<Node> unary()
    {
        if (at().is(TokenKind::Minus) || at().is(TokenKind::Bang))
        {
            auto n = make(Node::Kind::Unary);
            n->op = take().is(TokenKind::Minus) ? '-' : '!';
            if (++_depth > 256)
            {
                fail("function nested too deeply");
            }
            n->children.push_back(unary());
            --_depth;
            return n;
        }
        accept(TokenKind::Plus);
        return primary();
    }
    std::vector<std::unique_ptr<Node>> arguments()
    {
        std::vector<std::unique_ptr<Node>> args;
        if (!accept(TokenKind::LParen))
        {
            fail("'(' expected after a function name");
        }
        if (!accept(TokenKind::RParen))
        {
            do
            {
                args.push_back(expression());
            } while (accept(TokenKind::Comma));
            if (!accept(TokenKind::RParen))
            {
                fail("')' expected to close the arguments");
            }
        }
        return args;
    }
    std::unique_ptr<Node> primary()
    {
        const Token& t = at();
        if (t.is(TokenKind::Number))
        {
            auto n = make(Node::Kind::Number);
            n->number = take().number;
            return n;
        }
        if (accept(TokenKind::LParen))
        {
            auto n = expression();
            if (!accept(TokenKind::RParen))
            {
                fail("')' expected in function");
            }
            return n;
        }
        if (t.kind != TokenKind::Identifier && t.kind != TokenKind::Keyword)
        {
            fail("unexpected " + describeToken(t) + " in function");
        }
        for (std::size_t i = 0; i < _parameters.size(); ++i)
        {
            if (t.text == _parameters[i])
            {
                auto n = make(Node::Kind::Parameter);
                n->parameter = i;
                ++_index;
                return n;
            }
        }
        if (t.is(Keyword::Pi) || t.is(Keyword::True) || t.is(Keyword::Yes) || t.is(Keyword::On) ||
            t.is(Keyword::False) || t.is(Keyword::No) || t.is(Keyword::Off))
        {
            auto n = make(Node::Kind::Number);
            n->number = t.is(Keyword::Pi)                                                  ? M_PI
                        : (t.is(Keyword::True) || t.is(Keyword::Yes) || t.is(Keyword::On)) ? 1.0
                                                                                           : 0.0;
            ++_index;
            return n;
        }
        if (t.kind == TokenKind::Keyword && isBuiltinFunction(t.keyword))
        {
            auto n = make(Node::Kind::Builtin);
            n->keyword = take().keyword;
            n->name = std::string(t.text);
            n->children = arguments();
            return n;
        }
        if (t.kind == TokenKind::Identifier)
        {
            auto n = make(Node::Kind::UserCall);
            n->name = std::string(take().text);
            n->children = arguments();
            return n;
        }
        fail("'" + std::string(t.text) + "' is not supported in functions yet");
    }

    const std::vector<Token>& _tokens;
    const std::vector<std::string>& _parameters;
    std::size_t _index = 0;
    int _depth = 0;
};

double evaluateNode(const Node& n, const std::vector<double>& args,
                    const UserFunction::Environment& env, int depth)
{
    if (depth > 200) // recursion between user functions
    {
        throw UserFunctionError(n.loc, "function calls nested more than 200 deep");
    }
    auto child = [&](std::size_t i) { return evaluateNode(*n.children[i], args, env, depth); };
    switch (n.kind)
    {
    case Node::Kind::Number:
        return n.number;
    case Node::Kind::Parameter:
        return n.parameter < args.size() ? args[n.parameter] : 0.0;
    case Node::Kind::Unary:
        return n.op == '-' ? -child(0) : (child(0) == 0.0 ? 1.0 : 0.0);
    case Node::Kind::Binary:
    {
        const double a = child(0);
        const double b = child(1);
        switch (n.op)
        {
        case '+':
            return a + b;
        case '-':
            return a - b;
        case '*':
            return a * b;
        case '/':
            return a / b; // as POV-Ray's function VM: inf or nan, no error
        case '<':
            return a < b;
        case '>':
            return a > b;
        case 'l':
            return a <= b;
        case 'g':
            return a >= b;
        case '=':
            return a == b;
        case 'n':
            return a != b;
        case '&':
            return a != 0.0 && b != 0.0;
        default:
            return a != 0.0 || b != 0.0;
        }
    }
    case Node::Kind::Builtin:
    {
        std::vector<double> values;
        for (std::size_t i = 0; i < n.children.size(); ++i)
        {
            values.push_back(child(i));
        }
        try
        {
            return env.builtin(n.keyword, values);
        }
        catch (const std::exception& e)
        {
            throw UserFunctionError(n.loc, n.name + ": " + e.what());
        }
    }
    case Node::Kind::UserCall:
    {
        const std::shared_ptr<const UserFunction> f = env.function(n.name);
        if (!f)
        {
            throw UserFunctionError(n.loc, "'" + n.name + "' is not a function here");
        }
        std::vector<double> values;
        for (std::size_t i = 0; i < n.children.size(); ++i)
        {
            values.push_back(child(i));
        }
        return f->evaluate(values, env, depth + 1);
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
    _root = FunctionParser(tokens, _parameters).parseAll();
}

UserFunction::~UserFunction() = default;

double UserFunction::evaluate(const std::vector<double>& args, const Environment& env,
                              int depth) const
{
    return evaluateNode(*_root, args, env, depth);
}

} // namespace osgPov::sdl
