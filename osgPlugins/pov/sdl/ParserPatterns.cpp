// SPDX-License-Identifier: MIT
// Pigment patterns: the pattern word with its list entries, and the pattern modifiers.
#include "Parser.h"

#include "scene/ImageFile.h"
#include "scene/ImageMap.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <iterator>
#include <optional>
#include <sstream>
#include <string_view>

namespace osgPov::sdl
{

namespace
{

struct PatternWord
{
    Keyword keyword;
    scene::PatternKind kind;
};

constexpr PatternWord patternWords[] = {
    {Keyword::Checker, scene::PatternKind::Checker},
    {Keyword::Hexagon, scene::PatternKind::Hexagon},
    {Keyword::Brick, scene::PatternKind::Brick},
    {Keyword::Gradient, scene::PatternKind::Gradient},
    {Keyword::Radial, scene::PatternKind::Radial},
    {Keyword::Onion, scene::PatternKind::Onion},
    {Keyword::Spherical, scene::PatternKind::Spherical},
    {Keyword::Cylindrical, scene::PatternKind::Cylindrical},
    {Keyword::Boxed, scene::PatternKind::Boxed},
    {Keyword::Planar, scene::PatternKind::Planar},
    {Keyword::Bozo, scene::PatternKind::Bozo},
    {Keyword::Spotted, scene::PatternKind::Spotted},
    {Keyword::Bumps, scene::PatternKind::Bumps},
    {Keyword::Dents, scene::PatternKind::Dents},
    {Keyword::Granite, scene::PatternKind::Granite},
    {Keyword::Leopard, scene::PatternKind::Leopard},
    {Keyword::Marble, scene::PatternKind::Marble},
    {Keyword::Wood, scene::PatternKind::Wood},
    {Keyword::Agate, scene::PatternKind::Agate},
    {Keyword::Wrinkles, scene::PatternKind::Wrinkles},
    {Keyword::Crackle, scene::PatternKind::Crackle},
    {Keyword::Average, scene::PatternKind::Average},
    {Keyword::Spiral1, scene::PatternKind::Spiral1},
    {Keyword::Spiral2, scene::PatternKind::Spiral2},
    {Keyword::Quilted, scene::PatternKind::Quilted},
    {Keyword::Ripples, scene::PatternKind::Ripples},
    {Keyword::Waves, scene::PatternKind::Waves},
};

bool isColorMapItem(const scene::GenericItem& item)
{
    return item.keyword == "color_map" || item.keyword == "colour_map";
}

/// The numbers and colours of one `[...]` map entry, in order.
void collectEntryValues(const scene::GenericItem& entry, std::vector<double>& numbers,
                        std::vector<scene::Color>& colors)
{
    static const std::pair<std::string_view, int> channels[] = {
        {"red", 0}, {"green", 1}, {"blue", 2}, {"filter", 3}, {"transmit", 4}, {"gray", 5}};
    for (const scene::GenericEntry& e : entry.entries)
    {
        const auto channel = std::find_if(std::begin(channels), std::end(channels),
                                          [&](const auto& c) { return e.keyword == c.first; });
        const double* amount =
            e.values.size() == 1 ? std::get_if<double>(&e.values.front()) : nullptr;
        if (channel != std::end(channels) && amount)
        {
            // `rgb <0, 0, 1> transmit 0.5`: a channel of the colour before (or of a new one).
            if (colors.empty())
            {
                colors.emplace_back();
            }
            scene::Color& c = colors.back();
            switch (channel->second)
            {
            case 3:
                c.filter = *amount;
                break;
            case 4:
                c.transmit = *amount;
                break;
            case 5:
                c.rgb = glm::dvec3(*amount);
                break;
            default:
                c.rgb[channel->second] = *amount;
                break;
            }
            continue;
        }
        for (const scene::GenericValue& v : e.values)
        {
            if (const auto* d = std::get_if<double>(&v))
            {
                // A float after the values is a grey colour (`[0.5 color 0.3]` comes as a colour).
                numbers.push_back(*d);
            }
            else if (const auto* vec = std::get_if<scene::GenericVector>(&v))
            {
                scene::Color c;
                c.rgb = {(*vec)[0], (*vec)[1], (*vec)[2]};
                c.filter = vec->size >= 4 ? (*vec)[3] : 0.0;
                c.transmit = vec->size >= 5 ? (*vec)[4] : 0.0;
                colors.push_back(c);
            }
        }
    }
}

} // namespace

bool Parser::parsePatternStart(std::optional<scene::PigmentPattern>& pattern)
{
    const Token& t = peek();
    if (t.is(Keyword::ImageMap))
    {
        scene::PigmentPattern p;
        p.pattern.kind = scene::PatternKind::ImageMap;
        p.pattern.imageMap = parseImageMap();
        pattern = std::move(p);
        return true;
    }
    if (t.is(Keyword::Function))
    {
        // `function { ... }`: the user function's value, compiled now while the names it
        // calls (a macro's locals among them) are in scope.
        const Token word = next();
        scene::GenericItem item;
        item.keyword = "function";
        item.loc = word.loc;
        parseFunctionBody(item);
        scene::PigmentPattern p;
        p.pattern.kind = scene::PatternKind::Function;
        p.pattern.function = compileFunction(item, p.pattern.functionProblem);
        if (p.pattern.function)
        {
            p.pattern.functionProblem.clear();
        }
        else if (p.pattern.functionProblem.empty())
        {
            p.pattern.functionProblem = "it cannot be compiled";
        }
        pattern = std::move(p);
        return true;
    }
    if (t.is(Keyword::Slope))
    {
        next();
        scene::PigmentPattern p;
        p.pattern.kind = scene::PatternKind::Slope;
        p.pattern.slope = parseSlope();
        pattern = std::move(p);
        return true;
    }
    if (t.is(Keyword::PigmentPattern))
    {
        // `pigment_pattern { PIGMENT_BODY }`: the pigment's grey. POV-Ray starts it from a new
        // (black) pigment, not the #default one.
        next();
        const Token open = expect(TokenKind::LBrace, "'{' after pigment_pattern");
        const scene::Pigment pigment = parsePigmentBody(scene::Pigment{}, TokenKind::RBrace, open);
        scene::PigmentPattern p;
        p.pattern.kind = scene::PatternKind::PigmentPattern;
        p.pattern.pigment = std::make_shared<const scene::Pigment>(pigment);
        pattern = std::move(p);
        return true;
    }
    if (t.is(Keyword::Mandel) || t.is(Keyword::Julia) || t.is(Keyword::Magnet))
    {
        const Token word = next();
        scene::PigmentPattern p;
        parseFractalStart(word, p.pattern);
        pattern = std::move(p);
        return true;
    }
    const PatternWord* word = nullptr;
    for (const PatternWord& w : patternWords)
    {
        if (t.is(w.keyword))
        {
            word = &w;
        }
    }
    if (!word)
    {
        return false;
    }
    next();
    scene::PigmentPattern p;
    p.pattern.kind = word->kind;
    const bool spiral =
        word->kind == scene::PatternKind::Spiral1 || word->kind == scene::PatternKind::Spiral2;
    if (word->kind == scene::PatternKind::Marble || word->kind == scene::PatternKind::Wood ||
        spiral)
    {
        p.pattern.wave = scene::Wave::Triangle; // POV-Ray's default for these
    }
    if (spiral)
    {
        p.pattern.arms = static_cast<int>(std::clamp(parseFloat(), -32768.0, 32767.0));
    }
    if (word->kind == scene::PatternKind::Gradient)
    {
        const scene::SourceLoc loc = peek().loc;
        p.pattern.gradient = parseVector3();
        if (p.pattern.gradient == glm::dvec3(0.0))
        {
            fail(loc, "gradient vector is zero");
        }
    }
    for (int i = 0; i < scene::listSize(word->kind); ++i)
    {
        p.list.push_back(scene::defaultListColor(word->kind, i));
    }
    // `checker C1, C2`, `hexagon C1, C2, C3`, `brick C1, C2`: colours or pigments, commas
    // optional, each replacing a default in turn. Patterned pigments make the list a pigment
    // map whose values are the entries' indices.
    const std::size_t size = static_cast<std::size_t>(scene::listSize(word->kind));
    std::vector<std::shared_ptr<const scene::Pigment>> entries;
    for (std::size_t i = 0; i < size; ++i)
    {
        if (i > 0)
        {
            accept(TokenKind::Comma);
        }
        if (peek().is(Keyword::Pigment))
        {
            const scene::SourceLoc loc = peek().loc;
            const scene::Pigment entry = parsePigment(_defaultTexture.pigment);
            if (entry.unrendered && !entry.pattern)
            {
                warn(loc, "a pigment of no typed form inside a list pattern is drawn with one "
                          "colour");
            }
            p.list[i] = entry.color;
            if (entry.pattern)
            {
                entries.resize(size);
                entries[i] = std::make_shared<const scene::Pigment>(entry);
            }
        }
        else if (startsColor(peek()) && !peek().is(TokenKind::Identifier))
        {
            p.list[i] = parseColor();
        }
        else if (peek().is(TokenKind::Identifier) && !isMacroCall())
        {
            // A declared colour or pigment.
            const Value* v = _symbols.find(std::string(peek().text));
            if (v && std::holds_alternative<Boxed<scene::Pigment>>(*v))
            {
                const scene::Pigment& entry = std::get<Boxed<scene::Pigment>>(*v).get();
                p.list[i] = entry.color;
                if (entry.pattern)
                {
                    entries.resize(size);
                    entries[i] = std::get<Boxed<scene::Pigment>>(*v).pointer;
                }
                next();
            }
            else if (v && std::holds_alternative<Vector>(*v))
            {
                p.list[i] = parseColor();
            }
            else
            {
                break;
            }
        }
        else
        {
            break;
        }
    }
    for (std::size_t i = 0; i < entries.size(); ++i)
    {
        scene::Pigment solid;
        solid.color = p.list[i];
        p.pigmentMap.push_back(
            {static_cast<double>(i),
             entries[i] ? entries[i] : std::make_shared<const scene::Pigment>(solid)});
    }
    pattern = std::move(p);
    return true;
}

namespace
{

/// The typed form of a `warp { ... }` entry's block, or none when it has kinds or modifiers we
/// do not hold (black_hole, the mapping warps, ...).
/// A generic value as a vector (a float promoted), or none.
std::optional<glm::dvec3> vectorOf(const scene::GenericValue& value)
{
    if (const auto* d = std::get_if<double>(&value))
    {
        return glm::dvec3(*d);
    }
    if (const auto* v = std::get_if<scene::GenericVector>(&value))
    {
        return glm::dvec3((*v)[0], (*v)[1], (*v)[2]);
    }
    return std::nullopt;
}

/// The typed form of a `warp { ... }` entry's block, or none when it has modifiers we do not
/// hold (a black hole's turbulence, ...). `badRepeat`: where a repeat vector lies along no
/// single axis (POV-Ray's error).
std::optional<scene::Warp> typedWarp(const scene::GenericItem& block,
                                     std::optional<scene::SourceLoc>& badRepeat)
{
    using Kind = scene::Warp::Kind;
    static const std::pair<std::string_view, Kind> kinds[] = {
        {"turbulence", Kind::Turbulence}, {"repeat", Kind::Repeat},
        {"planar", Kind::Planar},         {"cylindrical", Kind::Cylindrical},
        {"spherical", Kind::Spherical},   {"toroidal", Kind::Toroidal},
        {"cubic", Kind::Cubic},           {"black_hole", Kind::BlackHole}};
    if (block.entries.empty())
    {
        return std::nullopt;
    }
    const scene::GenericEntry& first = block.entries.front();
    const auto known = std::find_if(std::begin(kinds), std::end(kinds),
                                    [&](const auto& k) { return first.keyword == k.first; });
    if (known == std::end(kinds))
    {
        return std::nullopt;
    }
    scene::Warp w;
    w.kind = known->second;
    // The kind's own values: turbulence V, repeat V, planar [V [, F]], black_hole C, R.
    std::vector<glm::dvec3> values;
    for (const scene::GenericValue& v : first.values)
    {
        const std::optional<glm::dvec3> vector = vectorOf(v);
        if (!vector)
        {
            return std::nullopt;
        }
        values.push_back(*vector);
    }
    switch (w.kind)
    {
    case Kind::Turbulence:
        if (values.size() != 1)
        {
            return std::nullopt;
        }
        w.turbulence = values[0];
        break;
    case Kind::Repeat:
    {
        if (values.size() != 1)
        {
            return std::nullopt;
        }
        const glm::dvec3 v = values[0];
        if ((v.x != 0.0) + (v.y != 0.0) + (v.z != 0.0) != 1)
        {
            badRepeat = first.loc;
            return std::nullopt;
        }
        w.axis = v.x != 0.0 ? 0 : v.y != 0.0 ? 1 : 2;
        w.width = v[w.axis];
        break;
    }
    case Kind::Planar:
        if (values.size() > 2)
        {
            return std::nullopt;
        }
        w.orientation = values.empty() ? w.orientation : values[0];
        w.planarDistance = values.size() == 2 ? values[1].x : 0.0;
        break;
    case Kind::BlackHole:
        if (values.size() != 2)
        {
            return std::nullopt;
        }
        w.center = values[0];
        w.radius = values[1].x;
        break;
    default:
        if (!values.empty())
        {
            return std::nullopt;
        }
        break;
    }
    const bool mapping =
        w.kind == Kind::Cylindrical || w.kind == Kind::Spherical || w.kind == Kind::Toroidal;
    for (std::size_t i = 1; i < block.entries.size(); ++i)
    {
        const scene::GenericEntry& e = block.entries[i];
        if (w.kind == Kind::BlackHole && e.keyword == "inverse" && e.values.empty())
        {
            w.inverted = true;
            continue;
        }
        const std::optional<glm::dvec3> v =
            e.values.size() == 1 ? vectorOf(e.values.front()) : std::nullopt;
        if (!v)
        {
            return std::nullopt;
        }
        if (w.kind == Kind::Repeat && e.keyword == "offset")
        {
            w.offset = *v;
        }
        else if (w.kind == Kind::Repeat && e.keyword == "flip")
        {
            for (int a = 0; a < 3; ++a)
            {
                w.flip[a] = (*v)[a] != 0.0 ? -1.0 : 1.0;
            }
        }
        else if (w.kind == Kind::Turbulence && e.keyword == "octaves")
        {
            w.turbulenceParams.octaves = std::clamp(static_cast<int>(v->x), 1, 10);
        }
        else if (w.kind == Kind::Turbulence && e.keyword == "omega")
        {
            w.turbulenceParams.omega = v->x;
        }
        else if (w.kind == Kind::Turbulence && e.keyword == "lambda")
        {
            w.turbulenceParams.lambda = v->x;
        }
        else if (mapping && e.keyword == "orientation")
        {
            w.orientation = *v;
        }
        else if (mapping && e.keyword == "dist_exp")
        {
            w.distExp = v->x;
        }
        else if (w.kind == Kind::Toroidal && e.keyword == "major_radius")
        {
            w.majorRadius = v->x;
        }
        else if (w.kind == Kind::BlackHole && e.keyword == "falloff")
        {
            w.falloff = v->x;
        }
        else if (w.kind == Kind::BlackHole && e.keyword == "strength")
        {
            w.strength = v->x;
        }
        else
        {
            // A black hole's repeat (its copies do not lie where POV-Ray's do yet), turbulence
            // and type 1, ...: untyped.
            return std::nullopt;
        }
    }
    return w;
}

} // namespace

std::string Parser::parseImageKind()
{
    static const Keyword kinds[] = {Keyword::Png, Keyword::Gif,  Keyword::Tga,  Keyword::Pgm,
                                    Keyword::Ppm, Keyword::Jpeg, Keyword::Tiff, Keyword::Sys,
                                    Keyword::Pot, Keyword::Iff,  Keyword::Exr,  Keyword::Hdr,
                                    Keyword::Bmp};
    for (Keyword k : kinds)
    {
        if (peek().is(k))
        {
            return std::string(next().text);
        }
    }
    return {};
}

std::string imageKindOf(const std::string& file)
{
    // No kind written: the file's extension says it (POV-Ray's rule).
    const std::size_t dot = file.find_last_of('.');
    std::string kind = dot == std::string::npos ? std::string() : file.substr(dot + 1);
    std::transform(kind.begin(), kind.end(), kind.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return kind;
}

std::shared_ptr<const scene::ImageMap> Parser::parseImageMap(double* bumpSize,
                                                             MaterialMapParts* material)
{
    next();
    const std::string block = bumpSize ? "bump_map" : material ? "material_map" : "image_map";
    const Token open = expect(TokenKind::LBrace, ("'{' after " + block).c_str());
    auto map = std::make_shared<scene::ImageMap>();
    std::string kind = parseImageKind();
    std::string file;
    scene::SourceLoc nameLoc = peek().loc;
    if (peek().is(Keyword::Function))
    {
        next();
        scene::GenericItem image;
        image.keyword = "function";
        parseFunctionBody(image);
        map->problem = "image functions";
    }
    else
    {
        const Value name = parseAdditive();
        if (!std::holds_alternative<std::string>(name))
        {
            fail(nameLoc, block + ": the image file name must be a string");
        }
        file = std::get<std::string>(name);
    }
    if (kind.empty())
    {
        kind = imageKindOf(file);
    }
    std::vector<PaletteAssignment> assignments;
    scene::ImageDecoding decoding;
    // POV-Ray 3.7 decodes the picture to the working gamma; older scenes only with assumed_gamma.
    decoding.workingGamma = _globals.assumedGamma   ? *_globals.assumedGamma
                            : _version.value >= 370 ? 1.0
                                                    : 0.0;
    decoding.legacy = _version.value < 370;
    for (;;)
    {
        const Token& t = peek();
        if (accept(TokenKind::RBrace))
        {
            break;
        }
        if (t.is(TokenKind::End))
        {
            fail(open.loc, "'}' expected to close '" + block + " {'");
        }
        if (bumpSize && accept(Keyword::BumpSize))
        {
            *bumpSize = parseFloat();
            continue;
        }
        if (material && t.is(Keyword::Texture))
        {
            material->textures.push_back(std::make_shared<const scene::Texture>(parseTexture()));
            continue;
        }
        if (accept(Keyword::MapType))
        {
            const int type = static_cast<int>(parseFloat());
            if (type != 0 && type != 1 && type != 2 && type != 5)
            {
                map->problem = "map_type " + std::to_string(type);
            }
            else
            {
                map->mapping = static_cast<scene::ImageMap::Mapping>(type);
            }
        }
        else if (accept(Keyword::Once))
        {
            map->once = true;
        }
        else if (accept(Keyword::Interpolate))
        {
            map->interpolate = static_cast<int>(parseFloat());
        }
        else if (accept(Keyword::Gamma))
        {
            decoding.fileGammaGiven = true;
            decoding.fileGamma = accept(Keyword::Srgb) ? 0.0 : parseFloat();
        }
        else if (accept(Keyword::Premultiplied))
        {
            parseOptionalBool();
        }
        else if (peek().is(Keyword::Filter) || peek().is(Keyword::Transmit))
        {
            const Token word = next();
            PaletteAssignment a;
            a.filter = word.is(Keyword::Filter);
            a.loc = word.loc;
            if (!accept(Keyword::All))
            {
                a.entryLoc = peek().loc;
                a.entry = parseFloat();
                accept(TokenKind::Comma);
            }
            a.value = parseFloat();
            assignments.push_back(a);
        }
        else if (peek().is(Keyword::UseColor) || peek().is(Keyword::UseColour) ||
                 peek().is(Keyword::UseIndex) || peek().is(Keyword::UseAlpha))
        {
            // What a bump map's heights read (an image_map pigment takes the colours).
            map->useIndex = next().is(Keyword::UseIndex);
        }
        else
        {
            fail(t.loc, "unexpected " + describeToken(t) + " in " + block);
        }
    }
    if (!map->problem.empty() || file.empty())
    {
        return map;
    }
    const std::string path = findIncludeFile(file, nameLoc.fileId);
    if (path.empty())
    {
        fail(nameLoc, "cannot find " + block + " image \"" + file + "\"");
    }
    if (!scene::readsImageKind(kind))
    {
        map->problem =
            (kind.empty() ? std::string("an image of no known kind") : kind + " images") +
            " (PNG, GIF, TGA, PPM and PGM are read)";
        return map;
    }
    // One picture per file and decoding, however often the scene maps it.
    const std::string key = path + "|" + std::to_string(decoding.fileGammaGiven) + "|" +
                            std::to_string(decoding.fileGamma) + "|" +
                            std::to_string(decoding.workingGamma) + "|" +
                            std::to_string(decoding.legacy);
    std::shared_ptr<const scene::RasterImage>& image = _images[key];
    if (!image)
    {
        auto read = std::make_shared<scene::RasterImage>();
        std::string error;
        if (!scene::readImage(path, kind, decoding, *read, error))
        {
            fail(nameLoc, block + ": " + error);
        }
        image = std::move(read);
    }
    map->image = image;
    assignFilterTransmit(*map, assignments, file);
    if (material)
    {
        // What picks each pixel's texture: its palette index, else its red as stored.
        const scene::RasterImage& picture = *image;
        material->numbers.assign(static_cast<std::size_t>(picture.width) * picture.height, 0);
        if (!picture.indices.empty())
        {
            std::copy(picture.indices.begin(), picture.indices.end(), material->numbers.begin());
        }
        else
        {
            scene::ImagePixels stored;
            std::string error;
            if (!scene::readImagePixels(path, kind, scene::PixelExpansion::Rgba, stored, error))
            {
                fail(nameLoc, block + ": " + error);
            }
            const double top = stored.sixteen ? 65535.0 : 255.0;
            for (int y = 0; y < stored.height; ++y)
            {
                for (int x = 0; x < stored.width; ++x)
                {
                    material->numbers[static_cast<std::size_t>(y) * stored.width + x] =
                        static_cast<int>(stored.sample(x, y, 0) / top * 255.0);
                }
            }
        }
    }
    return map;
}

void Parser::parseMaterialMap(scene::Texture& texture)
{
    const Token word = peek();
    MaterialMapParts parts;
    std::shared_ptr<const scene::ImageMap> map = parseImageMap(nullptr, &parts);
    if (parts.textures.empty())
    {
        fail(word.loc, "material_map needs its textures");
    }
    auto list = std::make_shared<scene::TextureList>();
    list->entries = parts.textures;
    list->materialMap = map;
    if (map->image)
    {
        auto entries = std::make_shared<std::vector<std::uint16_t>>();
        const int count = static_cast<int>(parts.textures.size());
        for (const int number : parts.numbers)
        {
            entries->push_back(static_cast<std::uint16_t>(scene::materialEntryOf(number, count)));
        }
        list->materialEntries = entries;
    }
    texture.list = list;
}

void Parser::assignFilterTransmit(scene::ImageMap& map,
                                  const std::vector<PaletteAssignment>& assignments,
                                  const std::string& file)
{
    const int entries = map.image->indices.empty() ? 0 : map.image->paletteSize;
    if (entries > 0)
    {
        map.palette.assign(static_cast<std::size_t>(entries), scene::ImageMap::PaletteEntry{});
    }
    for (const PaletteAssignment& a : assignments)
    {
        const char* word = a.filter ? "filter" : "transmit";
        if (!a.entry)
        {
            if (entries == 0)
            {
                (a.filter ? map.filterAll : map.transmitAll) = a.value;
            }
            for (scene::ImageMap::PaletteEntry& e : map.palette)
            {
                (a.filter ? e.filter : e.transmit) = a.value; // a palette's `all` sets each
            }
            continue;
        }
        if (entries == 0)
        {
            fail(a.loc, std::string(word) + " of a palette entry: \"" + file +
                            "\" has no palette (as in POV-Ray, only palette images have one)");
        }
        // POV-Ray's register: the number + 0.01, truncated towards zero.
        const double entry = *a.entry + 0.01;
        if (!(entry > -1.0 && entry < static_cast<double>(entries)))
        {
            std::ostringstream number;
            number << *a.entry;
            fail(a.entryLoc, std::string(word) + ": palette entry " + number.str() +
                                 " is out of range (\"" + file + "\" has " +
                                 std::to_string(entries) + ")");
        }
        scene::ImageMap::PaletteEntry& e =
            map.palette[static_cast<std::size_t>(static_cast<int>(entry))];
        (a.filter ? e.filter : e.transmit) = a.value;
    }
}

bool Parser::parseWarp(scene::PigmentPattern& p, scene::GenericItemRef& untyped, const char* block)
{
    const Token at = peek();
    if (!at.is(Keyword::Warp))
    {
        return false;
    }
    // Read as an untyped entry; dropped again when it has a typed form.
    const scene::GenericItemRef before = untyped;
    addUntypedEntry(untyped, block, at);
    const scene::GenericItem* warpBlock =
        untyped->entries.empty() ? nullptr : untyped->entries.back().block();
    std::optional<scene::SourceLoc> badRepeat;
    std::optional<scene::Warp> warp = warpBlock ? typedWarp(*warpBlock, badRepeat) : std::nullopt;
    if (badRepeat)
    {
        fail(*badRepeat, "the repeat vector must be parallel to x, y or z");
    }
    if (!warp)
    {
        return true; // warned by the builder
    }
    untyped = before;
    warp->before = p.transform;
    p.transform = scene::Transform{};
    p.warps.push_back(*warp);
    return true;
}

bool Parser::parsePatternModifier(scene::PigmentPattern& p)
{
    const Token& t = peek();
    if (t.is(Keyword::ColorMap) || t.is(Keyword::ColourMap))
    {
        const Token word = next();
        const scene::GenericItemRef map = parseGenericBlock(word);
        p.colorMap = colorMapFrom(*map);
        p.pigmentMap.clear(); // a pattern has one map: the last written
        return true;
    }
    if (t.is(Keyword::PigmentMap) && scene::listSize(p.pattern.kind) == 0)
    {
        p.pigmentMap = parsePigmentMap(p.pattern.kind == scene::PatternKind::Average);
        p.colorMap.clear();
        return true;
    }
    if (t.is(Keyword::DensityMap) && _densityDepth > 0 && scene::listSize(p.pattern.kind) == 0)
    {
        p.pigmentMap = parsePigmentMap(p.pattern.kind == scene::PatternKind::Average, true);
        p.colorMap.clear();
        return true;
    }
    if (t.is(TokenKind::Identifier) && !isMacroCall())
    {
        const Value* v = _symbols.find(std::string(t.text));
        if (v && std::holds_alternative<ItemRef>(*v) && isColorMapItem(*std::get<ItemRef>(*v)))
        {
            p.colorMap = colorMapFrom(*std::get<ItemRef>(*v));
            next();
            return true;
        }
        return false;
    }
    scene::Pattern& pattern = p.pattern;
    if ((pattern.kind == scene::PatternKind::Mandel || pattern.kind == scene::PatternKind::Julia) &&
        parseFractalModifier(pattern))
    {
        return true;
    }
    if (pattern.kind == scene::PatternKind::Crackle && parseCrackleModifier(pattern))
    {
        return true;
    }
    if (accept(Keyword::Frequency))
    {
        pattern.frequency = parseFloat();
    }
    else if (accept(Keyword::Phase))
    {
        pattern.phase = parseFloat();
    }
    else if (accept(Keyword::RampWave))
    {
        pattern.wave = scene::Wave::Ramp;
    }
    else if (accept(Keyword::TriangleWave))
    {
        pattern.wave = scene::Wave::Triangle;
    }
    else if (accept(Keyword::SineWave))
    {
        pattern.wave = scene::Wave::Sine;
    }
    else if (accept(Keyword::ScallopWave))
    {
        pattern.wave = scene::Wave::Scallop;
    }
    else if (accept(Keyword::CubicWave))
    {
        pattern.wave = scene::Wave::Cubic;
    }
    else if (accept(Keyword::PolyWave))
    {
        pattern.wave = scene::Wave::Poly;
        pattern.waveExponent = startsExpression(peek()) ? parseFloat() : 1.0;
    }
    else if (accept(Keyword::Turbulence))
    {
        // A float is the same amount on every axis.
        pattern.turbulence = parseVector3();
    }
    else if (accept(Keyword::Octaves))
    {
        // POV-Ray truncates and keeps 1 to 10.
        const double n = parseFloat();
        pattern.turbulenceParams.octaves = !(n >= 1.0) ? 1 : n > 10.0 ? 10 : static_cast<int>(n);
    }
    else if (accept(Keyword::Omega))
    {
        pattern.turbulenceParams.omega = parseFloat();
    }
    else if (accept(Keyword::Lambda))
    {
        pattern.turbulenceParams.lambda = parseFloat();
    }
    else if (t.is(Keyword::NoiseGenerator))
    {
        pattern.noiseGenerator = parseNoiseGenerator();
    }
    else if (t.is(Keyword::AgateTurb) && pattern.kind == scene::PatternKind::Agate)
    {
        next();
        pattern.agateTurb = parseFloat();
    }
    else if (t.is(Keyword::BrickSize) && pattern.kind == scene::PatternKind::Brick)
    {
        next();
        pattern.brickSize = parseVector3();
    }
    else if (t.is(Keyword::Mortar) && pattern.kind == scene::PatternKind::Brick)
    {
        next();
        pattern.mortar = parseFloat();
    }
    else if ((t.is(Keyword::Control0) || t.is(Keyword::Control1)) &&
             pattern.kind == scene::PatternKind::Quilted)
    {
        const bool first = t.is(Keyword::Control0);
        next();
        (first ? pattern.control0 : pattern.control1) = parseFloat();
    }
    else
    {
        return false;
    }
    return true;
}

scene::SlopeParams Parser::parseSlope()
{
    scene::SlopeParams slope;
    const scene::SourceLoc loc = peek().loc;
    glm::dvec3 vector;
    glm::dvec3 altitude(0.0);
    // `, LOW [, HIGH]`: kept as POV-Ray keeps them, the low value and HIGH − LOW; equal
    // bounds are no range (povray warns).
    auto parseRange = [&](double& low, double& range, const char* what)
    {
        accept(TokenKind::Comma);
        const scene::SourceLoc at = peek().loc;
        low = startsExpression(peek()) ? parseFloat() : 0.0;
        accept(TokenKind::Comma);
        double high = startsExpression(peek()) ? parseFloat() : 0.0;
        if (high != 0.0 && high == low)
        {
            warn(at, std::string("zero ") + what + " range, ignored");
            low = 0.0;
            high = 0.0;
        }
        else
        {
            high -= low;
        }
        range = high;
    };
    if (accept(TokenKind::LBrace))
    {
        slope.pointAt = accept(Keyword::PointAt);
        vector = parseVector3();
        parseRange(slope.low, slope.range, "slope");
        if (peek().is(Keyword::Altitude))
        {
            const Token word = next();
            if (slope.pointAt)
            {
                fail(word.loc, "altitude cannot be used with point_at in slope");
            }
            altitude = parseVector3();
            parseRange(slope.altitudeLow, slope.altitudeRange, "altitude");
        }
        expect(TokenKind::RBrace, "'}' to close 'slope {'");
    }
    else
    {
        vector = parseVector3();
    }
    if (slope.pointAt)
    {
        slope.vector = vector;
        return slope;
    }
    // The two parts weigh as long as they were written.
    const double slopeLength = glm::length(vector);
    const double altitudeLength = glm::length(altitude);
    if (slopeLength + altitudeLength == 0.0)
    {
        fail(loc, "slope and altitude vectors are both zero");
    }
    slope.vector = slopeLength != 0.0 ? vector / slopeLength : vector;
    slope.altitude = altitudeLength != 0.0 ? altitude / altitudeLength : altitude;
    slope.slopeWeight = slopeLength / (slopeLength + altitudeLength);
    slope.altitudeWeight = 1.0 - slope.slopeWeight;
    return slope;
}

void Parser::parseFractalStart(const Token& word, scene::Pattern& pattern)
{
    scene::FractalParams& fractal = pattern.fractal;
    bool julia = word.is(Keyword::Julia);
    if (word.is(Keyword::Magnet))
    {
        const scene::SourceLoc loc = peek().loc;
        const double type = parseFloat();
        fractal.magnet = static_cast<int>(type);
        if (fractal.magnet != 1 && fractal.magnet != 2)
        {
            fail(loc, "magnet type must be 1 or 2");
        }
        julia = peek().is(Keyword::Julia);
        if (!julia && !peek().is(Keyword::Mandel))
        {
            fail(peek().loc, "'mandel' or 'julia' expected after the magnet type");
        }
        next();
    }
    pattern.kind = julia ? scene::PatternKind::Julia : scene::PatternKind::Mandel;
    if (julia)
    {
        const scene::SourceLoc loc = peek().loc;
        const Vector c = toVector(parseExpression(), 2, loc, "julia point");
        fractal.juliaPoint = {c[0], c[1]};
        accept(TokenKind::Comma);
    }
    // POV-Ray 3.7 truncates the count; a count below 1 leaves every point interior.
    fractal.iterations = static_cast<int>(std::clamp(parseFloat(), 0.0, 2147483647.0));
}

bool Parser::parseFractalModifier(scene::Pattern& pattern)
{
    scene::FractalParams& fractal = pattern.fractal;
    const Token& t = peek();
    if (t.is(Keyword::Exponent))
    {
        next();
        const scene::SourceLoc loc = peek().loc;
        if (fractal.magnet != 0)
        {
            fail(t.loc, "exponent is only for mandel and julia, not magnet");
        }
        const int exponent = static_cast<int>(parseFloat());
        fractal.exponent = exponent;
        if (exponent < 2 || exponent > 33)
        {
            // What povray does: warn and take 2.
            warn(loc,
                 "fractal exponent " + std::to_string(exponent) + " is outside 2 to 33; 2 is used");
            fractal.exponent = 2;
        }
        return true;
    }
    if (t.is(Keyword::Interior) || t.is(Keyword::Exterior))
    {
        const bool interior = t.is(Keyword::Interior);
        next();
        const scene::SourceLoc loc = peek().loc;
        const int type = static_cast<int>(parseFloat());
        const int last = interior ? 6 : 8;
        if (type < 0 || type > last)
        {
            fail(loc, std::string("fractal ") + (interior ? "interior" : "exterior") +
                          " type must be 0 to " + std::to_string(last));
        }
        accept(TokenKind::Comma);
        const scene::SourceLoc factorLoc = peek().loc;
        const double factor = parseFloat();
        // Types 7 and 8 take the iteration count modulo the factor's whole part (8: of 1 +
        // the factor) and divide by the factor: povray crashes where that whole part is 0.
        if ((!interior && type == 7 && !(factor >= 1.0)) ||
            (!interior && type == 8 && !(factor > 0.0)))
        {
            fail(factorLoc,
                 "fractal exterior type " + std::to_string(type) +
                     (type == 7 ? " needs a factor of at least 1" : " needs a positive factor"));
        }
        (interior ? fractal.interiorType : fractal.exteriorType) = type;
        (interior ? fractal.interiorFactor : fractal.exteriorFactor) = factor;
        return true;
    }
    return false;
}

bool Parser::parseCrackleModifier(scene::Pattern& pattern)
{
    if (accept(Keyword::Form))
    {
        pattern.crackleForm = parseVector3();
    }
    else if (accept(Keyword::Metric))
    {
        // A vector for backward compatibility: POV-Ray reads only its x.
        pattern.crackleMetric = parseVector3().x;
    }
    else if (accept(Keyword::Offset))
    {
        pattern.crackleOffset = parseFloat();
    }
    else if (accept(Keyword::Solid))
    {
        pattern.crackleSolid = true;
    }
    else
    {
        return false;
    }
    return true;
}

int Parser::parseNoiseGenerator()
{
    next();
    const scene::SourceLoc loc = peek().loc;
    const double n = parseFloat();
    if (n != 1.0 && n != 2.0 && n != 3.0)
    {
        fail(loc, "noise_generator must be 1, 2 or 3");
    }
    return static_cast<int>(n);
}

std::vector<scene::PigmentMapEntry> Parser::parsePigmentMap(bool average, bool density)
{
    const Token word = next();
    const Token open = expect(TokenKind::LBrace, ("'{' after " + std::string(word.text)).c_str());
    std::vector<scene::PigmentMapEntry> map;
    while (!accept(TokenKind::RBrace))
    {
        if (peek().is(TokenKind::End))
        {
            fail(open.loc, "'}' expected to close 'pigment_map {'");
        }
        const Token bracket = expect(TokenKind::LBracket, "'[' to start a pigment map entry");
        scene::PigmentMapEntry entry;
        entry.value = parseMapEntryValue<scene::Pigment>(average);
        // Each entry starts from the default pigment, as a pigment block does.
        entry.pigment = std::make_shared<const scene::Pigment>(
            density ? parseDensityBody(TokenKind::RBracket, bracket)
                    : parsePigmentBody(_defaultTexture.pigment, TokenKind::RBracket, bracket));
        map.push_back(std::move(entry));
    }
    if (map.empty())
    {
        fail(open.loc, "empty pigment map");
    }
    if (map.size() > 256)
    {
        fail(open.loc, "a pigment map holds at most 256 entries");
    }
    return map;
}

std::vector<scene::ColorMapEntry> Parser::colorMapFrom(const scene::GenericItem& map)
{
    std::vector<scene::ColorMapEntry> out;
    for (const scene::GenericEntry& e : map.entries)
    {
        for (const scene::GenericValue& v : e.values)
        {
            // `color_map { Declared_Map }`
            if (const auto* item = std::get_if<scene::GenericItemRef>(&v);
                item && *item && isColorMapItem(**item))
            {
                const std::vector<scene::ColorMapEntry> inner = colorMapFrom(**item);
                out.insert(out.end(), inner.begin(), inner.end());
            }
        }
        const scene::GenericItem* entry = e.block();
        if (e.keyword != "[" || !entry)
        {
            continue;
        }
        std::vector<double> numbers;
        std::vector<scene::Color> colors;
        collectEntryValues(*entry, numbers, colors);
        // `[v color C]`, or the old `[v1, v2 color C1 color C2]` (two entries).
        if (numbers.size() == colors.size() && (numbers.size() == 1 || numbers.size() == 2))
        {
            for (std::size_t i = 0; i < numbers.size(); ++i)
            {
                out.push_back({numbers[i], colors[i]});
            }
        }
        else
        {
            fail(e.loc, "a colour map entry is [VALUE COLOUR] or [VALUE, VALUE COLOUR COLOUR]");
        }
    }
    if (out.empty())
    {
        fail(map.loc, "empty colour map");
    }
    if (out.size() > 256)
    {
        fail(map.loc, "a colour map holds at most 256 entries");
    }
    return out;
}

} // namespace osgPov::sdl
