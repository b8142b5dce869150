// SPDX-License-Identifier: MIT
#include <osgPovMaterial/MaterialLibrary>
#include <osgPovMaterial/ProgramStats>

#include <osg/Depth>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Group>
#include <osg/Shader>

#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <string>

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

// OSG passes a StateSet define to a shader only when that shader object lists it in its own
// `#pragma import_defines`: a define tested but not listed is silently never set.
TEST(MaterialLibrary, ShadersDeclareEveryDefineTheyUse)
{
    osg::ref_ptr<MaterialLibrary> lib = new MaterialLibrary;
    const osg::Program* program = lib->program();
    // surface, common and sphere impostors in each stage, the lights, patterns, normals, the
    // normals' copies of the patterns and of the tilts, what lies behind see-through surfaces
    // and the fog turbulence's copy of the patterns
    ASSERT_EQ(program->getNumShaders(), 13u);
    const std::regex tested(
        R"((?:#\s*ifn?def|defined\s*\(|#\s*(?:el)?if)\s*(POV[NF]?_[A-Z0-9_]+))");
    const std::regex localDefine(R"(#\s*define\s+(POV[NF]?_[A-Z0-9_]+))");
    std::set<std::string> everyImport;
    for (unsigned i = 0; i < program->getNumShaders(); ++i)
    {
        const std::string source = program->getShader(i)->getShaderSource();
        const std::size_t pragma = source.find("#pragma import_defines(");
        ASSERT_NE(pragma, std::string::npos) << "shader " << i;
        const std::string imports = source.substr(pragma, source.find(')', pragma) - pragma);
        std::set<std::string> local;
        for (std::sregex_iterator it(source.begin(), source.end(), localDefine), e; it != e; ++it)
        {
            local.insert((*it)[1]);
        }
        int checked = 0;
        for (std::sregex_iterator it(source.begin(), source.end(), tested), e; it != e; ++it)
        {
            const std::string name = (*it)[1];
            const bool listed =
                std::regex_search(imports, std::regex("[(, ]" + name + "[,)]|[(, ]" + name + "$"));
            // A name only defined inside the shader (a default such as POV_SHADOW_STACK) is
            // not the StateSet's to set.
            EXPECT_TRUE(listed || local.count(name) != 0)
                << name << " is tested in shader " << i << " but not in its import_defines";
            everyImport.insert(name);
            ++checked;
        }
        EXPECT_GT(checked, 0) << "shader " << i;
    }
    // The defines the library and the builder set are among those the shaders test.
    for (const char* define : {"POV_LIGHT_COUNT",
                               "POV_TRANSPARENT",
                               "POV_REFRACTION",
                               "POV_CUBE_INSIDE",
                               "POV_REFLECTION_CUBE",
                               "POV_CRAND",
                               "POV_NOISE",
                               "POV_TURBULENCE",
                               "POV_NORMAL",
                               "POVN_PATTERN",
                               "POVN_PATTERN_BUMPS",
                               "POVN_NOISE",
                               "POVN_TURBULENCE",
                               "POVN_NORMAL_MAP",
                               "POVN_SLOPE_MAP",
                               "POV_GAMMA",
                               "POV_GAMMA_NEUTRAL",
                               "POV_WORKING_GAMMA_ONE",
                               "POV_PHONG",
                               "POV_SPECULAR",
                               "POV_METALLIC",
                               "POV_BRILLIANCE",
                               "POV_DOUBLE_ILLUMINATE",
                               "POV_BACK_DIFFUSE",
                               "POV_DIFFUSE",
                               "POV_LIGHT_FADE",
                               "POV_LIGHT_PARALLEL",
                               "POV_LIGHT_SPOT",
                               "POV_LIGHT_CYLINDER",
                               "POV_LEGACY_TRANSPARENCY",
                               "POV_FAR_CUT",
                               "POV_VERTEX_W",
                               "POV_SHADOWS",
                               "POV_PATTERN",
                               "POV_PATTERN_CHECKER",
                               "POV_PATTERN_HEXAGON",
                               "POV_PATTERN_BRICK",
                               "POV_PATTERN_GRADIENT",
                               "POV_PATTERN_RADIAL",
                               "POV_PATTERN_ONION",
                               "POV_PATTERN_SPHERICAL",
                               "POV_PATTERN_CYLINDRICAL",
                               "POV_PATTERN_BOXED",
                               "POV_PATTERN_PLANAR",
                               "POV_PATTERN_AVERAGE",
                               "POV_LONG_MAP",
                               "POV_PIGMENT_MAP",
                               "POV_FOG_TURBULENCE",
                               "POVF_PATTERN",
                               "POVF_NOISE",
                               "POVF_NO_VARYING"})
    {
        EXPECT_EQ(everyImport.count(define), 1u) << define;
    }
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

TEST(MaterialLibrary, PigmentMapsGetAProgramWithEachPatternedEntrysCode)
{
    osg::ref_ptr<MaterialLibrary> lib = new MaterialLibrary;
    lib->createSceneStateSet(SceneShading{});
    const auto mapOf = [](float red)
    {
        MaterialParams m;
        m.pattern.kind = PatternParams::Kind::Gradient;
        for (float value : {0.0f, 0.5f, 1.0f})
        {
            m.pattern.colors.emplace_back(red, 0.0f, 0.0f, 0.0f);
            m.pattern.transmits.push_back(0.0f);
            m.pattern.values.push_back(value);
        }
        PatternParams bozo;
        bozo.kind = PatternParams::Kind::Bozo;
        bozo.colors = {osg::Vec4(0, 0, 0, 0), osg::Vec4(1, 1, 1, 0)};
        bozo.transmits = {0.0f, 0.0f};
        bozo.values = {0.0f, 1.0f};
        m.pattern.pigmentMap = {PatternParams{}, bozo, PatternParams{}};
        return m;
    };
    const osg::StateSet* ss = lib->getOrCreateMaterialStateSet(mapOf(1.0f));
    const auto* program =
        dynamic_cast<const osg::Program*>(ss->getAttribute(osg::StateAttribute::PROGRAM));
    ASSERT_NE(program, nullptr);
    EXPECT_NE(program, lib->program());
    // The shared program's shaders, then entry 1's copy of the pattern code and the dispatcher.
    ASSERT_EQ(program->getNumShaders(), lib->program()->getNumShaders() + 2);
    EXPECT_NE(program->getShader(program->getNumShaders() - 2)
                  ->getShaderSource()
                  .find("void povP1PatternPigmentAt"),
              std::string::npos);
    EXPECT_NE(program->getShader(program->getNumShaders() - 1)
                  ->getShaderSource()
                  .find("void povPigmentMapBlend"),
              std::string::npos);
    EXPECT_EQ(program->getAttribBindingList().count("povVertexW"), 1u);
    const auto& defines = ss->getDefineList();
    for (const char* define :
         {"POV_PIGMENT_MAP", "POVP1_PATTERN_BOZO", "POVP1_NO_VARYING", "POVP1_NOISE"})
    {
        EXPECT_EQ(defines.count(define), 1u) << define;
    }
    EXPECT_EQ(defines.count("POVP0_PATTERN"), 0u); // a solid entry has no code
    EXPECT_NE(ss->getUniform("povP1PatternMatrix"), nullptr);
    EXPECT_NE(ss->getUniform("povP1NoiseHash"), nullptr);
    // Another material with the same map code shares the program.
    const osg::StateSet* other = lib->getOrCreateMaterialStateSet(mapOf(0.5f));
    EXPECT_NE(other, ss);
    EXPECT_EQ(other->getAttribute(osg::StateAttribute::PROGRAM), program);
    EXPECT_EQ(lib->programs().size(), 2u);
}

TEST(ActiveGlsl, CountsOnlyTheBranchesADefineSetCompiles)
{
    const std::string source = "#version 120\n"
                               "// a comment line counts for nothing\n"
                               "float a;\n"
                               "#ifdef POV_A\n"
                               "float b; // comment after code\n"
                               "#elif POV_N > 2 && !defined(POV_C)\n"
                               "float cc;\n"
                               "#else\n"
                               "float ddd;\n"
                               "#endif\n"
                               "#ifndef POV_N\n"
                               "#define POV_N 0\n"
                               "#endif\n"
                               "#if POV_N == 0\n"
                               "float eeee;\n"
                               "#endif\n"
                               "/* a block\n"
                               "   comment */\n";
    // "float a;" is 8 bytes plus its line end; each other kept line likewise.
    EXPECT_EQ(osgPovMaterial::activeGlslBytes(source, {}), 9u + 11u + 12u);
    EXPECT_EQ(osgPovMaterial::activeGlslBytes(source, {{"POV_A", ""}}), 9u + 9u + 12u);
    EXPECT_EQ(osgPovMaterial::activeGlslBytes(source, {{"POV_N", "3"}}), 9u + 10u);
    EXPECT_EQ(osgPovMaterial::activeGlslBytes(source, {{"POV_N", "3"}, {"POV_C", ""}}), 9u + 11u);
}

TEST(MaterialLibrary, SeeThroughSurfacesAndLayersDrawAfterWhatTheyCover)
{
    osg::ref_ptr<MaterialLibrary> lib = new MaterialLibrary;
    SceneShading shading;
    shading.lights = {LightParams{}};
    lib->createSceneStateSet(shading);

    osg::ref_ptr<osg::Geometry> opaque = new osg::Geometry;
    lib->applyMaterial(*opaque, MaterialParams{});
    EXPECT_EQ(opaque->getStateSet()->getRenderBinMode(), osg::StateSet::INHERIT_RENDERBIN_DETAILS);
    EXPECT_EQ(opaque->getDrawCallback(), nullptr);
    EXPECT_EQ(opaque->getStateSet()->getUniform("povBehindMap"), nullptr);

    MaterialParams glass;
    glass.transmit = 0.8f;
    osg::ref_ptr<osg::Geometry> seeThrough = new osg::Geometry;
    lib->applyMaterial(*seeThrough, glass);
    const osg::StateSet* ss = seeThrough->getStateSet();
    EXPECT_EQ(ss->getBinNumber(), MaterialLibrary::transparentBin);
    EXPECT_EQ(ss->getBinName(), "povBackToFrontBin");
    ASSERT_NE(ss->getUniform("povBehindMap"), nullptr);
    int unit = -1;
    ss->getUniform("povBehindMap")->get(unit);
    EXPECT_EQ(unit, static_cast<int>(MaterialLibrary::behindUnit));
    EXPECT_NE(seeThrough->getDrawCallback(), nullptr);

    // A layer over an opaque surface: before the see-through ones, only at its depth.
    MaterialParams tint = glass;
    tint.layer = 2;
    osg::ref_ptr<osg::Geometry> overOpaque = new osg::Geometry;
    lib->applyMaterial(*overOpaque, tint);
    const osg::StateSet* layerSs = overOpaque->getStateSet();
    EXPECT_EQ(layerSs->getBinNumber(), 2);
    EXPECT_LT(layerSs->getBinNumber(), MaterialLibrary::transparentBin);
    const auto* depth =
        dynamic_cast<const osg::Depth*>(layerSs->getAttribute(osg::StateAttribute::DEPTH));
    ASSERT_NE(depth, nullptr);
    EXPECT_EQ(depth->getFunction(), osg::Depth::LEQUAL);
    EXPECT_FALSE(depth->getWriteMask());
    EXPECT_NE(overOpaque->getDrawCallback(), nullptr);
    EXPECT_NE(overOpaque->getDrawCallback(), seeThrough->getDrawCallback())
        << "a layer is drawn once, a see-through solid far side first";

    // Over a see-through stack: with the see-through surfaces, after the layers below.
    tint.belowSeeThrough = true;
    osg::ref_ptr<osg::Geometry> overGlass = new osg::Geometry;
    lib->applyMaterial(*overGlass, tint);
    EXPECT_EQ(overGlass->getStateSet()->getBinNumber(), MaterialLibrary::transparentBin + 2);
}
