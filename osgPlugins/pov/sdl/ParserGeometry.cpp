// SPDX-License-Identifier: MIT
// The SDL's geometry queries: trace, inside, min_extent and max_extent. The scene layer answers
// them (scene/Intersect.h); this file reads the calls as POV-Ray 3.7 does.
#include "Parser.h"

#include "scene/Intersect.h"

#include <string>

namespace osgPov::sdl
{

namespace
{

Vector vectorValue(const glm::dvec3& v)
{
    Vector out;
    out.size = 3;
    out[0] = v.x;
    out[1] = v.y;
    out[2] = v.z;
    return out;
}

/// What a query cannot do for the part `part` of its object (the object or a CSG member):
/// "trace: 'isosurface' has no ray intersection yet", or that its clipped_by is not applied.
std::string unsupportedMessage(const std::string& function, const scene::Object& part,
                               const char* missing)
{
    const bool clipped = part.unrendered && part.unrendered->find("clipped_by");
    if (clipped)
    {
        return function + ": clipped_by is not applied by " + function + " yet";
    }
    return function + ": '" + scene::shapeKeyword(part.shape) + "' has no " + missing + " yet";
}

} // namespace

/// trace '(' OBJECT_ID ',' VECTOR ',' VECTOR [ ',' VECTOR_ID ] ')'
///   the nearest surface point along the ray, <0,0,0> on a miss; VECTOR_ID (a declared vector
///   or an array element) gets the surface normal there, <0,0,0> on a miss
/// inside '(' OBJECT_ID ',' VECTOR ')'      1 when the point is inside the object, else 0
/// min_extent '(' OBJECT_ID ')' | max_extent '(' OBJECT_ID ')'   its bounding box's corners
/// OBJECT_ID is any expression that yields an object: an identifier or an array element.
Value Parser::parseGeometryQuery(const Token& name)
{
    const std::string function(name.text);
    expect(TokenKind::LParen, ("'(' after " + function).c_str());
    const scene::SourceLoc objectLoc = peek().loc;
    if (startsObject(peek()) || peek().text == "object")
    {
        fail(objectLoc, function + " needs an object identifier: #declare the object first");
    }
    const Value objectValue = parseExpression();
    const Boxed<scene::Object>* boxed = std::get_if<Boxed<scene::Object>>(&objectValue);
    if (!boxed)
    {
        fail(objectLoc,
             function + ": object identifier expected, found a " + valueKindName(objectValue));
    }
    // Held by its pointer: parsing the other arguments may redeclare the identifier.
    const std::shared_ptr<const scene::Object> object = boxed->pointer;
    const bool tracing = name.is(Keyword::Trace);
    const char* missing = tracing                    ? "ray intersection"
                          : name.is(Keyword::Inside) ? "inside test"
                                                     : "bounding box";
    const scene::Query query = tracing                    ? scene::Query::Trace
                               : name.is(Keyword::Inside) ? scene::Query::Inside
                                                          : scene::Query::Bounds;
    if (const scene::Object* part = scene::unsupportedPart(*object, query))
    {
        fail(objectLoc, unsupportedMessage(function, *part, missing));
    }

    if (name.is(Keyword::MinExtent) || name.is(Keyword::MaxExtent))
    {
        expect(TokenKind::RParen, ("')' to close " + function + "(").c_str());
        const scene::Bounds b = scene::worldBounds(*object);
        return vectorValue(name.is(Keyword::MinExtent) ? b.min : b.max);
    }

    expect(TokenKind::Comma, ("',' after the object of " + function).c_str());
    if (name.is(Keyword::Inside))
    {
        if (const scene::Object* patch = scene::patchPart(*object))
        {
            fail(objectLoc, "inside: a " + std::string(scene::shapeKeyword(patch->shape)) +
                                " has no inside (POV-Ray wants a solid object here)");
        }
        const glm::dvec3 point = parseVector3();
        expect(TokenKind::RParen, "')' to close inside(");
        return scene::inside(*object, point) ? 1.0 : 0.0;
    }

    scene::Ray ray;
    ray.origin = parseVector3();
    expect(TokenKind::Comma, "',' before the direction of trace");
    ray.direction = parseVector3();
    const std::optional<scene::Hit> hit = scene::intersect(*object, ray);
    const glm::dvec3 point = hit ? hit->point : glm::dvec3(0.0);
    const glm::dvec3 normal = hit ? hit->normal : glm::dvec3(0.0);
    if (accept(TokenKind::Comma))
    {
        // POV-Ray takes only a declared vector here (not a float, colour or new name).
        const Token target = next();
        const std::string key(target.text);
        const Value* current = target.is(TokenKind::Identifier) ? _symbols.find(key) : nullptr;
        if (!current)
        {
            fail(target.loc, "trace: a declared vector identifier expected for the normal, found " +
                                 describeToken(target));
        }
        const ArrayRef* array = std::get_if<ArrayRef>(current);
        if (array && *array && peek().is(TokenKind::LBracket))
        {
            const ArrayRef keep = *array; // the index may run code that redeclares the name
            const std::size_t index = parseArrayIndex(*keep);
            const std::optional<Value>& element = keep->elements[index];
            const Vector* v = element ? std::get_if<Vector>(&*element) : nullptr;
            if (!v || v->isColor)
            {
                fail(target.loc,
                     "trace: the normal's array element must hold a vector, not " +
                         std::string(element ? valueKindName(*element) : "nothing yet"));
            }
            keep->elements[index] = vectorValue(normal);
        }
        else
        {
            const Vector* v = std::get_if<Vector>(current);
            if (!v || v->isColor)
            {
                fail(target.loc, "trace: the normal variable '" + key +
                                     "' must be a vector, not a " + valueKindName(*current));
            }
            _symbols.declare(key, vectorValue(normal)); // where it lives: local stays local
        }
    }
    expect(TokenKind::RParen, "')' to close trace(");
    return vectorValue(point);
}

} // namespace osgPov::sdl
