// SPDX-License-Identifier: MIT
#pragma once

#include "Token.h"

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace osgPov::sdl
{

/// A float expression as a tree, read once and evaluated many times: the body of a user
/// function (UserFunction) and a float expression of a loop (FloatCache).
struct FloatNode
{
    enum class Kind
    {
        Number,
        Parameter, ///< a function's parameter, by index
        Symbol,    ///< an identifier read when evaluated
        Negate,
        Not,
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
    std::vector<std::unique_ptr<const FloatNode>> children;
};

/// A float expression that cannot be read, and where.
class FloatExpressionError : public std::runtime_error
{
public:
    FloatExpressionError(const scene::SourceLoc& where, const std::string& message)
        : std::runtime_error(message), loc(where)
    {
    }
    scene::SourceLoc loc;
};

/// Reads a float expression with the SDL's precedence (| & comparisons + * unary) from
/// tokens[index, end), as far as the grammar goes. Numbers, parentheses and operators are read
/// here; what an identifier or keyword means is the caller's (`readName`), since function bodies
/// and SDL expressions differ there. Errors throw FloatExpressionError.
class FloatExpressionParser
{
public:
    using ReadName = std::function<std::unique_ptr<FloatNode>(FloatExpressionParser&)>;

    FloatExpressionParser(const std::vector<Token>& tokens, std::size_t index, std::size_t end,
                          int maxDepth, ReadName readName);

    std::unique_ptr<FloatNode> parse();

    const Token& at() const;
    const Token& peekSecond() const;
    const Token& take();
    std::size_t position() const { return _index; }
    /// '(' [ EXPRESSION { ',' EXPRESSION } ] ')'
    std::vector<std::unique_ptr<const FloatNode>> arguments();
    std::unique_ptr<FloatNode> make(FloatNode::Kind kind) const;
    [[noreturn]] void fail(const std::string& message) const;

private:
    bool accept(TokenKind kind);
    void enter();
    std::unique_ptr<FloatNode> binary(char op, std::unique_ptr<FloatNode> a,
                                      std::unique_ptr<FloatNode> b) const;
    std::unique_ptr<FloatNode> logicalOr();
    std::unique_ptr<FloatNode> logicalAnd();
    std::unique_ptr<FloatNode> relational();
    std::unique_ptr<FloatNode> additive();
    std::unique_ptr<FloatNode> multiplicative();
    std::unique_ptr<FloatNode> unary();
    std::unique_ptr<FloatNode> primary();

    const std::vector<Token>& _tokens;
    std::size_t _index;
    std::size_t _end;
    int _maxDepth;
    int _depth = 0;
    ReadName _readName;
    Token _endToken;
};

/// The value of `op` (not '/', whose zero divisor each caller treats its own way).
double applyFloatOperator(char op, double a, double b);

} // namespace osgPov::sdl
