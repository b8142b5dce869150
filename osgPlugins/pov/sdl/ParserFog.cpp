// SPDX-License-Identifier: MIT
// fog { ... }: constant and ground fog as POV-Ray 3.7 parses them (docs/fog.md §1).
#include "Parser.h"

#include <glm/geometric.hpp>

namespace osgPov::sdl
{

/// fog { fog_type N | distance D | D | COLOUR | fog_offset F | fog_alt F | up V |
///       turbulence V | octaves N | omega F | lambda F | turb_depth F | TRANSFORM }
/// The transforms turn only the up vector (a translate is ignored with a warning, as POV-Ray
/// does). A declared fog or anything else without a typed form keeps the whole fog untyped.
bool Parser::declaresVector(const Token& token)
{
    if (!token.is(TokenKind::Identifier) || isMacroCall())
    {
        return false;
    }
    const Value* v = _symbols.find(std::string(token.text));
    return v && std::holds_alternative<Vector>(*v);
}

void Parser::parseFog()
{
    const Token word = next();
    const Token open = expect(TokenKind::LBrace, "'{' after fog");
    scene::Fog fog;
    fog.loc = word.loc;
    scene::Transform upTransform;
    for (;;)
    {
        const Token& t = peek();
        if (accept(TokenKind::RBrace))
        {
            const double length = glm::length(upTransform.direction(fog.up));
            if (length > 0.0)
            {
                fog.up = upTransform.direction(fog.up) / length;
            }
            _sink.addFog(fog);
            return;
        }
        if (t.is(TokenKind::End))
        {
            fail(open.loc, "'}' expected to close 'fog {'");
        }
        if (t.is(Keyword::Translate))
        {
            warn(t.loc, "a fog's up vector cannot be translated (ignored, as in POV-Ray)");
            scene::Transform ignored;
            parseTransform(ignored);
            continue;
        }
        if (parseTransform(upTransform))
        {
            continue;
        }
        if (accept(Keyword::FogType))
        {
            fog.type = static_cast<int>(parseFloat());
        }
        else if (accept(Keyword::Distance))
        {
            fog.distance = parseFloat();
        }
        else if (accept(Keyword::FogOffset))
        {
            fog.offset = parseFloat();
        }
        else if (accept(Keyword::FogAlt))
        {
            fog.alt = parseFloat();
        }
        else if (accept(Keyword::Up))
        {
            fog.up = parseVector3();
        }
        else if (accept(Keyword::Turbulence))
        {
            fog.turbulence = parseVector3();
            fog.turbulent = true;
        }
        else if (accept(Keyword::Octaves))
        {
            // POV-Ray truncates and keeps 1 to 10.
            const double n = parseFloat();
            fog.turbulenceParams.octaves = !(n >= 1.0) ? 1 : n > 10.0 ? 10 : static_cast<int>(n);
            fog.turbulent = true;
        }
        else if (accept(Keyword::Omega))
        {
            fog.turbulenceParams.omega = parseFloat();
            fog.turbulent = true;
        }
        else if (accept(Keyword::Lambda))
        {
            fog.turbulenceParams.lambda = parseFloat();
            fog.turbulent = true;
        }
        else if (accept(Keyword::TurbDepth))
        {
            fog.turbDepth = parseFloat();
            fog.turbulent = true;
        }
        else if (t.is(TokenKind::Number))
        {
            // POV-Ray's old spelling, without `distance` (it warns too).
            warn(t.loc, "should use the distance keyword");
            fog.distance = parseFloat();
        }
        else if ((startsColor(t) && !t.is(TokenKind::Identifier)) || declaresVector(t))
        {
            fog.color = parseColor();
        }
        else
        {
            auto item = std::make_shared<scene::GenericItem>();
            item->keyword = "fog";
            item->loc = word.loc;
            parseGenericEntries(*item, TokenKind::RBrace, open);
            _sink.addGenericItem(item);
            return;
        }
    }
}

} // namespace osgPov::sdl
