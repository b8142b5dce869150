// SPDX-License-Identifier: MIT
#include "FloatCache.h"

#include <cmath>
#include <string>

namespace osgPov::sdl
{

namespace
{

/// The pure float built-ins the cache may evaluate (no state, no strings, no vectors).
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

/// In an SDL expression a name is a float identifier or a pure built-in call; anything else
/// (a macro, an array element, another keyword) is left to the general parser.
std::unique_ptr<FloatNode> readSdlName(FloatExpressionParser& p, const FloatCache::IsMacro& isMacro)
{
    const Token& t = p.at();
    if (t.is(TokenKind::Identifier))
    {
        if (isMacro(t.text) || p.peekSecond().is(TokenKind::LBracket))
        {
            p.fail("not cached");
        }
        auto n = p.make(FloatNode::Kind::Symbol);
        n->name = std::string(p.take().text);
        return n;
    }
    if (p.peekSecond().is(TokenKind::LParen))
    {
        auto n = p.make(FloatNode::Kind::Builtin);
        n->keyword = p.take().keyword;
        n->children = p.arguments();
        if (!isPureFloatBuiltin(n->keyword, n->children.size()))
        {
            p.fail("not cached");
        }
        return n;
    }
    p.fail("not cached");
}

/// The tree of the expression at tokens[index, end), and the index after it; null where the
/// place does not qualify.
std::shared_ptr<const FloatNode> compile(const std::vector<Token>& tokens, std::size_t index,
                                         std::size_t end, const FloatCache::IsMacro& isMacro,
                                         std::size_t& after)
{
    try
    {
        FloatExpressionParser parser(tokens, index, end, 64,
                                     [&](FloatExpressionParser& p)
                                     { return readSdlName(p, isMacro); });
        std::shared_ptr<const FloatNode> root = parser.parse();
        // The general parser stops where the grammar cannot go on; a '?' (ternary), '.'
        // (member) or '[' (index) would go on, so such places do not qualify.
        const TokenKind k = parser.at().kind;
        if (k == TokenKind::Question || k == TokenKind::Dot || k == TokenKind::LBracket)
        {
            return nullptr;
        }
        after = parser.position();
        return root;
    }
    catch (const FloatExpressionError&)
    {
        return nullptr;
    }
}

/// Evaluates; false (decline) where the general parser would raise an error or the value
/// would not be a float.
bool eval(const FloatNode& n, const FloatCache::Lookup& lookup, const FloatCache::Builtin& builtin,
          double& out)
{
    double a = 0.0;
    double b = 0.0;
    switch (n.kind)
    {
    case FloatNode::Kind::Number:
        out = n.number;
        return true;
    case FloatNode::Kind::Symbol:
    {
        const std::optional<double> v = lookup(n.name);
        if (!v)
        {
            return false;
        }
        out = *v;
        return true;
    }
    case FloatNode::Kind::Negate:
        if (!eval(*n.children[0], lookup, builtin, a))
            return false;
        out = 0.0 - a; // as the parser computes it: -0 never appears
        return true;
    case FloatNode::Kind::Not:
        if (!eval(*n.children[0], lookup, builtin, a))
            return false;
        out = a == 0.0 ? 1.0 : 0.0;
        return true;
    case FloatNode::Kind::Binary:
        if (!eval(*n.children[0], lookup, builtin, a) || !eval(*n.children[1], lookup, builtin, b))
            return false;
        if (n.op == '/' && b == 0.0)
            return false; // the parser reports the division by zero
        out = n.op == '/' ? a / b : applyFloatOperator(n.op, a, b);
        return true;
    case FloatNode::Kind::Builtin:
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
    case FloatNode::Kind::Parameter:
    case FloatNode::Kind::UserCall:
        return false; // SDL expressions have neither
    }
    return false;
}

} // namespace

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
        entry.root = compile(*tokens, index, end, isMacro, entry.after);
        entry.tokens = tokens;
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
