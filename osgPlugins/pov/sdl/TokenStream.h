// SPDX-License-Identifier: MIT
#pragma once

#include "Token.h"

#include <functional>
#include <memory>
#include <vector>

namespace osgPov::sdl
{

/// The tokens being read: a stack of frames — the scene file, include files, macro bodies —
/// each a range of a shared token vector (a file is tokenized once and replayed by index, so
/// loops and macros are jumps). When a frame is read to its end it is popped and `onPop` runs,
/// so the parser can close the scope that frame opened.
class TokenStream
{
public:
    enum class FrameKind
    {
        File,
        Include,
        Macro
    };

    /// Reads tokens[begin, end) next; the frame below resumes after it. `enteredFrom` is where
    /// the include or macro call was written (for diagnostics' trails).
    void push(std::shared_ptr<const std::vector<Token>> tokens, std::size_t begin, std::size_t end,
              FrameKind kind, const scene::SourceLoc& enteredFrom);
    /// Reads a whole token vector (ending in its End token).
    void pushFile(std::shared_ptr<const std::vector<Token>> tokens, FrameKind kind,
                  const scene::SourceLoc& enteredFrom);

    /// The next token; TokenKind::End only when every frame is exhausted.
    const Token& peek()
    {
        if (!_frames.empty())
        {
            const Frame& top = _frames.back();
            if (top.index < top.end)
            {
                return (*top.tokens)[top.index]; // the common case: no frame to close
            }
        }
        return peekAcrossFrames();
    }
    /// The token after the next one in the same frame (End when there is none).
    const Token& peekSecond();
    /// The next token, consumed. The reference stays valid for the whole parse: every token
    /// vector is kept by the parser until it ends.
    const Token& next()
    {
        const Token& t = peek();
        if (!_frames.empty() && _frames.back().index < _frames.back().end)
        {
            ++_frames.back().index;
        }
        return t;
    }

    /// Frames open now (1 while reading the scene file itself).
    std::size_t depth() const { return _frames.size(); }
    FrameKind kindAt(std::size_t depth) const { return _frames[depth - 1].kind; }
    /// Position in the top frame, and a jump there (loops).
    std::size_t position() const;
    void seek(std::size_t index);
    /// The top frame's tokens and end, for skipping false branches token by token.
    const std::vector<Token>& topTokens() const { return *_frames.back().tokens; }
    std::shared_ptr<const std::vector<Token>> topTokensShared() const
    {
        return _frames.back().tokens;
    }
    std::size_t topEnd() const { return _frames.back().end; }

    /// Where each open include or macro frame was entered from, innermost first.
    std::vector<scene::SourceLoc> trail() const;

    /// Runs when a frame is popped, with the kind of the frame that closed.
    std::function<void(FrameKind)> onPop;

private:
    struct Frame
    {
        std::shared_ptr<const std::vector<Token>> tokens;
        std::size_t index = 0;
        std::size_t end = 0;
        FrameKind kind = FrameKind::File;
        scene::SourceLoc enteredFrom;
    };
    void popFinishedFrames();
    const Token& peekAcrossFrames();
    bool exhausted(const Frame& frame) const;

    std::vector<Frame> _frames;
    Token _end;
};

} // namespace osgPov::sdl
