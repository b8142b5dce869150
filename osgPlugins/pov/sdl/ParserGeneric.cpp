// SPDX-License-Identifier: MIT
// The generic grammar: a statement keyword and a `{ ... }` block of entries, kept as a
// scene::GenericItem tree for everything the scene model has no typed form for yet.
#include "Parser.h"

#include "BuiltinFunctions.h"

#include "DepthCounter.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <string_view>

namespace osgPov::sdl
{

namespace
{

/// Blocks nested deeper than this fail with a clear error rather than overflow the stack. Each
/// block level also counts against the expression nesting limit it shares.
constexpr int maxBlockDepth = 128;

/// Statements kept generically at the top level and in CSG: POV-Ray 3.7's finite, infinite
/// and CSG objects, and the atmospheric items.
constexpr std::array<std::string_view, 41> statementWords = {"bicubic_patch",
                                                             "blob",
                                                             "box",
                                                             "cone",
                                                             "cubic",
                                                             "cylinder",
                                                             "difference",
                                                             "disc",
                                                             "fog",
                                                             "height_field",
                                                             "intersection",
                                                             "isosurface",
                                                             "julia_fractal",
                                                             "lathe",
                                                             "light_group",
                                                             "light_source",
                                                             "media",
                                                             "merge",
                                                             "mesh",
                                                             "mesh2",
                                                             "object",
                                                             "ovus",
                                                             "parametric",
                                                             "plane",
                                                             "poly",
                                                             "polygon",
                                                             "polynomial",
                                                             "prism",
                                                             "quadric",
                                                             "quartic",
                                                             "rainbow",
                                                             "sky_sphere",
                                                             "smooth_triangle",
                                                             "sor",
                                                             "sphere",
                                                             "sphere_sweep",
                                                             "superellipsoid",
                                                             "text",
                                                             "torus",
                                                             "triangle",
                                                             "union"};

/// Keywords that take no value, so the positional values after them belong to the block:
/// `lathe { linear_spline 4, <...> }`, `prism { conic_sweep ... }`.
constexpr std::array<std::string_view, 8> flagWords = {
    "b_spline",      "bezier_spline", "conic_sweep",      "cubic_spline",
    "linear_spline", "linear_sweep",  "quadratic_spline", "open"};

template <std::size_t N>
bool contains(const std::array<std::string_view, N>& words, std::string_view word)
{
    return std::find(words.begin(), words.end(), word) != words.end();
}

scene::GenericVector toGenericVector(const Vector& v)
{
    scene::GenericVector out;
    out.c = v.c;
    out.size = v.size;
    out.isColor = v.isColor;
    return out;
}

/// Shortest text that reads back as `v`, whatever the process locale.
std::string formatNumber(double v)
{
    std::array<char, 32> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
    return std::string(buffer.data(), result.ptr);
}

} // namespace

bool Parser::startsGenericStatement(const Token& token)
{
    return (token.is(TokenKind::Keyword) || token.is(TokenKind::Identifier)) &&
           contains(statementWords, genericWord(token));
}

std::string Parser::genericWord(const Token& token)
{
    if (token.is(TokenKind::Keyword))
    {
        return startsExpression(token) ? std::string() : std::string(token.text);
    }
    // TODO(sdl #3): once Keywords.def lists every POV-Ray word, an undeclared identifier is an
    // error here; until then words such as `union` still arrive as identifiers.
    if (token.is(TokenKind::Identifier) && !_symbols.find(std::string(token.text)) &&
        _macros.count(std::string(token.text)) == 0)
    {
        return std::string(token.text);
    }
    return {};
}

/// generic_statement := WORD '{' ENTRIES '}'   (union, mesh2, fog, sky_sphere, ...)
void Parser::parseGenericStatement()
{
    emitObject(parseObject());
}

/// generic_block := WORD '{' { ENTRY } '}'   with WORD already read
scene::GenericItemRef Parser::parseGenericBlock(const Token& word)
{
    const DepthCounter nesting(_expressionDepth);
    if (nesting.depth() > maxBlockDepth)
    {
        fail(word.loc, "blocks nested too deeply");
    }
    auto item = std::make_shared<scene::GenericItem>();
    item->keyword = std::string(word.text);
    item->loc = word.loc;
    if (item->keyword == "density")
    {
        return parseDensityBlock(word);
    }
    if (item->keyword == "function")
    {
        parseFunctionBody(*item);
        // POV-Ray compiles a function where it is written: the names it calls are those in
        // scope here (a macro's parameter may later share a callee's name, as math.inc's
        // vGradient of `function { __Gradient_Fn(x, y, z) }` does). One that cannot compile
        // yet says why when it is called. An internal one calls no names; it is compiled
        // when called, with the noise generator global_settings has set by then (f_noise3d).
        const std::size_t start = item->text.find_first_not_of(" \t\r\n");
        if (start == std::string::npos || item->text.compare(start, 8, "internal") != 0)
        {
            std::string why;
            compiledFunction(item, why);
        }
        return item;
    }
    const Token open = expect(TokenKind::LBrace, ("'{' after " + item->keyword).c_str());
    parseGenericEntries(*item, TokenKind::RBrace, open);
    return item;
}

scene::GenericItemRef Parser::parseDensityBlock(const Token& word)
{
    auto item = std::make_shared<scene::GenericItem>();
    item->keyword = "density";
    item->loc = word.loc;
    const Token open = expect(TokenKind::LBrace, "'{' after density");
    item->entries.push_back(
        {"pigment",
         {std::make_shared<const scene::Pigment>(parseDensityBody(TokenKind::RBrace, open))},
         word.loc});
    return item;
}

scene::Pigment Parser::parseDensityBody(TokenKind closer, const Token& open)
{
    // Without a colour or pattern a density is 1 everywhere.
    scene::Pigment base;
    base.color.rgb = glm::dvec3(1.0);
    if (peek().is(TokenKind::Identifier))
    {
        const Value* v = _symbols.find(std::string(peek().text));
        const scene::GenericItem* declared =
            v && std::holds_alternative<ItemRef>(*v) ? std::get<ItemRef>(*v).get() : nullptr;
        if (declared && declared->keyword == "density" && !declared->entries.empty() &&
            !declared->entries.front().values.empty())
        {
            if (const auto* pigment = std::get_if<std::shared_ptr<const scene::Pigment>>(
                    &declared->entries.front().values.front());
                pigment && *pigment)
            {
                base = **pigment;
                next();
            }
        }
    }
    const DepthCounter inDensity(_densityDepth);
    return parsePigmentBody(base, closer, open);
}

/// ENTRIES up to `close` ('}' of a block or ']' of a map entry), which is consumed.
void Parser::parseGenericEntries(scene::GenericItem& item, TokenKind close, const Token& open)
{
    for (;;)
    {
        const Token& t = peek();
        if (t.is(close))
        {
            next();
            return;
        }
        if (t.is(TokenKind::End))
        {
            const bool brace = close == TokenKind::RBrace;
            fail(open.loc, std::string(brace ? "'}'" : "']'") + " expected to close '" +
                               (brace ? item.keyword + " {" : std::string("[")) + "'");
        }
        parseGenericEntry(item);
    }
}

/// ENTRY := '[' { ENTRY } ']'                       a map entry: [0.5 color Red]
///        | WORD '{' { ENTRY } '}'                   a nested block
///        | function [ '(' PARAMS ')' ] '{' TEXT '}'
///        | (color | colour | red | green | blue | gray) COLOUR
///        | matrix '<' F x 12 '>'
///        | WORD [ VALUE { ',' VALUE } ]             a keyword and its values
///        | VALUE { [','] VALUE }                    values without a keyword
///        | MACRO '(' ARGUMENTS ')'                  its body is read as entries
void Parser::parseGenericEntry(scene::GenericItem& item)
{
    const Token& t = peek();
    if (accept(TokenKind::Comma))
    {
        return; // a separator between values that another entry interrupted
    }
    if (t.is(TokenKind::LBracket))
    {
        const Token open = next();
        const DepthCounter nesting(_expressionDepth);
        if (nesting.depth() > maxBlockDepth)
        {
            fail(open.loc, "blocks nested too deeply");
        }
        auto entry = std::make_shared<scene::GenericItem>();
        entry->keyword = "[";
        entry->loc = open.loc;
        parseGenericEntries(*entry, TokenKind::RBracket, open);
        item.entries.push_back({"[", {scene::GenericItemRef(entry)}, open.loc});
        return;
    }
    if (t.is(TokenKind::Identifier) && isMacroCall())
    {
        invokeMacro();
        return;
    }
    if (t.is(Keyword::Color) || t.is(Keyword::Colour) || t.is(Keyword::Red) ||
        t.is(Keyword::Green) || t.is(Keyword::Blue) || t.is(Keyword::Gray))
    {
        const scene::SourceLoc loc = t.loc;
        const scene::Color c = parseColor();
        scene::GenericVector v;
        v.c = {c.rgb.r, c.rgb.g, c.rgb.b, c.filter, c.transmit};
        v.size = 5;
        v.isColor = true;
        item.entries.push_back({"color", {v}, loc});
        return;
    }
    const std::string word = genericWord(t);
    if (!word.empty())
    {
        const Token w = next();
        scene::GenericEntry entry{word, {}, w.loc};
        if (word == "function" || peek().is(TokenKind::LBrace))
        {
            entry.values.emplace_back(parseGenericBlock(w));
        }
        else if (word == "matrix")
        {
            parseMatrixValues(entry);
        }
        else if (!contains(flagWords, word) && startsGenericValue(peek()))
        {
            // `area_light <8,0,0> <0,0,8> 8, 8`: its values need no commas between them.
            const bool greedy = word == "area_light";
            entry.values.push_back(parseGenericValue());
            for (;;)
            {
                if (peek().is(TokenKind::Comma) && startsGenericValue(_tokens.peekSecond()))
                {
                    next();
                }
                else if (!greedy || !startsGenericValue(peek()) || !genericWord(peek()).empty())
                {
                    break;
                }
                entry.values.push_back(parseGenericValue());
            }
        }
        item.entries.push_back(std::move(entry));
        return;
    }
    if (t.is(TokenKind::Less) && isPolynomial(item))
    {
        // The coefficients of a polynomial surface: more numbers than a vector holds
        // (quartic has 35), kept as floats in order.
        const Token open = next();
        scene::GenericEntry entry{"coefficients", {}, open.loc};
        do
        {
            entry.values.emplace_back(parseFloatInVector());
        } while (accept(TokenKind::Comma) || startsExpression(peek()));
        expect(TokenKind::Greater, "'>' to close the coefficients");
        item.entries.push_back(std::move(entry));
        return;
    }
    if (startsGenericValue(t))
    {
        scene::GenericEntry entry{"", {}, t.loc};
        do
        {
            entry.values.push_back(parseGenericValue());
            if (peek().is(TokenKind::Comma) && startsGenericValue(_tokens.peekSecond()))
            {
                next();
            }
        } while (startsGenericValue(peek()) && genericWord(peek()).empty() &&
                 !(isPolynomial(item) && peek().is(TokenKind::Less)));
        item.entries.push_back(std::move(entry));
        return;
    }
    unexpected(t, "'" + item.keyword + (item.keyword == "[" ? "' entry" : " {'"));
}

bool Parser::isPolynomial(const scene::GenericItem& item)
{
    return item.keyword == "quartic" || item.keyword == "cubic" || item.keyword == "poly";
}

double Parser::parseFloatInVector()
{
    const scene::SourceLoc loc = peek().loc;
    return toFloat(parseTernary(false), loc, "number");
}

/// matrix '<' F x 12 '>'   kept as 12 float values
void Parser::parseMatrixValues(scene::GenericEntry& entry)
{
    expect(TokenKind::Less, "'<' after matrix");
    for (int i = 0; i < 12; ++i)
    {
        if (i > 0)
        {
            expect(TokenKind::Comma, "',' between the 12 matrix values");
        }
        entry.values.emplace_back(toFloat(parseTernary(false), peek().loc, "matrix value"));
    }
    expect(TokenKind::Greater, "'>' to close the matrix");
}

/// function [ '(' NAME { ',' NAME } ')' ] '{' TEXT '}'   (after `function`)
/// A function body is not an SDL expression: it is kept as text, with #declared floats
/// replaced by their values since later stages have no symbol table.
void Parser::parseFunctionBody(scene::GenericItem& item)
{
    // `function W, H { pigment {...} }` in image_map: an image of W×H pixels made from SDL,
    // kept as entries (the size first), not as function text.
    if (!peek().is(TokenKind::LParen) && !peek().is(TokenKind::LBrace) && startsExpression(peek()))
    {
        scene::GenericEntry size{"size", {}, peek().loc};
        size.values.emplace_back(parseFloat());
        accept(TokenKind::Comma);
        size.values.emplace_back(parseFloat());
        item.entries.push_back(std::move(size));
        const Token open = expect(TokenKind::LBrace, "'{' after the image function's size");
        parseGenericEntries(item, TokenKind::RBrace, open);
        return;
    }
    if (accept(TokenKind::LParen))
    {
        if (!accept(TokenKind::RParen))
        {
            do
            {
                const Token p = next();
                if (!p.is(TokenKind::Identifier) && !p.is(TokenKind::Keyword))
                {
                    fail(p.loc, "parameter name expected, found " + describeToken(p));
                }
                item.parameters.emplace_back(p.text);
            } while (accept(TokenKind::Comma));
            expect(TokenKind::RParen, "')' to close the function's parameters");
        }
    }
    const Token open = expect(TokenKind::LBrace, "'{' after function");
    if (peek().is(Keyword::Transform))
    {
        // `function { transform { T } }`: a function of x, y, z whose value is the point moved
        // by T, kept as its matrix's 16 numbers (column by column) for compileFunction().
        const Token word = next();
        const scene::Transform transform = parseTransformBlock();
        scene::GenericEntry entry{"transform", {}, word.loc};
        for (int c = 0; c < 4; ++c)
        {
            for (int r = 0; r < 4; ++r)
            {
                entry.values.emplace_back(transform.matrix[c][r]);
            }
        }
        item.entries.push_back(std::move(entry));
        expect(TokenKind::RBrace, "'}' to close the function");
        return;
    }
    if (peek().is(Keyword::Pattern) || peek().is(Keyword::Pigment))
    {
        // `function { pattern { P } }` / `function { pigment { P } }`: typed here, with the
        // parser's pattern reader, and kept as an entry for compileFunction().
        const Token word = peek();
        scene::GenericEntry entry{std::string(word.text), {}, word.loc};
        entry.values.emplace_back(std::make_shared<const scene::Pigment>(parsePigment({})));
        item.entries.push_back(std::move(entry));
        expect(TokenKind::RBrace, "'}' to close the function");
        return;
    }
    int depth = 1;
    for (;;)
    {
        const Token& t = peek();
        if (t.is(TokenKind::End))
        {
            fail(open.loc, "'}' expected to close 'function {'");
        }
        const Token token = next();
        if (token.is(TokenKind::LBrace))
        {
            ++depth;
        }
        else if (token.is(TokenKind::RBrace) && --depth == 0)
        {
            return;
        }
        if (!item.text.empty())
        {
            item.text += ' ';
        }
        const Value* v =
            token.is(TokenKind::Identifier) ? _symbols.find(std::string(token.text)) : nullptr;
        if (v && std::holds_alternative<double>(*v))
        {
            item.text += formatNumber(std::get<double>(*v));
        }
        else if (token.is(TokenKind::Keyword) && isBuiltinConstant(token.keyword) &&
                 (token.is(Keyword::Clock) || token.is(Keyword::ClockOn) ||
                  token.is(Keyword::Now) || token.is(Keyword::ImageWidth) ||
                  token.is(Keyword::ImageHeight)))
        {
            // The render's constants are numbers when the function is declared, as floats are.
            const Value c = builtinConstant(token.keyword, _options);
            item.text += formatNumber(std::get<double>(c));
        }
        else if (token.is(TokenKind::String))
        {
            item.text += '"' + std::string(token.string) + '"';
        }
        else
        {
            item.text += token.text;
        }
    }
}

bool Parser::startsGenericValue(const Token& token)
{
    if (token.is(TokenKind::Identifier))
    {
        if (_macros.count(std::string(token.text)) > 0)
        {
            return true;
        }
        return _symbols.find(std::string(token.text)) != nullptr;
    }
    return startsExpression(token);
}

/// VALUE := ADDITIVE_EXPRESSION | IDENTIFIER   (an identifier may hold any declared item)
/// Comparisons, '&', '|' and '?:' need parentheses here, as in POV-Ray: in `14 <-1, 0, 1>`
/// the '<' opens the next value.
scene::GenericValue Parser::parseGenericValue()
{
    const scene::SourceLoc loc = peek().loc;
    return toGenericValue(parseAdditive(), loc);
}

scene::GenericValue Parser::toGenericValue(const Value& value, const scene::SourceLoc& loc)
{
    return std::visit(
        [&](const auto& v) -> scene::GenericValue
        {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::string> ||
                          std::is_same_v<T, ItemRef>)
            {
                return v;
            }
            else if constexpr (std::is_same_v<T, Vector>)
            {
                return toGenericVector(v);
            }
            else if constexpr (std::is_same_v<T, ArrayRef>)
            {
                fail(loc, "an array cannot be used here");
            }
            else if constexpr (std::is_same_v<T, Boxed<scene::Camera>>)
            {
                fail(loc, "a camera cannot be used here");
            }
            else if constexpr (std::is_same_v<T, Boxed<scene::SkySphere>>)
            {
                fail(loc, "a sky_sphere cannot be used here");
            }
            else if constexpr (std::is_same_v<T, Boxed<scene::Material>>)
            {
                // Inside a statement kept generically: what findInterior reads of it.
                return v.get().rest;
            }
            else
            {
                return v.pointer; // a boxed pigment, finish, texture or object, shared
            }
        },
        value);
}

/// After '#declare NAME =' when no expression starts: pigment, finish, texture, an object, or
/// any other declarable item (normal, interior, material, color_map, function, transform, ...).
Value Parser::parseItemForDeclare()
{
    const Token& t = peek();
    if (t.is(Keyword::Pigment))
    {
        return parsePigment(_defaultTexture.pigment);
    }
    if (t.is(Keyword::Finish))
    {
        return parseFinish(_defaultTexture.finish);
    }
    if (t.is(Keyword::Normal))
    {
        // Typed where its pattern is; kept generically where it has none typed (as before).
        scene::Normal normal = parseNormal(_defaultTexture.normal);
        if (!normal.pattern && normal.unrendered)
        {
            auto item = std::make_shared<scene::GenericItem>(*normal.unrendered);
            return ItemRef(item);
        }
        return normal;
    }
    if (t.is(Keyword::Texture))
    {
        // `#declare T = texture {...} texture {...}`: a layered texture, the last on top.
        scene::Texture texture = parseTexture();
        while (peek().is(Keyword::Texture))
        {
            addTextureLayer(texture, parseTexture());
        }
        return texture;
    }
    if (t.is(Keyword::Material))
    {
        return parseMaterial();
    }
    if (t.is(Keyword::Camera))
    {
        // The camera's untyped parts (focal blur, ...) are not kept in a declared camera.
        scene::GenericItem untyped;
        return parseCameraBlock(untyped);
    }
    if (t.is(Keyword::SkySphere))
    {
        ItemRef untyped;
        std::optional<scene::SkySphere> sky = parseSkySphereBlock(untyped);
        return sky ? Value(std::move(*sky)) : Value(untyped);
    }
    if (t.is(Keyword::LightSource))
    {
        return parseLightSourceStatement(true);
    }
    if (startsGenericStatement(t))
    {
        return parseObject();
    }
    if (genericWord(t).empty())
    {
        unexpected(t, "#declare (a value or item was expected)");
    }
    const Token word = next();
    if (word.text != "function" && !peek().is(TokenKind::LBrace))
    {
        unexpected(peek(), "#declare ('{' after " + std::string(word.text) + " was expected)");
    }
    return ItemRef(parseGenericBlock(word));
}

} // namespace osgPov::sdl
