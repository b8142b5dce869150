// SPDX-License-Identifier: MIT
// normal { ... }: the pattern that tilts the shading normal, its amount and modifiers.
#include "Parser.h"

namespace osgPov::sdl
{

/// normal { PATTERN [[,] AMOUNT] { bump_size F | accuracy F | PATTERN_MODIFIER | TRANSFORM } }
/// PATTERN is any typed pigment pattern but the list ones (checker, hexagon, brick take
/// normals, not colours, as entries) or ripples | waves. Anything else (a declared normal,
/// normal_map, slope_map, bump_map, ...) keeps the block untyped from there on.
scene::Normal Parser::parseNormal(const scene::Normal& base)
{
    next();
    const Token open = expect(TokenKind::LBrace, "'{' after normal");
    scene::Normal normal = base;
    std::optional<scene::NormalPattern> pattern;
    if (base.pattern)
    {
        pattern = *base.pattern;
    }
    auto finish = [&]
    {
        normal.pattern = pattern ? std::make_shared<const scene::NormalPattern>(*pattern) : nullptr;
        return normal;
    };
    // The optional amount after the pattern word: `bumps 0.4`, `granite, 0.3`.
    auto amount = [&]
    {
        accept(TokenKind::Comma);
        if (startsExpression(peek()) && !(peek().is(TokenKind::Identifier) && isMacroCall()))
        {
            pattern->amount = parseFloat();
        }
    };
    for (;;)
    {
        const Token& t = peek();
        if (accept(TokenKind::RBrace))
        {
            return finish();
        }
        if (t.is(TokenKind::End))
        {
            fail(open.loc, "'}' expected to close 'normal {'");
        }
        scene::Transform unused; // a transform before any pattern moves nothing
        if (parseTransform(pattern ? pattern->pattern.transform : unused))
        {
            continue;
        }
        if (t.is(Keyword::Ripples) || t.is(Keyword::Waves))
        {
            const bool ripples = t.is(Keyword::Ripples);
            next();
            pattern = scene::NormalPattern{};
            pattern->pattern.pattern.kind =
                ripples ? scene::PatternKind::Ripples : scene::PatternKind::Waves;
            normal.unrendered = nullptr;
            amount();
            continue;
        }
        const bool listPattern =
            t.is(Keyword::Checker) || t.is(Keyword::Hexagon) || t.is(Keyword::Brick);
        std::optional<scene::PigmentPattern> started;
        if (!listPattern && parsePatternStart(started))
        {
            pattern = scene::NormalPattern{};
            pattern->pattern = std::move(*started);
            normal.unrendered = nullptr; // a new pattern replaces what the base had
            amount();
            continue;
        }
        if (pattern && accept(Keyword::BumpSize))
        {
            pattern->amount = parseFloat();
            continue;
        }
        if (pattern && t.is(Keyword::Accuracy))
        {
            next();
            const scene::SourceLoc loc = peek().loc;
            const double accuracy = parseFloat();
            if (!(accuracy > 0.0))
            {
                fail(loc, "accuracy must be positive");
            }
            pattern->accuracy = accuracy;
            continue;
        }
        if (pattern && !listPattern && parsePatternModifier(pattern->pattern))
        {
            continue;
        }
        if (pattern && !listPattern && parseWarp(pattern->pattern, normal.unrendered, "normal"))
        {
            continue;
        }
        if (pattern && !listPattern && !t.is(TokenKind::Identifier))
        {
            // no_bump_scale, slope_map, warp {}, ...: kept, and warned by the builder.
            addUntypedEntry(normal.unrendered, "normal", t);
            continue;
        }
        // A pattern or map without a typed form: from here on the block is kept as written.
        normal.unrendered = keepRestUntyped("normal", t.loc, normal.unrendered, open);
        pattern.reset();
        return finish();
    }
}

} // namespace osgPov::sdl
