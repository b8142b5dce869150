// SPDX-License-Identifier: MIT
#include <osgPovMaterial/MaterialLibrary>
#include <osgPovMaterial/ProgramStats>

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Group>
#include <osg/Shader>

#include <gtest/gtest.h>

using namespace osgPovMaterial;

namespace
{
osg::ref_ptr<osg::Geometry> drawable(osg::StateSet* ss)
{
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    g->setStateSet(ss);
    return g;
}
} // namespace

TEST(MaterialLibrary, ShadersDeclareEveryDefineTheyUse)
{
    osg::ref_ptr<MaterialLibrary> lib = new MaterialLibrary;
    const osg::Program* program = lib->program();
    ASSERT_EQ(program->getNumShaders(), 2u);
    std::string source;
    for (unsigned i = 0; i < program->getNumShaders(); ++i)
    {
        source += program->getShader(i)->getShaderSource();
    }
    for (const char* define :
         {"POV_LIGHT_COUNT", "POV_GAMMA", "POV_PHONG", "POV_SPECULAR", "POV_METALLIC",
          "POV_BRILLIANCE", "POV_DOUBLE_ILLUMINATE", "POV_BACK_DIFFUSE", "POV_DIFFUSE",
          "POV_LIGHT_FADE", "POV_LIGHT_PARALLEL", "POV_LEGACY_TRANSPARENCY"})
    {
        EXPECT_NE(source.find(define), std::string::npos) << define;
    }
    EXPECT_NE(source.find("#pragma import_defines"), std::string::npos);
}

TEST(MaterialLibrary, SceneStateSetHoldsLightsAsUniformArrays)
{
    osg::ref_ptr<MaterialLibrary> lib = new MaterialLibrary;
    SceneShading shading;
    LightParams a;
    a.position.set(1, 2, 3);
    LightParams b;
    b.parallel = true;
    b.fadePower = 2.0f;
    b.fadeDistance = 5.0f;
    shading.lights = {a, b};
    osg::ref_ptr<osg::StateSet> ss = lib->createSceneStateSet(shading);
    EXPECT_EQ(ss->getDefineList().at("POV_LIGHT_COUNT").first, "2");
    EXPECT_EQ(ss->getDefineList().count("POV_LIGHT_PARALLEL"), 1u);
    EXPECT_EQ(ss->getDefineList().count("POV_LIGHT_FADE"), 1u);
    osg::Uniform* params = ss->getUniform("povLightParams");
    ASSERT_NE(params, nullptr);
    EXPECT_EQ(params->getNumElements(), 2u);
    osg::Vec4 p;
    params->getElement(1, p);
    EXPECT_EQ(p, osg::Vec4(1.0f, 1.0f, 5.0f, 2.0f));
}

TEST(MaterialLibrary, NoFadeOrParallelCodeWhenNoLightUsesIt)
{
    osg::ref_ptr<MaterialLibrary> lib = new MaterialLibrary;
    SceneShading shading;
    shading.lights = {LightParams{}};
    osg::ref_ptr<osg::StateSet> ss = lib->createSceneStateSet(shading);
    EXPECT_EQ(ss->getDefineList().count("POV_LIGHT_PARALLEL"), 0u);
    EXPECT_EQ(ss->getDefineList().count("POV_LIGHT_FADE"), 0u);
}

TEST(MaterialLibrary, ProgramVariantsFollowDistinctKeysNotColours)
{
    osg::ref_ptr<MaterialLibrary> lib = new MaterialLibrary;
    SceneShading shading;
    shading.lights = {LightParams{}};
    osg::ref_ptr<osg::Group> root = new osg::Group;
    root->setStateSet(lib->createSceneStateSet(shading).get());
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    root->addChild(geode.get());
    MaterialParams red;
    red.pigment.set(1, 0, 0);
    MaterialParams green = red;
    green.pigment.set(0, 1, 0);
    MaterialParams shiny = red;
    shiny.phong = 1.0f;
    geode->addDrawable(drawable(lib->getOrCreateMaterialStateSet(red)));
    geode->addDrawable(drawable(lib->getOrCreateMaterialStateSet(green)));
    geode->addDrawable(drawable(lib->getOrCreateMaterialStateSet(shiny)));
    geode->addDrawable(drawable(lib->getOrCreateMaterialStateSet(red)));
    EXPECT_EQ(lib->materialCount(), 3u);
    EXPECT_EQ(countProgramVariants(*root), 2u);
}
