// SPDX-License-Identifier: MIT
#include "Parser.h"

namespace osgPov::sdl
{

namespace
{

/// Whether `value` is an array whose elements are of type T (read by its first one set): in a
/// pigment an array of colours is read as an expression instead (`C[i] * 0.5`).
template <class T> bool isArrayOf(const Value* value)
{
    const ArrayRef* array = value ? std::get_if<ArrayRef>(value) : nullptr;
    if (!array || !*array)
    {
        return false;
    }
    for (const std::optional<Value>& element : (*array)->elements)
    {
        if (element)
        {
            return std::holds_alternative<T>(*element);
        }
    }
    return false;
}

} // namespace

template <class T> double Parser::parseMapEntryValue(bool average)
{
    const Token& t = peek();
    const Value* declared =
        t.is(TokenKind::Identifier) ? _symbols.find(std::string(t.text)) : nullptr;
    const bool weightless = average && (!startsExpression(t) ||
                                        (declared && std::holds_alternative<Boxed<T>>(*declared)));
    const double value = weightless ? 1.0 : parseFloat();
    accept(TokenKind::Comma);
    return value;
}

// Pigment maps are read in ParserPatterns.cpp, texture maps here.
template double Parser::parseMapEntryValue<scene::Pigment>(bool);
template double Parser::parseMapEntryValue<scene::Texture>(bool);

template <class T> T Parser::parseArrayElement(const char* block)
{
    const Token name = next();
    const Value element = parseIdentifierValue(name);
    const auto* declared = std::get_if<Boxed<T>>(&element);
    if (!declared)
    {
        fail(name.loc, std::string("a ") + block + " was expected in " + block + " {}, found a " +
                           valueKindName(element));
    }
    return declared->get();
}

/// pigment { [PIGMENT_ID] [COLOUR | PATTERN [LIST_ENTRIES]] { PATTERN_MODIFIER | TRANSFORM } }
/// PATTERN := checker | hexagon | brick | gradient V | radial | onion | spherical | cylindrical |
///            boxed | planar
/// PATTERN_MODIFIER := color_map {...} | COLOR_MAP_ID | frequency F | phase F | WAVE |
///                     brick_size V | mortar F | (anything else, kept untyped: turbulence ...)
/// Other patterns (noise, image maps, ...) are kept untyped from their word on.
scene::Pigment Parser::parsePigment(const scene::Pigment& base)
{
    next();
    const Token open = expect(TokenKind::LBrace, "'{' after pigment");
    // `uv_mapping` comes first, as povray requires.
    const bool uv = accept(Keyword::UvMapping);
    scene::Pigment pigment = parsePigmentBody(base, TokenKind::RBrace, open);
    if (uv)
    {
        scene::uvMapPigment(pigment);
    }
    return pigment;
}

scene::Pigment Parser::parsePigmentBody(const scene::Pigment& base, TokenKind closer,
                                        const Token& open)
{
    scene::Pigment pigment = base;
    std::optional<scene::PigmentPattern> pattern;
    if (base.pattern)
    {
        pattern = *base.pattern;
    }
    auto finish = [&]
    {
        if (pattern)
        {
            // Where one colour must stand for the pattern (nested in a list, in shadows).
            pigment.color = pattern->list.empty() ? scene::colorMapAt(pattern->colorMap.empty()
                                                                          ? scene::defaultColorMap()
                                                                          : pattern->colorMap,
                                                                      0.0)
                                                  : pattern->list[0];
            pigment.pattern = std::make_shared<const scene::PigmentPattern>(*pattern);
        }
        else
        {
            pigment.pattern = nullptr;
        }
        return pigment;
    };
    for (;;)
    {
        const Token& t = peek();
        if (accept(closer))
        {
            return finish();
        }
        if (t.is(TokenKind::End))
        {
            fail(open.loc, closer == TokenKind::RBrace
                               ? "'}' expected to close 'pigment {'"
                               : "']' expected to close the pigment map entry");
        }
        if (t.is(Keyword::UvMapping))
        {
            fail(t.loc, "uv_mapping must come first in 'pigment {'");
        }
        if (t.is(TokenKind::Identifier))
        {
            const Value* v = _symbols.find(std::string(t.text));
            std::optional<Value> element;
            if (isArrayOf<Boxed<scene::Pigment>>(v))
            {
                // An element of an array of pigments (a colour among them): pigment { P[i] }.
                const Token name = next();
                element = parseIdentifierValue(name);
                if (!std::holds_alternative<Boxed<scene::Pigment>>(*element))
                {
                    pigment.color = toColor(*element, name.loc);
                    continue;
                }
                v = &*element;
            }
            if (v && std::holds_alternative<Boxed<scene::Pigment>>(*v))
            {
                pigment = std::get<Boxed<scene::Pigment>>(*v).get();
                pattern.reset();
                if (pigment.pattern)
                {
                    pattern = *pigment.pattern;
                }
                if (!element)
                {
                    next();
                }
                continue;
            }
        }
        scene::Transform moved;
        if (parseTransform(moved))
        {
            if (pattern)
            {
                scene::transformPattern(*pattern, moved); // a pigment map's entries with it
            }
            continue;
        }
        if (parsePatternStart(pattern))
        {
            pigment.unrendered = nullptr; // a new pattern replaces what the base had
            continue;
        }
        if (pattern && parsePatternModifier(*pattern))
        {
            // A pigment map with an entry of no typed form is kept untyped whole, as if the
            // map were not typed at all: drawing the other entries would not be the pigment.
            for (const scene::PigmentMapEntry& entry : pattern->pigmentMap)
            {
                const scene::Pigment& p = *entry.pigment;
                if (p.unrendered && !p.pattern && !p.unrendered->entries.empty())
                {
                    auto untyped = std::make_shared<scene::GenericItem>();
                    untyped->keyword = "pigment";
                    untyped->loc = p.unrendered->loc;
                    untyped->entries.push_back(p.unrendered->entries.front());
                    pigment.unrendered = untyped;
                    pattern.reset();
                    break;
                }
            }
            continue;
        }
        if (!pattern && startsColor(t))
        {
            pigment.color = parseColor();
            continue;
        }
        if (accept(Keyword::QuickColor) || accept(Keyword::QuickColour))
        {
            parseColor(); // povray draws it only below +Q6: at its default +Q9, as here, never
            continue;
        }
        if (pattern && parseWarp(*pattern, pigment.unrendered, "pigment"))
        {
            continue;
        }
        if (pattern)
        {
            // turbulence, octaves, warp {}, quick_color ...: kept, and warned by the builder.
            addUntypedEntry(pigment.unrendered, "pigment", t);
            continue;
        }
        // A pattern, map or warp without a typed form: from here on the block is kept as
        // written, since the colours that follow belong to the pattern.
        pigment.unrendered = keepRestUntyped("pigment", t.loc, pigment.unrendered, open, closer);
        return finish();
    }
}

/// finish { [FINISH_ID] { ambient COLOUR | emission COLOUR | diffuse F [, F] | brilliance F |
///          phong F | phong_size F | specular F | roughness F | metallic [F] } }
/// reflection COLOUR | reflection { COLOUR [, COLOUR] [fresnel [BOOL]] [falloff F]
///                                  [exponent F] [metallic [F]] }   (pov-model.md §1.10)
void Parser::parseReflection(scene::Finish& finish)
{
    next();
    const scene::SourceLoc openLoc = peek().loc;
    if (!accept(TokenKind::LBrace))
    {
        finish.reflectionMin = finish.reflectionMax = parseColor().rgb;
        finish.reflectionFalloff = 1.0;
        finish.reflectionFresnel = false;
        return;
    }
    const glm::dvec3 first = parseColor().rgb;
    glm::dvec3 second = first;
    bool two = false;
    // The comma between the two colours is optional: `reflection { 0.0 1.0 fresnel on }`.
    const bool comma = accept(TokenKind::Comma);
    const Token& following = peek();
    const Value* declared =
        following.is(TokenKind::Identifier) ? _symbols.find(std::string(following.text)) : nullptr;
    const bool colourFollows = following.is(TokenKind::Identifier)
                                   ? declared && (std::holds_alternative<double>(*declared) ||
                                                  std::holds_alternative<Vector>(*declared))
                                   : startsColor(following);
    if (comma || colourFollows)
    {
        second = parseColor().rgb;
        two = true;
    }
    bool fresnel = false;
    for (;;)
    {
        if (accept(TokenKind::RBrace))
        {
            break;
        }
        if (peek().is(TokenKind::End))
        {
            fail(openLoc, "'}' expected to close 'reflection {'");
        }
        if (accept(Keyword::Fresnel))
        {
            fresnel = parseOptionalBool();
        }
        else if (accept(Keyword::Falloff))
        {
            finish.reflectionFalloff = parseFloat();
        }
        else if (accept(Keyword::Exponent))
        {
            const scene::SourceLoc loc = peek().loc;
            const double e = parseFloat();
            if (e == 0.0)
            {
                fail(loc, "reflection exponent must not be 0");
            }
            finish.reflectionPower = 1.0 / e;
        }
        else if (accept(Keyword::Metallic))
        {
            finish.reflectionMetallic = startsExpression(peek()) ? parseFloat() : 1.0;
        }
        else
        {
            unexpected(peek(), "reflection { }");
        }
    }
    // With fresnel and one colour, that colour is the maximum and the minimum is black.
    finish.reflectionMin = fresnel && !two ? glm::dvec3(0.0) : first;
    finish.reflectionMax = second;
    finish.reflectionFresnel = fresnel;
}

scene::Finish Parser::parseFinish(const scene::Finish& base)
{
    next();
    const Token open = expect(TokenKind::LBrace, "'{' after finish");
    scene::Finish finish = base;
    for (;;)
    {
        const Token& t = peek();
        if (accept(TokenKind::RBrace))
        {
            return finish;
        }
        if (t.is(TokenKind::End))
        {
            fail(open.loc, "'}' expected to close 'finish {'");
        }
        if (t.is(TokenKind::Identifier))
        {
            const Value* v = _symbols.find(std::string(t.text));
            if (v && std::holds_alternative<ArrayRef>(*v) && !isMacroCall())
            {
                // An element of an array of finishes: finish { F[i] }.
                finish = parseArrayElement<scene::Finish>("finish");
                continue;
            }
            if (v && std::holds_alternative<Boxed<scene::Finish>>(*v))
            {
                finish = std::get<Boxed<scene::Finish>>(*v).get();
                next();
                continue;
            }
            addUntypedEntry(finish.unrendered, "finish", t);
            continue;
        }
        if (accept(Keyword::Ambient))
        {
            finish.ambient = parseColor().rgb;
        }
        else if (accept(Keyword::Emission))
        {
            finish.emission = parseColor().rgb;
        }
        else if (accept(Keyword::Diffuse))
        {
            // `diffuse Kd, Kb`: the optional second value lights the back side.
            finish.diffuse = parseFloat();
            if (accept(TokenKind::Comma))
            {
                finish.backDiffuse = parseFloat();
            }
        }
        else if (accept(Keyword::Brilliance))
        {
            finish.brilliance = parseFloat();
        }
        else if (accept(Keyword::Phong))
        {
            finish.phong = parseFloat();
        }
        else if (accept(Keyword::PhongSize))
        {
            finish.phongSize = parseFloat();
        }
        else if (accept(Keyword::Specular))
        {
            finish.specular = parseFloat();
        }
        else if (t.is(Keyword::Roughness))
        {
            const scene::SourceLoc loc = next().loc;
            const double r = parseFloat();
            if (r == 0.0)
            {
                warn(loc, "zero roughness used; the previous roughness is kept");
            }
            else
            {
                finish.roughnessExponent = 1.0 / r; // POV-Ray stores the exponent
            }
        }
        else if (accept(Keyword::Metallic))
        {
            finish.metallic = startsExpression(peek()) ? parseFloat() : 1.0;
        }
        else if (accept(Keyword::Crand))
        {
            finish.crand = parseFloat();
        }
        else if (t.is(Keyword::Irid))
        {
            // irid { AMOUNT [thickness F] [turbulence F] }
            next();
            const Token iridOpen = expect(TokenKind::LBrace, "'{' after irid");
            finish.irid = parseFloat();
            while (!accept(TokenKind::RBrace))
            {
                if (accept(Keyword::Thickness))
                {
                    finish.iridThickness = parseFloat();
                }
                else if (accept(Keyword::Turbulence))
                {
                    finish.iridTurbulence = parseVector3().x; // POV-Ray reads a vector's x
                }
                else if (peek().is(TokenKind::End))
                {
                    fail(iridOpen.loc, "'}' expected to close 'irid {'");
                }
                else
                {
                    unexpected(peek(), "irid");
                }
            }
        }
        else if (accept(Keyword::ConserveEnergy))
        {
            finish.conserveEnergy = !startsExpression(peek()) || parseFloat() != 0.0;
        }
        else if (t.is(Keyword::Reflection))
        {
            parseReflection(finish);
        }
        else if (accept(Keyword::ReflectionExponent))
        {
            const scene::SourceLoc loc = peek().loc;
            const double e = parseFloat();
            if (e == 0.0)
            {
                fail(loc, "reflection_exponent must not be 0");
            }
            finish.reflectionPower = 1.0 / e; // POV-Ray stores the inverse
        }
        else
        {
            addUntypedEntry(finish.unrendered, "finish", t);
        }
    }
}

void Parser::addUntypedEntry(scene::GenericItemRef& untyped, const char* block, const Token& at)
{
    auto item = std::make_shared<scene::GenericItem>();
    if (untyped)
    {
        *item = *untyped;
    }
    else
    {
        item->keyword = block;
        item->loc = at.loc;
    }
    parseGenericEntry(*item);
    untyped = item;
}

scene::GenericItemRef Parser::keepRestUntyped(const char* keyword, const scene::SourceLoc& loc,
                                              const scene::GenericItemRef& before,
                                              const Token& open, TokenKind closer)
{
    auto untyped = std::make_shared<scene::GenericItem>();
    untyped->keyword = keyword;
    untyped->loc = loc;
    if (before)
    {
        untyped->entries = before->entries;
    }
    parseGenericEntries(*untyped, closer, open);
    return untyped;
}

void Parser::addTextureLayer(scene::Texture& base, const scene::Texture& layer)
{
    // A layered texture laid on top adds its own stack, bottom first: one flat list.
    scene::Texture bottom = layer;
    bottom.layers.clear();
    base.layers.push_back(std::make_shared<const scene::Texture>(std::move(bottom)));
    base.layers.insert(base.layers.end(), layer.layers.begin(), layer.layers.end());
}

/// material { [MATERIAL_ID] { texture {...} | interior {...} | interior_texture {...} |
///            TRANSFORM } }
/// Each texture is a layer on top of those before it, as on an object; a transform moves the
/// textures written before it.
scene::Material Parser::parseMaterial()
{
    const Token keyword = next();
    const Token open = expect(TokenKind::LBrace, "'{' after material");
    scene::Material material;
    auto rest = std::make_shared<scene::GenericItem>();
    rest->keyword = "material";
    rest->loc = keyword.loc;
    for (;;)
    {
        const Token& t = peek();
        if (accept(TokenKind::RBrace))
        {
            material.rest = rest;
            return material;
        }
        if (t.is(TokenKind::End))
        {
            fail(open.loc, "'}' expected to close 'material {'");
        }
        scene::Transform transform;
        if (t.is(TokenKind::Identifier) && !isMacroCall())
        {
            const Token name = next();
            const Value value = parseIdentifierValue(name); // an element too: MArr[i]
            const auto* declared = std::get_if<Boxed<scene::Material>>(&value);
            if (!declared)
            {
                fail(name.loc, "a material identifier was expected in material {}, found a " +
                                   std::string(valueKindName(value)));
            }
            material.texture = declared->get().texture;
            rest = std::make_shared<scene::GenericItem>(*declared->get().rest);
            rest->loc = keyword.loc;
        }
        else if (t.is(Keyword::Texture))
        {
            scene::Texture texture = parseTexture();
            if (material.texture)
            {
                addTextureLayer(*material.texture, texture);
            }
            else
            {
                material.texture = std::move(texture);
            }
        }
        else if (t.is(Keyword::Interior) || t.is(Keyword::InteriorTexture))
        {
            parseGenericEntry(*rest);
        }
        else if (parseTransform(transform))
        {
            if (material.texture)
            {
                scene::transformTexture(*material.texture, transform);
            }
        }
        else
        {
            unexpected(t, "material {");
        }
    }
}

void Parser::putTexture(scene::Object& object, scene::Texture texture)
{
    if (object.uvMapping)
    {
        scene::uvMapTexture(texture);
    }
    // A texture put on an object is not moved by the object's transforms written before it:
    // its pattern is kept relative to the object's own space (Texture.h).
    scene::transformTexture(texture, object.transform.inverted(), scene::TextureMove::OntoSurface);
    if (object.textured)
    {
        addTextureLayer(object.texture, texture);
    }
    else
    {
        object.texture = std::move(texture);
        object.textured = true;
    }
}

/// texture { PATTERN { PATTERN_MODIFIER | WARP | TRANSFORM } texture_map { ENTRY... }
///           { PATTERN_MODIFIER | WARP | TRANSFORM } }
/// ENTRY := '[' V [','] (TEXTURE_ID | pigment {...} | normal {...} | finish {...} ...) ']'
/// The entries lie in the pattern's space: POV-Ray evaluates them at the point the pattern
/// reads, after all its transforms and warps wherever they are written (povray 3.7 checked),
/// as it does a pigment map's. Their patterns take the transforms; warps and turbulence the
/// builder warns about.
void Parser::parseTextureMap(scene::Texture& texture, scene::PigmentPattern pattern,
                             const Token& open)
{
    auto list = std::make_shared<scene::TextureList>();
    const bool average = pattern.pattern.kind == scene::PatternKind::Average;
    // hexagon texture {A} texture {B} texture {C}, brick texture {A} texture {B}: one per cell.
    const std::size_t cells = static_cast<std::size_t>(scene::listSize(pattern.pattern.kind));
    bool mapped = false;
    for (;;)
    {
        const Token& t = peek();
        if (accept(TokenKind::RBrace))
        {
            break;
        }
        if (t.is(TokenKind::End))
        {
            fail(open.loc, "'}' expected to close 'texture {'");
        }
        scene::Transform transform;
        if (cells > 0 && t.is(Keyword::Texture) && list->entries.size() < cells)
        {
            list->values.push_back(static_cast<double>(list->entries.size()));
            list->entries.push_back(std::make_shared<const scene::Texture>(parseTexture()));
            mapped = true;
        }
        else if (cells == 0 && t.is(Keyword::TextureMap))
        {
            const Token word = next();
            const Token mapOpen = expect(TokenKind::LBrace, "'{' after texture_map");
            list->entries.clear();
            list->values.clear();
            while (!accept(TokenKind::RBrace))
            {
                if (peek().is(TokenKind::End))
                {
                    fail(mapOpen.loc, "'}' expected to close 'texture_map {'");
                }
                const Token bracket =
                    expect(TokenKind::LBracket, "'[' to start a texture map entry");
                list->values.push_back(parseMapEntryValue<scene::Texture>(average));
                list->entries.push_back(std::make_shared<const scene::Texture>(
                    parseTextureBody(TokenKind::RBracket, bracket)));
            }
            if (list->entries.empty())
            {
                fail(word.loc, "empty texture map");
            }
            if (list->entries.size() > 256)
            {
                fail(word.loc, "a texture map holds at most 256 entries");
            }
            mapped = true;
        }
        else if (parseTransform(transform))
        {
            scene::transformPattern(pattern, transform);
        }
        else if (!parseWarp(pattern, texture.unrendered, "texture") &&
                 !parsePatternModifier(pattern))
        {
            addUntypedEntry(texture.unrendered, "texture", t);
        }
    }
    if (!mapped)
    {
        fail(open.loc, cells > 0 ? "a texture of cells needs its textures"
                                 : "a patterned texture needs a texture_map");
    }
    // A missing cell's texture is the default one, as povray draws it.
    while (list->entries.size() < cells)
    {
        list->values.push_back(static_cast<double>(list->entries.size()));
        list->entries.push_back(std::make_shared<const scene::Texture>(_defaultTexture));
    }
    // The pattern's space → the object's: every transform, the warps left out.
    scene::Transform toTexture;
    for (const scene::Warp& warp : pattern.warps)
    {
        toTexture.append(warp.before);
    }
    toTexture.append(pattern.transform);
    for (scene::TextureRef& entry : list->entries)
    {
        auto moved = std::make_shared<scene::Texture>(*entry);
        scene::transformTexture(*moved, toTexture);
        entry = moved;
    }
    list->pattern = std::make_shared<const scene::PigmentPattern>(std::move(pattern));
    texture.list = list;
}

/// texture { [TEXTURE_ID] { pigment {...} | finish {...} | TRANSFORM } }
scene::Texture Parser::parseTexture()
{
    next();
    const Token open = expect(TokenKind::LBrace, "'{' after texture");
    // `uv_mapping` comes first, as povray requires, and reaches every pattern in the texture.
    const bool uv = accept(Keyword::UvMapping);
    scene::Texture texture = parseTextureBody(TokenKind::RBrace, open);
    if (uv)
    {
        scene::uvMapTexture(texture);
    }
    return texture;
}

scene::Texture Parser::parseTextureBody(TokenKind close, const Token& open)
{
    scene::Texture texture = _defaultTexture;
    std::optional<scene::PigmentPattern> pattern;
    for (;;)
    {
        const Token& t = peek();
        if (accept(close))
        {
            return texture;
        }
        if (t.is(TokenKind::End))
        {
            fail(open.loc, close == TokenKind::RBrace ? "'}' expected to close 'texture {'"
                                                      : "']' expected to close '['");
        }
        if (t.is(Keyword::UvMapping))
        {
            fail(t.loc, "uv_mapping must come first in 'texture {'");
        }
        if (t.is(TokenKind::Identifier))
        {
            const Value* v = _symbols.find(std::string(t.text));
            if (v && std::holds_alternative<ArrayRef>(*v) && !isMacroCall())
            {
                // An element of an array of textures: texture { T[i][j] }.
                texture = parseArrayElement<scene::Texture>("texture");
                continue;
            }
            if (v && std::holds_alternative<Boxed<scene::Texture>>(*v))
            {
                texture = std::get<Boxed<scene::Texture>>(*v).get();
                next();
                continue;
            }
            addUntypedEntry(texture.unrendered, "texture", t);
            continue;
        }
        if (t.is(Keyword::Pigment))
        {
            texture.pigment = parsePigment(texture.pigment);
        }
        else if (t.is(Keyword::Finish))
        {
            texture.finish = parseFinish(texture.finish);
        }
        else if (t.is(Keyword::Normal))
        {
            texture.normal = parseNormal(texture.normal);
        }
        else if (t.is(Keyword::MaterialMap))
        {
            parseMaterialMap(texture);
        }
        else if (t.is(Keyword::Checker) && _tokens.peekSecond().is(Keyword::Texture))
        {
            // checker texture {A} [texture {B}]: a missing entry is the default texture (black
            // cells in povray's render).
            next();
            auto list = std::make_shared<scene::TextureList>();
            while (list->entries.size() < 2 && peek().is(Keyword::Texture))
            {
                list->entries.push_back(std::make_shared<const scene::Texture>(parseTexture()));
            }
            if (list->entries.size() == 1)
            {
                list->entries.push_back(std::make_shared<const scene::Texture>(_defaultTexture));
            }
            texture.list = list;
        }
        else if (t.is(Keyword::Tiles))
        {
            // tiles { TEXTURE... tile2 TEXTURE... }: POV-Ray's old checker of textures, each
            // tile's textures layered in the order written. povray 3.7 puts the first tile
            // where checker puts its second texture (checked: swapped, the two images match).
            const Token word = next();
            const Token tilesOpen = expect(TokenKind::LBrace, "'{' after tiles");
            auto list = std::make_shared<scene::TextureList>();
            std::vector<scene::Texture> tiles(1);
            std::vector<int> counts(1, 0);
            while (!accept(TokenKind::RBrace))
            {
                const Token& inner = peek();
                if (inner.is(TokenKind::End))
                {
                    fail(tilesOpen.loc, "'}' expected to close 'tiles {'");
                }
                if (inner.is(Keyword::Tile2) && tiles.size() == 1)
                {
                    next();
                    tiles.emplace_back();
                    counts.push_back(0);
                }
                else if (inner.is(Keyword::Texture))
                {
                    scene::Texture layer = parseTexture();
                    if (counts.back()++ == 0)
                    {
                        tiles.back() = std::move(layer);
                    }
                    else
                    {
                        tiles.back().layers.push_back(
                            std::make_shared<const scene::Texture>(std::move(layer)));
                    }
                }
                else
                {
                    unexpected(inner, "tiles");
                }
            }
            if (tiles.size() != 2 || counts[0] == 0 || counts[1] == 0)
            {
                fail(word.loc, "tiles needs a texture before and after tile2");
            }
            list->entries.push_back(std::make_shared<const scene::Texture>(tiles[1]));
            list->entries.push_back(std::make_shared<const scene::Texture>(tiles[0]));
            texture.list = list;
        }
        else if (close == TokenKind::RBrace && !texture.list && parsePatternStart(pattern))
        {
            parseTextureMap(texture, std::move(*pattern), open);
            return texture;
        }
        else
        {
            // A texture's transforms move its patterns: the pigment's and normal's so far, and
            // the ones written later (POV-Ray transforms the whole texture when it meets them).
            scene::Transform transform;
            if (parseTransform(transform))
            {
                scene::transformTexture(texture, transform);
            }
            else
            {
                addUntypedEntry(texture.unrendered, "texture", t);
            }
        }
    }
}

/// COLOUR := [color | colour] ( EXPRESSION | COLOUR_KEYWORD F ) { COLOUR_KEYWORD F }
/// COLOUR_KEYWORD := red | green | blue | filter | transmit | gray   (each sets one channel)
/// A float is grey; a vector gives rgb, rgbf (4) or rgbft (5).
scene::Color Parser::parseColor()
{
    const scene::SourceLoc loc = peek().loc;
    const bool colorWord = accept(Keyword::Color) || accept(Keyword::Colour);
    Vector color;
    color.size = 5;
    color.isColor = true;
    bool any = false;
    if (startsExpression(peek()))
    {
        const Value v = parseExpression();
        const scene::Color c = toColor(v, loc);
        color.c = {c.rgb.r, c.rgb.g, c.rgb.b, c.filter, c.transmit};
        any = true;
    }
    while (parseColorKeyword(color))
    {
        any = true;
    }
    if (!any)
    {
        fail(peek().loc, std::string(colorWord ? "colour value" : "colour") + " expected, found " +
                             describeToken(peek()));
    }
    scene::Color out;
    out.rgb = {color[0], color[1], color[2]};
    out.filter = color[3];
    out.transmit = color[4];
    return out;
}

bool Parser::startsColor(const Token& token)
{
    return startsExpression(token) || token.is(Keyword::Color) || token.is(Keyword::Colour) ||
           token.is(Keyword::Red) || token.is(Keyword::Green) || token.is(Keyword::Blue) ||
           token.is(Keyword::Filter) || token.is(Keyword::Transmit) || token.is(Keyword::Gray);
}

bool Parser::parseColorKeyword(Vector& color)
{
    const Token& t = peek();
    int channel = -1;
    if (t.is(Keyword::Red))
    {
        channel = 0;
    }
    else if (t.is(Keyword::Green))
    {
        channel = 1;
    }
    else if (t.is(Keyword::Blue))
    {
        channel = 2;
    }
    else if (t.is(Keyword::Filter))
    {
        channel = 3;
    }
    else if (t.is(Keyword::Transmit))
    {
        channel = 4;
    }
    else if (t.is(Keyword::Gray))
    {
        next();
        const double g = parseFloat();
        color[0] = color[1] = color[2] = g;
        return true;
    }
    else
    {
        return false;
    }
    next();
    color[channel] = parseFloat();
    return true;
}

} // namespace osgPov::sdl
