// SPDX-License-Identifier: MIT
#pragma once

#include "FloatExpression.h"
#include "Token.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace osgPov::sdl
{

/// A compile or evaluation error of a user function, and where in its text it arose.
using UserFunctionError = FloatExpressionError;

/// `function { ... }` / `function(a, b) { ... }` compiled once into an expression tree, then
/// evaluated as often as called (from SDL now; by isosurfaces and function patterns later).
/// Float-valued: numbers, the parameters (x, y, z by default), + - * /, comparisons, & | !,
/// built-in float functions and calls of other user functions (POV-Ray's functions have no ?:).
class UserFunction
{
public:
    /// What evaluation needs from outside: built-ins, and other user functions by name.
    struct Environment
    {
        std::function<double(Keyword, const std::vector<double>&)> builtin;
        /// nullptr when `name` is no function.
        std::function<std::shared_ptr<const UserFunction>(const std::string& name)> function;
    };

    /// Compiles `tokens` (the body, ending with an End token) for `parameters`.
    UserFunction(const std::vector<Token>& tokens, std::vector<std::string> parameters);

    std::size_t parameterCount() const { return _parameters.size(); }
    /// `depth`: calls already open (recursion stops with an error past 200).
    double evaluate(const std::vector<double>& args, const Environment& env, int depth = 0) const;

private:
    std::vector<std::string> _parameters;
    std::unique_ptr<const FloatNode> _root;
};

} // namespace osgPov::sdl
