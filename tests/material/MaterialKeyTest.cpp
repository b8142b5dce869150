// SPDX-License-Identifier: MIT
#include <osgPovMaterial/MaterialKey>

#include <gtest/gtest.h>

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
