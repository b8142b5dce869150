// SPDX-License-Identifier: MIT
#pragma once

#include "FloatExpression.h"
#include "Token.h"

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

namespace osgPov::sdl
{

/// Loops re-read the same float expressions over and over (`#while (I < N)`,
/// `#declare I = I + 1;`). A FloatCache compiles such an expression the first time it is read,
/// keyed by where its tokens are, and evaluates the compiled tree on later reads instead of
/// parsing again. Only plain float expressions qualify: numbers, identifiers, operators,
/// parentheses and pure float built-ins. When an identifier turns out not to hold a float, or
/// anything would raise an error, evaluation declines and the parser reads the tokens as usual,
/// so the cache never changes a result or a message.
class FloatCache
{
public:
    /// An identifier's float value, or nullopt when it holds something else (or nothing).
    using Lookup = std::function<std::optional<double>(std::string_view name)>;
    using IsMacro = std::function<bool(std::string_view name)>;
    /// A pure float built-in applied to `count` floats; nullopt where it would raise an error.
    using Builtin =
        std::function<std::optional<double>(Keyword, const double* args, std::size_t count)>;

    /// The value of the expression at tokens[index], and the index after it; nullopt when it
    /// does not qualify (then the caller parses it). `end` bounds the frame being read.
    std::optional<std::pair<double, std::size_t>>
    evaluate(const std::shared_ptr<const std::vector<Token>>& tokens, std::size_t index,
             std::size_t end, const Lookup& lookup, const IsMacro& isMacro, const Builtin& builtin);

private:
    struct Entry
    {
        std::shared_ptr<const FloatNode> root; ///< null: this place does not qualify
        std::size_t after = 0;
        /// The tokens the key points into, kept so that no other vector takes their address
        /// (a file #read and closed would, and the next one read would find its entries).
        std::shared_ptr<const std::vector<Token>> tokens;
    };
    std::map<std::pair<const std::vector<Token>*, std::size_t>, Entry> _entries;
};

} // namespace osgPov::sdl
