// SPDX-License-Identifier: MIT
#pragma once

#include "Token.h"

#include <memory>
#include <vector>

namespace osgPov::sdl
{

/// The tokens being read: a stack of frames (a file now; include files, macro bodies and loops
/// later), each a shared token vector and a position. A file is tokenized once and replayed by
/// index.
class TokenStream
{
public:
    /// Reads `tokens` next, until its End token; the frame below resumes after it.
    void push(std::shared_ptr<const std::vector<Token>> tokens);

    /// The next token; TokenKind::End only when every frame is exhausted.
    const Token& peek();
    Token next();

    /// Where each open frame was entered from (for diagnostics' trails).
    std::vector<scene::SourceLoc> trail() const;

private:
    struct Frame
    {
        std::shared_ptr<const std::vector<Token>> tokens;
        std::size_t index = 0;
    };
    void popFinishedFrames();

    std::vector<Frame> _frames;
    Token _end;
};

} // namespace osgPov::sdl
