// SPDX-License-Identifier: MIT
#pragma once

namespace osgPov::sdl
{

/// Counts one level of some recursion (directives, expressions) for as long as it lives, so the
/// count stays right however the level ends (errors throw through it).
class DepthCounter
{
public:
    explicit DepthCounter(int& depth) : _depth(depth) { ++_depth; }
    ~DepthCounter() { --_depth; }
    DepthCounter(const DepthCounter&) = delete;
    DepthCounter& operator=(const DepthCounter&) = delete;

    int depth() const { return _depth; }

private:
    int& _depth;
};

} // namespace osgPov::sdl
