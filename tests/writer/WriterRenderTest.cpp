// SPDX-License-Identifier: MIT
// The writer against POV-Ray: scenes read and written again render as they were written, and
// stock OSG graphs of every primitive-set kind render in POV-Ray as osgPov draws them.
#include "ImageFiles.h"
#include "ImageMetrics.h"
#include "OffscreenRenderer.h"
#include "Process.h"

#include <osgPovMaterial/MaterialParams>
#include <osgPovMaterial/ParamsRecord>

#include <osg/Camera>
#include <osg/ClearNode>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/LightSource>
#include <osg/Material>
#include <osg/MatrixTransform>
#include <osg/Texture2D>
#include <osgDB/ReadFile>
#include <osgDB/Registry>
#include <osgDB/WriteFile>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace
{

using namespace osgPov;
namespace fs = std::filesystem;

constexpr int width = 160;
constexpr int height = 120;

std::string outDir(const std::string& name)
{
    const std::string dir = std::string(OSGPOV_BINARY_DIR) + "/tests/writer/" + name;
    fs::create_directories(dir);
    return dir;
}

/// POV-Ray renders `scene` into `image` as the image tests do: one ray per pixel centre.
bool povray(const std::string& scene, const std::string& image, const std::string& library)
{
    const compare::ProcessResult r = compare::runProcess(
        {"povray", "+I" + scene, "+O" + image, "+W" + std::to_string(width),
         "+H" + std::to_string(height), "-D", "-A", "+FN8", "-P", "+L" + library},
        image + ".log", 120.0, fs::path(image).parent_path().string());
    return r.exitCode == 0;
}

std::string textOf(const std::string& path)
{
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

double psnrBetween(const std::string& a, const std::string& b)
{
    const auto x = compare::readRgbImage(a);
    const auto y = compare::readRgbImage(b);
    EXPECT_TRUE(x && y) << a << " or " << b << " unreadable";
    return x && y ? compare::compareImages(*x, *y).psnr : 0.0;
}

struct RoundTrip
{
    const char* scene; ///< under tests/image/
    double minPsnr;    ///< measured − 1.5 dB, at most 60 (identical images give 100)
};

// Measured with this test; the scenes the writer cannot say exactly are in docs/writer.md.
const RoundTrip roundTrips[] = {
    {"scenes/lit.pov", 48.0},
    {"scenes/ambient.pov", 52.8},
    {"scenes/camera.pov", 54.4},
    {"scenes/csg_lit.pov", 40.3},
    {"scenes/crackle_lit.pov", 56.6},
    {"scenes/height_field_lit.pov", 53.9},
    {"shapes/sphere.pov", 38.3},
    {"shapes/torus.pov", 33.6},
    {"shapes/plane.pov", 60.0},
    {"shapes/mesh2.pov", 60.0},
    {"shapes/text.pov", 60.0},
    {"shapes/difference.pov", 31.3},
    {"patterns/bricks.pov", 45.1},
    {"patterns/gradient.pov", 26.4},
    {"patterns/noise.pov", 35.8},
    {"patterns/pigment_map.pov", 41.2},
    {"patterns/spirals.pov", 48.0},
    {"patterns/fractals.pov", 43.7},
    {"patterns/ripples.pov", 60.0},
    {"patterns/uv_mapping.pov", 40.0},
    {"patterns/slope.pov", 45.6},
    {"patterns/sky.pov", 48.5},
    {"patterns/texture_checker.pov", 43.1},
    {"normals/bumps.pov", 43.2},
    {"normals/back_side.pov", 44.8},
    {"normals/slope_map.pov", 60.0},
    {"normals/waves_count.pov", 60.0},
    {"fog/constant.pov", 49.7},
    {"fog/ground.pov", 60.0},
    {"reflection/floor.pov", 46.3},
    {"reflection/fresnel.pov", 55.2},
    {"shadows/area.pov", 48.7},
    {"shadows/spot.pov", 49.7},
    {"shadows/cylinder.pov", 58.5},
    {"shadows/parallel.pov", 47.4},
    {"shadows/tiny.pov", 32.6},
    {"shadows/huge.pov", 46.2},
    {"transparency/layers.pov", 45.8},
    {"transparency/layered_plane.pov", 51.4},
    {"transparency/refraction.pov", 43.3},
    {"stability/finish.pov", 46.0},
    {"shapes/box.pov", 60.0},
    {"shapes/cylinder.pov", 60.0},
    {"shapes/union.pov", 60.0},
    {"shapes/quadric.pov", 60.0},
    {"shapes/lathe.pov", 33.6},
    {"shapes/isosurface.pov", 35.3},
    {"fog/turbulence.pov", 60.0},
    {"patterns/sky_layers.pov", 44.1},
    {"patterns/sky_layers_legacy.pov", 47.5},
    {"patterns/sky_legacy.pov", 60.0},
    {"patterns/long_map.pov", 38.4},
    {"patterns/turbulence.pov", 35.7},
    {"patterns/csg.pov", 42.0},
    {"patterns/shapes.pov", 47.6},
    {"normals/slopes.pov", 41.4},
    {"transparency/conserve_energy.pov", 43.8},
    {"transparency/see_through.pov", 39.1},
    {"shadows/two_lights.pov", 49.2},
    {"shadows/point.pov", 47.2},
    {"shadows/transparent.pov", 48.0},
    {"shadows/far_light.pov", 46.3},
    {"shadows/inside.pov", 47.9},
    {"reflection/bumped.pov", 42.9},
    {"reflection/curved.pov", 39.2},
    {"scenes/superellipsoid_lit.pov", 51.3},
    {"scenes/isosurface_lit.pov", 47.8},
    {"stability/patterns.pov", 43.0},
    {"cameras/fisheye.pov", 60.0},
    {"cameras/cylinder1.pov", 45.2},
    {"cameras/cylinder2.pov", 45.6},
    {"cameras/omnimax.pov", 49.8},
    {"cameras/panoramic.pov", 59.0},
    {"cameras/spherical.pov", 60.0},
    {"cameras/ultra_wide_angle.pov", 44.6},
    {"patterns/image_map.pov", 31.9},
    {"crand/crand.pov", 28.0}, // crand draws a new random stream each render (31.1–31.8 dB)
    {"patterns/checker.pov", 41.0},
    {"patterns/function.pov", 11.5},
    {"patterns/sky_solid.pov", 60.0},
    {"patterns/texture_map.pov", 45.4},
    {"patterns/warps.pov", 42.4},
    {"patterns/warps_mapping.pov", 41.9},
    {"patterns/waves.pov", 60.0},
    {"scenes/polynomial_lit.pov", 52.6},
    {"shadows/area_adaptive.pov", 53.1},
    {"shadows/area_large.pov", 48.8},
    {"shadows/small.pov", 47.3},
    {"shapes/bicubic_patch.pov", 38.3},
    {"shapes/blob.pov", 32.9},
    {"shapes/clipped.pov", 38.3},
    {"shapes/clipped_plane.pov", 41.3},
    {"shapes/cone.pov", 41.3},
    {"shapes/cone_open.pov", 41.3},
    {"shapes/cylinder_open.pov", 36.6},
    {"shapes/disc.pov", 32.3},
    {"shapes/halfspace.pov", 41.3},
    {"shapes/height_field.pov", 60.0},
    {"shapes/intersection.pov", 41.3},
    {"shapes/inverse.pov", 34.3},
    {"shapes/julia.pov", 27.9},
    {"shapes/matrix.pov", 60.0},
    {"shapes/merge.pov", 36.6},
    {"shapes/mesh.pov", 60.0},
    {"shapes/nested.pov", 38.3},
    {"shapes/polygon.pov", 60.0},
    {"shapes/prism.pov", 35.3},
    {"shapes/quartic.pov", 36.6},
    {"shapes/smooth_triangle.pov", 60.0},
    {"shapes/sor.pov", 36.6},
    {"shapes/superellipsoid.pov", 35.3},
    {"shapes/triangle.pov", 60.0},
    {"stability/chaos.pov", 60.0},
    {"transparency/materials.pov", 32.5},
    {"patterns/material_map.pov", 43.6}, // 45.12 dB: exported as material_map
    {"scenes/irid_lit.pov", 60.0},
    {"normals/normal_maps.pov", 60.0},
    {"fog/light_attenuation.pov", 60.0},
};

void PrintTo(const RoundTrip& c, std::ostream* os)
{
    *os << c.scene;
}

class ReadAndWrittenAgain : public testing::TestWithParam<RoundTrip>
{
};

TEST_P(ReadAndWrittenAgain, RendersInPovRayAsTheOriginal)
{
    const RoundTrip& c = GetParam();
    const std::string scene = std::string(OSGPOV_SOURCE_DIR) + "/tests/image/" + c.scene;
    std::string name = c.scene;
    std::replace(name.begin(), name.end(), '/', '_');
    const std::string dir = outDir(name);
    osg::ref_ptr<osg::Node> graph = osgDB::readNodeFile(scene);
    ASSERT_TRUE(graph);
    ASSERT_TRUE(osgDB::writeNodeFile(*graph, dir + "/export.pov"));
    const std::string library = fs::path(scene).parent_path().string();
    ASSERT_TRUE(povray(scene, dir + "/original.png", library)) << textOf(dir + "/original.png.log");
    ASSERT_TRUE(povray(dir + "/export.pov", dir + "/export.png", library))
        << textOf(dir + "/export.png.log");
    const double psnr = psnrBetween(dir + "/original.png", dir + "/export.png");
    std::cout << c.scene << ": POV-Ray's render of the export against the original's: PSNR " << psnr
              << " dB\n";
    EXPECT_GE(psnr, c.minPsnr);
}

INSTANTIATE_TEST_SUITE_P(Writer, ReadAndWrittenAgain, testing::ValuesIn(roundTrips),
                         [](const auto& info)
                         {
                             std::string n = info.param.scene;
                             std::string out;
                             for (char ch : n.substr(0, n.size() - 4))
                             {
                                 out += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
                             }
                             return out;
                         });

/// The node kit's parameters of every drawable below `node`, in traversal order.
void collectMaterials(const osg::Node& node, std::vector<osgPovMaterial::MaterialParams>& out)
{
    if (const osg::Geode* geode = node.asGeode())
    {
        for (unsigned i = 0; i < geode->getNumDrawables(); ++i)
        {
            const auto* p = osgPovMaterial::paramsOf<osgPovMaterial::MaterialParams>(
                geode->getDrawable(i)->getStateSet());
            if (p)
            {
                out.push_back(*p);
            }
        }
    }
    else if (const osg::Group* group = node.asGroup())
    {
        if (dynamic_cast<const osg::Camera*>(&node))
        {
            return; // mirror and shadow passes draw the same drawables again
        }
        for (unsigned i = 0; i < group->getNumChildren(); ++i)
        {
            collectMaterials(*group->getChild(i), out);
        }
    }
}

class MaterialsWrittenBack : public testing::TestWithParam<const char*>
{
};

TEST_P(MaterialsWrittenBack, ReadAgainAreTheSameParameters)
{
    const std::string scene = std::string(OSGPOV_SOURCE_DIR) + "/tests/image/" + GetParam();
    std::string name = std::string("materials_") + GetParam();
    std::replace(name.begin(), name.end(), '/', '_');
    const std::string dir = outDir(name);
    osg::ref_ptr<osg::Node> graph = osgDB::readNodeFile(scene);
    ASSERT_TRUE(graph);
    ASSERT_TRUE(osgDB::writeNodeFile(*graph, dir + "/export.pov"));
    osg::ref_ptr<osg::Node> again = osgDB::readNodeFile(dir + "/export.pov");
    ASSERT_TRUE(again);
    std::vector<osgPovMaterial::MaterialParams> before, after;
    collectMaterials(*graph, before);
    collectMaterials(*again, after);
    ASSERT_FALSE(before.empty());
    ASSERT_EQ(before.size(), after.size());
    const auto same = [](float a, float b)
    { return a == b || std::abs(a - b) <= 1e-6f * std::abs(a); };
    for (std::size_t i = 0; i < before.size(); ++i)
    {
        const osgPovMaterial::MaterialParams& a = before[i];
        const osgPovMaterial::MaterialParams& b = after[i];
        SCOPED_TRACE("drawable " + std::to_string(i));
        EXPECT_EQ(a.pigment, b.pigment);
        EXPECT_EQ(a.filter, b.filter);
        EXPECT_EQ(a.transmit, b.transmit);
        EXPECT_EQ(a.ambient, b.ambient);
        EXPECT_EQ(a.emission, b.emission);
        EXPECT_EQ(a.diffuse, b.diffuse);
        EXPECT_EQ(a.backDiffuse, b.backDiffuse);
        EXPECT_EQ(a.brilliance, b.brilliance);
        EXPECT_EQ(a.phong, b.phong);
        EXPECT_EQ(a.phongSize, b.phongSize);
        EXPECT_EQ(a.specular, b.specular);
        EXPECT_TRUE(same(a.specularExponent, b.specularExponent))
            << a.specularExponent << " " << b.specularExponent;
        EXPECT_EQ(a.metallic, b.metallic);
        EXPECT_EQ(a.reflectionMin, b.reflectionMin);
        EXPECT_EQ(a.reflectionMax, b.reflectionMax);
        EXPECT_EQ(a.reflectionFresnelIor, b.reflectionFresnelIor);
        EXPECT_EQ(a.ior, b.ior);
        EXPECT_EQ(a.pattern.kind, b.pattern.kind);
        EXPECT_EQ(a.pattern.colors, b.pattern.colors);
        EXPECT_EQ(a.pattern.values, b.pattern.values);
        EXPECT_EQ(a.normal.pattern.kind, b.normal.pattern.kind);
        EXPECT_EQ(a.normal.amount, b.normal.amount);
    }
}

INSTANTIATE_TEST_SUITE_P(Writer, MaterialsWrittenBack,
                         testing::Values("scenes/lit.pov", "stability/finish.pov",
                                         "patterns/bricks.pov", "normals/bumps.pov",
                                         "reflection/fresnel.pov", "transparency/refraction.pov"),
                         [](const auto& info)
                         {
                             std::string out;
                             for (const char* c = info.param; *c && *c != '.'; ++c)
                             {
                                 out += std::isalnum(static_cast<unsigned char>(*c)) ? *c : '_';
                             }
                             return out;
                         });

// --- stock graphs ---------------------------------------------------------------------------

/// A unit quad in the xz plane (OSG's ground is xy; this one faces −y, the camera), drawn
/// with `set` over vertices laid out as that set expects.
osg::ref_ptr<osg::Geometry> panel(GLenum mode, bool normals, bool colours, bool uvs, bool elements)
{
    // Four corners of a square facing −y, in the order each mode needs for two triangles.
    const osg::Vec3 a(0, 0, 0), b(1, 0, 0), c(1, 0, 1), d(0, 0, 1);
    std::vector<osg::Vec3> corners;
    switch (mode)
    {
    case GL_TRIANGLES:
        corners = {a, b, c, a, c, d};
        break;
    case GL_TRIANGLE_STRIP:
    case GL_QUAD_STRIP:
        corners = {a, b, d, c};
        break;
    default: // fans, quads, polygons
        corners = {a, b, c, d};
        break;
    }
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array(corners.begin(), corners.end());
    g->setVertexArray(v.get());
    if (normals)
    {
        osg::ref_ptr<osg::Vec3Array> n = new osg::Vec3Array(v->size());
        std::fill(n->begin(), n->end(), osg::Vec3(0, -1, 0));
        g->setNormalArray(n.get(), osg::Array::BIND_PER_VERTEX);
    }
    if (colours)
    {
        osg::ref_ptr<osg::Vec4Array> c4 = new osg::Vec4Array;
        for (const osg::Vec3& p : *v)
        {
            c4->push_back(osg::Vec4(0.9f, 0.3f + 0.6f * p.x(), 0.2f + 0.5f * p.z(), 1.0f));
        }
        g->setColorArray(c4.get(), osg::Array::BIND_PER_VERTEX);
    }
    if (uvs)
    {
        osg::ref_ptr<osg::Vec2Array> t = new osg::Vec2Array;
        for (const osg::Vec3& p : *v)
        {
            t->push_back(osg::Vec2(p.x(), p.z()));
        }
        g->setTexCoordArray(0, t.get());
    }
    if (elements)
    {
        osg::ref_ptr<osg::DrawElementsUShort> e = new osg::DrawElementsUShort(mode);
        for (unsigned i = 0; i < v->size(); ++i)
        {
            e->push_back(static_cast<unsigned short>(i));
        }
        g->addPrimitiveSet(e.get());
    }
    else
    {
        g->addPrimitiveSet(new osg::DrawArrays(mode, 0, static_cast<GLsizei>(v->size())));
    }
    return g;
}

osg::ref_ptr<osg::Node> placed(osg::Geometry* g, double x, double z, osg::StateSet* ss = nullptr)
{
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(g);
    geode->setStateSet(ss);
    osg::ref_ptr<osg::MatrixTransform> t = new osg::MatrixTransform(
        osg::Matrixd::scale(1.2, 1.2, 1.2) * osg::Matrixd::translate(x, 0, z));
    t->addChild(geode.get());
    return t;
}

/// A checker picture written to `path` and read back, so that it has a file name.
osg::ref_ptr<osg::Image> checkerImage(const std::string& path)
{
    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(8, 8, 1, GL_RGB, GL_UNSIGNED_BYTE);
    for (int y = 0; y < 8; ++y)
    {
        for (int x = 0; x < 8; ++x)
        {
            unsigned char* p = image->data(x, y);
            const bool on = ((x / 2) + (y / 2)) % 2 == 0;
            p[0] = on ? 230 : 30;
            p[1] = on ? 200 : 60;
            p[2] = on ? 40 : 160;
        }
    }
    EXPECT_TRUE(osgDB::writeImageFile(*image, path));
    return osgDB::readImageFile(path);
}

/// Every primitive-set kind, with and without normals, colours and texture coordinates; a
/// material with a highlight; an unlit panel; a point light.
osg::ref_ptr<osg::ClearNode> stockGraph(const std::string& dir)
{
    osg::ref_ptr<osg::ClearNode> root = new osg::ClearNode;
    root->setClearColor(osg::Vec4(0.2f, 0.25f, 0.35f, 1.0f));
    const GLenum modes[] = {GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN,
                            GL_QUADS,     GL_QUAD_STRIP,     GL_POLYGON};
    for (int i = 0; i < 6; ++i)
    {
        // Top row: DrawArrays with vertex colours; bottom row: DrawElements, a material.
        root->addChild(placed(panel(modes[i], true, true, false, false), -4.2 + 1.4 * i, 0.9));
        osg::ref_ptr<osg::StateSet> ss = new osg::StateSet;
        osg::ref_ptr<osg::Material> m = new osg::Material;
        m->setDiffuse(osg::Material::FRONT_AND_BACK, osg::Vec4(0.2f, 0.5f + 0.08f * i, 0.8f, 1));
        m->setAmbient(osg::Material::FRONT_AND_BACK, osg::Vec4(0.2f, 0.5f, 0.8f, 1));
        m->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(0.5f, 0.5f, 0.5f, 1));
        m->setShininess(osg::Material::FRONT_AND_BACK, 20.0f);
        ss->setAttributeAndModes(m.get());
        root->addChild(
            placed(panel(modes[i], true, false, false, true), -4.2 + 1.4 * i, -0.7, ss.get()));
    }
    // Unlit, without normals: its colour as it is.
    osg::ref_ptr<osg::StateSet> unlit = new osg::StateSet;
    unlit->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    osg::ref_ptr<osg::Geometry> flat = panel(GL_TRIANGLES, false, false, false, false);
    osg::ref_ptr<osg::Vec4Array> yellow = new osg::Vec4Array(1);
    (*yellow)[0].set(0.95f, 0.85f, 0.3f, 1.0f);
    flat->setColorArray(yellow.get(), osg::Array::BIND_OVERALL);
    root->addChild(placed(flat.get(), -4.2, -2.3, unlit.get()));
    // An image map on texture coordinates.
    osg::ref_ptr<osg::StateSet> textured = new osg::StateSet;
    osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D(checkerImage(dir + "/checker.png"));
    texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);
    texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);
    textured->setTextureAttributeAndModes(0, texture.get());
    textured->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    root->addChild(placed(panel(GL_QUADS, true, false, true, false), -2.8, -2.3, textured.get()));
    osg::ref_ptr<osg::LightSource> light = new osg::LightSource;
    light->getLight()->setPosition(osg::Vec4(-2.0f, -8.0f, 6.0f, 1.0f));
    light->getLight()->setDiffuse(osg::Vec4(1.0f, 1.0f, 1.0f, 1.0f));
    light->getLight()->setAmbient(osg::Vec4(0.0f, 0.0f, 0.0f, 1.0f));
    root->addChild(light.get());
    root->getOrCreateStateSet()->setMode(GL_LIGHT0, osg::StateAttribute::ON);
    return root;
}

TEST(WriterStockGraph, EveryPrimitiveSetRendersInPovRayAsOsgPovDrawsIt)
{
    const std::string dir = outDir("stock");
    osg::ref_ptr<osg::ClearNode> root = stockGraph(dir);
    // The same look-at for both: OSG's eye 12 units down −y, z up.
    const osg::Vec3d eye(0.0, -12.0, 1.0), centre(0.0, 0.0, 0.0), up(0.0, 0.0, 1.0);
    osg::ref_ptr<osgDB::Options> options =
        new osgDB::Options("camera=0,-12,1,0,0,0,0,0,1,30 image_width=160 image_height=120");
    ASSERT_TRUE(osgDB::writeNodeFile(*root, dir + "/stock.pov", options.get()));
    const std::string text = textOf(dir + "/stock.pov");
    EXPECT_EQ(text.find("uv_vectors"), text.rfind("uv_vectors")) << "one textured panel";
    EXPECT_NE(text.find("image_map { png"), std::string::npos);
    EXPECT_NE(text.find("texture_list"), std::string::npos); // the vertex colours
    ASSERT_TRUE(povray(dir + "/stock.pov", dir + "/pov.png", dir)) << textOf(dir + "/pov.png.log");

    headless::RenderRequest request;
    request.scene = root;
    request.view = osg::Matrixd::lookAt(eye, centre, up);
    request.projection = osg::Matrixd::perspective(30.0, double(width) / height, 1.0, 1000.0);
    request.width = width;
    request.height = height;
    request.frames = 1;
    const headless::RenderOutput out = headless::renderOffscreen(request);
    ASSERT_TRUE(out.image) << out.error;
    ASSERT_TRUE(osgDB::writeImageFile(*out.image, dir + "/osg.png"));
    const auto pov = compare::readRgbImage(dir + "/pov.png");
    const auto osg = compare::readRgbImage(dir + "/osg.png");
    ASSERT_TRUE(pov && osg);
    const compare::ImageMetrics m = compare::compareImages(*pov, *osg);
    // Silhouettes: the share of pixels that one image covers (far from the background's
    // colour) and the other does not.
    const auto covered = [](const compare::RgbImage& im, int x, int y)
    {
        const int bg[3] = {im.at(0, 0, 0), im.at(0, 0, 1), im.at(0, 0, 2)};
        int off = 0;
        for (int c = 0; c < 3; ++c)
        {
            off = std::max(off, std::abs(im.at(x, y, c) - bg[c]));
        }
        return off > 24;
    };
    int differ = 0;
    for (int y = 0; y < height; ++y)
    {
        for (int x = 0; x < width; ++x)
        {
            differ += covered(*pov, x, y) != covered(*osg, x, y) ? 1 : 0;
        }
    }
    const double coverage = double(differ) / (width * height);
    std::cout << "stock graph: POV-Ray's render of the export against osgPov's of the graph: "
                 "PSNR "
              << m.psnr << " dB, coverage differs on " << coverage * 100.0 << " %\n";
    // Measured 26.63 dB and 0 %: OSG shades display values per vertex, POV-Ray linear ones
    // per pixel (docs/writer.md); the silhouettes are the same pixels.
    EXPECT_GE(m.psnr, 25.1);
    EXPECT_LE(coverage, 0.002);
}

TEST(WriterStockGraph, SplitWritesTheObjectsApartAndViewOnlyKeepsThem)
{
    const std::string dir = outDir("split");
    osg::ref_ptr<osg::ClearNode> root = stockGraph(dir);
    osg::ref_ptr<osgDB::Options> split = new osgDB::Options("split copy_images");
    ASSERT_TRUE(osgDB::writeNodeFile(*root, dir + "/scene.pov", split.get()));
    const std::string main = textOf(dir + "/scene.pov");
    const std::string geometry = textOf(dir + "/scene_geometry.inc");
    EXPECT_NE(main.find("#include \"scene_geometry.inc\""), std::string::npos);
    EXPECT_EQ(main.find("mesh2"), std::string::npos);
    EXPECT_NE(geometry.find("mesh2"), std::string::npos);
    EXPECT_EQ(geometry.find("camera"), std::string::npos);
    // copy_images: the picture lies beside the scene, named without its folder.
    EXPECT_NE(geometry.find("\"checker.png\""), std::string::npos);
    EXPECT_TRUE(fs::exists(dir + "/checker.png"));
    ASSERT_TRUE(povray(dir + "/scene.pov", dir + "/split.png", dir))
        << textOf(dir + "/split.png.log");

    // view_only: a new camera rewrites the main file and leaves the include as it was.
    std::ofstream(dir + "/scene_geometry.inc", std::ios::app) << "// kept\n";
    osg::ref_ptr<osgDB::Options> view = new osgDB::Options("view_only camera=3,-9,4,0,0,0,0,0,1");
    ASSERT_TRUE(osgDB::writeNodeFile(*root, dir + "/scene.pov", view.get()));
    EXPECT_NE(textOf(dir + "/scene_geometry.inc").find("// kept"), std::string::npos);
    EXPECT_NE(textOf(dir + "/scene.pov"), main);
}

TEST(WriterStockGraph, BadOptionsAreErrorsWithTheirText)
{
    osg::ref_ptr<osg::Group> root = new osg::Group;
    osg::ref_ptr<osgDB::Options> bad = new osgDB::Options("camera=1,2,3");
    const osgDB::ReaderWriter::WriteResult r =
        osgDB::Registry::instance()->writeNode(*root, outDir("bad") + "/bad.pov", bad.get());
    EXPECT_FALSE(r.success());
    EXPECT_NE(r.message().find("camera="), std::string::npos) << r.message();
}

} // namespace
