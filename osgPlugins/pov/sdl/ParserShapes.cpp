// SPDX-License-Identifier: MIT
// The parameters of each typed shape, up to its modifiers (ParserObjects.cpp reads those).
#include "Parser.h"

#include <glm/geometric.hpp>

namespace osgPov::sdl
{

/// SHAPE '{' PARAMETERS   for sphere, box, plane, cylinder, cone, torus, disc, triangle and
/// smooth_triangle; the modifiers and the closing '}' are left to the caller.
scene::Object Parser::parseShapeParameters()
{
    const Token keyword = next();
    scene::Object object;
    object.loc = keyword.loc;
    object.texture = _defaultTexture;
    expect(TokenKind::LBrace, ("'{' after " + std::string(keyword.text)).c_str());
    switch (keyword.keyword)
    {
    case Keyword::Sphere:
        object.shape = parseSphere();
        break;
    case Keyword::Box:
        object.shape = parseBox();
        break;
    case Keyword::Plane:
        object.shape = parsePlane();
        break;
    case Keyword::Cylinder:
        object.shape = parseCylinder(keyword);
        break;
    case Keyword::Cone:
        object.shape = parseCone(keyword);
        break;
    case Keyword::Torus:
        object.shape = parseTorus();
        break;
    case Keyword::Disc:
        object.shape = parseDisc();
        break;
    case Keyword::Text:
        object.shape = parseText(keyword);
        break;
    default:
        object.shape = parseTriangle(keyword.is(Keyword::SmoothTriangle));
        break;
    }
    return object;
}

/// sphere { V [,] F
scene::Sphere Parser::parseSphere()
{
    scene::Sphere sphere;
    sphere.center = parseVector3();
    accept(TokenKind::Comma);
    sphere.radius = parseFloat();
    return sphere;
}

/// box { V [,] V
scene::Box Parser::parseBox()
{
    scene::Box box;
    // `<-2,-2,0><2,2,.1>`: the second '<' opens the other corner, as in POV-Ray.
    const scene::SourceLoc loc = peek().loc;
    const Vector corner1 = toVector(parseAdditive(), 3, loc, "vector");
    box.corner1 = {corner1[0], corner1[1], corner1[2]};
    accept(TokenKind::Comma);
    box.corner2 = parseVector3();
    return box;
}

/// plane { V [,] F   the points at distance F along the unit normal V/|V|
scene::Plane Parser::parsePlane()
{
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
    plane.distance = distance; // along the unit normal: <0, 2, 0>, 1 is y = 1 (checked with povray)
    return plane;
}

/// cylinder { V, V, F    (`open` is read with the modifiers)
scene::Cylinder Parser::parseCylinder(const Token& keyword)
{
    scene::Cylinder cylinder;
    cylinder.base = parseVector3();
    accept(TokenKind::Comma);
    cylinder.cap = parseVector3();
    accept(TokenKind::Comma);
    cylinder.radius = parseFloat();
    if (cylinder.base == cylinder.cap)
    {
        fail(keyword.loc, "degenerate cylinder: its base point equals its cap point");
    }
    return cylinder;
}

/// cone { V, F, V, F    (`open` is read with the modifiers)
scene::Cone Parser::parseCone(const Token& keyword)
{
    scene::Cone cone;
    cone.base = parseVector3();
    accept(TokenKind::Comma);
    cone.baseRadius = parseFloat();
    accept(TokenKind::Comma);
    cone.cap = parseVector3();
    accept(TokenKind::Comma);
    cone.capRadius = parseFloat();
    if (cone.base == cone.cap)
    {
        fail(keyword.loc, "degenerate cone: its base point equals its cap point");
    }
    return cone;
}

/// torus { F, F    (`sturm` is read with the modifiers)
scene::Torus Parser::parseTorus()
{
    scene::Torus torus;
    torus.major = parseFloat();
    accept(TokenKind::Comma);
    torus.minor = parseFloat();
    return torus;
}

/// disc { V, V, F [, F]
scene::Disc Parser::parseDisc()
{
    scene::Disc disc;
    disc.center = parseVector3();
    accept(TokenKind::Comma);
    const scene::SourceLoc normalLoc = peek().loc;
    const glm::dvec3 normal = parseVector3();
    accept(TokenKind::Comma);
    disc.radius = parseFloat();
    if (accept(TokenKind::Comma))
    {
        disc.holeRadius = parseFloat();
    }
    const double length = glm::length(normal);
    if (!(length > 0.0))
    {
        fail(normalLoc, "disc normal must not be the zero vector");
    }
    disc.normal = normal / length;
    return disc;
}

/// triangle { V, V, V   |   smooth_triangle { V, V, V, V, V, V   (point, normal, ...)
scene::Triangle Parser::parseTriangle(bool smooth)
{
    scene::Triangle triangle;
    triangle.smooth = smooth;
    for (std::size_t i = 0; i < 3; ++i)
    {
        if (i > 0)
        {
            accept(TokenKind::Comma);
        }
        triangle.points[i] = parseVector3();
        if (smooth)
        {
            accept(TokenKind::Comma);
            const scene::SourceLoc loc = peek().loc;
            const glm::dvec3 n = parseVector3();
            const double length = glm::length(n);
            if (!(length > 0.0))
            {
                fail(loc, "smooth_triangle normal must not be the zero vector");
            }
            triangle.normals[i] = n / length;
        }
    }
    return triangle;
}

/// TRANSFORM_BLOCK := IDENTIFIER | '{' { TRANSFORM | IDENTIFIER | MACRO_CALL | inverse } '}'
/// (after `transform`). A declared transform is a generic `transform { ... }` item.
scene::Transform Parser::parseTransformBlock()
{
    const Token& t = peek();
    if (t.is(TokenKind::Identifier) && !isMacroCall())
    {
        return declaredTransform(next());
    }
    const Token open = expect(TokenKind::LBrace, "'{' or a transform identifier after transform");
    scene::Transform result;
    bool inverse = false;
    for (;;)
    {
        const Token& u = peek();
        if (accept(TokenKind::RBrace))
        {
            break;
        }
        if (u.is(TokenKind::End))
        {
            fail(open.loc, "'}' expected to close 'transform {'");
        }
        if (accept(Keyword::Inverse))
        {
            inverse = !inverse;
        }
        else if (u.is(TokenKind::Identifier) && isMacroCall())
        {
            invokeMacro(); // transforms.inc: its body is `transform { ... }`
        }
        else if (u.is(TokenKind::Identifier))
        {
            result.append(declaredTransform(next()));
        }
        else if (!parseTransform(result))
        {
            unexpected(u, "transform (translate, rotate, scale, matrix or transform expected)");
        }
    }
    return inverse ? result.inverted() : result;
}

scene::Transform Parser::declaredTransform(const Token& name)
{
    const Value value = parseIdentifierValue(name);
    const ItemRef* item = std::get_if<ItemRef>(&value);
    if (!item || (*item)->keyword != "transform")
    {
        fail(name.loc,
             "transform identifier expected, found a " + std::string(valueKindName(value)));
    }
    scene::Transform transform;
    std::string error;
    if (!transformFromGeneric(**item, transform, error))
    {
        fail(name.loc, "transform " + std::string(name.text) + ": " + error);
    }
    return transform;
}

/// A `transform { ... }` kept generically, made into one transform: its entries in order.
bool Parser::transformFromGeneric(const scene::GenericItem& item, scene::Transform& out,
                                  std::string& error)
{
    scene::Transform result;
    bool inverse = false;
    auto vectorOf = [](const scene::GenericValue& v, glm::dvec3& to)
    {
        if (const double* f = std::get_if<double>(&v))
        {
            to = glm::dvec3(*f);
            return true;
        }
        if (const scene::GenericVector* g = std::get_if<scene::GenericVector>(&v))
        {
            to = {(*g)[0], (*g)[1], g->size > 2 ? (*g)[2] : 0.0};
            return true;
        }
        return false;
    };
    for (const scene::GenericEntry& e : item.entries)
    {
        glm::dvec3 v(0.0);
        const bool oneVector = e.values.size() == 1 && vectorOf(e.values[0], v);
        if (e.keyword == "inverse" && e.values.empty())
        {
            inverse = !inverse;
        }
        else if (e.keyword == "translate" && oneVector)
        {
            result.append(scene::translation(v));
        }
        else if (e.keyword == "rotate" && oneVector)
        {
            result.append(scene::rotation(v));
        }
        else if (e.keyword == "scale" && oneVector)
        {
            result.append(scene::scaling(v));
        }
        else if (e.keyword == "matrix" && e.values.size() == 12)
        {
            std::array<double, 12> m{};
            for (std::size_t i = 0; i < 12; ++i)
            {
                m[i] = std::get<double>(e.values[i]);
            }
            bool invertible = true;
            result.append(scene::povMatrix(m, &invertible));
            if (!invertible)
            {
                error = "matrix is singular (it has no inverse)";
                return false;
            }
        }
        else if (e.values.size() == 1 &&
                 std::holds_alternative<scene::GenericItemRef>(e.values[0]) &&
                 std::get<scene::GenericItemRef>(e.values[0])->keyword == "transform")
        {
            scene::Transform inner;
            if (!transformFromGeneric(*std::get<scene::GenericItemRef>(e.values[0]), inner, error))
            {
                return false;
            }
            result.append(inner);
        }
        else
        {
            error = "'" + e.keyword + "' is not a transform";
            return false;
        }
    }
    out = inverse ? result.inverted() : result;
    return true;
}

} // namespace osgPov::sdl
