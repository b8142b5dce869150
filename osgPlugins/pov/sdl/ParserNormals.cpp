// SPDX-License-Identifier: MIT
// normal { ... }: the pattern that tilts the shading normal, its amount and modifiers.
#include "Parser.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace osgPov::sdl
{

namespace
{

/// The normal a pattern word starts. In a normal that already has one (from #default or a
/// declared texture) it changes only the pattern, as POV-Ray's copy-then-parse does: the
/// transforms, warps, frequency, phase, wave (unless the new kind has its own), amount,
/// accuracy and slope map stay.
scene::NormalPattern withNewPattern(const scene::NormalPattern* old, scene::PigmentPattern started,
                                    double unpatternedAmount)
{
    if (!old)
    {
        scene::NormalPattern n;
        n.pattern = std::move(started);
        n.amount = unpatternedAmount;
        return n;
    }
    scene::NormalPattern n = *old;
    n.normalMap.clear(); // a new pattern word starts without the old one's map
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
/// normal_map {...} | PATTERN_MODIFIER | TRANSFORM } }, or a list pattern with normals as its
/// entries: `checker normal {A}, normal {B}`.
scene::Normal Parser::parseNormal(const scene::Normal& base)
{
    next();
    const Token open = expect(TokenKind::LBrace, "'{' after normal");
    return parseNormalBody(base, TokenKind::RBrace, open);
}

/// PATTERN is any typed pigment pattern, a list pattern with or without normals as entries, or
/// bump_map {...}. Anything else (a declared normal, ...) keeps the block untyped from there on.
scene::Normal Parser::parseNormalBody(const scene::Normal& base, TokenKind closer,
                                      const Token& open)
{
    // `uv_mapping` comes first, as povray requires.
    const bool uv = accept(Keyword::UvMapping);
    scene::Normal normal = base;
    // Held by pointer: GCC 12 misreads an optional of it as maybe uninitialised.
    std::unique_ptr<scene::NormalPattern> pattern;
    if (base.pattern)
    {
        pattern = std::make_unique<scene::NormalPattern>(*base.pattern);
    }
    auto finish = [&]
    {
        if (pattern && pattern->pattern.pattern.kind == scene::PatternKind::Average &&
            pattern->normalMap.empty())
        {
            fail(open.loc, "average needs a normal_map");
        }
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
        pattern = std::make_unique<scene::NormalPattern>(
            withNewPattern(pattern.get(), std::move(started), normal.unpatternedAmount));
        normal.unrendered = nullptr;
        amount();
    };
    for (;;)
    {
        const Token& t = peek();
        if (accept(closer))
        {
            return finish();
        }
        if (t.is(TokenKind::End) || (closer != TokenKind::RBrace && t.is(TokenKind::RBrace)))
        {
            fail(open.loc, closer == TokenKind::RBrace
                               ? "'}' expected to close 'normal {'"
                               : "']' expected to close the normal map entry");
        }
        if (t.is(Keyword::UvMapping))
        {
            fail(t.loc, "uv_mapping must come first in 'normal {'");
        }
        if (const scene::Normal* declared = declaredNormal(t))
        {
            // A declared normal replaces what there was, as POV-Ray's copy does.
            next();
            normal = *declared;
            pattern.reset();
            if (normal.pattern)
            {
                pattern = std::make_unique<scene::NormalPattern>(*normal.pattern);
            }
            continue;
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
        if (listPattern)
        {
            // `brick 0.75`: no normals as entries. POV-Ray takes the slope of the entry index,
            // 0 to 2: its list patterns start with frequency 0, which leaves the value whole
            // (checked with povray: hexagon's edges between its second and third cells show).
            const bool entries = listOfNormalsAfterWord();
            scene::PigmentPattern started;
            started.pattern.kind = t.is(Keyword::Checker)   ? scene::PatternKind::Checker
                                   : t.is(Keyword::Hexagon) ? scene::PatternKind::Hexagon
                                                            : scene::PatternKind::Brick;
            const int size = t.is(Keyword::Hexagon) ? 3 : 2;
            next();
            if (entries)
            {
                pattern = std::make_unique<scene::NormalPattern>(
                    withNewPattern(pattern.get(), std::move(started), normal.unpatternedAmount));
                normal.unrendered = nullptr;
                pattern->normalMap = parseNormalList(size);
                keepUntypedIfAnyEntryIs(normal, pattern, t.loc);
                if (!pattern)
                {
                    continue;
                }
            }
            else
            {
                start(std::move(started));
            }
            pattern->pattern.pattern.frequency = 0.0;
            continue;
        }
        std::optional<scene::PigmentPattern> started;
        if (parsePatternStart(started))
        {
            start(std::move(*started));
            continue;
        }
        if (pattern && t.is(Keyword::SlopeMap))
        {
            pattern->slopeMap = parseSlopeMap();
            continue;
        }
        if (pattern && t.is(Keyword::NormalMap))
        {
            const scene::SourceLoc loc = t.loc;
            pattern->normalMap =
                parseNormalMap(pattern->pattern.pattern.kind == scene::PatternKind::Average);
            keepUntypedIfAnyEntryIs(normal, pattern, loc);
            continue;
        }
        if (accept(Keyword::BumpSize))
        {
            (pattern ? pattern->amount : normal.unpatternedAmount) = parseFloat();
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
        if (pattern && parsePatternModifier(pattern->pattern))
        {
            continue;
        }
        if (pattern && parseWarp(pattern->pattern, normal.unrendered, "normal"))
        {
            continue;
        }
        if (pattern && !t.is(TokenKind::Identifier))
        {
            // no_bump_scale, warp {}, ...: kept, and warned by the builder.
            addUntypedEntry(normal.unrendered, "normal", t);
            continue;
        }
        // A pattern or map without a typed form: from here on the block is kept as written.
        normal.unrendered = keepRestUntyped("normal", t.loc, normal.unrendered, open, closer);
        pattern.reset();
        return finish();
    }
}

/// normal_map { [VALUE[,] NORMAL_BODY] ... } (the keyword is next): each entry a normal started
/// from the default one, as POV-Ray's are; in an average's map a left-out weight is 1.
std::vector<scene::NormalMapEntry> Parser::parseNormalMap(bool average)
{
    next();
    const Token open = expect(TokenKind::LBrace, "'{' after normal_map");
    std::vector<scene::NormalMapEntry> map;
    while (!accept(TokenKind::RBrace))
    {
        if (peek().is(TokenKind::End))
        {
            fail(open.loc, "'}' expected to close 'normal_map {'");
        }
        const Token bracket = expect(TokenKind::LBracket, "'[' to start a normal map entry");
        scene::NormalMapEntry entry;
        entry.value = average && !startsExpression(peek()) ? 1.0 : parseFloat();
        accept(TokenKind::Comma);
        entry.normal = typedEntry(
            parseNormalBody(_defaultTexture.normal, TokenKind::RBracket, bracket), bracket.loc);
        map.push_back(std::move(entry));
    }
    if (map.empty())
    {
        fail(open.loc, "empty normal map");
    }
    if (map.size() > 256)
    {
        fail(open.loc, "a normal map holds at most 256 entries");
    }
    return map;
}

/// A list pattern's normals after its word: `normal {A} [,] normal {B}`, up to `size` of them;
/// those left out are the default normal's.
std::vector<scene::NormalMapEntry> Parser::parseNormalList(int size)
{
    std::vector<scene::NormalMapEntry> list;
    while (static_cast<int>(list.size()) < size)
    {
        const scene::SourceLoc loc = peek().loc;
        if (const scene::Normal* declared = declaredNormal(peek()))
        {
            next();
            list.push_back({static_cast<double>(list.size()), typedEntry(*declared, loc)});
        }
        else if (peek().is(Keyword::Normal))
        {
            list.push_back({static_cast<double>(list.size()),
                            typedEntry(parseNormal(_defaultTexture.normal), loc)});
        }
        else
        {
            break;
        }
        accept(TokenKind::Comma);
    }
    if (list.size() == 1)
    {
        fail(peek().loc, "a list pattern's second normal expected");
    }
    while (static_cast<int>(list.size()) < size)
    {
        // hexagon's third, left out: the default normal's; without a pattern, bumps of no
        // size, which leave the surface's own.
        std::shared_ptr<const scene::NormalPattern> entry = _defaultTexture.normal.pattern;
        if (!entry)
        {
            scene::NormalPattern flat;
            flat.pattern.pattern.kind = scene::PatternKind::Bumps;
            flat.amount = 0.0;
            entry = std::make_shared<const scene::NormalPattern>(flat);
        }
        list.push_back({static_cast<double>(list.size()), entry});
    }
    return list;
}

const scene::Normal* Parser::declaredNormal(const Token& t)
{
    if (!t.is(TokenKind::Identifier))
    {
        return nullptr;
    }
    const Value* v = _symbols.find(std::string(t.text));
    return v && std::holds_alternative<Boxed<scene::Normal>>(*v)
               ? &std::get<Boxed<scene::Normal>>(*v).get()
               : nullptr;
}

/// A map entry's normal: its pattern; null where it has only an untyped one; an error where it
/// has none (POV-Ray's "No normal type given").
std::shared_ptr<const scene::NormalPattern> Parser::typedEntry(const scene::Normal& normal,
                                                               const scene::SourceLoc& loc)
{
    if (!normal.pattern && !normal.unrendered)
    {
        fail(loc, "no normal type given in the normal map entry");
    }
    return normal.pattern;
}

/// A normal map with an entry of no typed form is kept untyped whole, as a pigment map is:
/// drawing the other entries would not be the normal.
void Parser::keepUntypedIfAnyEntryIs(scene::Normal& normal,
                                     std::unique_ptr<scene::NormalPattern>& pattern,
                                     const scene::SourceLoc& loc)
{
    const bool untyped = std::any_of(pattern->normalMap.begin(), pattern->normalMap.end(),
                                     [](const scene::NormalMapEntry& e) { return !e.normal; });
    if (untyped)
    {
        auto item = std::make_shared<scene::GenericItem>();
        item->keyword = "normal";
        item->loc = loc;
        item->entries.push_back({});
        item->entries.back().keyword = "normal_map (an entry of no typed form)";
        item->entries.back().loc = loc;
        normal.unrendered = item;
        pattern.reset();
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
