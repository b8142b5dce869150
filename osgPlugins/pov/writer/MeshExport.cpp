// SPDX-License-Identifier: MIT
#include "MeshExport.h"

#include "SdlText.h"

#include <osgPovMaterial/MaterialLibrary>

#include <osg/TriangleIndexFunctor>

#include <cmath>
#include <map>

namespace osgPov::writer
{

namespace
{

struct TriangleCollector
{
    std::vector<std::array<unsigned, 3>>* out = nullptr;
    void operator()(unsigned a, unsigned b, unsigned c) { out->push_back({a, b, c}); }
};

const char* modeName(GLenum mode)
{
    switch (mode)
    {
    case GL_POINTS:
        return "points";
    case GL_LINES:
        return "lines";
    case GL_LINE_STRIP:
        return "line strips";
    case GL_LINE_LOOP:
        return "line loops";
    default:
        return "primitives of an unknown mode";
    }
}

bool makesTriangles(GLenum mode)
{
    return mode == GL_TRIANGLES || mode == GL_TRIANGLE_STRIP || mode == GL_TRIANGLE_FAN ||
           mode == GL_QUADS || mode == GL_QUAD_STRIP || mode == GL_POLYGON;
}

template <typename Array> void appendVertices(const osg::Array& array, std::vector<osg::Vec3d>& out)
{
    for (const auto& v : static_cast<const Array&>(array))
    {
        out.emplace_back(v.x(), v.y(), v.z());
    }
}

/// Per-vertex normals as doubles, or empty when the geometry has none per vertex.
std::vector<osg::Vec3d> vertexNormals(const osg::Geometry& geometry, std::size_t count)
{
    std::vector<osg::Vec3d> normals;
    const osg::Array* array = geometry.getNormalArray();
    if (!array || array->getBinding() != osg::Array::BIND_PER_VERTEX ||
        array->getNumElements() < count)
    {
        return normals;
    }
    if (array->getType() == osg::Array::Vec3ArrayType)
    {
        appendVertices<osg::Vec3Array>(*array, normals);
    }
    else if (array->getType() == osg::Array::Vec3dArrayType)
    {
        appendVertices<osg::Vec3dArray>(*array, normals);
    }
    normals.resize(normals.size() >= count ? count : 0);
    return normals;
}

std::vector<osg::Vec2d> vertexUvs(const osg::Geometry& geometry, std::size_t count)
{
    std::vector<osg::Vec2d> uvs;
    const osg::Array* array = geometry.getTexCoordArray(0);
    if (!array || array->getNumElements() < count)
    {
        return uvs;
    }
    if (array->getType() == osg::Array::Vec2ArrayType)
    {
        for (const osg::Vec2& t : static_cast<const osg::Vec2Array&>(*array))
        {
            uvs.emplace_back(t.x(), t.y());
        }
    }
    else if (array->getType() == osg::Array::Vec3ArrayType)
    {
        for (const osg::Vec3& t : static_cast<const osg::Vec3Array&>(*array))
        {
            uvs.emplace_back(t.x(), t.y());
        }
    }
    uvs.resize(uvs.size() >= count ? count : 0);
    return uvs;
}

template <typename T>
void writeVectorList(std::string& text, const char* keyword, const std::vector<T>& values,
                     std::string (*format)(const T&))
{
    text += "  " + std::string(keyword) + " { " + std::to_string(values.size());
    for (std::size_t i = 0; i < values.size(); ++i)
    {
        text += (i % 4 == 0) ? ",\n    " : ", ";
        text += format(values[i]);
    }
    text += "\n  }\n";
}

std::string vec3Of(const osg::Vec3d& v)
{
    return vec3(v);
}
std::string vec2Of(const osg::Vec2d& v)
{
    return vec2(v);
}

} // namespace

std::vector<osg::Vec3d> vertexPositions(const osg::Geometry& geometry)
{
    std::vector<osg::Vec3d> out;
    const osg::Array* array = geometry.getVertexArray();
    if (!array)
    {
        return out;
    }
    switch (array->getType())
    {
    case osg::Array::Vec3ArrayType:
        appendVertices<osg::Vec3Array>(*array, out);
        break;
    case osg::Array::Vec3dArrayType:
        appendVertices<osg::Vec3dArray>(*array, out);
        break;
    case osg::Array::Vec2ArrayType:
        for (const osg::Vec2& v : static_cast<const osg::Vec2Array&>(*array))
        {
            out.emplace_back(v.x(), v.y(), 0.0);
        }
        break;
    case osg::Array::Vec4ArrayType:
        for (const osg::Vec4& v : static_cast<const osg::Vec4Array&>(*array))
        {
            // A point at infinity (w = 0) has no place in a mesh; it stays at its direction.
            const double w = v.w() != 0.0f ? v.w() : 1.0;
            out.emplace_back(v.x() / w, v.y() / w, v.z() / w);
        }
        break;
    default:
        break;
    }
    // The node kit's points at infinity (w = 0, an infinite plane's directions) become points
    // far along them from the first finite vertex: a mesh has no vertex at infinity.
    const auto* w = dynamic_cast<const osg::FloatArray*>(
        geometry.getVertexAttribArray(osgPovMaterial::MaterialLibrary::vertexWAttribute));
    if (w && w->size() == out.size())
    {
        osg::Vec3d finite;
        for (std::size_t i = 0; i < out.size(); ++i)
        {
            if ((*w)[i] != 0.0f)
            {
                finite = out[i];
                break;
            }
        }
        for (std::size_t i = 0; i < out.size(); ++i)
        {
            if ((*w)[i] == 0.0f && out[i].length2() > 0.0)
            {
                out[i] = finite + out[i] / out[i].length() * farReach;
            }
        }
    }
    return out;
}

std::string infinitePlaneText(const osg::Geometry& geometry)
{
    const auto* w = dynamic_cast<const osg::FloatArray*>(
        geometry.getVertexAttribArray(osgPovMaterial::MaterialLibrary::vertexWAttribute));
    const auto* vertices = dynamic_cast<const osg::Vec3Array*>(geometry.getVertexArray());
    const auto* normals = dynamic_cast<const osg::Vec3Array*>(geometry.getNormalArray());
    if (!w || !vertices || !normals || normals->empty() || w->size() != vertices->size())
    {
        return {};
    }
    const osg::Vec3d n(normals->front());
    std::size_t finite = 0;
    osg::Vec3d centre;
    for (std::size_t i = 0; i < w->size(); ++i)
    {
        const osg::Vec3d v((*vertices)[i]);
        if ((*w)[i] != 0.0f)
        {
            ++finite;
            centre = v / (*w)[i];
        }
        else if (std::abs(v * n) > 1e-6 * v.length())
        {
            return {}; // a direction off the plane: not a plane
        }
    }
    for (const osg::Vec3& other : *normals)
    {
        if ((osg::Vec3d(other) - n).length2() > 1e-12)
        {
            return {};
        }
    }
    if (finite != 1 || n.length2() == 0.0)
    {
        return {};
    }
    const osg::Vec3d unit = n / n.length();
    // Hollow: a camera inside the half-space sees fog and media through it, as osgPov draws
    // them (the meshes written for every other shape have no inside at all).
    return "plane { " + vec3(unit) + ", " + number(unit * centre) + " hollow }";
}

std::string impostorSphereText(const osg::Geometry& geometry)
{
    const auto* spheres = dynamic_cast<const osg::Vec4Array*>(
        geometry.getVertexAttribArray(osgPovMaterial::MaterialLibrary::sphereAttribute));
    if (!spheres || spheres->empty())
    {
        return {};
    }
    const osg::Vec4& s = spheres->front();
    for (const osg::Vec4& other : *spheres)
    {
        if (other != s)
        {
            return {}; // more than one sphere: not the node kit's
        }
    }
    if (!(s.w() > 0.0f) || !s.valid())
    {
        return {};
    }
    return "sphere { " + vec3(osg::Vec3d(s.x(), s.y(), s.z())) + ", " + number(s.w()) + " }";
}

GeometryTriangles triangulate(const osg::Geometry& geometry)
{
    GeometryTriangles result;
    const osg::Array* vertices = geometry.getVertexArray();
    const unsigned count = vertices ? vertices->getNumElements() : 0u;
    std::vector<std::array<unsigned, 3>> all;
    osg::TriangleIndexFunctor<TriangleCollector> functor;
    functor.out = &all;
    for (unsigned i = 0; i < geometry.getNumPrimitiveSets(); ++i)
    {
        const osg::PrimitiveSet* set = geometry.getPrimitiveSet(i);
        if (!makesTriangles(set->getMode()))
        {
            const std::string name = modeName(set->getMode());
            bool known = false;
            for (const std::string& s : result.skippedModes)
            {
                known = known || s == name;
            }
            if (!known)
            {
                result.skippedModes.push_back(name);
            }
            continue;
        }
        set->accept(functor);
    }
    result.triangles.reserve(all.size());
    const std::vector<osg::Vec3d> positions = vertexPositions(geometry);
    const auto finite = [&](unsigned v)
    {
        const osg::Vec3d& p = positions[v];
        return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
    };
    for (const auto& t : all)
    {
        if (t[0] >= count || t[1] >= count || t[2] >= count || t[0] >= positions.size() ||
            t[1] >= positions.size() || t[2] >= positions.size())
        {
            ++result.outOfRange;
        }
        else if (!finite(t[0]) || !finite(t[1]) || !finite(t[2]))
        {
            ++result.nonFinite;
        }
        else if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
        {
            ++result.degenerate;
        }
        else
        {
            result.triangles.push_back(t);
        }
    }
    return result;
}

std::string mesh2Text(const osg::Geometry& geometry, const GeometryTriangles& triangles,
                      const VertexColourTextures* colours)
{
    if (triangles.triangles.empty())
    {
        return {};
    }
    // Only the vertices some triangle uses, renumbered in first-use order.
    const std::vector<osg::Vec3d> positions = vertexPositions(geometry);
    const std::vector<osg::Vec3d> normals = vertexNormals(geometry, positions.size());
    const std::vector<osg::Vec2d> uvs = vertexUvs(geometry, positions.size());
    std::map<unsigned, unsigned> renumbered;
    std::vector<unsigned> used;
    for (const auto& t : triangles.triangles)
    {
        for (unsigned v : t)
        {
            if (renumbered.emplace(v, static_cast<unsigned>(used.size())).second)
            {
                used.push_back(v);
            }
        }
    }
    std::vector<osg::Vec3d> p, n;
    std::vector<osg::Vec2d> uv;
    for (unsigned v : used)
    {
        p.push_back(positions[v]);
        if (!normals.empty())
        {
            osg::Vec3d normal = normals[v];
            // POV-Ray needs a direction; a zero normal falls back to the face's.
            n.push_back(normal.length2() > 0.0 ? normal / normal.length() : osg::Vec3d(0, 1, 0));
        }
        if (!uvs.empty())
        {
            uv.push_back(uvs[v]);
        }
    }
    std::string text = "mesh2 {\n";
    writeVectorList(text, "vertex_vectors", p, &vec3Of);
    if (!n.empty())
    {
        writeVectorList(text, "normal_vectors", n, &vec3Of);
    }
    if (!uv.empty())
    {
        writeVectorList(text, "uv_vectors", uv, &vec2Of);
    }
    const bool textured = colours && !colours->textures.empty();
    if (textured)
    {
        text += "  texture_list { " + std::to_string(colours->textures.size());
        for (const std::string& t : colours->textures)
        {
            text += ",\n    " + t;
        }
        text += "\n  }\n";
    }
    // With as many normals as vertices, face_indices index the normals too.
    text += "  face_indices { " + std::to_string(triangles.triangles.size());
    for (std::size_t i = 0; i < triangles.triangles.size(); ++i)
    {
        const auto& t = triangles.triangles[i];
        const unsigned a = renumbered[t[0]], b = renumbered[t[1]], c = renumbered[t[2]];
        text += (i % 4 == 0) ? ",\n    " : ", ";
        text += "<" + std::to_string(a) + ", " + std::to_string(b) + ", " + std::to_string(c) + ">";
        if (textured)
        {
            text += ", " + std::to_string(colours->ofVertex[t[0]]) + ", " +
                    std::to_string(colours->ofVertex[t[1]]) + ", " +
                    std::to_string(colours->ofVertex[t[2]]);
        }
    }
    text += "\n  }\n";
    if (!uv.empty())
    {
        text += "  uv_indices { " + std::to_string(triangles.triangles.size());
        for (std::size_t i = 0; i < triangles.triangles.size(); ++i)
        {
            const auto& t = triangles.triangles[i];
            text += (i % 4 == 0) ? ",\n    " : ", ";
            text += "<" + std::to_string(renumbered[t[0]]) + ", " +
                    std::to_string(renumbered[t[1]]) + ", " + std::to_string(renumbered[t[2]]) +
                    ">";
        }
        text += "\n  }\n";
    }
    return text + "}";
}

} // namespace osgPov::writer
