// SPDX-License-Identifier: MIT
// The plugin as OSG applications see it: found through OSG_LIBRARY_PATH (set by CTest).
#include <osg/ClearNode>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Program>
#include <osgDB/ReadFile>
#include <osgDB/Registry>
#include <osgDB/WriteFile>
#include <osgUtil/IntersectionVisitor>
#include <osgUtil/LineSegmentIntersector>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace
{
osgDB::ReaderWriter* povPlugin()
{
    return osgDB::Registry::instance()->getReaderWriterForExtension("pov");
}

std::string writeTemp(const std::string& name, const std::string& text)
{
    const std::string path = std::string(OSGPOV_BINARY_DIR) + "/tests/" + name;
    std::ofstream(path) << text;
    return path;
}
} // namespace

TEST(ReaderWriterPOV, IsOursAndListsItsOptions)
{
    osgDB::ReaderWriter* rw = povPlugin();
    ASSERT_NE(rw, nullptr);
    EXPECT_STREQ(rw->className(), "POV-Ray scene reader/writer (osgPov)");
    EXPECT_TRUE(rw->acceptsExtension("pov"));
    EXPECT_TRUE(rw->acceptsExtension("inc"));
    const auto& options = rw->supportedOptions();
    EXPECT_EQ(options.count("library_path=<dir>"), 1u);
    EXPECT_EQ(options.count("declare=<name>=<value>"), 1u);
}

TEST(ReaderWriterPOV, ReadsShowcaseIntoAShadedGraph)
{
    osg::ref_ptr<osg::Node> node =
        osgDB::readRefNodeFile(std::string(OSGPOV_SOURCE_DIR) + "/examples/scenes/showcase.pov");
    ASSERT_TRUE(node.valid());
    auto* root = dynamic_cast<osg::ClearNode*>(node.get());
    ASSERT_NE(root, nullptr);
    // The showcase's light casts shadows: the objects sit under an osgShadow::ShadowedScene.
    ASSERT_EQ(root->getNumChildren(), 1u);
    const osg::Group* objects = root->getChild(0)->asGroup();
    ASSERT_NE(objects, nullptr);
    EXPECT_STREQ(objects->className(), "ShadowedScene");
    EXPECT_EQ(objects->getNumChildren(), 5u);
    EXPECT_NE(root->getStateSet()->getAttribute(osg::StateAttribute::PROGRAM), nullptr);
}

TEST(ReaderWriterPOV, ReadObjectWorksForOsgconv)
{
    osg::ref_ptr<osg::Object> object =
        osgDB::readRefObjectFile(std::string(OSGPOV_SOURCE_DIR) + "/examples/scenes/showcase.pov");
    EXPECT_NE(dynamic_cast<osg::Node*>(object.get()), nullptr);
}

TEST(ReaderWriterPOV, ReadsStreams)
{
    std::istringstream in("#version 3.7; sphere { 0, 1 pigment { rgb 1 } }");
    osgDB::ReaderWriter::ReadResult r = povPlugin()->readNode(in, nullptr);
    ASSERT_TRUE(r.validNode()) << r.message();
}

TEST(ReaderWriterPOV, ErrorsCarryFileLineAndColumn)
{
    const std::string path = writeTemp("bad_scene.pov", "#version 3.7;\nsphere { 0, Oops }\n");
    osgDB::ReaderWriter::ReadResult r = povPlugin()->readNode(path, nullptr);
    EXPECT_FALSE(r.validNode());
    EXPECT_NE(r.message().find("bad_scene.pov:2:13: error: undeclared identifier 'Oops'"),
              std::string::npos)
        << r.message();
}

TEST(ReaderWriterPOV, OptionsReachTheScene)
{
    const std::string path = writeTemp("declared.pov", "sphere { 0, R }\n");
    osg::ref_ptr<osgDB::Options> options =
        new osgDB::Options("declare=R=2 sphere_segments=8 sphere_impostors=off");
    osgDB::ReaderWriter::ReadResult r = povPlugin()->readNode(path, options.get());
    ASSERT_TRUE(r.validNode()) << r.message();
    auto* root = dynamic_cast<osg::Group*>(r.getNode());
    ASSERT_NE(root, nullptr);
    auto* geode = dynamic_cast<osg::Geode*>(root->getChild(0));
    ASSERT_NE(geode, nullptr);
    const osg::Geometry* sphere = geode->getDrawable(0)->asGeometry();
    EXPECT_NEAR(sphere->getBoundingBox().xMax(), 2.0, 1e-5); // R was declared 2
    // 8 segments × 4 rings, no degenerate triangles at the poles: 8 × 2 × 3 = 48.
    EXPECT_EQ(sphere->getPrimitiveSet(0)->getNumIndices(), 48u * 3u);
    // By default the sphere is ray-cast: a box of 12 triangles just around it.
    osg::ref_ptr<osgDB::Options> declared = new osgDB::Options("declare=R=2");
    r = povPlugin()->readNode(path, declared.get());
    ASSERT_TRUE(r.validNode()) << r.message();
    const osg::Geometry* box =
        r.getNode()->asGroup()->getChild(0)->asGeode()->getDrawable(0)->asGeometry();
    EXPECT_NEAR(box->getBoundingBox().xMax(), 2.0, 0.01);
    EXPECT_EQ(box->getPrimitiveSet(0)->getNumIndices(), 12u * 3u);
}

TEST(ReaderWriterPOV, MissingFileAndOtherExtensions)
{
    EXPECT_EQ(povPlugin()->readNode("/nonexistent/x.pov", nullptr).status(),
              osgDB::ReaderWriter::ReadResult::FILE_NOT_FOUND);
    EXPECT_EQ(povPlugin()->readNode("x.obj", nullptr).status(),
              osgDB::ReaderWriter::ReadResult::FILE_NOT_HANDLED);
}

TEST(ReaderWriterPOV, IntersectorsWorkOnInfinitePlanes)
{
    // Regression: planes once had Vec4 vertices, which OSG's primitive functors cannot read;
    // osgviewer's manipulators intersect the scene at start-up and crashed.
    std::istringstream in("plane { y, 0 } sphere { <0,1,0>, 1 }");
    osgDB::ReaderWriter::ReadResult r = povPlugin()->readNode(in, nullptr);
    ASSERT_TRUE(r.validNode()) << r.message();
    osg::ref_ptr<osgUtil::LineSegmentIntersector> picker =
        new osgUtil::LineSegmentIntersector(osg::Vec3d(0, 5, 0), osg::Vec3d(0, -5, 0));
    osgUtil::IntersectionVisitor visitor(picker.get());
    r.getNode()->accept(visitor);
    ASSERT_TRUE(picker->containsIntersections());
    EXPECT_NEAR(picker->getFirstIntersection().getWorldIntersectPoint().y(), 2.0, 0.01);
}

TEST(ReaderWriterPOV, WritesScenesToStreamsAndRefusesOtherExtensions)
{
    osg::ref_ptr<osg::Node> node = new osg::Node;
    EXPECT_EQ(povPlugin()->writeNode(*node, "out.osgt", nullptr).status(),
              osgDB::ReaderWriter::WriteResult::FILE_NOT_HANDLED);
    std::ostringstream out;
    osgDB::ReaderWriter::WriteResult r = povPlugin()->writeNode(*node, out, nullptr);
    EXPECT_TRUE(r.success()) << r.message();
    EXPECT_NE(out.str().find("#version 3.7;"), std::string::npos);
    EXPECT_NE(out.str().find("camera {"), std::string::npos);
}

TEST(ReaderWriterPOV, ShadowOptionsReachTheBuilder)
{
    const std::string path =
        writeTemp("lit.pov", "light_source { <0, 5, 0> rgb 1 }\nsphere { 0, 1 }\n");
    osgDB::ReaderWriter::ReadResult on = povPlugin()->readNode(path, nullptr);
    ASSERT_TRUE(on.validNode()) << on.message();
    EXPECT_STREQ(on.getNode()->asGroup()->getChild(0)->className(), "ShadowedScene");
    osg::ref_ptr<osgDB::Options> options = new osgDB::Options("shadows=off");
    osgDB::ReaderWriter::ReadResult off = povPlugin()->readNode(path, options.get());
    ASSERT_TRUE(off.validNode()) << off.message();
    EXPECT_STREQ(off.getNode()->asGroup()->getChild(0)->className(), "Geode");
}
