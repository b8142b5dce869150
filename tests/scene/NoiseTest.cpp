// SPDX-License-Identifier: MIT
// scene/Noise.h against POV-Ray itself: each test writes a probe scene that prints povray's
// f_noise3d and vturbulence at random points (#write, 15 decimals), runs povray on it, and
// compares our values with povray's.
#include "scene/Noise.h"
#include "scene/Pattern.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{

using osgPov::scene::NoiseGenerator;
using osgPov::scene::TurbulenceParams;

std::vector<glm::dvec3> randomPoints(int n, double extent, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-extent, extent);
    std::vector<glm::dvec3> points;
    for (int i = 0; i < n; ++i)
    {
        points.emplace_back(u(rng), u(rng), u(rng));
    }
    return points;
}

/// One line of numbers per point: `expression` with P replaced by the point, from povray.
std::vector<std::vector<double>> povrayValues(const std::string& globals,
                                              const std::string& expression,
                                              const std::vector<glm::dvec3>& points,
                                              const std::string& prelude = "")
{
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() /
        ("osgpov-noise-" +
         std::to_string(std::hash<std::string>()(globals + expression + prelude)));
    std::filesystem::create_directories(dir);
    {
        std::ofstream pov(dir / "probe.pov");
        pov.precision(17);
        pov << "#version 3.7;\nglobal_settings { " << globals << " }\n"
            << "#include \"functions.inc\"\n"
            << prelude << "\n#fopen F \"values.txt\" write\n";
        for (const glm::dvec3& p : points)
        {
            std::ostringstream point;
            point.precision(17);
            point << "<" << p.x << ", " << p.y << ", " << p.z << ">";
            std::string e = expression;
            for (std::size_t at; (at = e.find('P')) != std::string::npos;)
            {
                e.replace(at, 1, point.str());
            }
            pov << "#write (F, " << e << ", \"\\n\")\n";
        }
        pov << "#fclose F\n";
    }
    const std::string command =
        "cd '" + dir.string() + "' && povray +Iprobe.pov -D -GA -W8 -H8 >povray.log 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << "povray failed, see " << dir / "povray.log";
    std::vector<std::vector<double>> rows;
    std::ifstream in(dir / "values.txt");
    for (std::string line; std::getline(in, line);)
    {
        std::istringstream fields(line);
        std::vector<double> row;
        for (double v; fields >> v;)
        {
            row.push_back(v);
        }
        rows.push_back(row);
    }
    EXPECT_EQ(rows.size(), points.size());
    return rows;
}

TEST(Noise, HashTableIsTwoCopiesOfAPermutation)
{
    const auto& hash = osgPov::scene::noiseHashTable();
    std::vector<int> seen(4096, 0);
    for (int i = 0; i < 4096; ++i)
    {
        ASSERT_LT(hash[i], 4096);
        ++seen[hash[i]];
        EXPECT_EQ(hash[i], hash[i + 4096]);
    }
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), 4096);
    // Not the identity: the shuffle ran.
    int fixed = 0;
    for (int i = 0; i < 4096; ++i)
    {
        fixed += hash[i] == i;
    }
    EXPECT_LT(fixed, 20);
}

TEST(Noise, StaysInTheUnitRangeAndIsContinuous)
{
    for (NoiseGenerator g :
         {NoiseGenerator::Original, NoiseGenerator::RangeCorrected, NoiseGenerator::Perlin})
    {
        for (const glm::dvec3& p : randomPoints(2000, 1e4, 3))
        {
            const double n = osgPov::scene::noise(p, g);
            ASSERT_GE(n, 0.0);
            ASSERT_LE(n, 1.0);
            // Lipschitz across a cell boundary and within cells: no jumps.
            const double step = osgPov::scene::noise(p + glm::dvec3(1e-6, 0.0, 0.0), g);
            ASSERT_LT(std::abs(step - n), 1e-4) << p.x << " " << p.y << " " << p.z;
        }
    }
}

TEST(Noise, MatchesPovrayForEachGenerator)
{
    const std::vector<glm::dvec3> points = randomPoints(150, 60.0, 11);
    for (int g = 1; g <= 3; ++g)
    {
        const auto rows = povrayValues("noise_generator " + std::to_string(g),
                                       "str(f_noise3d(P.x, P.y, P.z), 0, 15)", points);
        ASSERT_EQ(rows.size(), points.size());
        double worst = 0.0;
        for (std::size_t i = 0; i < points.size(); ++i)
        {
            ASSERT_EQ(rows[i].size(), 1u);
            worst = std::max(
                worst, std::abs(osgPov::scene::noise(points[i], static_cast<NoiseGenerator>(g)) -
                                rows[i][0]));
        }
        EXPECT_LT(worst, 1e-12) << "generator " << g;
    }
}

TEST(Noise, VectorTurbulenceMatchesPovray)
{
    const std::vector<glm::dvec3> points = randomPoints(150, 30.0, 5);
    const std::vector<TurbulenceParams> sets = {
        {1, 2.0, 0.5}, {6, 2.0, 0.5}, {3, 2.7, 0.5}, {3, 2.0, 0.8}};
    for (const TurbulenceParams& t : sets)
    {
        std::ostringstream e;
        e << "vstr(3, vturbulence(" << t.lambda << ", " << t.omega << ", " << t.octaves
          << ", P), \" \", 0, 15)";
        const auto rows = povrayValues("", e.str(), points);
        ASSERT_EQ(rows.size(), points.size());
        double worst = 0.0;
        for (std::size_t i = 0; i < points.size(); ++i)
        {
            ASSERT_EQ(rows[i].size(), 3u);
            // POV-Ray keeps lambda and omega as 32-bit floats.
            const glm::dvec3 mine =
                osgPov::scene::dturbulence(points[i], osgPov::scene::storedTurbulence(t));
            for (int c = 0; c < 3; ++c)
            {
                worst = std::max(worst, std::abs(mine[c] - rows[i][c]));
            }
        }
        EXPECT_LT(worst, 1e-12) << "octaves " << t.octaves;
    }
}

/// A noise pattern as SDL (`pattern { SDL }` in a povray function) and as our Pattern.
struct NoisePatternCase
{
    const char* sdl;
    osgPov::scene::Pattern pattern;
};

osgPov::scene::Pattern makePattern(osgPov::scene::PatternKind kind)
{
    osgPov::scene::Pattern p;
    p.kind = kind;
    if (kind == osgPov::scene::PatternKind::Marble || kind == osgPov::scene::PatternKind::Wood)
    {
        p.wave = osgPov::scene::Wave::Triangle;
    }
    return p;
}

TEST(NoisePattern, ValuesMatchPovray)
{
    using osgPov::scene::PatternKind;
    std::vector<NoisePatternCase> cases;
    for (const auto& [sdl, kind] :
         std::vector<std::pair<const char*, PatternKind>>{{"bozo", PatternKind::Bozo},
                                                          {"spotted", PatternKind::Spotted},
                                                          {"bumps", PatternKind::Bumps},
                                                          {"dents", PatternKind::Dents},
                                                          {"granite", PatternKind::Granite},
                                                          {"leopard", PatternKind::Leopard},
                                                          {"marble", PatternKind::Marble},
                                                          {"wood", PatternKind::Wood},
                                                          {"agate", PatternKind::Agate},
                                                          {"wrinkles", PatternKind::Wrinkles}})
    {
        cases.push_back({sdl, makePattern(kind)});
    }
    auto turbulent = [](PatternKind kind, glm::dvec3 amount, osgPov::scene::TurbulenceParams t)
    {
        osgPov::scene::Pattern p = makePattern(kind);
        p.turbulence = amount;
        p.turbulenceParams = t;
        return p;
    };
    cases.push_back(
        {"marble turbulence 0.8", turbulent(PatternKind::Marble, glm::dvec3(0.8), {6, 2.0, 0.5})});
    cases.push_back({"wood turbulence <0.1, 0.2, 0.3> octaves 3",
                     turbulent(PatternKind::Wood, {0.1, 0.2, 0.3}, {3, 2.0, 0.5})});
    cases.push_back({"granite turbulence 0.5 omega 0.6 lambda 2.2",
                     turbulent(PatternKind::Granite, glm::dvec3(0.5), {6, 2.2, 0.6})});
    cases.push_back({"checker turbulence <0.5, 0.2, 0.9>",
                     turbulent(PatternKind::Checker, {0.5, 0.2, 0.9}, {6, 2.0, 0.5})});
    osgPov::scene::Pattern agate = turbulent(PatternKind::Agate, glm::dvec3(0.3), {4, 2.0, 0.5});
    agate.agateTurb = 0.6;
    cases.push_back({"agate agate_turb 0.6 turbulence 0.3 octaves 4", agate});
    osgPov::scene::Pattern own = makePattern(PatternKind::Wrinkles);
    own.noiseGenerator = 1;
    cases.push_back({"wrinkles noise_generator 1", own});

    const std::vector<glm::dvec3> points = randomPoints(60, 8.0, 17);
    std::string prelude;
    std::string expression = "concat(";
    for (std::size_t i = 0; i < cases.size(); ++i)
    {
        prelude +=
            "#declare F" + std::to_string(i) + " = function { pattern { " + cases[i].sdl + " } }\n";
        expression += std::string(i ? ", \" \", " : "") + "str(F" + std::to_string(i) +
                      "(P.x, P.y, P.z), 0, 15)";
    }
    expression += ")";
    const auto rows = povrayValues("", expression, points, prelude);
    ASSERT_EQ(rows.size(), points.size());
    for (std::size_t c = 0; c < cases.size(); ++c)
    {
        double worst = 0.0;
        for (std::size_t i = 0; i < points.size(); ++i)
        {
            ASSERT_EQ(rows[i].size(), cases.size());
            const osgPov::scene::Pattern& p = cases[c].pattern;
            const double raw = osgPov::scene::patternValue(p, points[i]);
            const double mine =
                osgPov::scene::listSize(p.kind) > 0 ? raw : osgPov::scene::mapInput(p, raw);
            worst = std::max(worst, std::abs(mine - rows[i][c]));
        }
        EXPECT_LT(worst, 1e-9) << cases[c].sdl;
    }
}

} // namespace
