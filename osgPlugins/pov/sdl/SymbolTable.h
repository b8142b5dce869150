// SPDX-License-Identifier: MIT
#pragma once

#include "Value.h"

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace osgPov::sdl
{

/// POV-Ray's identifiers. Scoping is dynamic: the global frame at the bottom, then one frame per
/// include file or macro call. `#declare` writes the global frame (or the innermost frame that
/// already has the name, as POV-Ray does), `#local` the top one; look-up runs innermost first.
class SymbolTable
{
public:
    SymbolTable() : _frames(1) {}

    void pushFrame() { _frames.emplace_back(); }
    void popFrame()
    {
        if (_frames.size() > 1)
        {
            _frames.pop_back();
        }
    }

    void declare(const std::string& name, Value value);
    void local(const std::string& name, Value value);
    /// The number of frames: where a `#local` started, for localIn().
    std::size_t depth() const { return _frames.size(); }
    /// #local into the frame that was innermost at `depth` (or the innermost, if that has gone).
    void localIn(std::size_t depth, const std::string& name, Value value);
    bool undef(const std::string& name);
    const Value* find(std::string_view name) const;
    /// `name` in the innermost frame only; nullptr when it is not declared there.
    const Value* findInnermost(std::string_view name) const;
    /// Assigns to the innermost visible `name`; false (nothing assigned) when there is none.
    bool assignVisible(std::string_view name, Value value);

private:
    std::vector<std::map<std::string, Value, std::less<>>> _frames;
};

} // namespace osgPov::sdl
