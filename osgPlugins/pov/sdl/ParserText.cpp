// SPDX-License-Identifier: MIT
// text { (ttf "FONT" | internal N) "STRING" THICKNESS [,] OFFSET   (the modifiers are read by
// the caller)
#include "Parser.h"

#include <cstdio>

namespace osgPov::sdl
{

namespace
{

std::string formatNumber(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%g", v);
    return buffer;
}

std::string stringOf(const Value& value)
{
    const std::string* s = std::get_if<std::string>(&value);
    return s ? *s : std::string();
}

} // namespace

scene::Text Parser::parseText(const Token& keyword)
{
    scene::Text text;
    scene::SourceLoc fontLoc = peek().loc;
    if (accept(Keyword::Internal))
    {
        // POV-Ray's built-in fonts are the ones povray-includes ships (each checked against
        // povray's min_extent/max_extent of the same text).
        static const char* const builtIn[] = {"povlogo.ttf", "timrom.ttf", "cyrvetic.ttf",
                                              "crystal.ttf"};
        const double n = parseFloat();
        if (!(n >= 0.0 && n < 4.0))
        {
            fail(fontLoc, "text: internal font " + formatNumber(n) + " does not exist (0 to 3)");
        }
        text.font = builtIn[static_cast<int>(n)];
    }
    else
    {
        if (!accept(Keyword::Ttf))
        {
            unexpected(peek(), "text (ttf \"font.ttf\" or internal N was expected)");
        }
        fontLoc = peek().loc;
        const Value font = parseAdditive();
        if (!std::holds_alternative<std::string>(font))
        {
            fail(fontLoc, "text: the font file name must be a string");
        }
        text.font = stringOf(font);
    }
    // The font is found as an include file is (the scene's folder, library paths, POV-Ray's
    // include folder, where povray-includes keeps its fonts).
    text.fontPath = findIncludeFile(text.font, keyword.loc.fileId);
    if (text.fontPath.empty() && text.font.find('.') == std::string::npos)
    {
        text.fontPath = findIncludeFile(text.font + ".ttf", keyword.loc.fileId); // as POV-Ray
    }
    if (text.fontPath.empty())
    {
        fail(fontLoc, "cannot find font file \"" + text.font + "\"");
    }
    accept(TokenKind::Comma);
    const scene::SourceLoc stringLoc = peek().loc;
    const Value string = parseAdditive();
    if (!std::holds_alternative<std::string>(string))
    {
        fail(stringLoc, "text: a string was expected");
    }
    text.string = stringOf(string);
    accept(TokenKind::Comma);
    text.thickness = parseFloat();
    accept(TokenKind::Comma);
    text.offset = parseVector3();
    return text;
}

} // namespace osgPov::sdl
