// SPDX-License-Identifier: MIT
// mesh {} and mesh2 {}, read as POV-Ray 3.7 reads them (its messages checked with povray
// 3.7.0.10): the shape's own blocks in a fixed order, then the object modifiers.
#include "Parser.h"

#include "scene/Intersect.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace osgPov::sdl
{

namespace
{

/// The kinds of token that may follow a complete vector in a mesh2 list; anything else (an
/// operator, `.x`) may continue an expression, so the fast path leaves it to the parser.
bool endsListVector(TokenKind kind)
{
    return kind == TokenKind::Comma || kind == TokenKind::RBrace || kind == TokenKind::Less ||
           kind == TokenKind::Number;
}

/// POV-Ray draws a mesh face whose three normals are equal as a flat triangle, with its own
/// geometric normal (checked with povray: mesh and mesh2; a lone smooth_triangle keeps them).
void flattenEqualNormals(scene::MeshData& mesh)
{
    for (scene::MeshTriangle& face : mesh.triangles)
    {
        if (face.smooth && mesh.normals[face.normals[0]] == mesh.normals[face.normals[1]] &&
            mesh.normals[face.normals[1]] == mesh.normals[face.normals[2]])
        {
            face.smooth = false;
        }
    }
}

glm::dvec3 unitOrZero(const glm::dvec3& n)
{
    const double length = glm::length(n);
    return length > 0.0 ? n / length : glm::dvec3(0.0);
}

/// Drops the `hierarchy` entries: POV-Ray's bounding of a mesh's faces, nothing to draw.
void dropHierarchy(scene::Object& object)
{
    if (!object.unrendered)
    {
        return;
    }
    auto item = std::make_shared<scene::GenericItem>(*object.unrendered);
    std::vector<scene::GenericEntry> kept;
    for (scene::GenericEntry& entry : item->entries)
    {
        if (entry.keyword != "hierarchy")
        {
            kept.push_back(std::move(entry));
        }
    }
    item->entries = std::move(kept);
    object.unrendered = item->entries.empty() ? nullptr : item;
}

} // namespace

/// `<n, n[, n]>` of plain numbers (each may have a '-'), read straight from the tokens: an
/// exported mesh2 is hundreds of thousands of these, and the expression parser's generality
/// (operators, identifiers, macros) costs most of its time. False, consuming nothing, when
/// the tokens are anything else; the caller then parses an expression.
bool Parser::parseFastVector(int size, double* out)
{
    if (!peek().is(TokenKind::Less))
    {
        return false;
    }
    const std::vector<Token>& tokens = _tokens.topTokens();
    const std::size_t end = _tokens.topEnd();
    std::size_t i = _tokens.position() + 1;
    for (int k = 0; k < size; ++k)
    {
        if (k > 0)
        {
            if (i >= end || !tokens[i].is(TokenKind::Comma))
            {
                return false;
            }
            ++i;
        }
        const bool negative = i < end && tokens[i].is(TokenKind::Minus);
        i += negative ? 1 : 0;
        if (i >= end || !tokens[i].is(TokenKind::Number))
        {
            return false;
        }
        out[k] = negative ? -tokens[i].number : tokens[i].number;
        ++i;
    }
    if (i + 1 >= end || !tokens[i].is(TokenKind::Greater) || !endsListVector(tokens[i + 1].kind))
    {
        return false;
    }
    _tokens.seek(i + 1);
    return true;
}

glm::dvec3 Parser::parseMeshVector()
{
    double v[3];
    if (parseFastVector(3, v))
    {
        return {v[0], v[1], v[2]};
    }
    return parseVector3();
}

/// N '}' of a mesh2 block's count: a whole number of entries.
std::size_t Parser::parseMeshCount(const char* block)
{
    const scene::SourceLoc loc = peek().loc;
    double n = 0.0;
    const TokenKind after = _tokens.peekSecond().kind;
    if (peek().is(TokenKind::Number) && (after == TokenKind::Less || after == TokenKind::Comma))
    {
        // `vertex_vectors { 3 <0,0,0> ...`: POV-Ray reads the count without a comma, where the
        // expression parser would take '<' for less-than.
        n = next().number;
    }
    else
    {
        n = parseFloat();
    }
    if (!(n >= 0.0) || n > 1e9)
    {
        fail(loc, std::string("the count of ") + block + " must be 0 or more");
    }
    accept(TokenKind::Comma);
    return static_cast<std::size_t>(n);
}

/// The '}' after the `count` entries of `block`.
void Parser::closeMeshBlock(const char* block, std::size_t count)
{
    if (!peek().is(TokenKind::RBrace))
    {
        fail(peek().loc, std::string("'}' expected to close '") + block + " {' after its " +
                             std::to_string(count) + " entries, found " + describeToken(peek()));
    }
    next();
}

/// An index as POV-Ray reads it (truncated towards zero), which must lie in 0..size-1.
std::uint32_t Parser::meshIndex(double value, std::size_t size, const scene::SourceLoc& loc,
                                const char* what)
{
    const double index = std::trunc(value);
    if (!(index >= 0.0) || index >= static_cast<double>(size))
    {
        fail(loc, std::string(what) + " index out of range: " + std::to_string(long(index)) +
                      " (there are " + std::to_string(size) + ")");
    }
    return static_cast<std::uint32_t>(index);
}

/// MESH := mesh '{' { MESH_TRIANGLE | inside_vector V } OBJECT_MODIFIERS '}'
/// MESH_TRIANGLE := triangle '{' V, V, V [uv_vectors UV, UV, UV] [texture '{' T '}'] '}'
///                | smooth_triangle '{' V, V, V, V, V, V [uv_vectors ...] [texture ...] '}'
scene::Object Parser::parseMesh()
{
    const Token keyword = next();
    scene::Object object;
    object.loc = keyword.loc;
    object.texture = _defaultTexture;
    const Token open = expect(TokenKind::LBrace, "'{' after mesh");
    if (peek().is(TokenKind::Identifier) && !isMacroCall())
    {
        // mesh { M modifiers }: a copy of the declared mesh M, moved and textured further, as
        // POV-Ray reads it (no triangles may follow).
        const Token name = next();
        const Value base = parseIdentifierValue(name);
        const Boxed<scene::Object>* boxed = std::get_if<Boxed<scene::Object>>(&base);
        if (!boxed || !std::holds_alternative<scene::Mesh>(boxed->get().shape))
        {
            fail(name.loc, "a mesh identifier expected after 'mesh {', found a " +
                               std::string(boxed ? scene::shapeKeyword(boxed->get().shape)
                                                 : valueKindName(base)));
        }
        scene::Object copy = boxed->get();
        copy.loc = keyword.loc;
        parseObjectModifiers(copy);
        return copy;
    }
    auto data = std::make_shared<scene::MeshData>();
    std::size_t degenerate = 0;
    for (;;)
    {
        const Token& t = peek();
        if (accept(Keyword::InsideVector))
        {
            data->insideVector = parseVector3();
            continue;
        }
        if (!t.is(Keyword::Triangle) && !t.is(Keyword::SmoothTriangle))
        {
            break;
        }
        if (!parseMeshTriangle(*data))
        {
            ++degenerate;
        }
    }
    if (data->triangles.empty())
    {
        fail(open.loc, "mesh has no triangles");
    }
    if (degenerate > 0)
    {
        warn(keyword.loc, "mesh: " + std::to_string(degenerate) + " degenerate triangle" +
                              (degenerate > 1 ? "s" : "") + " dropped");
    }
    return finishMesh(std::move(object), std::move(data));
}

/// What mesh and mesh2 end with: the faces POV-Ray draws flat, the modifiers after the data.
scene::Object Parser::finishMesh(scene::Object object, std::shared_ptr<scene::MeshData> data)
{
    flattenEqualNormals(*data);
    object.shape = scene::Mesh{std::move(data)};
    parseObjectModifiers(object);
    dropHierarchy(object);
    return object;
}

/// One MESH_TRIANGLE added to `mesh`; false when it is degenerate (dropped, as POV-Ray does).
bool Parser::parseMeshTriangle(scene::MeshData& mesh)
{
    const Token keyword = next();
    const Token open = expect(TokenKind::LBrace, "'{' after triangle");
    const scene::Triangle triangle = parseTriangle(keyword.is(Keyword::SmoothTriangle));
    scene::MeshTriangle face;
    face.smooth = triangle.smooth;
    std::array<glm::dvec2, 3> uv{};
    if (accept(Keyword::UvVectors))
    {
        for (std::size_t i = 0; i < 3; ++i)
        {
            if (i > 0)
            {
                accept(TokenKind::Comma);
            }
            const scene::SourceLoc loc = peek().loc;
            const Vector v = toVector(parseExpression(), 2, loc, "uv vector");
            uv[i] = {v[0], v[1]};
        }
        face.hasUv = true;
    }
    if (peek().is(Keyword::Texture))
    {
        next();
        expect(TokenKind::LBrace, "'{' after texture");
        // POV-Ray takes only a declared texture here.
        const Token name = next();
        const Value* v =
            name.is(TokenKind::Identifier) ? _symbols.find(std::string(name.text)) : nullptr;
        if (!v || !std::holds_alternative<Boxed<scene::Texture>>(*v))
        {
            fail(name.loc,
                 "texture identifier expected in a mesh triangle, found " + describeToken(name));
        }
        const scene::Texture& texture = std::get<Boxed<scene::Texture>>(*v).get();
        std::size_t index = 0;
        while (index < mesh.textures.size() && !(mesh.textures[index] == texture))
        {
            ++index;
        }
        if (index == mesh.textures.size())
        {
            mesh.textures.push_back(texture);
        }
        face.textures.fill(static_cast<std::int32_t>(index));
        expect(TokenKind::RBrace, "'}' to close the triangle's texture");
    }
    if (!peek().is(TokenKind::RBrace))
    {
        fail(peek().loc, "'}' expected to close '" + std::string(keyword.text) + " {' at line " +
                             std::to_string(open.loc.line) + ", found " + describeToken(peek()));
    }
    next();
    if (scene::isDegenerate(triangle))
    {
        return false;
    }
    for (std::size_t i = 0; i < 3; ++i)
    {
        face.vertices[i] = static_cast<std::uint32_t>(mesh.vertices.size());
        mesh.vertices.push_back(triangle.points[i]);
        if (face.smooth)
        {
            face.normals[i] = static_cast<std::uint32_t>(mesh.normals.size());
            mesh.normals.push_back(triangle.normals[i]);
        }
        if (face.hasUv)
        {
            face.uvs[i] = static_cast<std::uint32_t>(mesh.uvs.size());
            mesh.uvs.push_back(uv[i]);
        }
    }
    mesh.triangles.push_back(face);
    return true;
}

/// MESH2 := mesh2 '{' vertex_vectors '{' N, V... '}' [normal_vectors '{' N, V... '}']
///          [uv_vectors '{' N, UV... '}'] [texture_list '{' N, texture {...}... '}']
///          face_indices '{' N, <a, b, c> [, t [, t, t]]... '}' [normal_indices '{' N, <...>...
///          '}'] [uv_indices '{' N, <...>... '}'] [inside_vector V] OBJECT_MODIFIERS '}'
/// Commas are optional, as in POV-Ray.
scene::Object Parser::parseMesh2()
{
    const Token keyword = next();
    scene::Object object;
    object.loc = keyword.loc;
    object.texture = _defaultTexture;
    expect(TokenKind::LBrace, "'{' after mesh2");
    auto data = std::make_shared<scene::MeshData>();
    data->mesh2 = true;
    if (!accept(Keyword::VertexVectors))
    {
        fail(peek().loc, "vertex_vectors expected first in mesh2, found " + describeToken(peek()));
    }
    parseMesh2Vectors(data->vertices, "vertex_vectors");
    if (accept(Keyword::NormalVectors))
    {
        parseMesh2Vectors(data->normals, "normal_vectors");
        for (glm::dvec3& n : data->normals)
        {
            n = unitOrZero(n);
        }
    }
    if (accept(Keyword::UvVectors))
    {
        expect(TokenKind::LBrace, "'{' after uv_vectors");
        const std::size_t count = parseMeshCount("uv_vectors");
        data->uvs.reserve(count);
        for (std::size_t i = 0; i < count; ++i)
        {
            double v[2];
            if (!parseFastVector(2, v))
            {
                const scene::SourceLoc loc = peek().loc;
                const Vector u = toVector(parseExpression(), 2, loc, "uv vector");
                v[0] = u[0];
                v[1] = u[1];
            }
            data->uvs.push_back({v[0], v[1]});
            accept(TokenKind::Comma);
        }
        closeMeshBlock("uv_vectors", count);
    }
    if (accept(Keyword::TextureList))
    {
        expect(TokenKind::LBrace, "'{' after texture_list");
        const std::size_t count = parseMeshCount("texture_list");
        for (std::size_t i = 0; i < count; ++i)
        {
            if (!peek().is(Keyword::Texture))
            {
                fail(peek().loc,
                     "texture expected in texture_list, found " + describeToken(peek()));
            }
            data->textures.push_back(parseTexture());
            accept(TokenKind::Comma);
        }
        closeMeshBlock("texture_list", count);
    }
    if (!peek().is(Keyword::FaceIndices))
    {
        fail(peek().loc, "face_indices expected in mesh2, found " + describeToken(peek()));
    }
    const scene::SourceLoc facesLoc = next().loc;
    parseMesh2Faces(*data);
    if (data->triangles.empty())
    {
        fail(facesLoc, "mesh2 has no triangles");
    }
    parseMesh2Indices(*data, !data->normals.empty(), facesLoc);
    if (accept(Keyword::InsideVector))
    {
        data->insideVector = parseVector3();
    }
    std::size_t degenerate = 0;
    for (const scene::MeshTriangle& face : data->triangles)
    {
        const auto& v = data->vertices;
        const glm::dvec3 n = glm::cross(v[face.vertices[1]] - v[face.vertices[0]],
                                        v[face.vertices[2]] - v[face.vertices[0]]);
        degenerate += glm::length(n) > 1e-10 ? 0 : 1;
    }
    if (degenerate > 0)
    {
        // POV-Ray keeps them (they count in the bounds) but they are never seen.
        warn(keyword.loc, "mesh2: " + std::to_string(degenerate) + " degenerate triangle" +
                              (degenerate > 1 ? "s" : "") + " (not drawn)");
    }
    return finishMesh(std::move(object), std::move(data));
}

/// '{' N, V... '}' after vertex_vectors or normal_vectors.
void Parser::parseMesh2Vectors(std::vector<glm::dvec3>& out, const char* block)
{
    expect(TokenKind::LBrace, ("'{' after " + std::string(block)).c_str());
    const std::size_t count = parseMeshCount(block);
    out.reserve(count);
    for (std::size_t i = 0; i < count; ++i)
    {
        out.push_back(parseMeshVector());
        accept(TokenKind::Comma);
    }
    closeMeshBlock(block, count);
}

/// '{' N, <a, b, c> [, t [, t, t]]... '}' after face_indices: one texture index for the face,
/// or one per corner.
void Parser::parseMesh2Faces(scene::MeshData& mesh)
{
    expect(TokenKind::LBrace, "'{' after face_indices");
    const std::size_t count = parseMeshCount("face_indices");
    mesh.triangles.reserve(count);
    for (std::size_t i = 0; i < count; ++i)
    {
        const scene::SourceLoc loc = peek().loc;
        const glm::dvec3 v = parseMeshVector();
        scene::MeshTriangle face;
        for (int k = 0; k < 3; ++k)
        {
            face.vertices[k] = meshIndex(v[k], mesh.vertices.size(), loc, "mesh2 face");
        }
        accept(TokenKind::Comma);
        int given = 0;
        std::array<std::int32_t, 3> textures{-1, -1, -1};
        while (given < 3)
        {
            const Token& t = peek();
            if (t.is(TokenKind::Less) || t.is(TokenKind::RBrace) || !startsExpression(t))
            {
                break;
            }
            if (t.is(TokenKind::Identifier))
            {
                const Value* value = _symbols.find(std::string(t.text));
                if (value && std::holds_alternative<Vector>(*value))
                {
                    break; // the next face
                }
            }
            const scene::SourceLoc texLoc = peek().loc;
            const double index = parseFloat();
            textures[given++] = static_cast<std::int32_t>(
                meshIndex(index, mesh.textures.size(), texLoc, "mesh2 texture"));
            accept(TokenKind::Comma);
        }
        // One index textures the whole face; with two, the third corner takes the second's.
        for (int k = given; k < 3 && given > 0; ++k)
        {
            textures[k] = textures[k - 1];
        }
        face.textures = textures;
        mesh.triangles.push_back(face);
    }
    closeMeshBlock("face_indices", count);
}

/// [normal_indices '{' N, <...>... '}'] [uv_indices '{' N, <...>... '}'] after face_indices.
/// Without normal_indices (uv_indices) the face indices choose the normals (uvs) too, which
/// POV-Ray allows only when there are as many of them as vertices.
void Parser::parseMesh2Indices(scene::MeshData& mesh, bool hasNormals,
                               const scene::SourceLoc& facesLoc)
{
    auto readIndices = [&](const char* block, std::size_t size, const char* what, auto assign)
    {
        expect(TokenKind::LBrace, ("'{' after " + std::string(block)).c_str());
        const std::size_t count = parseMeshCount(block);
        for (std::size_t i = 0; i < count; ++i)
        {
            const scene::SourceLoc loc = peek().loc;
            const glm::dvec3 v = parseMeshVector();
            std::array<std::uint32_t, 3> index{};
            for (int k = 0; k < 3; ++k)
            {
                index[k] = meshIndex(v[k], size, loc, what);
            }
            // POV-Ray accepts fewer indices than faces: the faces left over stay flat.
            if (i < mesh.triangles.size())
            {
                assign(mesh.triangles[i], index);
            }
            accept(TokenKind::Comma);
        }
        closeMeshBlock(block, count);
    };
    if (accept(Keyword::NormalIndices))
    {
        readIndices("normal_indices", mesh.normals.size(), "mesh2 normal",
                    [](scene::MeshTriangle& face, const std::array<std::uint32_t, 3>& index)
                    {
                        face.normals = index;
                        face.smooth = true;
                    });
    }
    else if (hasNormals)
    {
        if (mesh.normals.size() != mesh.vertices.size())
        {
            fail(facesLoc, "normal_indices missing in mesh2 (needed when normal_vectors and "
                           "vertex_vectors differ in number)");
        }
        for (scene::MeshTriangle& face : mesh.triangles)
        {
            face.normals = face.vertices;
            face.smooth = true;
        }
    }
    if (accept(Keyword::UvIndices))
    {
        readIndices("uv_indices", mesh.uvs.size(), "mesh2 uv",
                    [](scene::MeshTriangle& face, const std::array<std::uint32_t, 3>& index)
                    {
                        face.uvs = index;
                        face.hasUv = true;
                    });
    }
    else if (!mesh.uvs.empty())
    {
        if (mesh.uvs.size() != mesh.vertices.size())
        {
            fail(facesLoc, "uv_indices missing in mesh2 (needed when uv_vectors and "
                           "vertex_vectors differ in number)");
        }
        for (scene::MeshTriangle& face : mesh.triangles)
        {
            face.uvs = face.vertices;
            face.hasUv = true;
        }
    }
}

} // namespace osgPov::sdl
