// SPDX-License-Identifier: MIT
#include "FloatExpression.h"

namespace osgPov::sdl
{

FloatExpressionParser::FloatExpressionParser(const std::vector<Token>& tokens, std::size_t index,
                                             std::size_t end, int maxDepth, ReadName readName)
    : _tokens(tokens), _index(index), _end(std::min(end, tokens.size())), _maxDepth(maxDepth),
      _readName(std::move(readName))
{
    if (_end > 0)
    {
        _endToken.loc = _tokens[_end - 1].loc;
    }
}

const Token& FloatExpressionParser::at() const
{
    return _index < _end ? _tokens[_index] : _endToken;
}

const Token& FloatExpressionParser::peekSecond() const
{
    return _index + 1 < _end ? _tokens[_index + 1] : _endToken;
}

const Token& FloatExpressionParser::take()
{
    const Token& t = at();
    if (_index < _end)
    {
        ++_index;
    }
    return t;
}

bool FloatExpressionParser::accept(TokenKind kind)
{
    if (at().is(kind))
    {
        take();
        return true;
    }
    return false;
}

void FloatExpressionParser::fail(const std::string& message) const
{
    throw FloatExpressionError(at().loc, message);
}

void FloatExpressionParser::enter()
{
    if (++_depth > _maxDepth)
    {
        fail("expression nested too deeply");
    }
}

std::unique_ptr<FloatNode> FloatExpressionParser::make(FloatNode::Kind kind) const
{
    auto n = std::make_unique<FloatNode>();
    n->kind = kind;
    n->loc = at().loc;
    return n;
}

std::unique_ptr<FloatNode> FloatExpressionParser::binary(char op, std::unique_ptr<FloatNode> a,
                                                         std::unique_ptr<FloatNode> b) const
{
    auto n = make(FloatNode::Kind::Binary);
    n->op = op;
    n->children.push_back(std::move(a));
    n->children.push_back(std::move(b));
    return n;
}

std::unique_ptr<FloatNode> FloatExpressionParser::parse()
{
    enter();
    auto root = logicalOr();
    --_depth;
    return root;
}

std::unique_ptr<FloatNode> FloatExpressionParser::logicalOr()
{
    auto a = logicalAnd();
    while (accept(TokenKind::Pipe))
    {
        a = binary('|', std::move(a), logicalAnd());
    }
    return a;
}

std::unique_ptr<FloatNode> FloatExpressionParser::logicalAnd()
{
    auto a = relational();
    while (accept(TokenKind::Amp))
    {
        a = binary('&', std::move(a), relational());
    }
    return a;
}

std::unique_ptr<FloatNode> FloatExpressionParser::relational()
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
        take();
        a = binary(op, std::move(a), additive());
    }
}

std::unique_ptr<FloatNode> FloatExpressionParser::additive()
{
    auto a = multiplicative();
    while (at().is(TokenKind::Plus) || at().is(TokenKind::Minus))
    {
        const char op = take().is(TokenKind::Plus) ? '+' : '-';
        a = binary(op, std::move(a), multiplicative());
    }
    return a;
}

std::unique_ptr<FloatNode> FloatExpressionParser::multiplicative()
{
    auto a = unary();
    while (at().is(TokenKind::Star) || at().is(TokenKind::Slash))
    {
        const char op = take().is(TokenKind::Star) ? '*' : '/';
        a = binary(op, std::move(a), unary());
    }
    return a;
}

std::unique_ptr<FloatNode> FloatExpressionParser::unary()
{
    if (at().is(TokenKind::Minus) || at().is(TokenKind::Bang))
    {
        auto n = make(take().is(TokenKind::Minus) ? FloatNode::Kind::Negate : FloatNode::Kind::Not);
        enter();
        n->children.push_back(unary());
        --_depth;
        return n;
    }
    accept(TokenKind::Plus);
    return primary();
}

std::vector<std::unique_ptr<const FloatNode>> FloatExpressionParser::arguments()
{
    std::vector<std::unique_ptr<const FloatNode>> args;
    if (!accept(TokenKind::LParen))
    {
        fail("'(' expected after a function name");
    }
    if (!accept(TokenKind::RParen))
    {
        do
        {
            args.push_back(parse());
        } while (accept(TokenKind::Comma));
        if (!accept(TokenKind::RParen))
        {
            fail("')' expected to close the arguments");
        }
    }
    return args;
}

std::unique_ptr<FloatNode> FloatExpressionParser::primary()
{
    const Token& t = at();
    if (t.is(TokenKind::Number))
    {
        auto n = make(FloatNode::Kind::Number);
        n->number = take().number;
        return n;
    }
    if (accept(TokenKind::LParen))
    {
        auto n = parse();
        if (!accept(TokenKind::RParen))
        {
            fail("')' expected");
        }
        return n;
    }
    if (t.kind != TokenKind::Identifier && t.kind != TokenKind::Keyword)
    {
        fail("unexpected " + describeToken(t));
    }
    return _readName(*this);
}

double applyFloatOperator(char op, double a, double b)
{
    switch (op)
    {
    case '+':
        return a + b;
    case '-':
        return a - b;
    case '*':
        return a * b;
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

} // namespace osgPov::sdl
