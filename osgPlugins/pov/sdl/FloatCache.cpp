// SPDX-License-Identifier: MIT
#include "FloatCache.h"

#include <cmath>
#include <string>

namespace osgPov::sdl
{

struct FloatCache::Node
{
    enum class Kind
    {
        Number,
        Symbol,
        Negate,
        Not,
        Binary,
        Call
    };
    Kind kind = Kind::Number;
    double number = 0.0;
    std::string_view name; ///< views the token vector, which outlives the cache entry
    char op = 0;
    Keyword keyword = Keyword::None;
    std::vector<std::shared_ptr<const Node>> children;
};

namespace
{

using Node = FloatCache::Node;
using NodeRef = std::shared_ptr<const Node>;

/// The pure float built-ins the cache evaluates itself (no state, no strings, no vectors).
bool isPureFloatBuiltin(Keyword k, std::size_t args)
{
    switch (k)
    {
    case Keyword::Abs:
    case Keyword::Sin:
    case Keyword::Cos:
    case Keyword::Tan:
    case Keyword::Sqrt:
    case Keyword::Exp:
    case Keyword::Floor:
    case Keyword::Ceil:
    case Keyword::Radians:
    case Keyword::Degrees:
        return args == 1;
    case Keyword::Mod:
    case Keyword::Pow:
    case Keyword::Atan2:
        return args == 2;
    case Keyword::Min:
    case Keyword::Max:
        return args >= 2;
    default:
        return false;
    }
}

/// Recursive descent with the SDL's precedence; returns null as soon as something does not
/// qualify, leaving the general parser to read it.
class Compiler
{
public:
    Compiler(const std::vector<Token>& tokens, std::size_t index, std::size_t end,
             const FloatCache::IsMacro& isMacro)
        : _tokens(tokens), _index(index), _end(end), _isMacro(isMacro)
    {
    }

    NodeRef compile(std::size_t& after)
    {
        NodeRef root = logicalOr();
        if (!root || _index > _end)
        {
            return nullptr;
        }
        // The general parser stops where the grammar cannot go on; a '?' (ternary), '.'
        // (member) or '[' (index) would go on, so such places do not qualify.
        const TokenKind k = at().kind;
        if (k == TokenKind::Question || k == TokenKind::Dot || k == TokenKind::LBracket)
        {
            return nullptr;
        }
        after = _index;
        return root;
    }

private:
    const Token& at() const
    {
        static const Token end;
        return _index < _end ? _tokens[_index] : end;
    }
    bool is(TokenKind k) const { return at().kind == k; }
    NodeRef binary(char op, NodeRef a, NodeRef b)
    {
        if (!a || !b)
        {
            return nullptr;
        }
        auto n = std::make_shared<Node>();
        n->kind = Node::Kind::Binary;
        n->op = op;
        n->children = {std::move(a), std::move(b)};
        return n;
    }

    NodeRef logicalOr()
    {
        NodeRef a = logicalAnd();
        while (a && is(TokenKind::Pipe))
        {
            ++_index;
            a = binary('|', a, logicalAnd());
        }
        return a;
    }
    NodeRef logicalAnd()
    {
        NodeRef a = relational();
        while (a && is(TokenKind::Amp))
        {
            ++_index;
            a = binary('&', a, relational());
        }
        return a;
    }
    NodeRef relational()
    {
        NodeRef a = additive();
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
            if (!a)
            {
                return nullptr;
            }
            ++_index;
            a = binary(op, a, additive());
        }
    }
    NodeRef additive()
    {
        NodeRef a = multiplicative();
        while (a && (is(TokenKind::Plus) || is(TokenKind::Minus)))
        {
            const char op = is(TokenKind::Plus) ? '+' : '-';
            ++_index;
            a = binary(op, a, multiplicative());
        }
        return a;
    }
    NodeRef multiplicative()
    {
        NodeRef a = unary();
        while (a && (is(TokenKind::Star) || is(TokenKind::Slash)))
        {
            const char op = is(TokenKind::Star) ? '*' : '/';
            ++_index;
            a = binary(op, a, unary());
        }
        return a;
    }
    NodeRef unary()
    {
        if (++_depth > 64)
        {
            return nullptr;
        }
        NodeRef result;
        if (is(TokenKind::Minus) || is(TokenKind::Bang))
        {
            auto n = std::make_shared<Node>();
            n->kind = is(TokenKind::Minus) ? Node::Kind::Negate : Node::Kind::Not;
            ++_index;
            NodeRef operand = unary();
            if (operand)
            {
                n->children = {operand};
                result = n;
            }
        }
        else
        {
            if (is(TokenKind::Plus))
            {
                ++_index;
            }
            result = primary();
        }
        --_depth;
        return result;
    }
    NodeRef primary()
    {
        const Token& t = at();
        auto n = std::make_shared<Node>();
        if (t.is(TokenKind::Number))
        {
            n->kind = Node::Kind::Number;
            n->number = t.number;
            ++_index;
            return n;
        }
        if (t.is(TokenKind::LParen))
        {
            ++_index;
            NodeRef inner = logicalOr();
            if (!inner || !is(TokenKind::RParen))
            {
                return nullptr;
            }
            ++_index;
            return inner;
        }
        if (t.is(TokenKind::Identifier))
        {
            // A macro call or an array element has to be read by the parser.
            if (_isMacro(t.text) ||
                (_index + 1 < _end && _tokens[_index + 1].is(TokenKind::LBracket)))
            {
                return nullptr;
            }
            n->kind = Node::Kind::Symbol;
            n->name = t.text;
            ++_index;
            return n;
        }
        if (t.is(TokenKind::Keyword) && _index + 1 < _end &&
            _tokens[_index + 1].is(TokenKind::LParen))
        {
            n->kind = Node::Kind::Call;
            n->keyword = t.keyword;
            _index += 2;
            if (!is(TokenKind::RParen))
            {
                for (;;)
                {
                    NodeRef arg = logicalOr();
                    if (!arg)
                    {
                        return nullptr;
                    }
                    n->children.push_back(arg);
                    if (!is(TokenKind::Comma))
                    {
                        break;
                    }
                    ++_index;
                }
            }
            if (!is(TokenKind::RParen) || !isPureFloatBuiltin(n->keyword, n->children.size()))
            {
                return nullptr;
            }
            ++_index;
            return n;
        }
        return nullptr;
    }

    const std::vector<Token>& _tokens;
    std::size_t _index;
    std::size_t _end;
    const FloatCache::IsMacro& _isMacro;
    int _depth = 0;
};

/// Evaluates; false (decline) where the general parser would raise an error or the value
/// would not be a float.
bool eval(const Node& n, const FloatCache::Lookup& lookup, const FloatCache::Builtin& builtin,
          double& out)
{
    double a = 0.0;
    double b = 0.0;
    switch (n.kind)
    {
    case Node::Kind::Number:
        out = n.number;
        return true;
    case Node::Kind::Symbol:
    {
        const std::optional<double> v = lookup(n.name);
        if (!v)
        {
            return false;
        }
        out = *v;
        return true;
    }
    case Node::Kind::Negate:
        if (!eval(*n.children[0], lookup, builtin, a))
            return false;
        out = 0.0 - a; // as the parser computes it: -0 never appears
        return true;
    case Node::Kind::Not:
        if (!eval(*n.children[0], lookup, builtin, a))
            return false;
        out = a == 0.0 ? 1.0 : 0.0;
        return true;
    case Node::Kind::Binary:
        if (!eval(*n.children[0], lookup, builtin, a) || !eval(*n.children[1], lookup, builtin, b))
            return false;
        switch (n.op)
        {
        case '+':
            out = a + b;
            return true;
        case '-':
            out = a - b;
            return true;
        case '*':
            out = a * b;
            return true;
        case '/':
            if (b == 0.0)
                return false; // the parser reports the division by zero
            out = a / b;
            return true;
        case '<':
            out = a < b;
            return true;
        case '>':
            out = a > b;
            return true;
        case 'l':
            out = a <= b;
            return true;
        case 'g':
            out = a >= b;
            return true;
        case '=':
            out = a == b;
            return true;
        case 'n':
            out = a != b;
            return true;
        case '&':
            out = (a != 0.0 && b != 0.0);
            return true;
        default:
            out = (a != 0.0 || b != 0.0);
            return true;
        }
    case Node::Kind::Call:
    {
        double args[8];
        const std::size_t count = n.children.size();
        if (count > 8)
            return false;
        for (std::size_t i = 0; i < count; ++i)
        {
            if (!eval(*n.children[i], lookup, builtin, args[i]))
                return false;
        }
        const std::optional<double> r = builtin(n.keyword, args, count);
        if (!r)
            return false;
        out = *r;
        return true;
    }
    }
    return false;
}

} // namespace

FloatCache::~FloatCache() = default;

std::optional<std::pair<double, std::size_t>>
FloatCache::evaluate(const std::shared_ptr<const std::vector<Token>>& tokens, std::size_t index,
                     std::size_t end, const Lookup& lookup, const IsMacro& isMacro,
                     const Builtin& builtin)
{
    const auto key = std::make_pair(tokens.get(), index);
    auto it = _entries.find(key);
    if (it == _entries.end())
    {
        Entry entry;
        Compiler compiler(*tokens, index, end, isMacro);
        entry.root = compiler.compile(entry.after);
        it = _entries.emplace(key, std::move(entry)).first;
    }
    const Entry& entry = it->second;
    // An expression that runs to the end of its frame (a macro body) may go on in the frame
    // below it, after the call: only the general parser can follow it there.
    if (!entry.root || entry.after >= end)
    {
        return std::nullopt;
    }
    double value = 0.0;
    if (!eval(*entry.root, lookup, builtin, value))
    {
        return std::nullopt;
    }
    return std::make_pair(value, entry.after);
}

} // namespace osgPov::sdl
