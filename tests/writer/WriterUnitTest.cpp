// SPDX-License-Identifier: MIT
// The writer's parts on their own: triangles of every primitive set, mesh2 text, numbers,
// cameras, options.
#include "writer/CameraExport.h"
#include "writer/MeshExport.h"
#include "writer/SceneExport.h"
#include "writer/SdlText.h"
#include "writer/WriteOptions.h"

#include <osgPovMaterial/MaterialLibrary>

#include <osg/Camera>
#include <osg/Geode>
#include <osg/LOD>
#include <osg/Light>
#include <osg/Geometry>
#include <osg/MatrixTransform>
#include <osg/Switch>
#include <osgDB/Options>

#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>

namespace
{

using namespace osgPov::writer;

/// Eight vertices on a circle in the xy plane, normals +z.
osg::ref_ptr<osg::Geometry> ring(osg::PrimitiveSet* set)
{
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
    for (int i = 0; i < 8; ++i)
    {
        const double a = i * osg::PI / 4.0;
        v->push_back(osg::Vec3(std::cos(a), std::sin(a), 0.0f));
    }
    g->setVertexArray(v.get());
    g->addPrimitiveSet(set);
    return g;
}

struct PrimitiveCase
{
    const char* name;
    osg::PrimitiveSet* (*make)();
    std::size_t triangles;
};

const PrimitiveCase primitiveCases[] = {
    {"Triangles",
     [] { return static_cast<osg::PrimitiveSet*>(new osg::DrawArrays(GL_TRIANGLES, 0, 6)); }, 2},
    {"Strip",
     [] { return static_cast<osg::PrimitiveSet*>(new osg::DrawArrays(GL_TRIANGLE_STRIP, 0, 8)); },
     6},
    {"Fan",
     [] { return static_cast<osg::PrimitiveSet*>(new osg::DrawArrays(GL_TRIANGLE_FAN, 0, 8)); }, 6},
    {"Quads", [] { return static_cast<osg::PrimitiveSet*>(new osg::DrawArrays(GL_QUADS, 0, 8)); },
     4},
    {"QuadStrip",
     [] { return static_cast<osg::PrimitiveSet*>(new osg::DrawArrays(GL_QUAD_STRIP, 0, 8)); }, 6},
    {"Polygon",
     [] { return static_cast<osg::PrimitiveSet*>(new osg::DrawArrays(GL_POLYGON, 0, 8)); }, 6},
    {"ArrayLengths",
     []
     {
         auto* set = new osg::DrawArrayLengths(GL_TRIANGLE_FAN, 0);
         set->push_back(4); // 2 triangles
         set->push_back(4); // 2 more, from vertex 4
         return static_cast<osg::PrimitiveSet*>(set);
     },
     4},
    {"ElementsUByte",
     []
     {
         auto* set = new osg::DrawElementsUByte(GL_TRIANGLES);
         for (unsigned char i : {0, 1, 2, 0, 2, 3})
             set->push_back(i);
         return static_cast<osg::PrimitiveSet*>(set);
     },
     2},
    {"ElementsUShort",
     []
     {
         auto* set = new osg::DrawElementsUShort(GL_TRIANGLE_STRIP);
         for (unsigned short i : {0, 1, 2, 3, 4})
             set->push_back(i);
         return static_cast<osg::PrimitiveSet*>(set);
     },
     3},
    {"ElementsUInt",
     []
     {
         auto* set = new osg::DrawElementsUInt(GL_QUADS);
         for (unsigned i : {0u, 1u, 2u, 3u, 4u, 5u, 6u, 7u})
             set->push_back(i);
         return static_cast<osg::PrimitiveSet*>(set);
     },
     4},
};

void PrintTo(const PrimitiveCase& c, std::ostream* os)
{
    *os << c.name;
}

class EveryPrimitiveSet : public testing::TestWithParam<PrimitiveCase>
{
};

TEST_P(EveryPrimitiveSet, GivesItsTrianglesAndAMesh2OfThem)
{
    const PrimitiveCase& c = GetParam();
    osg::ref_ptr<osg::Geometry> g = ring(c.make());
    const GeometryTriangles t = triangulate(*g);
    EXPECT_EQ(t.triangles.size(), c.triangles);
    EXPECT_TRUE(t.skippedModes.empty());
    const std::string text = mesh2Text(*g, t, nullptr);
    EXPECT_NE(text.find("face_indices { " + std::to_string(c.triangles) + ","), std::string::npos)
        << text;
    // No normals, colours or uv vectors that the geometry does not have.
    EXPECT_EQ(text.find("normal_vectors"), std::string::npos);
    EXPECT_EQ(text.find("uv_vectors"), std::string::npos);
    EXPECT_EQ(text.find("texture_list"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Writer, EveryPrimitiveSet, testing::ValuesIn(primitiveCases),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(WriterMesh, PointsAndLinesAreSkippedAndNamed)
{
    osg::ref_ptr<osg::Geometry> g = ring(new osg::DrawArrays(GL_LINES, 0, 8));
    g->addPrimitiveSet(new osg::DrawArrays(GL_POINTS, 0, 8));
    g->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, 3));
    const GeometryTriangles t = triangulate(*g);
    EXPECT_EQ(t.triangles.size(), 1u);
    ASSERT_EQ(t.skippedModes.size(), 2u);
    EXPECT_EQ(t.skippedModes[0], "lines");
    EXPECT_EQ(t.skippedModes[1], "points");
}

TEST(WriterMesh, IndicesPastTheArrayAndDegenerateTrianglesAreLeftOut)
{
    auto* set = new osg::DrawElementsUInt(GL_TRIANGLES);
    for (unsigned i : {0u, 1u, 2u, 0u, 1u, 99u, 3u, 3u, 4u})
    {
        set->push_back(i);
    }
    osg::ref_ptr<osg::Geometry> g = ring(set);
    const GeometryTriangles t = triangulate(*g);
    EXPECT_EQ(t.triangles.size(), 1u);
    EXPECT_EQ(t.outOfRange, 1u);
    EXPECT_EQ(t.degenerate, 1u);
}

TEST(WriterMesh, TrianglesWithANanCornerAreLeftOutAndCounted)
{
    osg::ref_ptr<osg::Geometry> g = ring(new osg::DrawArrays(GL_TRIANGLES, 0, 6));
    (*static_cast<osg::Vec3Array*>(g->getVertexArray()))[4].x() = std::nanf("");
    const GeometryTriangles t = triangulate(*g);
    EXPECT_EQ(t.triangles.size(), 1u);
    EXPECT_EQ(t.nonFinite, 1u);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(g.get());
    const SceneText text = exportScene(*geode, WriteOptions{}, {});
    EXPECT_EQ(text.main.find("nan"), std::string::npos);
    ASSERT_FALSE(text.warnings.empty());
    EXPECT_NE(text.warnings.front().find("NaN"), std::string::npos);
}

TEST(WriterMesh, NormalsAndUvsOnlyWhereThereAreOnePerVertex)
{
    osg::ref_ptr<osg::Geometry> g = ring(new osg::DrawArrays(GL_TRIANGLES, 0, 3));
    osg::ref_ptr<osg::Vec3Array> overall = new osg::Vec3Array(1);
    (*overall)[0].set(0.0f, 0.0f, 1.0f);
    g->setNormalArray(overall.get(), osg::Array::BIND_OVERALL);
    EXPECT_EQ(mesh2Text(*g, triangulate(*g), nullptr).find("normal_vectors"), std::string::npos);

    osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array(8);
    for (osg::Vec3& n : *normals)
    {
        n.set(0.0f, 0.0f, 2.0f); // not unit: written unit
    }
    g->setNormalArray(normals.get(), osg::Array::BIND_PER_VERTEX);
    osg::ref_ptr<osg::Vec2Array> uv = new osg::Vec2Array(8);
    (*uv)[1].set(0.25f, 0.5f);
    g->setTexCoordArray(0, uv.get());
    const std::string text = mesh2Text(*g, triangulate(*g), nullptr);
    // Only the three vertices the triangle uses.
    EXPECT_NE(text.find("normal_vectors { 3,"), std::string::npos) << text;
    EXPECT_NE(text.find("<0, 0, 1>"), std::string::npos) << text;
    EXPECT_NE(text.find("uv_vectors { 3,"), std::string::npos) << text;
    EXPECT_NE(text.find("<0.25, 0.5>"), std::string::npos) << text;
}

// The node kit's ray-cast sphere is written as the sphere it draws, not as its box.
TEST(WriterMesh, ARayCastSphereIsWrittenAsASphere)
{
    osg::ref_ptr<osg::Geometry> g = ring(new osg::DrawArrays(GL_TRIANGLES, 0, 6));
    EXPECT_EQ(impostorSphereText(*g), "");
    osg::ref_ptr<osg::Vec4Array> spheres = new osg::Vec4Array(8);
    for (osg::Vec4& s : *spheres)
    {
        s.set(1.0f, -2.0f, 0.25f, 0.5f);
    }
    g->setVertexAttribArray(osgPovMaterial::MaterialLibrary::sphereAttribute, spheres.get(),
                            osg::Array::BIND_PER_VERTEX);
    EXPECT_EQ(impostorSphereText(*g), "sphere { <1, -2, 0.25>, 0.5 }");
    (*spheres)[3].w() = 0.75f; // two spheres in one geometry: no sphere of the node kit's
    EXPECT_EQ(impostorSphereText(*g), "");
}

TEST(WriterText, NumbersReadBackToTheSameValue)
{
    for (double v : {0.1, 1.0 / 3.0, 1e-300, -2.5e17, 123456789.125})
    {
        EXPECT_EQ(std::strtod(number(v).c_str(), nullptr), v) << number(v);
    }
    // Values that came from floats are spelt as the float was written.
    EXPECT_EQ(number(static_cast<double>(0.9f)), "0.9");
    EXPECT_EQ(matrix(osg::Matrixd::translate(1, 2, 3)),
              "matrix <1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 2, 3>");
}

/// The numbers of `keyword <a, b, c>` in a camera's text.
osg::Vec3d vectorAfter(const std::string& text, const std::string& keyword)
{
    std::smatch m;
    const std::regex re(keyword + " <([^,]+), ([^,]+), ([^>]+)>");
    EXPECT_TRUE(std::regex_search(text, m, re)) << keyword << " in " << text;
    return m.size() == 4 ? osg::Vec3d(std::stod(m[1]), std::stod(m[2]), std::stod(m[3]))
                         : osg::Vec3d();
}

TEST(WriterCamera, ALookAtBecomesTheSameRaysInPovRaysWorld)
{
    const osg::Vec3d eye(1, -10, 2), centre(0, 0, 1);
    const osg::Matrixd view = osg::Matrixd::lookAt(eye, centre, osg::Vec3d(0, 0, 1));
    const osg::Matrixd projection = osg::Matrixd::perspective(40.0, 2.0, 0.5, 100.0);
    const osg::Matrixd zUp(1, 0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 1);
    bool offCentre = true;
    const std::string text = cameraText(view, projection, zUp, offCentre);
    EXPECT_FALSE(offCentre);
    EXPECT_NE(text.find("perspective"), std::string::npos);
    const osg::Vec3d location = vectorAfter(text, "location");
    EXPECT_NEAR((location - osg::Vec3d(1, 2, -10)).length(), 0.0, 1e-9); // (x, z, y)
    const osg::Vec3d direction = vectorAfter(text, "direction");
    const osg::Vec3d right = vectorAfter(text, "right");
    const osg::Vec3d up = vectorAfter(text, "up");
    // Through the image's centre the ray meets the look-at point; the image is 40° high and
    // twice as wide.
    osg::Vec3d toCentre = osg::Vec3d(0, 1, 0) - location;
    osg::Vec3d d = direction;
    toCentre.normalize();
    d.normalize();
    EXPECT_NEAR((d - toCentre).length(), 0.0, 1e-9);
    EXPECT_NEAR(up.length() / direction.length(), 2.0 * std::tan(osg::DegreesToRadians(20.0)),
                1e-9);
    EXPECT_NEAR(right.length() / up.length(), 2.0, 1e-9);
    // Up points to +y (OSG's z), right to +x.
    EXPECT_GT(up.y(), 0.0);
    EXPECT_GT(right.x(), 0.0);
}

TEST(WriterOptions, BadValuesAreErrorsAndOthersBelongToTheReader)
{
    osg::ref_ptr<osgDB::Options> o =
        new osgDB::Options("camera=1,2 image_width=x split library_path=/tmp copy_images");
    const WriteOptions w = parseWriteOptions(o.get());
    ASSERT_EQ(w.errors.size(), 2u);
    EXPECT_NE(w.errors[0].find("camera="), std::string::npos);
    EXPECT_NE(w.errors[1].find("image_width="), std::string::npos);
    EXPECT_TRUE(w.split);
    EXPECT_TRUE(w.copyImages);
    EXPECT_FALSE(w.viewOnly);
    // POV-Ray's INI spelling works too.
    osg::ref_ptr<osgDB::Options> ini = new osgDB::Options("Camera=0,-5,1,0,0,0,0,0,1,40");
    const WriteOptions c = parseWriteOptions(ini.get());
    ASSERT_TRUE(c.camera);
    EXPECT_EQ(c.camera->size(), 10u);
    EXPECT_TRUE(c.errors.empty());
}

TEST(WriterScene, SharedGeometryIsDeclaredOnceAndSwitchesWriteTheirActiveChildren)
{
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(ring(new osg::DrawArrays(GL_TRIANGLES, 0, 3)));
    osg::ref_ptr<osg::Group> root = new osg::Group;
    for (int i = 0; i < 3; ++i)
    {
        osg::ref_ptr<osg::MatrixTransform> t =
            new osg::MatrixTransform(osg::Matrixd::translate(i * 3.0, 0.0, 0.0));
        t->addChild(geode.get());
        root->addChild(t.get());
    }
    osg::ref_ptr<osg::Switch> sw = new osg::Switch;
    sw->addChild(geode.get(), false);
    osg::ref_ptr<osg::MatrixTransform> shown =
        new osg::MatrixTransform(osg::Matrixd::translate(0.0, 7.0, 0.0));
    shown->addChild(geode.get());
    sw->addChild(shown.get(), true);
    root->addChild(sw.get());
    const SceneText text = exportScene(*root, WriteOptions{}, {});
    auto count = [&](const std::string& what)
    {
        std::size_t n = 0;
        for (std::size_t at = text.main.find(what); at != std::string::npos;
             at = text.main.find(what, at + 1))
        {
            ++n;
        }
        return n;
    };
    EXPECT_EQ(count("mesh2 {"), 1u);
    EXPECT_EQ(count("object { OsgPov_Mesh1"), 4u); // three transforms and the switch's one
    // The switch's shown child: y = 7 in OSG is z = 7 in POV-Ray's world.
    EXPECT_NE(text.main.find("matrix <1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 7>"), std::string::npos)
        << text.main;
    EXPECT_NE(text.main.find("#version 3.7;"), std::string::npos);
    EXPECT_NE(text.main.find("assumed_gamma 1"), std::string::npos);
}

TEST(WriterScene, LodsWriteTheirNearestChildAndTheGraphsOwnCameraAndStateLightsAreUsed)
{
    osg::ref_ptr<osg::LOD> lod = new osg::LOD;
    osg::ref_ptr<osg::Geode> far = new osg::Geode;
    far->addDrawable(ring(new osg::DrawArrays(GL_TRIANGLES, 0, 3)));
    osg::ref_ptr<osg::Geode> near = new osg::Geode;
    near->addDrawable(ring(new osg::DrawArrays(GL_TRIANGLE_FAN, 0, 8)));
    lod->addChild(far.get(), 50.0f, 1000.0f);
    lod->addChild(near.get(), 0.0f, 50.0f);
    osg::ref_ptr<osg::Camera> camera = new osg::Camera;
    camera->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
    camera->setRenderOrder(osg::Camera::NESTED_RENDER);
    camera->setViewMatrixAsLookAt(osg::Vec3d(2, -20, 3), osg::Vec3d(), osg::Vec3d(0, 0, 1));
    camera->setProjectionMatrixAsPerspective(45.0, 1.5, 1.0, 100.0);
    camera->addChild(lod.get());
    osg::ref_ptr<osg::Light> sun = new osg::Light;
    sun->setPosition(osg::Vec4(0.0f, 0.0f, 1.0f, 0.0f));
    camera->getOrCreateStateSet()->setAttributeAndModes(sun.get());
    const SceneText text = exportScene(*camera, WriteOptions{}, {});
    EXPECT_NE(text.main.find("face_indices { 6,"), std::string::npos) << "the fan of 8";
    EXPECT_EQ(text.main.find("face_indices { 1,"), std::string::npos) << "not the far child";
    // The camera's eye in POV-Ray's coordinates, (x, z, y).
    EXPECT_NE(text.main.find("location <2, 3, -20>"), std::string::npos) << text.main;
    // The state's light is parallel, from +z in OSG: +y in POV-Ray.
    EXPECT_NE(text.main.find("parallel point_at"), std::string::npos) << text.main;
    EXPECT_EQ(text.main.find("head light"), std::string::npos);
}

} // namespace
