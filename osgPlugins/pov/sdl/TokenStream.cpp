// SPDX-License-Identifier: MIT
#include "TokenStream.h"

namespace osgPov::sdl
{

void TokenStream::push(std::shared_ptr<const std::vector<Token>> tokens)
{
    if (tokens && !tokens->empty())
    {
        _frames.push_back(Frame{std::move(tokens), 0});
    }
}

void TokenStream::popFinishedFrames()
{
    while (_frames.size() > 1)
    {
        const Frame& top = _frames.back();
        if ((*top.tokens)[top.index].kind != TokenKind::End)
        {
            return;
        }
        _frames.pop_back();
    }
}

const Token& TokenStream::peek()
{
    popFinishedFrames();
    if (_frames.empty())
    {
        return _end;
    }
    const Frame& top = _frames.back();
    return (*top.tokens)[top.index];
}

Token TokenStream::next()
{
    Token t = peek();
    if (!_frames.empty() && t.kind != TokenKind::End)
    {
        ++_frames.back().index;
    }
    return t;
}

std::vector<scene::SourceLoc> TokenStream::trail() const
{
    std::vector<scene::SourceLoc> locs;
    for (std::size_t i = _frames.size(); i-- > 1;)
    {
        const Frame& below = _frames[i - 1];
        const std::size_t at = below.index > 0 ? below.index - 1 : 0;
        locs.push_back((*below.tokens)[at].loc);
    }
    return locs;
}

} // namespace osgPov::sdl
