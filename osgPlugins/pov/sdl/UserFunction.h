// SPDX-License-Identifier: MIT
#pragma once

#include "FloatExpression.h"
#include "Token.h"

#include "scene/Function.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace osgPov::sdl
{

/// A compile error of a user function, and where in its text it arose.
using UserFunctionError = FloatExpressionError;

/// `function { ... }` / `function(a, b) { ... }`: its body read once into an expression tree,
/// then compiled into scene::FunctionCode, which SDL calls and isosurfaces run.
/// Float-valued: numbers, the parameters (x, y, z by default), + - * /, comparisons, & | !,
/// POV-Ray's float functions, calls of other user functions (POV-Ray's functions have no ?:),
/// and `internal(N)`, one of POV-Ray's internal functions, as the whole body.
class UserFunction
{
public:
    /// The compiled code of the function `name` a body calls, or nullptr when `name` is no
    /// function (the compiler says so at `where`). It may throw UserFunctionError.
    using Resolve = std::function<std::shared_ptr<const scene::FunctionCode>(
        const std::string& name, const scene::SourceLoc& where)>;

    /// Reads `tokens` (the body, ending with an End token) for `parameters`.
    UserFunction(const std::vector<Token>& tokens, std::vector<std::string> parameters);

    /// The parameters' count: an internal function's own, else the names' (x, y, z by default).
    std::size_t parameterCount() const;
    /// The body as code; throws UserFunctionError. `noiseGenerator`: the scene's (1, 2 or 3)
    /// when compiled, which f_noise3d reads.
    std::shared_ptr<const scene::FunctionCode> compile(const Resolve& resolve,
                                                       int noiseGenerator = 2) const;

private:
    std::vector<std::string> _parameters;
    std::unique_ptr<const FloatNode> _root;
};

} // namespace osgPov::sdl
