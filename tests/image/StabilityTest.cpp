// SPDX-License-Identifier: MIT
// Numerical stability (issue #5): scenes at and past the extremes of finishes, lights,
// patterns, normals, fog and scale render into a 32-bit float target with the working colour
// neither clamped nor encoded (`povview --float-check`), and every value must be finite. Those
// POV-Ray still draws smoothly are also compared with its render (PSNR bound = measured − 1.5).

#include "BoundedScenes.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>

using namespace osgPov::imagetest;

namespace
{

/// povview's --float-check figures for `scene` (a path under tests/image/).
nlohmann::json floatCheck(const std::string& scene)
{
    const std::string dir = outDir("float-" + std::filesystem::path(scene).stem().string());
    std::filesystem::create_directories(dir);
    const std::string stats = dir + "/stats.json";
    const std::string command = std::string("'") + OSGPOV_POVVIEW + "' '" + OSGPOV_SOURCE_DIR +
                                "/tests/image/" + scene + "' -W 160 -H 120 --frames 1 " +
                                "--float-check -o '" + dir + "/linear.png' --stats '" + stats +
                                "' 2>'" + dir + "/povview.log'";
    if (std::system(command.c_str()) != 0)
    {
        ADD_FAILURE() << "povview failed: " << dir << "/povview.log";
        return {};
    }
    std::ifstream in(stats);
    return nlohmann::json::parse(in, nullptr, false);
}

class FloatTarget : public testing::TestWithParam<const char*>
{
};

TEST_P(FloatTarget, EveryValueIsFinite)
{
    const nlohmann::json stats = floatCheck(GetParam());
    ASSERT_TRUE(stats.contains("float")) << stats.dump();
    const nlohmann::json& f = stats["float"];
    EXPECT_EQ(f["values"].get<int>(), 160 * 120 * 3);
    EXPECT_EQ(f["non_finite"].get<int>(), 0) << GetParam();
    EXPECT_TRUE(f["min"].is_number() && f["max"].is_number()) << f.dump();
}

INSTANTIATE_TEST_SUITE_P(ImageTest, FloatTarget,
                         testing::Values("stability/finish.pov", "stability/patterns.pov",
                                         "stability/chaos.pov", "shadows/tiny.pov",
                                         "shadows/huge.pov", "fog/ground.pov"),
                         [](const testing::TestParamInfo<const char*>& info)
                         {
                             std::string name = std::filesystem::path(info.param).stem().string();
                             return name;
                         });

// Measured with `build/bin/povcompare tests/image/stability/X.pov -W 160 -H 120`.
const std::vector<BoundedScene> stableScenes = {
    {"finish", 64.2},   // 65.77 dB
    {"patterns", 45.1}, // 46.68 dB
};

class StableScene : public testing::TestWithParam<BoundedScene>
{
};

TEST_P(StableScene, MatchesPovRay)
{
    expectWithinBound("stability", GetParam());
}

INSTANTIATE_TEST_SUITE_P(ImageTest, StableScene, testing::ValuesIn(stableScenes), sceneName);

} // namespace
