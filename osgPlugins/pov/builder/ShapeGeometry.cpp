// SPDX-License-Identifier: MIT
#include "ShapeGeometry.h"

#include "Convert.h"

#include <glm/geometric.hpp>

#include <osg/PrimitiveSet>

#include <cmath>
#include <initializer_list>
#include <utility>

namespace osgPov::builder
{

namespace
{

/// Returns a finite box for geometries whose vertices lie at infinity.
class FixedBoundingBox : public osg::Drawable::ComputeBoundingBoxCallback
{
public:
    explicit FixedBoundingBox(const osg::BoundingBox& box) : _box(box) {}
    osg::BoundingBox computeBound(const osg::Drawable&) const override { return _box; }

private:
    osg::BoundingBox _box;
};

void addIndices(osg::DrawElementsUInt& triangles, std::initializer_list<unsigned> indices)
{
    for (unsigned i : indices)
    {
        triangles.push_back(i);
    }
}

osg::ref_ptr<osg::Geometry> makeGeometry(osg::Array* vertices, osg::Vec3Array* normals,
                                         osg::PrimitiveSet* primitives)
{
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    g->setVertexArray(vertices);
    g->setNormalArray(normals, osg::Array::BIND_PER_VERTEX);
    g->addPrimitiveSet(primitives);
    g->setUseDisplayList(false);
    g->setUseVertexBufferObjects(true);
    return g;
}

} // namespace

osg::ref_ptr<osg::Geometry> createMeshGeometry(const TriangleMesh& mesh)
{
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array;
    vertices->reserve(mesh.positions.size());
    normals->reserve(mesh.normals.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i)
    {
        vertices->push_back(toOsg(mesh.positions[i]));
        normals->push_back(toOsg(mesh.normals[i]));
    }
    osg::ref_ptr<osg::DrawElementsUInt> triangles = new osg::DrawElementsUInt(GL_TRIANGLES);
    triangles->reserve(mesh.triangles.size() * 3);
    for (const auto& t : mesh.triangles)
    {
        addIndices(*triangles, {t[0], t[1], t[2]});
    }
    osg::ref_ptr<osg::Geometry> g = makeGeometry(vertices.get(), normals.get(), triangles.get());
    if (!mesh.uvs.empty() && mesh.uvs.size() == mesh.positions.size())
    {
        // uv_mapping's coordinates (pov_surface.vert reads unit 0 under POV_UV_MAPPING).
        osg::ref_ptr<osg::Vec2Array> uvs = new osg::Vec2Array;
        uvs->reserve(mesh.uvs.size());
        for (const glm::dvec2& uv : mesh.uvs)
        {
            uvs->push_back(osg::Vec2(static_cast<float>(uv.x), static_cast<float>(uv.y)));
        }
        g->setTexCoordArray(0, uvs.get(), osg::Array::BIND_PER_VERTEX);
    }
    return g;
}

osg::ref_ptr<osg::Geometry> createPlaneGeometry(const scene::Plane& plane)
{
    const glm::dvec3 n = glm::normalize(plane.normal);
    const glm::dvec3 helper = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 u = glm::normalize(glm::cross(n, helper));
    const glm::dvec3 v = glm::cross(n, u);
    const glm::dvec3 origin = n * plane.distance;

    // Positions stay Vec3 (OSG's functors and intersectors read only those); the w of each
    // vertex travels in its own attribute: 1 for the centre, 0 for the four directions.
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
    osg::ref_ptr<osg::FloatArray> w = new osg::FloatArray;
    osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array;
    vertices->push_back(toOsg(origin));
    w->push_back(1.0f);
    const glm::dvec3 directions[4] = {u, v, -u, -v};
    for (const glm::dvec3& d : directions)
    {
        vertices->push_back(toOsg(d));
        w->push_back(0.0f); // a point at infinity
    }
    for (int i = 0; i < 5; ++i)
    {
        normals->push_back(toOsg(n));
    }
    osg::ref_ptr<osg::DrawElementsUInt> triangles = new osg::DrawElementsUInt(GL_TRIANGLES);
    addIndices(*triangles, {0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 1});
    osg::ref_ptr<osg::Geometry> g = makeGeometry(vertices.get(), normals.get(), triangles.get());
    g->setVertexAttribArray(vertexWAttribute, w.get(), osg::Array::BIND_PER_VERTEX);
    const osg::Vec3 o = toOsg(origin);
    const osg::Vec3 e(1.0f, 1.0f, 1.0f);
    g->setComputeBoundingBoxCallback(new FixedBoundingBox(osg::BoundingBox(o - e, o + e)));
    g->setCullingActive(false);
    return g;
}

bool hasVertexW(const osg::Geometry& geometry)
{
    return geometry.getVertexAttribArray(vertexWAttribute) != nullptr;
}

osg::ref_ptr<osg::Geometry> createSphereImpostorGeometry(const scene::Sphere& sphere)
{
    const double r = std::abs(sphere.radius);
    const glm::dvec3& c = sphere.center;
    if (!(r > 0.0) || !std::isfinite(r) || !std::isfinite(c.x) || !std::isfinite(c.y) ||
        !std::isfinite(c.z))
    {
        return nullptr;
    }
    // A little larger than the sphere, so that float rounding of the corners never cuts a
    // pixel off its silhouette (the shader finds the faces from the box's own points).
    const double extent = r * (1.0 + 1e-3);
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec4Array> spheres = new osg::Vec4Array;
    osg::ref_ptr<osg::DrawElementsUInt> triangles = new osg::DrawElementsUInt(GL_TRIANGLES);
    // Each face its own four corners and its outward normal: the vertex stage drops the faces
    // that turn away from the eye where the near ones hide them (pov_surface.vert).
    for (int axis = 0; axis < 3; ++axis)
    {
        for (const double side : {-1.0, 1.0})
        {
            glm::dvec3 normal(0.0);
            normal[axis] = side;
            glm::dvec3 u(0.0);
            glm::dvec3 v(0.0);
            u[(axis + 1) % 3] = 1.0;
            v[(axis + 2) % 3] = side; // u × v = normal: counter-clockwise seen from outside
            const auto first = static_cast<unsigned>(vertices->size());
            for (const auto& [a, b] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}})
            {
                vertices->push_back(toOsg(c + extent * (normal + a * u + b * v)));
                normals->push_back(toOsg(normal));
                spheres->push_back(osg::Vec4(toOsg(c), static_cast<float>(r)));
            }
            addIndices(*triangles, {first, first + 1, first + 2, first, first + 2, first + 3});
        }
    }
    osg::ref_ptr<osg::Geometry> g = makeGeometry(vertices.get(), normals.get(), triangles.get());
    g->setVertexAttribArray(sphereAttribute, spheres.get(), osg::Array::BIND_PER_VERTEX);
    return g;
}

bool isSphereImpostor(const osg::Geometry& geometry)
{
    return geometry.getVertexAttribArray(sphereAttribute) != nullptr;
}

unsigned countTriangles(const osg::Geometry& geometry)
{
    unsigned count = 0;
    for (unsigned i = 0; i < geometry.getNumPrimitiveSets(); ++i)
    {
        const osg::PrimitiveSet* p = geometry.getPrimitiveSet(i);
        if (p->getMode() == GL_TRIANGLES)
        {
            count += p->getNumIndices() / 3;
        }
    }
    return count;
}

} // namespace osgPov::builder
