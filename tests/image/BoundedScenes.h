// SPDX-License-Identifier: MIT
#pragma once
// The shape most image tests share: scenes of one folder, each with a PSNR bound (measured less
// a margin), and mistakes — mutated copies of a scene that stand for a wrong implementation —
// whose PSNR must fall below their scene's bound, which proves the bound tight.

#include "ImageCompare.h"

#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

namespace osgPov::imagetest
{

/// A scene of a test folder and the least PSNR it must reach against POV-Ray.
struct BoundedScene
{
    const char* name;
    double bound;
};

inline void PrintTo(const BoundedScene& s, std::ostream* os)
{
    *os << s.name;
}

/// osgPov renders `scene` with `from` replaced by `to`: `what` names the mistake.
struct SceneMistake
{
    const char* scene;
    const char* from;
    const char* to;
    const char* what;
};

inline void PrintTo(const SceneMistake& m, std::ostream* os)
{
    *os << m.what;
}

/// `folder/NAME.pov` reaches its bound.
inline void expectWithinBound(const std::string& folder, const BoundedScene& s)
{
    const compare::ComparisonReport r =
        compare(folder + "/" + s.name + ".pov", folder + "-" + s.name);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_GE(r.metrics.psnr, s.bound);
}

/// The mistake falls below the bound of its scene among `scenes`.
inline void expectCaught(const std::string& folder, const std::vector<BoundedScene>& scenes,
                         const SceneMistake& m)
{
    double bound = 0.0;
    bool found = false;
    for (const BoundedScene& s : scenes)
    {
        if (std::string(s.name) == m.scene)
        {
            bound = s.bound;
            found = true;
        }
    }
    ASSERT_TRUE(found) << m.scene;
    const compare::ComparisonReport r =
        compareMutated(folder + "/" + m.scene + ".pov", m.from, m.to, folder + "-wrong-" + m.what);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_LT(r.metrics.psnr, bound) << m.what;
}

/// Test names from the scene's or mistake's name.
inline std::string sceneName(const testing::TestParamInfo<BoundedScene>& info)
{
    return info.param.name;
}
inline std::string mistakeName(const testing::TestParamInfo<SceneMistake>& info)
{
    return info.param.what;
}

} // namespace osgPov::imagetest
