// SPDX-License-Identifier: MIT
// Object statements: the common frame (object references, modifiers, transforms, CSG). The
// shapes' own parameters are read in ParserShapes.cpp.
#include "Parser.h"

#include "DepthCounter.h"

#include <algorithm>
#include <array>
#include <string_view>

namespace osgPov::sdl
{

namespace
{

/// The looks_like object a declared light's entry holds (placed); null for other entries.
const scene::Object* looksLikeOf(const scene::GenericEntry& entry)
{
    const auto* object = entry.keyword == "looks_like" && !entry.values.empty()
                             ? std::get_if<std::shared_ptr<const scene::Object>>(&entry.values[0])
                             : nullptr;
    return object ? object->get() : nullptr;
}

/// Modifiers every object accepts that have no typed form yet.
const std::initializer_list<std::string_view> untypedModifiers = {
    "cutaway_textures", "hierarchy", "interior",  "no_radiosity",
    "normal",           "photons",   "radiosity", "split_union"};

/// Statement words that make an object without a typed form yet; the other generic
/// statements (fog, media, rainbow, sky_sphere) are atmosphere, not objects.
constexpr std::array<std::string_view, 1> untypedShapeWords = {"light_group"};

/// CSG nested deeper than this fails with a clear error rather than overflow the stack.
constexpr int maxObjectDepth = 128;

bool isUntypedShapeWord(std::string_view word)
{
    return word == "text" || std::find(untypedShapeWords.begin(), untypedShapeWords.end(), word) !=
                                 untypedShapeWords.end();
}

} // namespace

bool Parser::startsObject(const Token& token) const
{
    switch (token.keyword)
    {
    case Keyword::Sphere:
    case Keyword::Box:
    case Keyword::Plane:
    case Keyword::Cylinder:
    case Keyword::Cone:
    case Keyword::Torus:
    case Keyword::Ovus:
    case Keyword::Disc:
    case Keyword::Triangle:
    case Keyword::SmoothTriangle:
    case Keyword::Text:
    case Keyword::Quadric:
    case Keyword::Cubic:
    case Keyword::Quartic:
    case Keyword::Poly:
    case Keyword::Polynomial:
    case Keyword::Superellipsoid:
    case Keyword::Isosurface:
    case Keyword::Parametric:
    case Keyword::SphereSweep:
    case Keyword::HeightField:
    case Keyword::JuliaFractal:
    case Keyword::BicubicPatch:
    case Keyword::Blob:
    case Keyword::Lathe:
    case Keyword::Prism:
    case Keyword::Sor:
    case Keyword::Polygon:
    case Keyword::Mesh:
    case Keyword::Mesh2:
    case Keyword::Union:
    case Keyword::Merge:
    case Keyword::Intersection:
    case Keyword::Difference:
        return token.is(TokenKind::Keyword);
    default:
        return false;
    }
}

/// object_statement := OBJECT
void Parser::parseObjectStatement()
{
    emitObject(parseObject());
}

/// OBJECT := SHAPE {...} | CSG {...} | object {...}         typed (scene::Object)
///         | text {...} | mesh2 {...} | ...                  an object with an UnrenderedShape
/// Anything else a generic statement starts (fog, sky_sphere, ...) is returned as an ItemRef.
Value Parser::parseObject()
{
    const Token& t = peek();
    if (t.text == "object")
    {
        return parseObjectReference();
    }
    if (!startsObject(t))
    {
        const Token word = next();
        scene::GenericItemRef item = parseGenericBlock(word);
        if (!isUntypedShapeWord(item->keyword))
        {
            return ItemRef(item);
        }
        // Its modifiers stay inside the item: nothing typed reads them yet.
        scene::Object object;
        object.loc = word.loc;
        object.texture = _defaultTexture;
        object.shape = scene::UnrenderedShape{item};
        return object;
    }
    scene::Object object;
    switch (t.keyword)
    {
    case Keyword::Union:
    case Keyword::Merge:
    case Keyword::Intersection:
    case Keyword::Difference:
        return parseCsg();
    case Keyword::Mesh:
        return parseMesh();
    case Keyword::Mesh2:
        return parseMesh2();
    case Keyword::Blob:
        return parseBlob();
    default:
        object = parseShapeParameters();
        break;
    }
    parseObjectModifiers(object);
    return object;
}

/// object { (IDENTIFIER | OBJECT) OBJECT_MODIFIERS }
/// POV-Ray copies the object, then applies the modifiers to the copy.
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
    }
    else if (startsObject(t) || startsGenericStatement(t))
    {
        base = parseObject();
    }
    else
    {
        unexpected(t, "object (an object identifier or object was expected)");
    }
    const Boxed<scene::Object>* boxed = std::get_if<Boxed<scene::Object>>(&base);
    const ItemRef* light = std::get_if<ItemRef>(&base);
    if (light && (*light)->keyword == "light_source")
    {
        // object { L modifiers } of a declared light: a copy, extended (as light_source { L }).
        auto item = std::make_shared<scene::GenericItem>(**light);
        item->loc = keyword.loc;
        if (!item->light)
        {
            parseGenericEntries(*item, TokenKind::RBrace, open);
            return ItemRef(item);
        }
        // A typed light: its transforms move it and its looks_like object; the rest is kept.
        scene::Transform moved;
        while (!accept(TokenKind::RBrace))
        {
            if (peek().is(TokenKind::End))
            {
                fail(open.loc, "'}' expected to close 'object {'");
            }
            if (!parseTransform(moved))
            {
                parseGenericEntry(*item);
            }
        }
        scene::LightSource copy = *item->light;
        scene::transformLight(copy, moved);
        item->light = std::make_shared<const scene::LightSource>(copy);
        for (scene::GenericEntry& entry : item->entries)
        {
            if (const scene::Object* object = looksLikeOf(entry))
            {
                scene::Object looks = *object;
                looks.transform.append(moved);
                entry.values[0] = std::make_shared<const scene::Object>(looks);
            }
        }
        return ItemRef(item);
    }
    if (!boxed)
    {
        fail(t.loc, "object identifier expected, found a " + std::string(valueKindName(base)));
    }
    scene::Object copy = boxed->get();
    copy.loc = keyword.loc;
    parseObjectModifiers(copy);
    return copy;
}

namespace
{

bool holdsLights(const scene::Object& object)
{
    if (const auto* light = std::get_if<scene::UnrenderedShape>(&object.shape))
    {
        return light->item && light->item->light;
    }
    const auto* csg = std::get_if<scene::Csg>(&object.shape);
    return csg && csg->children &&
           std::any_of(csg->children->begin(), csg->children->end(), holdsLights);
}

} // namespace

void Parser::addDeclaredLight(const scene::GenericItem& item, const scene::Transform& toWorld)
{
    scene::LightSource light = *item.light;
    scene::transformLight(light, toWorld);
    light.loc = item.loc;
    _sink.addLight(light);
    for (const scene::GenericEntry& entry : item.entries)
    {
        if (const scene::Object* object = looksLikeOf(entry))
        {
            scene::Object looks = *object;
            looks.transform.append(toWorld);
            _sink.addObject(looks);
        }
    }
}

scene::Object Parser::liftLights(const scene::Object& object, const scene::Transform& toWorld)
{
    const auto* csg = std::get_if<scene::Csg>(&object.shape);
    if (!csg || !holdsLights(object))
    {
        return object;
    }
    scene::Transform here = object.transform;
    here.append(toWorld);
    auto children = std::make_shared<std::vector<scene::Object>>();
    for (const scene::Object& child : *csg->children)
    {
        const auto* light = std::get_if<scene::UnrenderedShape>(&child.shape);
        if (light && light->item && light->item->light)
        {
            // Its looks_like object is sent with it (placed in the world), not kept in the CSG.
            addDeclaredLight(*light->item, here);
            continue;
        }
        children->push_back(liftLights(child, here));
    }
    scene::Object lifted = object;
    scene::Csg moved = *csg;
    moved.children = children;
    lifted.shape = moved;
    return lifted;
}

void Parser::emitObject(const Value& value)
{
    if (const Boxed<scene::Object>* boxed = std::get_if<Boxed<scene::Object>>(&value);
        boxed && holdsLights(boxed->get()))
    {
        emitObject(Value(liftLights(boxed->get(), scene::Transform{})));
        return;
    }
    if (const ItemRef* item = std::get_if<ItemRef>(&value);
        item && *item && (*item)->keyword == "light_source" && (*item)->light)
    {
        addDeclaredLight(**item, scene::Transform{}); // object { L } outside CSG
        return;
    }
    if (const Boxed<scene::Object>* boxed = std::get_if<Boxed<scene::Object>>(&value))
    {
        if (boxed->get().textured)
        {
            _sink.addObject(boxed->get());
            return;
        }
        // POV-Ray gives an object without a texture the default texture when the statement
        // that puts it in the scene ends (a #default after its #declare counts), unmoved by
        // the object's transforms (povray 3.7 checked).
        scene::Object object = boxed->get();
        object.texture = _defaultTexture;
        scene::transformTexture(object.texture, object.transform.inverted(),
                                scene::TextureMove::OntoSurface);
        _sink.addObject(object);
        return;
    }
    _sink.addGenericItem(std::get<ItemRef>(value));
}

/// CSG := (union | merge | intersection | difference) '{' { OBJECT } OBJECT_MODIFIERS '}'
/// Children and modifiers may interleave, as POV-Ray reads them.
Value Parser::parseCsg()
{
    const DepthCounter nesting(_expressionDepth);
    const Token keyword = next();
    if (nesting.depth() > maxObjectDepth)
    {
        fail(keyword.loc, "objects nested too deeply");
    }
    scene::Object object;
    object.loc = keyword.loc;
    object.texture = _defaultTexture;
    scene::Csg csg;
    csg.kind = keyword.is(Keyword::Union)          ? scene::CsgKind::Union
               : keyword.is(Keyword::Merge)        ? scene::CsgKind::Merge
               : keyword.is(Keyword::Intersection) ? scene::CsgKind::Intersection
                                                   : scene::CsgKind::Difference;
    const Token open =
        expect(TokenKind::LBrace, ("'{' after " + std::string(keyword.text)).c_str());
    std::vector<scene::Object> children;
    scene::GenericItem untyped;
    for (;;)
    {
        const Token& t = peek();
        if (t.is(TokenKind::RBrace))
        {
            break;
        }
        if (t.is(TokenKind::End))
        {
            fail(open.loc, "'}' expected to close '" + std::string(keyword.text) + " {'");
        }
        if (startsObject(t) || startsGenericStatement(t))
        {
            const scene::SourceLoc childLoc = t.loc;
            // A light moves with the CSG: typed here, sent to the scene when the CSG is.
            Value child =
                t.is(Keyword::LightSource) ? Value(parseLightSourceStatement(true)) : parseObject();
            if (const Boxed<scene::Object>* boxed = std::get_if<Boxed<scene::Object>>(&child))
            {
                children.push_back(boxed->get());
                continue;
            }
            const ItemRef& item = std::get<ItemRef>(child);
            if (item->keyword != "light_source")
            {
                fail(childLoc, "'" + item->keyword + "' is not an object and cannot be part of " +
                                   std::string(keyword.text));
            }
            // A light that moves with the CSG (emitObject's liftLights).
            scene::Object light;
            light.loc = childLoc;
            light.shape = scene::UnrenderedShape{item};
            children.push_back(std::move(light));
            continue;
        }
        if (t.is(TokenKind::Identifier) && !isMacroCall())
        {
            if (const Value* v = _symbols.find(std::string(t.text)))
            {
                fail(t.loc, "'" + std::string(t.text) + "' is a " + valueKindName(*v) +
                                "; an object or a modifier was expected in " +
                                std::string(keyword.text) + " (objects are written object { " +
                                std::string(t.text) + " })");
            }
        }
        if (!parseObjectModifier(object, untyped))
        {
            unexpected(t, std::string(keyword.text) + " (an object or a modifier was expected)");
        }
    }
    next();
    if (children.empty())
    {
        warn(object.loc, std::string(keyword.text) + " has no objects");
    }
    csg.children = std::make_shared<const std::vector<scene::Object>>(std::move(children));
    object.shape = std::move(csg);
    addUntypedModifiers(object, std::move(untyped));
    return object;
}

/// OBJECT_MODIFIERS '}'
void Parser::parseObjectModifiers(scene::Object& object)
{
    scene::GenericItem untyped;
    for (;;)
    {
        const Token& t = peek();
        if (accept(TokenKind::RBrace))
        {
            break;
        }
        if (t.is(TokenKind::End))
        {
            fail(object.loc, "'}' expected to close this object");
        }
        if (!parseObjectModifier(object, untyped))
        {
            unexpected(t, "object");
        }
    }
    addUntypedModifiers(object, std::move(untyped));
}

void Parser::addUntypedModifiers(scene::Object& object, scene::GenericItem untyped)
{
    if (untyped.entries.empty())
    {
        return;
    }
    auto item = std::make_shared<scene::GenericItem>();
    if (object.unrendered)
    {
        *item = *object.unrendered; // a copy's earlier modifiers come first
    }
    else
    {
        item->keyword = scene::shapeKeyword(object.shape);
        item->loc = object.loc;
        item->supplementsTyped = true;
    }
    for (scene::GenericEntry& entry : untyped.entries)
    {
        item->entries.push_back(std::move(entry));
    }
    object.unrendered = item;
}

/// OBJECT_MODIFIER := pigment {...} | finish {...} | texture {...} | TRANSFORM | open | sturm |
///                    no_shadow | no_image [BOOL] | no_reflection [BOOL] | inverse |
///                    hollow [BOOL] | double_illuminate [BOOL] | clipped_by {...} |
///                    bounded_by {...} | uv_mapping | UNTYPED_MODIFIER
/// UNTYPED_MODIFIER := interior {...} | material {...} | photons {...} | ...   (kept in `untyped`)
/// Returns false, consuming nothing, when the next token begins none of these.
bool Parser::parseObjectModifier(scene::Object& object, scene::GenericItem& untyped)
{
    const Token& t = peek();
    if (!object.textured &&
        (t.is(Keyword::Pigment) || t.is(Keyword::Finish) || t.is(Keyword::Normal)))
    {
        // An object without a texture of its own (a declared one among them) starts from the
        // default texture current now, in world space, as POV-Ray copies it: not from the one
        // it was made with, which its own transforms have moved (povray 3.7 checked).
        object.texture = _defaultTexture;
        scene::transformTexture(object.texture, object.transform.inverted(),
                                scene::TextureMove::OntoSurface);
    }
    // A texture put on an object is not moved by the object's transforms written before it:
    // its pattern is kept relative to the object's own space (Texture.h).
    if (t.is(Keyword::Pigment))
    {
        const std::shared_ptr<const scene::PigmentPattern> before = object.texture.pigment.pattern;
        object.texture.pigment = parsePigment(object.texture.pigment);
        if (object.uvMapping)
        {
            scene::uvMapPigment(object.texture.pigment);
        }
        if (!before && object.texture.pigment.pattern)
        {
            scene::transformPigment(object.texture.pigment, object.transform.inverted(),
                                    scene::TextureMove::OntoSurface);
        }
        object.textured = true;
    }
    else if (t.is(Keyword::Finish))
    {
        object.texture.finish = parseFinish(object.texture.finish);
        object.textured = true;
    }
    else if (t.is(Keyword::Normal))
    {
        const std::shared_ptr<const scene::NormalPattern> before = object.texture.normal.pattern;
        object.texture.normal = parseNormal(object.texture.normal);
        if (object.uvMapping)
        {
            scene::uvMapNormal(object.texture.normal);
        }
        if (!before && object.texture.normal.pattern)
        {
            scene::transformNormal(object.texture.normal, object.transform.inverted(),
                                   scene::TextureMove::OntoSurface);
        }
        object.textured = true;
    }
    else if (t.is(Keyword::Texture))
    {
        putTexture(object, parseTexture());
    }
    else if (t.is(Keyword::InteriorTexture))
    {
        // The same body as a texture, on the surface's inside; placed as a texture is.
        next();
        const Token open = expect(TokenKind::LBrace, "'{' after interior_texture");
        const bool uv = accept(Keyword::UvMapping);
        scene::Texture inside = parseTextureBody(TokenKind::RBrace, open);
        if (uv || object.uvMapping)
        {
            scene::uvMapTexture(inside);
        }
        scene::transformTexture(inside, object.transform.inverted(),
                                scene::TextureMove::OntoSurface);
        object.interiorTexture = std::make_shared<const scene::Texture>(std::move(inside));
    }
    else if (t.is(Keyword::Material))
    {
        const scene::SourceLoc loc = t.loc;
        scene::Material material = parseMaterial();
        if (material.texture)
        {
            putTexture(object, std::move(*material.texture));
        }
        if (!material.rest->entries.empty())
        {
            untyped.entries.push_back({"material", {material.rest}, loc});
        }
    }
    else if (t.is(Keyword::UvMapping))
    {
        if (object.textured)
        {
            fail(t.loc, "uv_mapping must come before the object's texture");
        }
        next();
        object.uvMapping = true;
    }
    else if (accept(Keyword::NoShadow))
    {
        object.noShadow = true;
    }
    else if (accept(Keyword::NoImage))
    {
        object.noImage = parseOptionalBool();
    }
    else if (accept(Keyword::NoReflection))
    {
        object.noReflection = parseOptionalBool();
    }
    else if (accept(Keyword::Inverse))
    {
        object.inverse = !object.inverse;
    }
    else if (accept(Keyword::Hollow))
    {
        object.hollow = parseOptionalBool();
    }
    else if (accept(Keyword::DoubleIlluminate))
    {
        object.doubleIlluminate = parseOptionalBool();
    }
    else if (t.is(Keyword::Open) && (std::holds_alternative<scene::Cylinder>(object.shape) ||
                                     std::holds_alternative<scene::Cone>(object.shape) ||
                                     std::holds_alternative<scene::Prism>(object.shape) ||
                                     std::holds_alternative<scene::Isosurface>(object.shape) ||
                                     std::holds_alternative<scene::Sor>(object.shape)))
    {
        next();
        if (auto* c = std::get_if<scene::Cylinder>(&object.shape))
        {
            c->open = true;
        }
        else if (auto* p = std::get_if<scene::Prism>(&object.shape))
        {
            p->open = true;
        }
        else if (auto* sor = std::get_if<scene::Sor>(&object.shape))
        {
            sor->open = true;
        }
        else if (auto* iso = std::get_if<scene::Isosurface>(&object.shape))
        {
            iso->open = true;
        }
        else
        {
            std::get<scene::Cone>(object.shape).open = true;
        }
    }
    else if (t.is(Keyword::ClippedBy) || t.is(Keyword::BoundedBy))
    {
        parseObjectList(object, next());
    }
    else if (accept(Keyword::Sturm))
    {
        // A more careful root solver for POV-Ray's polynomial shapes (CSG passes it on to
        // them); it changes nothing in a tessellation.
        parseOptionalBool();
    }
    else if (!parseTransform(object.transform) && !parseUntypedEntry(t, untyped, untypedModifiers))
    {
        return false;
    }
    return true;
}

/// clipped_by '{' (OBJECT... | bounded_by) '}'   |   bounded_by '{' (OBJECT... | clipped_by) '}'
/// The objects are kept in the object's own coordinates, so that the transforms written after
/// this move them with it and those before do not. Each further clipped_by adds its objects to
/// the ones before (all of them clip).
void Parser::parseObjectList(scene::Object& object, const Token& keyword)
{
    const bool clip = keyword.is(Keyword::ClippedBy);
    expect(TokenKind::LBrace, ("'{' after " + std::string(keyword.text)).c_str());
    scene::ObjectList& target = clip ? object.clippedBy : object.boundedBy;
    const scene::ObjectList& other = clip ? object.boundedBy : object.clippedBy;
    if (accept(clip ? Keyword::BoundedBy : Keyword::ClippedBy))
    {
        // clipped_by { bounded_by }: the same objects serve both.
        if (!other)
        {
            fail(keyword.loc, std::string(keyword.text) + " { " +
                                  (clip ? "bounded_by" : "clipped_by") + " } needs a " +
                                  (clip ? "bounded_by" : "clipped_by") + " written before it");
        }
        target = other;
        expect(TokenKind::RBrace, ("'}' to close " + std::string(keyword.text)).c_str());
        return;
    }
    std::vector<scene::Object> objects = target ? *target : std::vector<scene::Object>{};
    const scene::Transform toObject = object.transform.inverted();
    const std::size_t before = objects.size();
    while (!accept(TokenKind::RBrace))
    {
        const Token& t = peek();
        if (t.is(TokenKind::End))
        {
            fail(keyword.loc, "'}' expected to close " + std::string(keyword.text));
        }
        if (!(startsObject(t) || t.text == "object" || startsGenericStatement(t)))
        {
            unexpected(t, std::string(keyword.text) + " (an object was expected)");
        }
        const scene::SourceLoc childLoc = t.loc;
        const Value value = parseObject();
        const auto* boxed = std::get_if<Boxed<scene::Object>>(&value);
        if (!boxed)
        {
            fail(childLoc, std::string(keyword.text) + " holds objects only");
        }
        scene::Object child = boxed->get();
        child.transform.append(toObject);
        objects.push_back(std::move(child));
    }
    if (objects.size() == before)
    {
        warn(keyword.loc, std::string(keyword.text) + " has no objects");
        return;
    }
    target = std::make_shared<const std::vector<scene::Object>>(std::move(objects));
}

/// TRANSFORM := translate V | rotate V | scale V | matrix <F x 12> | transform TRANSFORM_BLOCK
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
    else if (t.is(Keyword::Transform))
    {
        next();
        transform.append(parseTransformBlock());
    }
    else
    {
        return false;
    }
    return true;
}

} // namespace osgPov::sdl
