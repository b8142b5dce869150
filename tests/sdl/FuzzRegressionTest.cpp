// SPDX-License-Identifier: MIT
// Every input the fuzzer ever crashed on (tests/fuzz/regressions) must now parse or stop with
// a diagnostic; under the sanitizer build any memory error fails the test.
#include "sdl/Parse.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace osgPov;

TEST(FuzzRegressions, EachFormerCrashParsesOrReportsAnError)
{
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(OSGPOV_SOURCE_DIR) / "tests" / "fuzz" / "regressions";
    int inputs = 0;
    for (const fs::directory_entry& entry : fs::directory_iterator(dir))
    {
        if (!entry.is_regular_file() || entry.path().filename() == "README")
        {
            continue;
        }
        std::ifstream in(entry.path(), std::ios::binary);
        std::stringstream text;
        text << in.rdbuf();
        scene::SourceManager sources;
        scene::CollectingSink sink;
        sdl::ParseOptions options;
        options.limits.loopIterations = 20000;
        options.limits.seconds = 5.0;
        const auto scene = sdl::parseSceneText(entry.path().filename().string(), text.str(),
                                               options, sources, sink);
        // Either outcome is fine; a failed parse must say why.
        EXPECT_TRUE(scene.has_value() || sink.hasErrors()) << entry.path();
        ++inputs;
    }
    EXPECT_GT(inputs, 0) << "no regression inputs in " << dir;
}
