// SPDX-License-Identifier: MIT
// Declared functions called from SDL expressions. Expected values were printed by POV-Ray
// 3.7.0.10 for the same scene (`povray -D +W1 +H1`, #debug with str()).
#include "sdl/Parse.h"

#include <gtest/gtest.h>

using namespace osgPov;

namespace
{
struct Run
{
    scene::SourceManager sources;
    scene::CollectingSink sink;
    std::optional<scene::Scene> scene;
    std::string error() const
    {
        const scene::Diagnostic* d = sink.firstError();
        return d ? scene::formatDiagnostic(sources, *d) : std::string();
    }
};

std::unique_ptr<Run> run(const std::string& text)
{
    auto r = std::make_unique<Run>();
    r->scene = sdl::parseSceneText("fn.pov", text, sdl::ParseOptions{}, r->sources, r->sink);
    return r;
}

double radiusOf(const std::string& declarations, const std::string& expression)
{
    auto r = run(declarations + "\nsphere { 0, " + expression + " }");
    EXPECT_TRUE(r->scene) << r->error();
    return r->scene ? std::get<scene::Sphere>(r->scene->objects.at(0).shape).radius : -1.0;
}
} // namespace

TEST(UserFunction, DefaultParametersAndDeclaredFloats)
{
    // POV-Ray prints 8.000 for F(1, 3, -4).
    const std::string decl = "#declare K = 2;\n#declare Sq = function(a) { a*a }\n"
                             "#declare F = function { x*K + Sq(y) - abs(z) + select(x, -1, 1) }";
    EXPECT_DOUBLE_EQ(radiusOf(decl, "F(1, 3, -4)"), 8.0);
    EXPECT_DOUBLE_EQ(radiusOf(decl, "Sq(1.5)"), 2.25);
}

TEST(UserFunction, DeclaredFloatsAreCapturedWhenTheFunctionIsDeclared)
{
    EXPECT_DOUBLE_EQ(
        radiusOf("#declare K = 2; #declare F = function { K * x } #declare K = 10;", "F(3, 0, 0)"),
        6.0);
}

TEST(UserFunction, OperatorsAndPrecedence)
{
    EXPECT_DOUBLE_EQ(radiusOf("#declare F = function(a, b) { a + b * 2 - -a / 4 }", "F(4, 3)"),
                     11.0);
    EXPECT_DOUBLE_EQ(
        radiusOf("#declare F = function(a) { (a < 2) + (a >= 2) * 10 + !a }", "F(3) + F(1)"), 11.0);
    EXPECT_DOUBLE_EQ(
        radiusOf("#declare F = function(a, b) { (a > 0) & (b > 0) | 0 }", "F(1, 2) + 1"), 2.0);
}

TEST(UserFunction, ErrorsSayWhereTheyCameFrom)
{
    EXPECT_NE(run("#declare F = function(a) { a }\nsphere { 0, F(1, 2) }")
                  ->error()
                  .find("fn.pov:2:13: error: function 'F' takes 1 arguments, not 2"),
              std::string::npos);
    EXPECT_NE(
        run("#declare F = function(a) { a ? 1 : 2 }\nsphere { 0, F(1) }")->error().find("select()"),
        std::string::npos);
    EXPECT_NE(run("#declare F = function(a) { G(a) }\nsphere { 0, F(1) }")
                  ->error()
                  .find("'G' is not a function here"),
              std::string::npos);
    EXPECT_NE(run("#declare F = function(a) { F(a) }\nsphere { 0, F(1) }")
                  ->error()
                  .find("nested more than 200 deep"),
              std::string::npos);
}
