// SPDX-License-Identifier: MIT
#pragma once
// What every image test does: POV-Ray and osgPov render a scene of tests/image/ at 160×120
// and the report compares them; a mutated copy stands for a formula-level mistake.

#include "Comparison.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace osgPov::imagetest
{

inline std::string outDir(const std::string& name)
{
    return std::string(OSGPOV_BINARY_DIR) + "/tests/image/" + name;
}

/// POV-Ray renders `scene` (a path under tests/image/); osgPov renders `osgScene` when given,
/// with `povviewArgs` (--shadows off ...).
inline compare::ComparisonReport compare(const std::string& scene, const std::string& name,
                                         const std::string& osgScene = {},
                                         const std::vector<std::string>& povviewArgs = {})
{
    compare::ComparisonRequest r;
    r.scene = std::string(OSGPOV_SOURCE_DIR) + "/tests/image/" + scene;
    r.osgScene = osgScene;
    r.width = 160;
    r.height = 120;
    r.frames = 1;
    r.outDir = outDir(name);
    r.povviewExecutable = OSGPOV_POVVIEW;
    r.povviewArgs = povviewArgs;
    if (!osgScene.empty())
    {
        // The mutated copy includes what the scene includes.
        r.libraryPaths.push_back(std::filesystem::path(r.scene).parent_path().string());
    }
    compare::ComparisonReport report = compare::runComparison(r);
    if (report.ok)
    {
        std::cout << compare::summaryLine(r, report) << '\n';
    }
    return report;
}

/// osgPov renders `scene` with `from` replaced by `to`; POV-Ray renders the scene as written.
inline compare::ComparisonReport compareMutated(const std::string& scene, const std::string& from,
                                                const std::string& to, const std::string& name)
{
    std::ifstream in(std::string(OSGPOV_SOURCE_DIR) + "/tests/image/" + scene);
    std::stringstream text;
    text << in.rdbuf();
    std::string source = text.str();
    const std::size_t at = source.find(from);
    EXPECT_NE(at, std::string::npos) << "'" << from << "' not in " << scene;
    if (at != std::string::npos)
    {
        source.replace(at, from.size(), to);
    }
    std::filesystem::create_directories(outDir(name));
    const std::string mutated = outDir(name) + "/mutated.pov";
    std::ofstream(mutated) << source;
    return compare(scene, name, mutated);
}

} // namespace osgPov::imagetest
