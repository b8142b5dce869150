// SPDX-License-Identifier: MIT
#include "Parser.h"

#include <glm/geometric.hpp>

#include <variant>

namespace osgPov::sdl
{

bool Parser::startsObject(const Token& token) const
{
    return token.is(Keyword::Sphere) || token.is(Keyword::Box) || token.is(Keyword::Plane);
}

/// object_statement := sphere {...} | box {...} | plane {...}
void Parser::parseObjectStatement()
{
    const Token& t = peek();
    scene::Object object;
    if (t.is(Keyword::Sphere))
    {
        object = parseSphere();
    }
    else if (t.is(Keyword::Box))
    {
        object = parseBox();
    }
    else
    {
        object = parsePlane();
    }
    _sink.addObject(object);
}

/// sphere { V [,] F OBJECT_MODIFIERS }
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
    parseObjectModifiers(object);
    return object;
}

/// box { V [,] V OBJECT_MODIFIERS }
scene::Object Parser::parseBox()
{
    scene::Object object;
    object.loc = next().loc;
    object.texture = _defaultTexture;
    expect(TokenKind::LBrace, "'{' after box");
    scene::Box box;
    box.corner1 = parseVector3();
    accept(TokenKind::Comma);
    box.corner2 = parseVector3();
    object.shape = box;
    parseObjectModifiers(object);
    return object;
}

/// plane { V [,] F OBJECT_MODIFIERS }   the points p with p·V = F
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
    parseObjectModifiers(object);
    return object;
}

/// OBJECT_MODIFIERS := { pigment {...} | finish {...} | texture {...} | TRANSFORM | no_shadow |
///                      hollow [BOOL] | double_illuminate [BOOL] } '}'
void Parser::parseObjectModifiers(scene::Object& object)
{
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
            object.texture = parseTexture();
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
        else if (!parseTransform(object.transform))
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
