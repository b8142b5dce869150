// SPDX-License-Identifier: MIT
#include "Parser.h"

#include <glm/geometric.hpp>

#include <variant>

namespace osgPov::sdl
{

namespace
{

/// Modifiers every object accepts that have no typed form yet.
const std::initializer_list<std::string_view> untypedModifiers = {
    "bounded_by", "clipped_by",       "cutaway_textures", "hierarchy",
    "interior",   "interior_texture", "inverse",          "material",
    "no_image",   "no_radiosity",     "no_reflection",    "normal",
    "photons",    "radiosity",        "split_union",      "sturm",
    "transform",  "uv_mapping"};

const char* shapeKeyword(const scene::Shape& shape)
{
    return std::holds_alternative<scene::Sphere>(shape) ? "sphere"
           : std::holds_alternative<scene::Box>(shape)  ? "box"
                                                        : "plane";
}

} // namespace

bool Parser::startsObject(const Token& token) const
{
    return token.is(Keyword::Sphere) || token.is(Keyword::Box) || token.is(Keyword::Plane);
}

/// object_statement := OBJECT
void Parser::parseObjectStatement()
{
    emitObject(parseObject());
}

/// OBJECT := (sphere | box | plane) {...}    typed, unless a modifier has no typed form
///         | object { ... }
///         | union {...} | mesh2 {...} | ...   generic
Value Parser::parseObject()
{
    const Token& t = peek();
    if (!startsObject(t))
    {
        if (t.text == "object")
        {
            return parseObjectReference();
        }
        const Token word = next();
        return ItemRef(parseGenericBlock(word));
    }
    scene::Object object = t.is(Keyword::Sphere) ? parseSphere()
                           : t.is(Keyword::Box)  ? parseBox()
                                                 : parsePlane();
    scene::GenericItem untyped;
    parseMixedObjectModifiers(object, untyped);
    if (untyped.entries.empty())
    {
        return object;
    }
    // object { <the typed part> <the rest> }: what `object { S modifiers }` also gives.
    auto item = std::make_shared<scene::GenericItem>(std::move(untyped));
    item->keyword = "object";
    item->loc = object.loc;
    item->entries.insert(item->entries.begin(),
                         scene::GenericEntry{"", {toGenericValue(object, object.loc)}, object.loc});
    return ItemRef(item);
}

/// object { (IDENTIFIER | OBJECT) OBJECT_MODIFIERS }
/// A typed object stays typed as far as its modifiers allow; a generic one gets the modifiers
/// appended to a copy of its entries, as POV-Ray copies the object and then applies them.
Value Parser::parseObjectReference()
{
    const Token keyword = next();
    const Token open = expect(TokenKind::LBrace, "'{' after object");
    const Token& t = peek();
    Value base;
    if (t.is(TokenKind::Identifier) && !isMacroCall())
    {
        const Token name = next();
        base = parseIdentifierValue(name); // an element too: object { Parts[i] }
        if (!std::holds_alternative<Boxed<scene::Object>>(base) &&
            !std::holds_alternative<ItemRef>(base))
        {
            fail(name.loc,
                 "object identifier expected, found a " + std::string(valueKindName(base)));
        }
    }
    else if (startsGenericStatement(t))
    {
        base = parseObject();
    }
    else
    {
        unexpected(t, "object (an object identifier or object was expected)");
    }
    if (const Boxed<scene::Object>* boxed = std::get_if<Boxed<scene::Object>>(&base))
    {
        scene::Object copy = boxed->get(); // POV-Ray copies the object, then modifies it
        scene::Object* object = &copy;
        object->loc = keyword.loc;
        scene::GenericItem untyped;
        parseMixedObjectModifiers(*object, untyped);
        if (untyped.entries.empty())
        {
            return *object;
        }
        auto item = std::make_shared<scene::GenericItem>(std::move(untyped));
        item->keyword = "object";
        item->loc = keyword.loc;
        item->entries.insert(item->entries.begin(),
                             scene::GenericEntry{"", {toGenericValue(*object, t.loc)}, t.loc});
        return ItemRef(item);
    }
    auto item = std::make_shared<scene::GenericItem>(*std::get<ItemRef>(base));
    item->loc = keyword.loc;
    item->supplementsTyped = false;
    parseGenericEntries(*item, TokenKind::RBrace, open);
    return ItemRef(item);
}

void Parser::emitObject(const Value& value)
{
    if (const Boxed<scene::Object>* boxed = std::get_if<Boxed<scene::Object>>(&value))
    {
        _sink.addObject(boxed->get());
        return;
    }
    const ItemRef& item = std::get<ItemRef>(value);
    const scene::Object* base = item->typedBase();
    if (!base)
    {
        _sink.addGenericItem(item);
        return;
    }
    // The typed part renders; what it has no typed form for goes beside it.
    _sink.addObject(*base);
    auto rest = std::make_shared<scene::GenericItem>(*item);
    rest->keyword = shapeKeyword(base->shape);
    rest->entries.erase(rest->entries.begin());
    rest->supplementsTyped = true;
    _sink.addGenericItem(rest);
}

/// sphere { V [,] F OBJECT_MODIFIERS }   (this reads up to the modifiers)
scene::Object Parser::parseSphere()
{
    scene::Object object;
    object.loc = next().loc;
    object.texture = _defaultTexture;
    expect(TokenKind::LBrace, "'{' after sphere");
    scene::Sphere sphere;
    sphere.center = parseVector3();
    accept(TokenKind::Comma);
    sphere.radius = parseFloat();
    object.shape = sphere;
    return object;
}

/// box { V [,] V OBJECT_MODIFIERS }   (this reads up to the modifiers)
scene::Object Parser::parseBox()
{
    scene::Object object;
    object.loc = next().loc;
    object.texture = _defaultTexture;
    expect(TokenKind::LBrace, "'{' after box");
    scene::Box box;
    // `<-2,-2,0><2,2,.1>`: the second '<' opens the other corner, as in POV-Ray.
    const scene::SourceLoc loc = peek().loc;
    const Vector corner1 = toVector(parseAdditive(), 3, loc, "vector");
    box.corner1 = {corner1[0], corner1[1], corner1[2]};
    accept(TokenKind::Comma);
    box.corner2 = parseVector3();
    object.shape = box;
    return object;
}

/// plane { V [,] F OBJECT_MODIFIERS }   the points p with p·V = F (this reads up to the
/// modifiers)
scene::Object Parser::parsePlane()
{
    scene::Object object;
    object.loc = next().loc;
    object.texture = _defaultTexture;
    expect(TokenKind::LBrace, "'{' after plane");
    const scene::SourceLoc normalLoc = peek().loc;
    scene::Plane plane;
    const glm::dvec3 normal = parseVector3();
    accept(TokenKind::Comma);
    const double distance = parseFloat();
    const double length = glm::length(normal);
    if (!(length > 0.0))
    {
        fail(normalLoc, "plane normal must not be the zero vector");
    }
    plane.normal = normal / length;
    plane.distance = distance / length;
    object.shape = plane;
    return object;
}

/// Typed modifiers only (an untyped one is an error).
void Parser::parseObjectModifiers(scene::Object& object)
{
    scene::GenericItem untyped;
    parseMixedObjectModifiers(object, untyped);
    if (!untyped.entries.empty())
    {
        fail(untyped.entries.front().loc,
             "'" + untyped.entries.front().keyword + "' has no typed form yet");
    }
}

/// OBJECT_MODIFIERS := { pigment {...} | finish {...} | texture {...} | TRANSFORM | no_shadow |
///                      hollow [BOOL] | double_illuminate [BOOL] | UNTYPED_MODIFIER } '}'
/// UNTYPED_MODIFIER := interior {...} | normal {...} | material {...} | photons {...} |
///                     bounded_by {...} | clipped_by {...} | inverse | no_image | ...
/// The untyped ones are kept in `untyped`, in order (TODO(sdl #3): with the transforms they
/// follow, once a typed form needs them).
void Parser::parseMixedObjectModifiers(scene::Object& object, scene::GenericItem& untyped)
{
    bool textured = false;
    for (;;)
    {
        const Token& t = peek();
        if (accept(TokenKind::RBrace))
        {
            return;
        }
        if (t.is(TokenKind::End))
        {
            fail(object.loc, "'}' expected to close this object");
        }
        if (t.is(Keyword::Pigment))
        {
            object.texture.pigment = parsePigment(object.texture.pigment);
        }
        else if (t.is(Keyword::Finish))
        {
            object.texture.finish = parseFinish(object.texture.finish);
        }
        else if (t.is(Keyword::Texture))
        {
            // Each further texture is a layer on top of the ones before (the last is on top).
            if (textured)
            {
                addTextureLayer(object.texture, parseTexture());
            }
            else
            {
                object.texture = parseTexture();
                textured = true;
            }
        }
        else if (accept(Keyword::NoShadow))
        {
            object.noShadow = true;
        }
        else if (accept(Keyword::Hollow))
        {
            parseOptionalBool(); // no effect without media and fog
        }
        else if (accept(Keyword::DoubleIlluminate))
        {
            object.doubleIlluminate = parseOptionalBool();
        }
        else if (!parseTransform(object.transform) &&
                 !parseUntypedEntry(t, untyped, untypedModifiers))
        {
            unexpected(t, "object");
        }
    }
}

/// TRANSFORM := translate V | rotate V | scale V | matrix <F x 12>
/// Returns false (and consumes nothing) when the next token is none of these.
bool Parser::parseTransform(scene::Transform& transform)
{
    const Token& t = peek();
    if (accept(Keyword::Translate))
    {
        transform.append(scene::translation(parseVector3()));
    }
    else if (accept(Keyword::Rotate))
    {
        transform.append(scene::rotation(parseVector3()));
    }
    else if (t.is(Keyword::Scale))
    {
        const scene::SourceLoc loc = next().loc;
        const glm::dvec3 s = parseVector3();
        if (s.x == 0.0 || s.y == 0.0 || s.z == 0.0)
        {
            warn(loc, "scale by 0 changed to scale by 1");
        }
        transform.append(scene::scaling(s));
    }
    else if (t.is(Keyword::Matrix))
    {
        const scene::SourceLoc loc = next().loc;
        expect(TokenKind::Less, "'<' after matrix");
        std::array<double, 12> m{};
        for (std::size_t i = 0; i < m.size(); ++i)
        {
            if (i > 0)
            {
                expect(TokenKind::Comma, "',' between the 12 matrix values");
            }
            m[i] = toFloat(parseTernary(false), peek().loc, "matrix value");
        }
        expect(TokenKind::Greater, "'>' to close the matrix");
        bool invertible = true;
        const scene::Transform mt = scene::povMatrix(m, &invertible);
        if (!invertible)
        {
            fail(loc, "matrix is singular (it has no inverse)");
        }
        transform.append(mt);
    }
    else
    {
        return false;
    }
    return true;
}

} // namespace osgPov::sdl
