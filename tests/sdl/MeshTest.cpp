// SPDX-License-Identifier: MIT
// mesh {} and mesh2 {} (geometry #4): what is read, and POV-Ray 3.7's errors for what it
// refuses (each checked with povray 3.7.0.10); also the geometry queries on a mesh.
#include "TestScene.h"

#include <gtest/gtest.h>

using namespace osgPov;
using sdltest::TestScene;

namespace
{

const scene::MeshData& meshOf(const TestScene& t, std::size_t i = 0)
{
    const auto* mesh = std::get_if<scene::Mesh>(&t.object(i).shape);
    EXPECT_NE(mesh, nullptr);
    static const scene::MeshData none;
    return mesh && mesh->data ? *mesh->data : none;
}

const std::string triangle3 = "vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> }\n";

} // namespace

TEST(Mesh, ReadsTrianglesSmoothTrianglesAndInsideVector)
{
    TestScene t("mesh { triangle { <0,0,0>, <1,0,0>, <0,1,0> }\n"
                "  smooth_triangle { <0,0,0>, <0,0.2,-1>, <1,0,0>, -z, <0,-1,0>, <0,0,-2> }\n"
                "  inside_vector y pigment { rgb 1 } translate x }");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const scene::MeshData& m = meshOf(t);
    ASSERT_EQ(m.triangles.size(), 2u);
    EXPECT_EQ(m.vertices.size(), 6u);
    EXPECT_FALSE(m.triangles[0].smooth);
    EXPECT_TRUE(m.triangles[1].smooth);
    EXPECT_EQ(m.normals[m.triangles[1].normals[2]], glm::dvec3(0, 0, -1)); // made unit length
    EXPECT_EQ(m.vertices[m.triangles[1].vertices[2]], glm::dvec3(0, -1, 0));
    ASSERT_TRUE(m.insideVector.has_value());
    EXPECT_EQ(*m.insideVector, glm::dvec3(0, 1, 0));
    EXPECT_FALSE(m.mesh2);
    EXPECT_TRUE(t.object(0).textured);
    EXPECT_FALSE(t.object(0).transform.isIdentity());
    EXPECT_STREQ(scene::shapeKeyword(t.object(0).shape), "mesh");
    EXPECT_TRUE(t.scene->unrendered.empty());
}

TEST(Mesh, FacesWithThreeEqualNormalsAreFlat)
{
    // As POV-Ray draws them (checked with povray), the normals compared once made unit length.
    TestScene t("mesh { smooth_triangle { 0, y, x, y, z, 2*y }\n"
                "       smooth_triangle { 0, y, x, y, z, <0, 1, 0.001> } }\n"
                "mesh2 { vertex_vectors { 3, 0, x, z } normal_vectors { 2, y, 3*y }\n"
                "        face_indices { 1, <0, 1, 2> } normal_indices { 1, <0, 1, 0> } }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    EXPECT_FALSE(meshOf(t, 0).triangles[0].smooth);
    EXPECT_TRUE(meshOf(t, 0).triangles[1].smooth);
    EXPECT_FALSE(meshOf(t, 1).triangles[0].smooth);
}

TEST(Mesh, TriangleTexturesAreDeclaredOnesSharedByEqualTextures)
{
    TestScene t("#declare R = texture { pigment { rgb x } }\n"
                "#declare G = texture { pigment { rgb y } }\n"
                "mesh { triangle { <0,0,0>, <1,0,0>, <0,1,0> texture { R } }\n"
                "  triangle { <0,0,0>, <1,0,0>, <0,-1,0> uv_vectors <0,0>, <1,0>, <0,1> }\n"
                "  triangle { <0,0,1>, <1,0,1>, <0,1,1> texture { G } }\n"
                "  triangle { <0,0,2>, <1,0,2>, <0,1,2> texture { R } } }");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const scene::MeshData& m = meshOf(t);
    ASSERT_EQ(m.textures.size(), 2u);
    EXPECT_EQ(m.triangles[0].textures[0], 0);
    EXPECT_EQ(m.triangles[1].textures[0], -1);
    EXPECT_TRUE(m.triangles[1].hasUv);
    EXPECT_EQ(m.uvs[m.triangles[1].uvs[2]], glm::dvec2(0, 1));
    EXPECT_EQ(m.triangles[2].textures[0], 1);
    EXPECT_EQ(m.triangles[3].textures[0], 0);
    EXPECT_EQ(m.textures[1].pigment.color.rgb, glm::dvec3(0, 1, 0));
}

TEST(Mesh, TriangleTextureMustBeAnIdentifier)
{
    // POV-Ray: "Expected 'texture identifier', pigment found instead".
    TestScene t("mesh { triangle { <0,0,0>, <1,0,0>, <0,1,0> texture { pigment { rgb 1 } } } }");
    EXPECT_FALSE(t.scene);
    EXPECT_EQ(t.firstError(),
              "test.pov:1:55: error: texture identifier expected in a mesh triangle, found "
              "'pigment'");
}

TEST(Mesh, DropsDegenerateTrianglesAndRefusesAnEmptyMesh)
{
    TestScene t("mesh { triangle { <0,0,0>, <1,0,0>, <2,0,0> }\n"
                "  triangle { <0,0,0>, <1,0,0>, <0,1,0> } }");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    EXPECT_EQ(meshOf(t).triangles.size(), 1u);
    EXPECT_NE(t.diagnostics().find("warning: mesh: 1 degenerate triangle dropped"),
              std::string::npos);
    // POV-Ray: "No triangles in triangle mesh." for both.
    TestScene empty("mesh { }");
    EXPECT_EQ(empty.firstError(), "test.pov:1:6: error: mesh has no triangles");
    TestScene allDegenerate("mesh { triangle { <0,0,0>, <1,0,0>, <2,0,0> } }");
    EXPECT_EQ(allDegenerate.firstError(), "test.pov:1:6: error: mesh has no triangles");
}

TEST(Mesh, ModifiersComeAfterTheTriangles)
{
    // POV-Ray: "No matching } in 'mesh', triangle found instead".
    TestScene t("mesh { triangle { <0,0,0>, <1,0,0>, <0,1,0> } pigment { rgb 1 }\n"
                "  triangle { <0,0,0>, <1,0,0>, <0,-1,0> } }");
    EXPECT_FALSE(t.scene);
    EXPECT_NE(t.firstError().find("test.pov:2:3: error:"), std::string::npos) << t.firstError();
}

TEST(Mesh, HierarchyIsAcceptedAndIgnored)
{
    TestScene t("mesh { triangle { <0,0,0>, <1,0,0>, <0,1,0> } hierarchy off }");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    EXPECT_EQ(t.object(0).unrendered, nullptr);
}

TEST(Mesh2, ReadsEveryBlock)
{
    TestScene t(
        "mesh2 { vertex_vectors { 4, <0,0,0>, <1,0,0>, <0,1,0>, <1,1,0> }\n"
        "  normal_vectors { 2, <0,0,-2>, <0,0,1> }\n"
        "  uv_vectors { 2, <0,0>, <1,1> }\n"
        "  texture_list { 2, texture { pigment { rgb x } } texture { pigment { rgb y } } }\n"
        "  face_indices { 2, <0,1,2>, 1, <1,3,2>, 0, 1, 1 }\n"
        "  normal_indices { 2, <0,0,0>, <1,1,0> }\n"
        "  uv_indices { 2, <0,1,0>, <1,1,1> }\n"
        "  inside_vector z pigment { rgb 1 } }");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const scene::MeshData& m = meshOf(t);
    EXPECT_TRUE(m.mesh2);
    EXPECT_STREQ(scene::shapeKeyword(t.object(0).shape), "mesh2");
    ASSERT_EQ(m.triangles.size(), 2u);
    EXPECT_EQ(m.vertices[3], glm::dvec3(1, 1, 0));
    EXPECT_EQ(m.normals[0], glm::dvec3(0, 0, -1));
    EXPECT_EQ(m.uvs[1], glm::dvec2(1, 1));
    EXPECT_EQ(m.textures.size(), 2u);
    EXPECT_EQ(m.triangles[0].vertices, (std::array<std::uint32_t, 3>{0, 1, 2}));
    EXPECT_EQ(m.triangles[0].textures, (std::array<std::int32_t, 3>{1, 1, 1}));
    EXPECT_EQ(m.triangles[1].textures, (std::array<std::int32_t, 3>{0, 1, 1}));
    EXPECT_TRUE(m.triangles[1].smooth);
    EXPECT_EQ(m.triangles[1].normals, (std::array<std::uint32_t, 3>{1, 1, 0}));
    EXPECT_EQ(m.triangles[1].uvs, (std::array<std::uint32_t, 3>{1, 1, 1}));
    EXPECT_TRUE(m.insideVector.has_value());
}

TEST(Mesh2, ExpressionsCommasOptionalAndTruncatedIndices)
{
    // The fast path gives way to the expression parser wherever a token is not a plain number.
    TestScene t("#declare A = <1,0,0>;\n"
                "mesh2 { vertex_vectors { 1+2, <0,0,0> A <0,1,0>*2 } normal_vectors { 3, 0,"
                " <0,0,1>, -<0,0,1> }\n"
                "  face_indices { 1 <0,1,1.7+0.3> } }");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const scene::MeshData& m = meshOf(t);
    ASSERT_EQ(m.vertices.size(), 3u);
    EXPECT_EQ(m.vertices[1], glm::dvec3(1, 0, 0));
    EXPECT_EQ(m.vertices[2], glm::dvec3(0, 2, 0));
    EXPECT_EQ(m.normals[2], glm::dvec3(0, 0, -1));
    EXPECT_EQ(m.triangles[0].vertices[2], 2u);
    // Normals as many as vertices: the face indices choose them.
    EXPECT_TRUE(m.triangles[0].smooth);
    TestScene truncated("mesh2 { " + triangle3 + "face_indices { 1, <0.9, 1.2, 2.99> } }");
    ASSERT_TRUE(truncated.scene) << truncated.diagnostics();
    EXPECT_EQ(meshOf(truncated).triangles[0].vertices, (std::array<std::uint32_t, 3>{0, 1, 2}));
}

TEST(Mesh2, FastPathKeepsNegativeNumbersAndLeavesOperatorsToTheParser)
{
    TestScene t("mesh2 { vertex_vectors { 3, <-1,-2.5,3e-1>, <1,0,0> + <0,0,1>, <0,1,0>.y }\n"
                "  face_indices { 1, <0,1,2> } }");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const scene::MeshData& m = meshOf(t);
    EXPECT_EQ(m.vertices[0], glm::dvec3(-1, -2.5, 0.3));
    EXPECT_EQ(m.vertices[1], glm::dvec3(1, 0, 1));
    EXPECT_EQ(m.vertices[2], glm::dvec3(1, 1, 1));
}

TEST(Mesh2, ErrorsAsPovRayGivesThem)
{
    struct Case
    {
        std::string body;
        std::string error;
    };
    const Case cases[] = {
        // "Vertex vectors not found in mesh2"
        {"face_indices { 1, <0,1,2> } }",
         "test.pov:1:9: error: vertex_vectors expected first in mesh2, found 'face_indices'"},
        // "Mesh face index out of range."
        {triangle3 + "face_indices { 1, <0,1,3> } }",
         "test.pov:2:19: error: mesh2 face index out of range: 3 (there are 3)"},
        {triangle3 + "face_indices { 1, <0,1,-1> } }",
         "test.pov:2:19: error: mesh2 face index out of range: -1 (there are 3)"},
        // "No matching } in 'vertex_vectors', < found instead"
        {"vertex_vectors { 2, <0,0,0>,<1,0,0>,<0,1,0> } face_indices { 1, <0,1,2> } }",
         "test.pov:1:45: error: '}' expected to close 'vertex_vectors {' after its 2 entries, "
         "found '<'"},
        // "Texture index out of range in mesh2."
        {triangle3 + "face_indices { 1, <0,1,2>, 0 } }",
         "test.pov:2:28: error: mesh2 texture index out of range: 0 (there are 0)"},
        // "Mesh normal index out of range."
        {triangle3 + "normal_vectors { 1, z } face_indices { 1, <0,1,2> }"
                     " normal_indices { 1, <0,0,1> } }",
         "test.pov:2:73: error: mesh2 normal index out of range: 1 (there are 1)"},
        // "Missing normal_indicies section in mesh2."
        {triangle3 + "normal_vectors { 2, z, z } face_indices { 1, <0,1,2> } }",
         "test.pov:2:28: error: normal_indices missing in mesh2 (needed when normal_vectors and "
         "vertex_vectors differ in number)"},
        // "No triangles in triangle mesh."
        {triangle3 + "face_indices { 0 } }", "test.pov:2:1: error: mesh2 has no triangles"},
        // "No matching } in 'mesh2', inside_vector found instead"
        {triangle3 + "face_indices { 1, <0,1,2> } pigment { rgb 1 } inside_vector z }",
         "test.pov:2:47: error: unexpected 'inside_vector' in object"},
    };
    for (const Case& c : cases)
    {
        TestScene t("mesh2 { " + c.body);
        EXPECT_FALSE(t.scene) << c.body;
        EXPECT_EQ(t.firstError(), c.error) << c.body;
    }
}

TEST(Mesh2, KeepsDegenerateFacesWithAWarning)
{
    TestScene t("mesh2 { " + triangle3 + "face_indices { 2, <0,1,2>, <0,1,1> } }");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    EXPECT_EQ(meshOf(t).triangles.size(), 2u);
    EXPECT_NE(t.diagnostics().find("warning: mesh2: 1 degenerate triangle (not drawn)"),
              std::string::npos);
}

TEST(Mesh2, DeclaredCopiesShareTheirData)
{
    TestScene t("#declare M = mesh2 { " + triangle3 +
                "face_indices { 1, <0,1,2> } }\n"
                "object { M } object { M translate x }");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    ASSERT_EQ(t.scene->objects.size(), 2u);
    EXPECT_EQ(std::get<scene::Mesh>(t.object(0).shape).data,
              std::get<scene::Mesh>(t.object(1).shape).data);
}

TEST(Mesh, GeometryQueries)
{
    // POV-Ray 3.7.0.10 printed these: a rotated mesh is bounded by its box moved as a box; a
    // mesh without inside_vector is no solid for inside(); with one, crossings are counted.
    TestScene t("#declare M = mesh { triangle { <0,0,0>, <1,0,0>, <0,1,0> } rotate 45*z }\n"
                "#debug concat(vstr(3, min_extent(M), \",\", 0, 6), \" \","
                " vstr(3, max_extent(M), \",\", 0, 6), \"\\n\")\n"
                "#debug concat(vstr(3, trace(M, <0.1,0.1,-5>, z), \",\", 0, 3), \"\\n\")\n"
                "#declare S = mesh { triangle { <-1,-1,-1>, <1,-1,-1>, <0,1,-1> }\n"
                "  triangle { <-1,-1,1>, <1,-1,1>, <0,1,1> } inside_vector z }\n"
                "#debug concat(str(inside(S, <0,0,0>), 0, 0), \" \", str(inside(S, <0,0,2>), 0,"
                " 0), \"\\n\")\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const std::vector<std::string> debug = t.debug();
    ASSERT_EQ(debug.size(), 3u) << t.diagnostics();
    EXPECT_EQ(debug[0], "-0.707107,0.000000,0.000000 0.707107,1.414214,0.000000");
    EXPECT_EQ(debug[1], "0.100,0.100,0.000");
    EXPECT_EQ(debug[2], "1 0");
    TestScene patch("#declare M = mesh { triangle { <0,0,0>, <1,0,0>, <0,1,0> } }\n"
                    "#declare I = inside(M, <0,0,0>);");
    EXPECT_FALSE(patch.scene);
}

TEST(Mesh2, SampleSceneLayout)
{
    // As objects/mesh2.pov writes it: counts without a comma, a trailing comma, vectors of
    // expressions, uv indices (moved here from the generic tests when mesh2 became typed).
    TestScene t("mesh2{\n"
                "  vertex_vectors{\n"
                "    14\n"
                "    <-1, -1, -1>, < 1, -1, -1>,\n"
                "    <-1,  1, -1>, < 1,  1, -1>,\n"
                "    <-1, -1,  1>, < 1, -1,  1>,\n"
                "    <-1,  1,  1>, < 1,  1,  1>,\n"
                "    -1.5*x, 1.5*x,\n"
                "    -1.5*y, 1.5*y,\n"
                "    -1.5*z, 1.5*z,\n"
                "  }\n"
                "  uv_vectors{\n"
                "    3\n"
                "    <0.0, 0.0>,\n"
                "    < 1.0,  1.0>, < 1.0, -1.0>\n"
                "  }\n"
                "  face_indices { 2, <0, 1, 2>, <1, 3, 2> }\n"
                "  uv_indices { 2, <0, 1, 2>, <0, 2, 1> }\n"
                "  pigment { color rgb <1, 0.8, 0.6> }\n"
                "}\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    const scene::MeshData& m = meshOf(t);
    ASSERT_EQ(m.vertices.size(), 14u);
    EXPECT_EQ(m.vertices[13], glm::dvec3(0, 0, 1.5));
    EXPECT_EQ(m.vertices[8], glm::dvec3(-1.5, 0, 0));
    ASSERT_EQ(m.uvs.size(), 3u);
    EXPECT_EQ(m.uvs[2], glm::dvec2(1, -1));
    EXPECT_EQ(m.triangles[1].uvs, (std::array<std::uint32_t, 3>{0, 2, 1}));
    EXPECT_DOUBLE_EQ(t.object(0).texture.pigment.color.rgb.g, 0.8);
}

TEST(Mesh, DeclaredMeshIsCopiedAndMovedFurther)
{
    // povray: mesh { M translate x } of a mesh declared with translate z bounds <1, 0, 1> to
    // <2, 1, 1>; "No matching } in 'mesh', triangle found" when triangles follow the name.
    TestScene t("#declare M = mesh { triangle { <0,0,0>, <1,0,0>, <0,1,0> } translate z }\n"
                "#declare N = mesh { M translate x }\n"
                "#declare Lo = min_extent(N);\n#declare Hi = max_extent(N);\n"
                "sphere { Lo, 1 } sphere { Hi, 1 } object { N }\n");
    ASSERT_TRUE(t.scene) << t.diagnostics();
    EXPECT_EQ(std::get<scene::Sphere>(t.object(0).shape).center, glm::dvec3(1, 0, 1));
    EXPECT_EQ(std::get<scene::Sphere>(t.object(1).shape).center, glm::dvec3(2, 1, 1));
    EXPECT_EQ(meshOf(t, 2).triangles.size(), 1u);
    TestScene more("#declare M = mesh { triangle { <0,0,0>, <1,0,0>, <0,1,0> } }\n"
                   "mesh { M triangle { <5,5,5>, <6,5,5>, <5,6,5> } }");
    EXPECT_FALSE(more.scene);
    TestScene notMesh("#declare S = sphere { 0, 1 }\nmesh { S }");
    EXPECT_EQ(notMesh.firstError(),
              "test.pov:2:8: error: a mesh identifier expected after 'mesh {', found a sphere");
}
