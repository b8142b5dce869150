// SPDX-License-Identifier: MIT
#include "PovviewOptions.h"

#include <gtest/gtest.h>

using namespace osgPov::povview;

namespace
{
bool parse(std::vector<std::string> args, PovviewOptions& o, std::string& error)
{
    return parsePovviewOptions(args, o, error);
}
} // namespace

TEST(PovviewOptions, OwnSpelling)
{
    PovviewOptions o;
    std::string error;
    ASSERT_TRUE(parse({"s.pov", "-o", "x.png", "-W", "64", "-H", "48", "--frames", "3", "--stats",
                       "s.json", "-D", "A=1.5", "-L", "inc", "--backend", "egl"},
                      o, error))
        << error;
    EXPECT_EQ(o.scene, "s.pov");
    EXPECT_EQ(o.output, "x.png");
    EXPECT_EQ(o.width, 64);
    EXPECT_EQ(o.height, 48);
    EXPECT_EQ(o.frames, 3);
    EXPECT_EQ(o.statsPath, "s.json");
    ASSERT_EQ(o.declares.size(), 1u);
    EXPECT_EQ(o.declares[0].first, "A");
    EXPECT_EQ(o.declares[0].second, 1.5);
    EXPECT_EQ(o.libraryPaths, std::vector<std::string>{"inc"});
    EXPECT_EQ(o.backend, osgPov::headless::Backend::Egl);
}

TEST(PovviewOptions, PovRaySpelling)
{
    PovviewOptions o;
    std::string error;
    ASSERT_TRUE(parse({"+W320", "+H240", "+Oout.png", "+Ldir", "Declare=N=2", "+Iscene.pov", "-D"},
                      o, error))
        << error;
    EXPECT_EQ(o.scene, "scene.pov");
    EXPECT_EQ(o.output, "out.png");
    EXPECT_EQ(o.width, 320);
    EXPECT_EQ(o.height, 240);
    EXPECT_EQ(o.libraryPaths, std::vector<std::string>{"dir"});
    ASSERT_EQ(o.declares.size(), 1u);
    EXPECT_EQ(o.declares[0].second, 2.0);
}

TEST(PovviewOptions, BareMinusDIsPovRaysDisplaySwitch)
{
    PovviewOptions o;
    std::string error;
    ASSERT_TRUE(parse({"s.pov", "-D", "Declare=A=1", "-D", "+W10"}, o, error)) << error;
    ASSERT_EQ(o.declares.size(), 1u);
    EXPECT_EQ(o.declares[0].first, "A");
    EXPECT_EQ(o.width, 10);
}

TEST(PovviewOptions, UsageErrors)
{
    for (const std::vector<std::string>& args :
         std::vector<std::vector<std::string>>{{},
                                               {"s.pov", "-W"},
                                               {"s.pov", "-W", "0"},
                                               {"s.pov", "-W", "12x"},
                                               {"s.pov", "--frames", "-1"},
                                               {"s.pov", "-D", "=3"},
                                               {"s.pov", "Declare=A=b"},
                                               {"s.pov", "--backend", "vulkan"},
                                               {"s.pov", "--bogus"}})
    {
        PovviewOptions o;
        std::string error;
        EXPECT_FALSE(parse(args, o, error)) << testing::PrintToString(args);
        EXPECT_FALSE(error.empty());
    }
}

TEST(PovviewOptions, ShadowOptions)
{
    PovviewOptions o;
    std::string error;
    ASSERT_TRUE(parse(
        {"s.pov", "--shadows", "dynamic", "--shadow-map-size", "512", "--shadow-area-samples", "9"},
        o, error))
        << error;
    EXPECT_TRUE(o.shadows);
    EXPECT_TRUE(o.shadowsEveryFrame);
    EXPECT_EQ(o.shadowMapSize, 512u);
    EXPECT_EQ(o.shadowAreaSamples, 9u);
    PovviewOptions off;
    ASSERT_TRUE(parse({"s.pov", "--shadows", "off"}, off, error)) << error;
    EXPECT_FALSE(off.shadows);
    PovviewOptions bad;
    EXPECT_FALSE(parse({"s.pov", "--shadows", "maybe"}, bad, error));
    PovviewOptions small;
    EXPECT_FALSE(parse({"s.pov", "--shadow-map-size", "32"}, small, error));
    EXPECT_EQ(error, "--shadow-map-size expects 64 to 16384");
}

TEST(PovviewOptions, SphereImpostors)
{
    PovviewOptions o;
    std::string error;
    EXPECT_TRUE(o.sphereImpostors);
    ASSERT_TRUE(parse({"s.pov", "--sphere-impostors", "off"}, o, error)) << error;
    EXPECT_FALSE(o.sphereImpostors);
    PovviewOptions bad;
    EXPECT_FALSE(parse({"s.pov", "--sphere-impostors", "maybe"}, bad, error));
    EXPECT_EQ(error, "--sphere-impostors expects on or off");
}
