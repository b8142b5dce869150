// SPDX-License-Identifier: MIT
#include "TokenStream.h"

namespace osgPov::sdl
{

void TokenStream::push(std::shared_ptr<const std::vector<Token>> tokens, std::size_t begin,
                       std::size_t end, FrameKind kind, const scene::SourceLoc& enteredFrom)
{
    if (tokens && begin <= end && end <= tokens->size())
    {
        _frames.push_back(Frame{std::move(tokens), begin, end, kind, enteredFrom});
    }
}

void TokenStream::pushFile(std::shared_ptr<const std::vector<Token>> tokens, FrameKind kind,
                           const scene::SourceLoc& enteredFrom)
{
    if (tokens && !tokens->empty())
    {
        const std::size_t end = tokens->size() - 1; // the End token stays outside the range
        push(std::move(tokens), 0, end, kind, enteredFrom);
    }
}

bool TokenStream::exhausted(const Frame& frame) const
{
    return frame.index >= frame.end;
}

void TokenStream::popFinishedFrames()
{
    // The scene file's frame stays, so its End token marks the end of everything.
    while (_frames.size() > 1 && exhausted(_frames.back()))
    {
        const FrameKind kind = _frames.back().kind;
        _frames.pop_back();
        if (onPop)
        {
            onPop(kind);
        }
    }
}

const Token& TokenStream::peekAcrossFrames()
{
    popFinishedFrames();
    if (_frames.empty())
    {
        return _end;
    }
    const Frame& top = _frames.back();
    if (exhausted(top))
    {
        _end.loc = top.end < top.tokens->size() ? (*top.tokens)[top.end].loc : _end.loc;
        return _end;
    }
    return (*top.tokens)[top.index];
}

const Token& TokenStream::peekSecond()
{
    peek();
    if (_frames.empty())
    {
        return _end;
    }
    const Frame& top = _frames.back();
    return top.index + 1 < top.end ? (*top.tokens)[top.index + 1] : _end;
}

std::size_t TokenStream::position() const
{
    return _frames.empty() ? 0 : _frames.back().index;
}

void TokenStream::seek(std::size_t index)
{
    if (!_frames.empty() && index <= _frames.back().end)
    {
        _frames.back().index = index;
    }
}

std::vector<scene::SourceLoc> TokenStream::trail() const
{
    std::vector<scene::SourceLoc> locs;
    for (std::size_t i = _frames.size(); i-- > 1;)
    {
        locs.push_back(_frames[i].enteredFrom);
    }
    return locs;
}

} // namespace osgPov::sdl
