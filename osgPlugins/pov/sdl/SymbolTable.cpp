// SPDX-License-Identifier: MIT
#include "SymbolTable.h"

#include <algorithm>

namespace osgPov::sdl
{

const char* valueKindName(const Value& value)
{
    switch (value.index())
    {
    case 0:
        return "float";
    case 1:
        return std::get<Vector>(value).isColor ? "colour" : "vector";
    case 2:
        return "string";
    case 3:
        return "pigment";
    case 4:
        return "finish";
    case 5:
        return "texture";
    case 6:
        return "array";
    case 7:
        return "statement";
    case 8:
        return "object";
    case 9:
        return "camera";
    case 10:
        return "sky_sphere";
    case 11:
        return "material";
    }
    return "value";
}

void SymbolTable::declare(const std::string& name, Value value)
{
    // A name already local to an enclosing macro or include is overwritten there.
    for (auto frame = _frames.rbegin(); frame != _frames.rend(); ++frame)
    {
        auto it = frame->find(name);
        if (it != frame->end())
        {
            it->second = std::move(value);
            return;
        }
    }
    _frames.front()[name] = std::move(value);
}

void SymbolTable::local(const std::string& name, Value value)
{
    _frames.back()[name] = std::move(value);
}

void SymbolTable::localIn(std::size_t depth, const std::string& name, Value value)
{
    const std::size_t frame = std::min(depth, _frames.size());
    _frames[frame == 0 ? 0 : frame - 1][name] = std::move(value);
}

bool SymbolTable::undef(const std::string& name)
{
    for (auto frame = _frames.rbegin(); frame != _frames.rend(); ++frame)
    {
        if (frame->erase(name) > 0)
        {
            return true;
        }
    }
    return false;
}

const Value* SymbolTable::find(std::string_view name) const
{
    for (auto frame = _frames.rbegin(); frame != _frames.rend(); ++frame)
    {
        auto it = frame->find(name);
        if (it != frame->end())
        {
            return &it->second;
        }
    }
    return nullptr;
}

const Value* SymbolTable::findInnermost(std::string_view name) const
{
    auto it = _frames.back().find(name);
    return it == _frames.back().end() ? nullptr : &it->second;
}

bool SymbolTable::assignVisible(std::string_view name, Value value)
{
    for (auto frame = _frames.rbegin(); frame != _frames.rend(); ++frame)
    {
        auto it = frame->find(name);
        if (it != frame->end())
        {
            it->second = std::move(value);
            return true;
        }
    }
    return false;
}

} // namespace osgPov::sdl
