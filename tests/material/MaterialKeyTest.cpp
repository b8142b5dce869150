// SPDX-License-Identifier: MIT
#include <osgPovMaterial/MaterialKey>

#include <osg/TextureCubeMap>

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

using osgPovMaterial::MaterialKey;
using osgPovMaterial::MaterialParams;

TEST(MaterialKey, DefaultFinishNeedsDiffuseOnly)
{
    const MaterialKey key = MaterialKey::fromParams(MaterialParams{});
    EXPECT_EQ(key.bits(), MaterialKey::Diffuse);
    EXPECT_EQ(key.defines(), std::vector<std::string>{"POV_DIFFUSE"});
}

TEST(MaterialKey, EachNonZeroTermSwitchesItsBit)
{
    MaterialParams p;
    p.phong = 0.5f;
    p.specular = 0.2f;
    p.brilliance = 2.0f;
    p.metallic = 1.0f;
    p.backDiffuse = 0.3f;
    p.doubleIlluminate = true;
    const MaterialKey key = MaterialKey::fromParams(p);
    for (MaterialKey::Bit bit : {MaterialKey::Diffuse, MaterialKey::BackDiffuse,
                                 MaterialKey::Brilliance, MaterialKey::Phong, MaterialKey::Specular,
                                 MaterialKey::Metallic, MaterialKey::DoubleIlluminate})
    {
        EXPECT_TRUE(key.has(bit)) << bit;
    }
    EXPECT_EQ(key.defines().size(), 7u);
}

TEST(MaterialKey, BitsThatCannotChangeTheResultAreDropped)
{
    MaterialParams p;
    p.diffuse = 0.0f;
    p.brilliance = 3.0f; // no diffuse: brilliance is unused
    p.metallic = 1.0f;   // no highlight: metallic is unused
    EXPECT_EQ(MaterialKey::fromParams(p).bits(), 0u);
}

TEST(MaterialKey, NoLightsLeavesOnlyAmbient)
{
    MaterialParams p;
    p.phong = 1.0f;
    EXPECT_EQ(MaterialKey::fromParams(p).forLightCount(0).bits(), 0u);
    EXPECT_EQ(MaterialKey::fromParams(p).forLightCount(2), MaterialKey::fromParams(p));
}

TEST(MaterialParams, OrderingSeesEveryField)
{
    MaterialParams a;
    MaterialParams b;
    EXPECT_EQ(a, b);
    b.specularExponent = 21.0f;
    EXPECT_FALSE(a == b);
    EXPECT_TRUE(a < b || b < a);
}

TEST(MaterialKey, PatternSelectsItsOwnDefinesAndSurvivesNoLights)
{
    MaterialParams p;
    p.pattern.kind = osgPovMaterial::PatternParams::Kind::Gradient;
    const MaterialKey key = MaterialKey::fromParams(p);
    const std::vector<std::string> defines = key.defines();
    EXPECT_NE(std::find(defines.begin(), defines.end(), "POV_PATTERN"), defines.end());
    EXPECT_NE(std::find(defines.begin(), defines.end(), "POV_PATTERN_GRADIENT"), defines.end());
    EXPECT_EQ(std::count_if(defines.begin(), defines.end(),
                            [](const std::string& d) { return d.rfind("POV_PATTERN_", 0) == 0; }),
              1);
    // Without lights the pigment still counts: only the light terms go.
    EXPECT_EQ(key.forLightCount(0).pattern(),
              static_cast<unsigned>(osgPovMaterial::PatternParams::Kind::Gradient));
    EXPECT_EQ(key.forLightCount(0).defines(),
              (std::vector<std::string>{"POV_PATTERN", "POV_PATTERN_GRADIENT"}));
}

TEST(MaterialParams, PatternsDifferByMatrixAndEntries)
{
    MaterialParams a;
    a.pattern.kind = osgPovMaterial::PatternParams::Kind::Checker;
    MaterialParams b = a;
    EXPECT_EQ(a, b);
    b.pattern.toPattern.makeScale(2.0f, 2.0f, 2.0f);
    EXPECT_FALSE(a == b);
    MaterialParams c = a;
    c.pattern.colors.emplace_back(1.0f, 0.0f, 0.0f, 0.0f);
    EXPECT_FALSE(a == c);
}

TEST(MaterialKey, NoiseCodeOnlyWhereThePatternReadsNoise)
{
    using Kind = osgPovMaterial::PatternParams::Kind;
    const auto definesOf = [](Kind kind, osg::Vec3 turbulence)
    {
        MaterialParams p;
        p.pattern.kind = kind;
        p.pattern.turbulence = turbulence;
        return MaterialKey::fromParams(p).forLightCount(0).defines();
    };
    EXPECT_EQ(definesOf(Kind::Checker, {}),
              (std::vector<std::string>{"POV_PATTERN", "POV_PATTERN_CHECKER"}));
    EXPECT_EQ(definesOf(Kind::Checker, {0.5f, 0.0f, 0.0f}),
              (std::vector<std::string>{"POV_PATTERN", "POV_PATTERN_CHECKER", "POV_NOISE",
                                        "POV_TURBULENCE"}));
    EXPECT_EQ(definesOf(Kind::Granite, {}),
              (std::vector<std::string>{"POV_PATTERN", "POV_PATTERN_GRANITE", "POV_NOISE"}));
    // Leopard is a sine pattern: no noise unless turbulence moves it.
    EXPECT_EQ(definesOf(Kind::Leopard, {}),
              (std::vector<std::string>{"POV_PATTERN", "POV_PATTERN_LEOPARD"}));
    // Marble and wood read turbulence inside: no warp define, and noise in any case.
    EXPECT_EQ(definesOf(Kind::Marble, {1.0f, 1.0f, 1.0f}),
              (std::vector<std::string>{"POV_PATTERN", "POV_PATTERN_MARBLE", "POV_NOISE"}));
    // Spotted and bumps are bozo's code: one program for the three.
    MaterialParams spotted, bozo;
    spotted.pattern.kind = Kind::Spotted;
    bozo.pattern.kind = Kind::Bozo;
    EXPECT_EQ(MaterialKey::fromParams(spotted), MaterialKey::fromParams(bozo));
    // The widest kind fits the key's pattern field.
    MaterialParams last;
    last.pattern.kind = Kind::Wrinkles;
    EXPECT_EQ(MaterialKey::fromParams(last).pattern(), static_cast<unsigned>(Kind::Wrinkles));
}

TEST(MaterialKey, CrackleReadsTheNoiseTablesAsPigmentAndAsNormal)
{
    using Kind = osgPovMaterial::PatternParams::Kind;
    MaterialParams p;
    p.pattern.kind = Kind::Crackle;
    const MaterialKey key = MaterialKey::fromParams(p);
    // The last kind still fits the key's pattern field.
    EXPECT_EQ(key.pattern(), static_cast<unsigned>(Kind::Crackle));
    // The noise code, for the hash its cell points are picked by (and solid's noise).
    EXPECT_EQ(key.forLightCount(0).defines(),
              (std::vector<std::string>{"POV_PATTERN", "POV_PATTERN_CRACKLE", "POV_NOISE"}));
    MaterialParams bumpy;
    bumpy.normal.pattern.kind = Kind::Crackle;
    const std::vector<std::string> defines = MaterialKey::fromParams(bumpy).defines();
    for (const char* define : {"POV_NORMAL", "POVN_PATTERN", "POVN_PATTERN_CRACKLE", "POVN_NOISE"})
    {
        EXPECT_NE(std::find(defines.begin(), defines.end(), define), defines.end()) << define;
    }
    // Waves, which sits just before crackle, has its own code, and reads no noise.
    MaterialParams waves;
    waves.pattern.kind = Kind::Waves;
    EXPECT_EQ(MaterialKey::fromParams(waves).forLightCount(0).defines(),
              (std::vector<std::string>{"POV_PATTERN", "POV_PATTERN_WAVES"}));
    // Each crackle parameter is part of the material.
    MaterialParams solid = p;
    solid.pattern.crackleSolid = true;
    EXPECT_FALSE(solid == p);
    MaterialParams metric = p;
    metric.pattern.crackleMetric = 1.0f;
    EXPECT_FALSE(metric == p);
}

TEST(MaterialKey, TransparentWhereAnythingShowsThroughOrALayerLiesOver)
{
    MaterialParams opaque;
    EXPECT_FALSE(MaterialKey::fromParams(opaque).has(MaterialKey::Transparent));
    MaterialParams filtered;
    filtered.filter = 0.5f;
    EXPECT_TRUE(filtered.seeThrough());
    EXPECT_TRUE(MaterialKey::fromParams(filtered).has(MaterialKey::Transparent));
    MaterialParams transmitting;
    transmitting.transmit = 0.2f;
    EXPECT_TRUE(MaterialKey::fromParams(transmitting).has(MaterialKey::Transparent));
    // A pattern with one see-through entry (filter in the colour's alpha, or its transmit).
    MaterialParams patterned;
    patterned.pattern.kind = osgPovMaterial::PatternParams::Kind::Checker;
    patterned.pattern.colors = {osg::Vec4(1, 1, 1, 0), osg::Vec4(0, 0, 0, 0)};
    patterned.pattern.transmits = {0.0f, 0.0f};
    EXPECT_FALSE(patterned.seeThrough());
    patterned.pattern.transmits[1] = 1.0f;
    EXPECT_TRUE(patterned.seeThrough());
    // An opaque layer over others is still composited (drawn after them, over their colour).
    MaterialParams layer;
    layer.layer = 1;
    const MaterialKey key = MaterialKey::fromParams(layer);
    EXPECT_TRUE(key.has(MaterialKey::Transparent));
    const std::vector<std::string> defines = key.forLightCount(0).defines();
    EXPECT_NE(std::find(defines.begin(), defines.end(), "POV_TRANSPARENT"), defines.end());
}

TEST(MaterialKey, CrandOnlyWithDiffuse)
{
    MaterialParams grainy;
    grainy.crand = 0.2f;
    const MaterialKey key = MaterialKey::fromParams(grainy);
    EXPECT_TRUE(key.has(MaterialKey::Crand));
    const std::vector<std::string> defines = key.defines();
    EXPECT_NE(std::find(defines.begin(), defines.end(), "POV_CRAND"), defines.end());
    grainy.diffuse = 0.0f;
    EXPECT_FALSE(MaterialKey::fromParams(grainy).has(MaterialKey::Crand));
    grainy.diffuse = 0.6f;
    EXPECT_FALSE(MaterialKey::fromParams(grainy).forLightCount(0).has(MaterialKey::Crand));
}

TEST(MaterialKey, CubeMirrorReflectionHasItsOwnVariant)
{
    osg::ref_ptr<osg::TextureCubeMap> cube = new osg::TextureCubeMap;
    MaterialParams curved;
    curved.reflectionMin.set(0.5f, 0.5f, 0.5f);
    curved.mirrorCube = cube.get();
    const MaterialKey key = MaterialKey::fromParams(curved);
    EXPECT_TRUE(key.has(MaterialKey::Reflection));
    EXPECT_TRUE(key.has(MaterialKey::ReflectionCube));
    const std::vector<std::string> defines = key.forLightCount(0).defines();
    EXPECT_NE(std::find(defines.begin(), defines.end(), "POV_REFLECTION_CUBE"), defines.end());
    MaterialParams flat = curved;
    flat.mirrorCube = nullptr;
    EXPECT_FALSE(MaterialKey::fromParams(flat).has(MaterialKey::ReflectionCube));
}

TEST(MaterialKey, RefractionNeedsAnIorBothCubesAndSeeThrough)
{
    osg::ref_ptr<osg::TextureCubeMap> surroundings = new osg::TextureCubeMap;
    osg::ref_ptr<osg::TextureCubeMap> inside = new osg::TextureCubeMap;
    MaterialParams glass;
    glass.filter = 0.9f;
    glass.ior = 1.5f;
    glass.mirrorCube = surroundings.get();
    glass.insideCube = inside.get();
    const MaterialKey key = MaterialKey::fromParams(glass);
    EXPECT_TRUE(key.has(MaterialKey::Refraction));
    EXPECT_TRUE(key.has(MaterialKey::Transparent));
    EXPECT_FALSE(key.has(MaterialKey::Reflection)) << "no reflection asked";
    EXPECT_TRUE(key.forLightCount(0).has(MaterialKey::Refraction));
    MaterialParams opaque = glass;
    opaque.filter = 0.0f;
    EXPECT_FALSE(MaterialKey::fromParams(opaque).has(MaterialKey::Refraction));
    MaterialParams air = glass;
    air.ior = 1.0f;
    EXPECT_FALSE(MaterialKey::fromParams(air).has(MaterialKey::Refraction));
    MaterialParams noCube = glass;
    noCube.insideCube = nullptr;
    EXPECT_FALSE(MaterialKey::fromParams(noCube).has(MaterialKey::Refraction));
}

// A texture map's entry is weighed by the map's pattern (POV_SELECT_MAP with the pattern's
// POVS_ copy) or, in an average, by one weight; either way also without lights.
TEST(MaterialKey, TextureMapEntriesSelectTheirOwnDefines)
{
    const auto has = [](const MaterialKey& key, const std::string& define)
    {
        const std::vector<std::string> defines = key.defines();
        return std::find(defines.begin(), defines.end(), define) != defines.end();
    };
    MaterialParams plain;
    EXPECT_FALSE(has(MaterialKey::fromParams(plain), "POV_SELECT_MAP"));
    MaterialParams mapped;
    mapped.selectMap.kind = osgPovMaterial::PatternParams::Kind::Bozo;
    const MaterialKey key = MaterialKey::fromParams(mapped);
    EXPECT_TRUE(key.has(MaterialKey::Select));
    EXPECT_TRUE(has(key, "POV_SELECT_MAP"));
    EXPECT_TRUE(has(key.forLightCount(0), "POV_SELECT_MAP"));
    EXPECT_FALSE(has(key, "POV_PATTERN")) << "the entry's own pigment is solid";
    MaterialParams averaged;
    averaged.selectWeight = 0.25f;
    EXPECT_TRUE(has(MaterialKey::fromParams(averaged), "POV_SELECT_MAP"));
    MaterialParams cell;
    cell.selectCell = 1;
    EXPECT_TRUE(has(MaterialKey::fromParams(cell), "POV_SELECT"));
    EXPECT_FALSE(has(MaterialKey::fromParams(cell), "POV_SELECT_MAP"));
}

TEST(MaterialKey, ANormalMapIsItsOwnCodeWhateverTheMapsAmount)
{
    using Kind = osgPovMaterial::PatternParams::Kind;
    MaterialParams mapped;
    mapped.normal.pattern.kind = Kind::Gradient;
    mapped.normal.amount = 0.0f; // unused by a map
    osgPovMaterial::NormalParams entry;
    entry.pattern.kind = Kind::Bumps;
    mapped.normal.map = {entry, entry};
    mapped.normal.mapValues = {0.0f, 1.0f};
    const MaterialKey key = MaterialKey::fromParams(mapped);
    EXPECT_TRUE(key.has(MaterialKey::NormalMap));
    EXPECT_EQ(key.normal(), static_cast<unsigned>(Kind::Gradient));
    const std::vector<std::string> defines = key.defines();
    EXPECT_NE(std::find(defines.begin(), defines.end(), "POVN_NORMAL_MAP"), defines.end());
    // Without lights no normal is drawn; an entry's values make another material.
    EXPECT_FALSE(key.forLightCount(0).has(MaterialKey::NormalMap));
    MaterialParams moved = mapped;
    moved.normal.mapValues[1] = 0.5f;
    EXPECT_TRUE(mapped < moved || moved < mapped);
    // A plain normal of amount 0 tilts nothing: no normal code.
    MaterialParams flat;
    flat.normal.pattern.kind = Kind::Bumps;
    flat.normal.amount = 0.0f;
    EXPECT_EQ(MaterialKey::fromParams(flat).normal(), 0u);
}
