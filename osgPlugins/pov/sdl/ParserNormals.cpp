// SPDX-License-Identifier: MIT
// normal { ... }: the pattern that tilts the shading normal, its amount and modifiers.
#include "Parser.h"

#include <cmath>
#include <limits>

namespace osgPov::sdl
{

namespace
{

/// The normal a pattern word starts. In a normal that already has one (from #default or a
/// declared texture) it changes only the pattern, as POV-Ray's copy-then-parse does: the
/// transforms, warps, frequency, phase, wave (unless the new kind has its own), amount,
/// accuracy and slope map stay.
scene::NormalPattern withNewPattern(const std::optional<scene::NormalPattern>& old,
                                    scene::PigmentPattern started)
{
    if (!old)
    {
        scene::NormalPattern n;
        n.pattern = std::move(started);
        return n;
    }
    scene::NormalPattern n = *old;
    const scene::Pattern& o = old->pattern.pattern;
    scene::Pattern& p = started.pattern;
    p.frequency = o.frequency;
    p.phase = o.phase;
    p.turbulence = o.turbulence;
    p.turbulenceParams = o.turbulenceParams;
    if (p.wave == scene::Wave::Ramp)
    {
        p.wave = o.wave;
        p.waveExponent = o.waveExponent;
    }
    started.transform = old->pattern.transform;
    started.warps = old->pattern.warps;
    n.pattern = std::move(started);
    return n;
}

} // namespace

/// normal { PATTERN [[,] AMOUNT] { bump_size F | accuracy F | slope_map {...} |
/// PATTERN_MODIFIER | TRANSFORM } }
/// PATTERN is any typed pigment pattern but the list ones (checker, hexagon, brick take
/// normals, not colours, as entries). Anything else (a declared normal, normal_map,
/// bump_map, ...) keeps the block untyped from there on.
scene::Normal Parser::parseNormal(const scene::Normal& base)
{
    next();
    const Token open = expect(TokenKind::LBrace, "'{' after normal");
    // `uv_mapping` comes first, as povray requires.
    const bool uv = accept(Keyword::UvMapping);
    scene::Normal normal = base;
    std::optional<scene::NormalPattern> pattern;
    if (base.pattern)
    {
        pattern = *base.pattern;
    }
    auto finish = [&]
    {
        normal.pattern = pattern ? std::make_shared<const scene::NormalPattern>(*pattern) : nullptr;
        if (uv)
        {
            scene::uvMapNormal(normal);
        }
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
    // A pattern word: the pattern it starts (replacing what the base had untyped), its amount.
    auto start = [&](scene::PigmentPattern started)
    {
        pattern = withNewPattern(pattern, std::move(started));
        normal.unrendered = nullptr;
        amount();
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
        if (t.is(Keyword::UvMapping))
        {
            fail(t.loc, "uv_mapping must come first in 'normal {'");
        }
        scene::Transform unused; // a transform before any pattern moves nothing
        if (parseTransform(pattern ? pattern->pattern.transform : unused))
        {
            continue;
        }
        const bool listPattern =
            t.is(Keyword::Checker) || t.is(Keyword::Hexagon) || t.is(Keyword::Brick);
        if (t.is(Keyword::BumpMap))
        {
            // `bump_map { IMAGE ... bump_size F }`: the image's grey as heights (POV-Ray's
            // bump_map); the size written inside is the amount.
            double size = std::numeric_limits<double>::quiet_NaN();
            scene::PigmentPattern started;
            started.pattern.kind = scene::PatternKind::ImageMap;
            started.pattern.imageMap = parseImageMap(&size);
            start(std::move(started));
            if (!std::isnan(size))
            {
                pattern->amount = size;
            }
            continue;
        }
        if (listPattern && !listOfNormalsAfterWord())
        {
            // `brick 0.75`: no normals as entries. POV-Ray takes the slope of the entry index,
            // 0 to 2: its list patterns start with frequency 0, which leaves the value whole
            // (checked with povray: hexagon's edges between its second and third cells show).
            scene::PigmentPattern started;
            started.pattern.kind = t.is(Keyword::Checker)   ? scene::PatternKind::Checker
                                   : t.is(Keyword::Hexagon) ? scene::PatternKind::Hexagon
                                                            : scene::PatternKind::Brick;
            next();
            start(std::move(started));
            pattern->pattern.pattern.frequency = 0.0;
            continue;
        }
        std::optional<scene::PigmentPattern> started;
        if (!listPattern && parsePatternStart(started))
        {
            start(std::move(*started));
            continue;
        }
        if (pattern && !listPattern && t.is(Keyword::SlopeMap))
        {
            pattern->slopeMap = parseSlopeMap();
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

bool Parser::listOfNormalsAfterWord()
{
    // After the pattern word: `normal { ... }` or a declared normal starts the entries; a
    // number (the amount), a modifier or the closing brace does not.
    const Token& after = _tokens.peekSecond();
    if (after.is(Keyword::Normal))
    {
        return true;
    }
    if (!after.is(TokenKind::Identifier))
    {
        return false;
    }
    const Value* v = _symbols.find(std::string(after.text));
    return !(v && (std::holds_alternative<double>(*v) || std::holds_alternative<Vector>(*v)));
}

/// slope_map { [VALUE[,] <HEIGHT, SLOPE>] ... } (the keyword is next); a float for the vector
/// is both, as POV-Ray promotes it.
std::vector<scene::SlopeMapEntry> Parser::parseSlopeMap()
{
    next();
    const Token open = expect(TokenKind::LBrace, "'{' after slope_map");
    std::vector<scene::SlopeMapEntry> map;
    while (!accept(TokenKind::RBrace))
    {
        if (peek().is(TokenKind::End))
        {
            fail(open.loc, "'}' expected to close 'slope_map {'");
        }
        expect(TokenKind::LBracket, "'[' to start a slope map entry");
        scene::SlopeMapEntry entry;
        // No comparisons at the top here: in `[0 <1, 0>]` the '<' starts the vector.
        const scene::SourceLoc valueLoc = peek().loc;
        entry.value = toFloat(parseAdditive(), valueLoc, "slope map value");
        accept(TokenKind::Comma);
        const scene::SourceLoc loc = peek().loc;
        const Vector v = toVector(parseAdditive(), 2, loc, "slope map entry");
        entry.height = v[0];
        entry.slope = v[1];
        expect(TokenKind::RBracket, "']' to close a slope map entry");
        map.push_back(entry);
    }
    if (map.empty())
    {
        fail(open.loc, "empty slope map");
    }
    if (map.size() > maxSlopeMapEntries)
    {
        fail(open.loc,
             "a slope map holds at most " + std::to_string(maxSlopeMapEntries) + " entries here");
    }
    return map;
}

} // namespace osgPov::sdl
