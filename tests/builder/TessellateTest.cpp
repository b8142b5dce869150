// SPDX-License-Identifier: MIT
// Tessellation (geometry #4): vertex counts, closed solids, outward winding and normals against
// the analytic shapes.
#include "builder/Tessellate.h"

#include <glm/geometric.hpp>

#include "MeshChecks.h"

#include <gtest/gtest.h>

#include <map>

using namespace osgPov;
using builder::TriangleMesh;

namespace
{

const builder::Tessellation coarse{16};

using buildertest::closesUp;

/// The signed volume (positive when the triangles face outwards).
double volume(const TriangleMesh& mesh)
{
    double v = 0.0;
    for (const auto& t : mesh.triangles)
    {
        v +=
            glm::dot(mesh.positions[t[0]], glm::cross(mesh.positions[t[1]], mesh.positions[t[2]])) /
            6.0;
    }
    return v;
}

} // namespace

TEST(Tessellate, SphereIsClosedWithRadialNormals)
{
    const TriangleMesh m = builder::tessellate(scene::Sphere{{1, 2, 3}, 2.0}, coarse);
    EXPECT_EQ(m.positions.size(), 2u + 16u * 7u);
    EXPECT_EQ(m.triangles.size(), 2u * 16u * 7u);
    EXPECT_TRUE(m.solid);
    EXPECT_TRUE(closesUp(m));
    for (std::size_t i = 0; i < m.positions.size(); ++i)
    {
        EXPECT_NEAR(glm::length(m.positions[i] - glm::dvec3(1, 2, 3)), 2.0, 1e-12);
        EXPECT_NEAR(glm::length(m.normals[i] - (m.positions[i] - glm::dvec3(1, 2, 3)) / 2.0), 0.0,
                    1e-12);
    }
    const double exact = 4.0 / 3.0 * M_PI * 8.0;
    EXPECT_GT(volume(m), 0.8 * exact); // outward; inscribed, so a little smaller
    EXPECT_LT(volume(m), exact);
}

TEST(Tessellate, BoxHasFlatFacesAndCloses)
{
    const TriangleMesh m = builder::tessellateBox({1, 1, 1}, {-1, 0, 2});
    EXPECT_EQ(m.positions.size(), 24u);
    EXPECT_EQ(m.triangles.size(), 12u);
    EXPECT_TRUE(closesUp(m));
    EXPECT_NEAR(volume(m), 2.0 * 1.0 * 1.0, 1e-12);
    for (const auto& t : m.triangles)
    {
        const glm::dvec3 face = glm::normalize(glm::cross(m.positions[t[1]] - m.positions[t[0]],
                                                          m.positions[t[2]] - m.positions[t[0]]));
        EXPECT_NEAR(glm::length(face - m.normals[t[0]]), 0.0, 1e-12);
    }
}

TEST(Tessellate, CylinderAndConeCloseUnlessOpen)
{
    const scene::Cylinder closed{{0, 0, 0}, {0, 0, 3}, 1.0, false};
    const TriangleMesh c = builder::tessellate(closed, coarse);
    EXPECT_TRUE(c.solid);
    EXPECT_TRUE(closesUp(c));
    EXPECT_GT(volume(c), 0.9 * M_PI * 3.0);
    EXPECT_LT(volume(c), M_PI * 3.0);
    scene::Cylinder open = closed;
    open.open = true;
    const TriangleMesh o = builder::tessellate(open, coarse);
    EXPECT_FALSE(o.solid);
    EXPECT_EQ(o.triangles.size(), 2u * 16u);

    const scene::Cone cone{{0, 0, 0}, 1.0, {0, 1, 0}, 0.0, false};
    const TriangleMesh k = builder::tessellate(cone, coarse);
    EXPECT_TRUE(closesUp(k));
    EXPECT_NEAR(volume(k), M_PI / 3.0, 0.05 * M_PI / 3.0);
    // The side normal leans up by 45° for a cone as wide as it is high.
    for (std::size_t i = 0; i < k.positions.size(); ++i)
    {
        if (k.positions[i].y == 0.0 && std::abs(k.normals[i].y) < 0.99)
        {
            EXPECT_NEAR(k.normals[i].y, std::sqrt(0.5), 1e-12);
        }
    }
}

TEST(Tessellate, TorusNormalsPointAwayFromTheTubeCentre)
{
    const TriangleMesh m = builder::tessellate(scene::Torus{2.0, 0.5}, coarse);
    EXPECT_TRUE(closesUp(m));
    const double exact = 2.0 * M_PI * M_PI * 2.0 * 0.25;
    EXPECT_GT(volume(m), 0.85 * exact); // 16 × 8 chords: inscribed, so smaller
    EXPECT_LT(volume(m), exact);
    for (std::size_t i = 0; i < m.positions.size(); ++i)
    {
        const glm::dvec3 p = m.positions[i];
        const glm::dvec3 ring = 2.0 * glm::normalize(glm::dvec3(p.x, 0.0, p.z));
        EXPECT_NEAR(glm::length(m.normals[i] - (p - ring) / 0.5), 0.0, 1e-12);
    }
}

TEST(Tessellate, DiscTriangleAndDegenerates)
{
    const TriangleMesh d = builder::tessellate(scene::Disc{{0, 0, 0}, {0, 0, 1}, 2.0, 1.0}, coarse);
    EXPECT_FALSE(d.solid);
    EXPECT_EQ(d.triangles.size(), 2u * 16u);
    for (const glm::dvec3& p : d.positions)
    {
        EXPECT_GE(glm::length(p), 1.0 - 1e-12);
    }
    scene::Triangle t;
    t.points = {glm::dvec3(0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)};
    const TriangleMesh m = builder::tessellate(t, coarse);
    ASSERT_EQ(m.triangles.size(), 1u);
    EXPECT_EQ(m.normals[0], glm::dvec3(0, 0, 1));
    t.points[2] = glm::dvec3(2, 0, 0); // collinear: nothing to draw
    EXPECT_TRUE(builder::tessellate(t, coarse).triangles.empty());
    EXPECT_TRUE(builder::tessellate(scene::Plane{}, coarse).triangles.empty());
}

namespace
{

scene::MeshData quadMesh(bool smooth)
{
    scene::MeshData m;
    m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    m.normals = {{0, 0, -1}};
    scene::MeshTriangle a;
    a.vertices = {0, 1, 2};
    scene::MeshTriangle b;
    b.vertices = {0, 2, 3};
    if (smooth)
    {
        a.smooth = b.smooth = true;
        a.normals = b.normals = {0, 0, 0};
    }
    m.triangles = {a, b};
    return m;
}

} // namespace

TEST(Tessellate, FlatMeshFacesGetTheirOwnVerticesAndFaceNormals)
{
    const auto data = std::make_shared<scene::MeshData>(quadMesh(false));
    const TriangleMesh mesh = builder::tessellate(scene::Mesh{data}, coarse);
    ASSERT_EQ(mesh.triangles.size(), 2u);
    EXPECT_EQ(mesh.positions.size(), 6u); // split: each corner carries its face's normal
    for (const glm::dvec3& n : mesh.normals)
    {
        EXPECT_EQ(n, glm::dvec3(0, 0, 1)); // (p1 - p0) × (p2 - p0)
    }
    EXPECT_FALSE(mesh.solid); // no inside_vector: only a surface, as for POV-Ray's CSG
}

TEST(Tessellate, SmoothMeshFacesShareVerticesAndKeepTheGivenNormals)
{
    auto data = std::make_shared<scene::MeshData>(quadMesh(true));
    data->insideVector = glm::dvec3(0, 0, 1);
    const TriangleMesh mesh = builder::tessellate(scene::Mesh{data}, coarse);
    ASSERT_EQ(mesh.triangles.size(), 2u);
    EXPECT_EQ(mesh.positions.size(), 4u);
    EXPECT_EQ(mesh.normals[0], glm::dvec3(0, 0, -1));
    EXPECT_TRUE(mesh.solid);
}

TEST(Tessellate, MeshPartsSplitByTextureAndSkipDegenerateFaces)
{
    scene::MeshData data = quadMesh(false);
    data.textures.resize(1);
    data.triangles[1].textures = {0, 0, 0};
    scene::MeshTriangle degenerate;
    degenerate.vertices = {0, 1, 1};
    data.triangles.push_back(degenerate);
    bool perCorner = true;
    const std::vector<builder::MeshPart> parts = builder::tessellateMeshParts(data, &perCorner);
    ASSERT_EQ(parts.size(), 2u);
    EXPECT_EQ(parts[0].texture, -1);
    EXPECT_EQ(parts[0].mesh.triangles.size(), 1u); // the degenerate face is not drawn
    EXPECT_EQ(parts[1].texture, 0);
    EXPECT_EQ(parts[1].mesh.triangles.size(), 1u);
    EXPECT_FALSE(perCorner);
    data.triangles[1].textures = {0, -1, 0};
    builder::tessellateMeshParts(data, &perCorner);
    EXPECT_TRUE(perCorner);
}
