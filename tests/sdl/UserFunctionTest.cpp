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

TEST(UserFunction, UAndVNameTheFirstTwoDefaultParameters)
{
    // povray prints 321.000 for F(1, 2, 3): a parametric's functions are written so.
    EXPECT_DOUBLE_EQ(radiusOf("#declare F = function { u + 10 * v + 100 * z }", "F(1, 2, 3)"),
                     321.0);
    // Declared parameters have no such aliases.
    auto r = run("#declare F = function(a, b) { u + a }\nsphere { 0, F(1, 2) }");
    EXPECT_FALSE(r->scene);
    EXPECT_NE(r->error().find("'u'"), std::string::npos) << r->error();
}

TEST(UserFunction, TransformFunctionsGiveThePointMoved)
{
    // povray: transforms.inc's vtransform and vinv_transform (function { transform { T } })
    // print 1.567425379, 3.578118965, 10.281744243 and 1, 2, 3; a component taken inside
    // another function 24.141607450.
    const std::string decl =
        "#include \"transforms.inc\"\n"
        "#declare T = transform { rotate <10, 20, 30> scale <1, 2, 3> translate <0.5, -1, 2> }\n"
        "#declare F = function { transform { T } }\n"
        "#declare G = function(x, y, z) { F(x, y, z).y + F(x, y, z).z * 2 }\n"
        "#declare P = vtransform(<1, 2, 3>, T);\n"
        "#declare Q = vinv_transform(P, T);";
    EXPECT_NEAR(radiusOf(decl, "P.x"), 1.567425379, 1e-9);
    EXPECT_NEAR(radiusOf(decl, "P.y"), 3.578118965, 1e-9);
    EXPECT_NEAR(radiusOf(decl, "P.z"), 10.281744243, 1e-9);
    EXPECT_NEAR(radiusOf(decl, "Q.x + 10 * Q.y + 100 * Q.z"), 321.0, 1e-9);
    EXPECT_NEAR(radiusOf(decl, "G(1, 2, 3)"), 24.141607450, 1e-9);
    // A vector has no fourth component.
    auto r = run(decl + "\n#declare H = function { F(x, y, z).filter }\nsphere { 0, H(1, 2, 3) }");
    EXPECT_FALSE(r->scene);
    EXPECT_NE(r->error().find("gives a vector"), std::string::npos) << r->error();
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
                  .find("the function calls itself"),
              std::string::npos);
}

TEST(UserFunction, PatternFunctionsAsPovRay)
{
    // povray 3.7.0.10: C 0 1, H 0 2 1, B 0.652129573, G 0.6 0.3 0.7, sine_wave 0.975528258.
    const std::string decl = "#declare C = function { pattern { checker } }\n"
                             "#declare H = function { pattern { hexagon } }\n"
                             "#declare B = function { pattern { bozo scale 0.3 } }\n"
                             "#declare G = function { pattern { gradient x frequency 2 } }\n"
                             "#declare G2 = function { pattern { gradient x } }\n"
                             "#declare S = function { pattern { gradient x sine_wave } }\n";
    EXPECT_DOUBLE_EQ(radiusOf(decl, "C(0.5, 0.5, 0.5)"), 0.0);
    EXPECT_DOUBLE_EQ(radiusOf(decl, "C(1.5, 0.5, 0.5)"), 1.0);
    EXPECT_DOUBLE_EQ(radiusOf(decl, "H(1.5, 0.5, 0.5)"), 2.0);
    EXPECT_DOUBLE_EQ(radiusOf(decl, "H(0.8, 0.5, 1.5)"), 1.0);
    EXPECT_NEAR(radiusOf(decl, "B(0.1, 0.2, 0.3)"), 0.652129573, 1e-9);
    EXPECT_NEAR(radiusOf(decl, "G(0.3, 0, 0)"), 0.6, 1e-12);
    EXPECT_NEAR(radiusOf(decl, "G2(1.3, 0, 0)"), 0.3, 1e-12);
    EXPECT_NEAR(radiusOf(decl, "G2(-0.3, 0, 0)"), 0.7, 1e-12);
    EXPECT_NEAR(radiusOf(decl, "S(0.3, 0, 0)"), 0.975528258, 1e-9);
}

TEST(UserFunction, PigmentFunctionsGiveColours)
{
    // povray 3.7.0.10: P(0.25, 0, 0) = <0.75, 0, 0.25, 0, 0.125>, .gray 0.25125, Q 26.50125.
    const std::string decl =
        "#declare P = function { pigment { gradient x color_map { [0 rgb <1,0,0>] "
        "[1 rgb <0,0,1> transmit 0.5] } } }\n"
        "#declare Q = function { P(x,y,z).gray + P(x,y,z).transmit * 10 + P(x,y,z).blue * 100 "
        "}\n";
    EXPECT_NEAR(radiusOf(decl, "P(0.25, 0, 0).red"), 0.75, 1e-12);
    EXPECT_NEAR(radiusOf(decl, "P(0.25, 0, 0).transmit"), 0.125, 1e-12);
    EXPECT_NEAR(radiusOf(decl, "Q(0.25, 0, 0)"), 26.50125, 1e-9);
    EXPECT_NE(run(decl + "#declare R = function { P(x, y, z) + 1 }\nsphere { 0, R(0, 0, 0) }")
                  ->error()
                  .find("'P' gives a colour"),
              std::string::npos);
}

TEST(UserFunction, InternalFunctionsThroughFunctionsInc)
{
    // povray 3.7.0.10 prints f_sphere(0.3, 0.2, 0.1, 1) = -0.625834261 and
    // f_rounded_box(0.6, 0.1, 0.2, 0.1, 0.5, 0.5, 0.5) = 0.1.
    const std::string decl = "#include \"functions.inc\"\n";
    EXPECT_NEAR(radiusOf(decl, "-f_sphere(0.3, 0.2, 0.1, 1)"), 0.625834261, 1e-9);
    EXPECT_NE(run(decl + "sphere { 0, f_sphere(1, 2, 3) }")->error().find("takes 4 arguments"),
              std::string::npos);
}

TEST(UserFunction, CallChainsTooDeepAreErrorsNotStackOverflows)
{
    std::string decl = "#declare F0 = function(a) { a + 1 }\n";
    for (int i = 1; i <= 150; ++i)
    {
        decl += "#declare F" + std::to_string(i) + " = function(a) { F" + std::to_string(i - 1) +
                "(a) }\n";
    }
    EXPECT_DOUBLE_EQ(radiusOf(decl, "F90(1)"), 2.0);
    EXPECT_NE(run(decl + "sphere { 0, F150(1) }")->error().find("more than 100 deep"),
              std::string::npos);
}

TEST(UserFunction, AFunctionCallsWhatItsNamesHoldWhereItIsWritten)
{
    // math.inc's Gradient_Length passes `function { __Gradient_Fn(x, y, z) }` to vGradient,
    // whose own parameter is __Gradient_Fn: the body calls the outer one (povray: 4), not
    // itself.
    const std::string decl = "#macro Inner(F, V) F(V, 0, 0) #end\n"
                             "#macro Outer(F, V) Inner(function { F(x, y, z) * 2 }, V) #end\n"
                             "#declare G = function { x + 1 }\n";
    EXPECT_DOUBLE_EQ(radiusOf(decl, "Outer(G, 1)"), 4.0);
}

TEST(UserFunction, NoiseReadsTheScenesGenerator)
{
    // povray 3.7.0.10 prints 1.710621975176 and 0.855310987588 (generator 1, not 2).
    const std::string decl = "#include \"functions.inc\"\n"
                             "global_settings { noise_generator 1 }\n"
                             "#declare F = function { f_noise3d(x, y, z) * 2 }\n";
    EXPECT_NEAR(radiusOf(decl, "F(0.3, 0.7, 1.1)"), 1.710621975176, 1e-11);
    EXPECT_NEAR(radiusOf(decl, "f_noise3d(0.3, 0.7, 1.1)"), 0.855310987588, 1e-11);
}

TEST(UserFunction, BadInternalIndicesAndEmptyBodiesSayWhy)
{
    // internal(1e300) once converted to an int the way C++ leaves undefined (UBSan found it).
    EXPECT_NE(run("#declare F = function { internal(1e300) }\nsphere { 0, F(1, 2, 3) }")
                  ->error()
                  .find("is none of POV-Ray's"),
              std::string::npos);
    EXPECT_NE(run("#declare F = function { internal(77) }\nsphere { 0, F(1, 2, 3) }")
                  ->error()
                  .find("internal function 77"),
              std::string::npos);
    EXPECT_NE(run("#declare F = function { }\nsphere { 0, F(1, 2, 3) }")->error().find("empty"),
              std::string::npos);
}

TEST(UserFunction, EachFunctionWrittenInAMacroArgumentIsItsOwn)
{
    // incdemo/math.pov plots several functions through one macro: each call's function is
    // a new item that may take the address of the one before it (POV-Ray: 20, 200, 3).
    const std::string plot = "#macro At2(Func) #declare R = R + Func(2); #end\n"
                             "#declare R = 0;\n";
    EXPECT_DOUBLE_EQ(radiusOf(plot + "At2(function (x) { x * 10 })", "R"), 20.0);
    EXPECT_DOUBLE_EQ(radiusOf(plot + "At2(function (x) { x * 10 })\n"
                                     "At2(function (x) { x * 100 })\n"
                                     "#declare A = function (x) { x + 1 };\nAt2(A)",
                              "R"),
                     223.0);
}
