// SPDX-License-Identifier: MIT
// POV-Ray 3.7's built-in functions and constants (sdl/BuiltinFunctions.h) through
// sdl::parseSceneText: values are read back from sphere centres or from #debug lines.
// Expected strings marked "povray" are what POV-Ray 3.7.0.10 printed for the same SDL
// (`povray -D +W1 +H1 +Itest.pov` with `#debug concat(...)` lines); the others come from the
// formulas in the comments.
#include "sdl/BuiltinFunctions.h"
#include "TestScene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace osgPov;

namespace
{

struct Result : sdltest::TestScene
{
    using TestScene::TestScene;

    std::vector<std::string> warnings() const
    {
        std::vector<std::string> out;
        for (const scene::Diagnostic& d : sink.diagnostics())
        {
            if (d.severity == scene::Severity::Warning)
            {
                out.push_back(scene::formatDiagnostic(sources, d));
            }
        }
        return out;
    }

    /// The centre of each sphere, in order.
    std::vector<glm::dvec3> centres() const
    {
        std::vector<glm::dvec3> out;
        for (const scene::Object& o : scene->objects)
        {
            if (const auto* s = std::get_if<scene::Sphere>(&o.shape))
            {
                out.push_back(s->center);
            }
        }
        return out;
    }
};

std::unique_ptr<Result> run(const std::string& text, const sdl::ParseOptions& options = {})
{
    return std::make_unique<Result>(text, options);
}

/// Each expression as the x of a sphere centre: `sphere { <E, 0, 0>, 1 }`.
std::vector<double> floats(const std::vector<std::string>& expressions,
                           const std::string& prelude = "")
{
    std::string text = prelude;
    for (const std::string& e : expressions)
    {
        text += "sphere { <" + e + ", 0, 0>, 1 }\n";
    }
    auto r = run(text);
    EXPECT_TRUE(r->scene) << r->firstError();
    std::vector<double> out;
    if (r->scene)
    {
        for (const glm::dvec3& c : r->centres())
        {
            out.push_back(c.x);
        }
    }
    return out;
}

/// Each string expression through #debug.
std::vector<std::string> strings(const std::vector<std::string>& expressions,
                                 const std::string& prelude = "")
{
    std::string text = prelude;
    for (const std::string& e : expressions)
    {
        text += "#debug " + e + "\n";
    }
    auto r = run(text);
    EXPECT_TRUE(r->scene) << r->firstError();
    return r->debug();
}

/// Expects the parse to fail with its first error at `place` ("line:column") naming `text`.
void expectError(const std::string& scene, const std::string& place, const std::string& text)
{
    run(scene)->expectFirstError(place, text);
}

constexpr double eps = 1e-12;

} // namespace

TEST(BuiltinFunctions, FloatFunctionsFollowTheirFormulas)
{
    const std::vector<double> v =
        floats({"abs(-2.5)",   "ceil(1.2)", "floor(-1.2)", "sqrt(16)",     "pow(2, 10)",  "exp(1)",
                "ln(exp(2))",  "log(1000)", "degrees(pi)", "radians(180)", "sin(pi / 2)", "cos(0)",
                "tan(pi / 4)", "atan(1)",   "atan2(1, 1)", "asin(1)",      "acos(-1)",    "sinh(1)",
                "cosh(1)",     "tanh(0.5)", "asinh(1)",    "acosh(2)",     "atanh(0.5)"});
    const std::vector<double> expected = {2.5,
                                          2,
                                          -2,
                                          4,
                                          1024,
                                          std::exp(1.0),
                                          2,
                                          3,
                                          180,
                                          M_PI,
                                          1,
                                          1,
                                          1,
                                          M_PI / 4,
                                          M_PI / 4,
                                          M_PI / 2,
                                          M_PI,
                                          std::sinh(1.0),
                                          std::cosh(1.0),
                                          std::tanh(0.5),
                                          std::asinh(1.0),
                                          std::acosh(2.0),
                                          std::atanh(0.5)};
    ASSERT_EQ(v.size(), expected.size());
    for (std::size_t i = 0; i < v.size(); ++i)
    {
        EXPECT_NEAR(v[i], expected[i], 1e-12) << "expression " << i;
    }
}

TEST(BuiltinFunctions, IntegerFunctionsTruncateAsPovRay)
{
    // povray: div(7,-2) = -3, mod(-7,2) = -1, int(-2.7) = -2, mod(7.5,2) = 1.5, div(7.5,2) = 3;
    // int(3e9) and int(-3e9) are -2147483648 (C's (int) on x86).
    EXPECT_EQ(floats({"div(7, -2)", "mod(-7, 2)", "int(-2.7)", "int(2.7)", "mod(7.5, 2)",
                      "div(7.5, 2)", "int(3e9)", "int(-3e9)"}),
              (std::vector<double>{-3, -1, -2, 2, 1.5, 3, -2147483648.0, -2147483648.0}));
}

TEST(BuiltinFunctions, MinMaxSelectAndBitwise)
{
    // povray: min(5) = 5, max(1,9,3) = 9; select(-1,10,20,30) = 10, select(0,...) = 20,
    // select(1,...) = 30, select(0,10,20) = 20; bitwise_and(12,10) = 8, bitwise_or(12,10,1) = 15,
    // bitwise_xor(12,10) = 6, bitwise_and(5) = 5.
    EXPECT_EQ(floats({"min(5)", "max(1, 9, 3)", "min(4, -2, 7)", "select(-1, 10, 20, 30)",
                      "select(0, 10, 20, 30)", "select(1, 10, 20, 30)", "select(0, 10, 20)",
                      "select(1, 10, 20)", "bitwise_and(12, 10)", "bitwise_or(12, 10, 1)",
                      "bitwise_xor(12, 10)", "bitwise_and(5)"}),
              (std::vector<double>{5, 9, -2, 10, 20, 30, 20, 20, 8, 15, 6, 5}));
}

TEST(BuiltinFunctions, AcosAndAsinClampWithAWarning)
{
    // povray: acos(2) warns "Domain error in acos." and reads acos(1) = 0.
    auto r = run("sphere { <acos(2), asin(-3), 0>, 1 }");
    ASSERT_TRUE(r->scene) << r->firstError();
    EXPECT_NEAR(r->centres()[0].x, 0.0, eps);
    EXPECT_NEAR(r->centres()[0].y, -M_PI / 2, eps);
    ASSERT_EQ(r->warnings().size(), 2u);
    EXPECT_EQ(r->warnings()[0].rfind("test.pov:1:16: warning: domain error in acos(2), clamped", 0),
              0u)
        << r->warnings()[0];
}

TEST(BuiltinFunctions, VectorFunctions)
{
    auto r = run("sphere { vcross(x, y), 1 }\n"
                 "sphere { vnormalize(<3, 0, 4>), 1 }\n"
                 "sphere { <vdot(<1, 2, 3>, <4, 5, 6>), vlength(<3, 4, 12>), 0>, 1 }\n"
                 "sphere { vrotate(<1, 0, 0>, <0, 0, 90>), 1 }\n"
                 "sphere { vrotate(<1, 2, 3>, <30, 45, 60>), 1 }\n"
                 "sphere { vaxis_rotate(<1, 0, 0>, <0, 1, 0>, 90), 1 }\n"
                 "sphere { vaxis_rotate(<1, 2, 3>, <1, 1, 0>, 30), 1 }\n");
    ASSERT_TRUE(r->scene) << r->firstError();
    const std::vector<glm::dvec3> c = r->centres();
    ASSERT_EQ(c.size(), 7u);
    EXPECT_EQ(c[0], glm::dvec3(0, 0, 1));
    EXPECT_NEAR(c[1].x, 0.6, eps);
    EXPECT_NEAR(c[1].z, 0.8, eps);
    EXPECT_NEAR(c[2].x, 32, eps);
    EXPECT_NEAR(c[2].y, 13, eps);
    // povray: <0,1,0>; <1.424703540,2.931760533,1.837117307> (x, then y, then z);
    // <0,0,-1>; <2.127647470,0.872352530,2.951629602>.
    const glm::dvec3 expected[] = {{0, 1, 0},
                                   {1.424703540, 2.931760533, 1.837117307},
                                   {0, 0, -1},
                                   {2.127647470, 0.872352530, 2.951629602}};
    for (int i = 0; i < 4; ++i)
    {
        for (int k = 0; k < 3; ++k)
        {
            EXPECT_NEAR(c[3 + i][k], expected[i][k], 1e-9) << i << " " << k;
        }
    }
}

TEST(BuiltinFunctions, VnormalizeOfZeroWarns)
{
    auto r = run("sphere { vnormalize(<0, 0, 0>), 1 }");
    ASSERT_TRUE(r->scene) << r->firstError();
    EXPECT_EQ(r->centres()[0], glm::dvec3(0));
    EXPECT_EQ(r->warnings().size(), 1u);
}

TEST(BuiltinFunctions, StrFormatsAsPovRay)
{
    // povray, each line in brackets.
    EXPECT_EQ(strings({"str(3.14159, 0, 2)", "str(3.14159, 8, 2)", "str(3.14159, -8, 2)",
                       "str(3.14159, 0, -1)", "str(-3.14159, -8, 3)", "str(1e300, 0, 2)",
                       "str(2.5, 0, 0)", "str(3.5, 0, 0)", "str(-0.0001, 0, 2)", "str(12, 3, 0)",
                       "str(12, -5, -1)", "str(123.456, 10, -1)", "str(-1.5, -7, 1)",
                       "str(0.5, 0, 0)", "str(1.5, 0, 0)"}),
              (std::vector<std::string>{"3.14", "    3.14", "00003.14", "3.141590", "-003.142",
                                        "1e+300", "2", "4", "-0.00", " 12", "12.000000",
                                        "123.456000", "-0001.5", "0", "2"}));
}

TEST(BuiltinFunctions, VstrFormatsEachComponent)
{
    // povray: a float fills only the first component; the count is clamped to 2..5.
    EXPECT_EQ(strings({"vstr(3, <1, 2, 3>, \", \", 0, 1)", "vstr(2, <1, 2, 3>, \",\", 0, -1)",
                       "vstr(5, <1, 2, 3>, \",\", 0, 1)", "vstr(1, 7, \",\", 0, 1)",
                       "vstr(3, <1, 0.5, 0>, \"/\", 0, 2)", "vstr(4, <1, 2, 3>, \"/\", 0, 1)"}),
              (std::vector<std::string>{"1.0, 2.0, 3.0", "1.000000,2.000000", "1.0,2.0,3.0,0.0,0.0",
                                        "7.0,0.0", "1.00/0.50/0.00", "1.0/2.0/3.0/0.0"}));
}

TEST(BuiltinFunctions, StringFunctions)
{
    // povray: "ell", "ABCabc", "Aa", "655125.000" (asc("A"), strlen("hello"), val("  12.5e1x")).
    EXPECT_EQ(strings({"substr(\"Hello\", 2, 3)", "concat(strupr(\"aBc\"), strlwr(\"AbC\"))",
                       "concat(chr(65), chr(97))",
                       "concat(str(asc(\"A\"), 0, 0), str(strlen(\"hello\"), 0, 0), "
                       "str(val(\"  12.5e1x\"), 0, 3))",
                       "concat(\"a\")", "concat(\"\", \"b\", \"\", \"c\")"}),
              (std::vector<std::string>{"ell", "ABCabc", "Aa", "655125.000", "a", "bc"}));
    // povray: strcmp("a","z") = -25, strcmp("abc","ab") = 99, strcmp("","") = 0,
    // val("abc") = 0, val(" +5") = 5, val("0x10") = 16, val("-2.5abc") = -2.5, strlen("") = 0,
    // asc("") = 0.
    EXPECT_EQ(floats({"strcmp(\"a\", \"z\")", "strcmp(\"abc\", \"ab\")", "strcmp(\"\", \"\")",
                      "val(\"abc\")", "val(\" +5\")", "val(\"0x10\")", "val(\"-2.5abc\")",
                      "strlen(\"\")", "asc(\"\")"}),
              (std::vector<double>{-25, 99, 0, 0, 5, 16, -2.5, 0, 0}));
}

TEST(BuiltinFunctions, StringsCountCharactersNotBytes)
{
    EXPECT_EQ(floats({"strlen(\"h\xc3\xa9llo\")", "asc(\"\xc3\xa9\")"}),
              (std::vector<double>{5, 233}));
    EXPECT_EQ(strings({"substr(\"h\xc3\xa9llo\", 2, 2)", "chr(233)"}),
              (std::vector<std::string>{"\xc3\xa9l", "\xc3\xa9"}));
}

TEST(BuiltinFunctions, Datetime)
{
    // povray: datetime(0) = "2000-01-01 00:00:00Z", datetime(1.5, "%Y/%m/%d %H:%M") =
    // "2000/01/02 12:00".
    EXPECT_EQ(strings({"datetime(0)", "datetime(1.5, \"%Y/%m/%d %H:%M\")"}),
              (std::vector<std::string>{"2000-01-01 00:00:00Z", "2000/01/02 12:00"}));
    // now: days since 2000-01-01, so far more than 20 years' worth.
    EXPECT_GT(floats({"now"})[0], 20 * 365.0);
}

TEST(BuiltinFunctions, StringComparisons)
{
    // povray: ("ab" = "ab") 1, ("ab" = "ac") 0, ("ab" != "ac") 1, ("a" < "b") 1, ("b" < "a") 0,
    // ("a" <= "a") 1, ("b" > "a") 1, ("a" >= "b") 0, ("abc" = "ab") 0.
    EXPECT_EQ(floats({"(\"ab\" = \"ab\")", "(\"ab\" = \"ac\")", "(\"ab\" != \"ac\")",
                      "(\"a\" < \"b\")", "(\"b\" < \"a\")", "(\"a\" <= \"a\")", "(\"b\" > \"a\")",
                      "(\"a\" >= \"b\")", "(\"abc\" = \"ab\")"}),
              (std::vector<double>{1, 0, 1, 1, 0, 1, 1, 0, 0}));
}

TEST(BuiltinFunctions, RandMatchesPovRaySequences)
{
    // povray: seed() hands out handles 0, 1, ...; each rand(S) advances S's own stream.
    // state = state * 1812433253 + 12345 (mod 2^32), rand = state / (2^32 - 1).
    const std::vector<std::string> lines =
        strings({"str(S, 0, 6)", "str(rand(S), 0, 10)", "str(rand(S), 0, 10)", "str(S2, 0, 6)",
                 "str(rand(S2), 0, 10)", "str(rand(S), 0, 10)", "str(rand(S3), 0, 10)",
                 "str(rand(S4), 0, 10)", "str(rand(S5), 0, 10)", "str(rand(S5), 0, 10)"},
                "#declare S = seed(1);\n#declare S2 = seed(12345);\n#declare S3 = seed(-7);\n"
                "#declare S4 = seed(2.9);\n#declare S5 = seed(0);\n");
    EXPECT_EQ(lines,
              (std::vector<std::string>{"0.000000", "0.4219928753", "0.4871211982", "1.000000",
                                        "0.4665636845", "0.6658962156", "0.0460728682",
                                        "0.8439828762", "0.0000028743", "0.4665636845"}));
}

TEST(BuiltinFunctions, RandIsDeterministicAcrossParses)
{
    const std::string scene = "#declare R = seed(42);\n"
                              "#declare I = 0;\n"
                              "#while (I < 5) sphere { <rand(R), rand(R), rand(R)>, 1 }\n"
                              "#declare I = I + 1; #end\n";
    auto a = run(scene);
    auto b = run(scene);
    ASSERT_TRUE(a->scene) << a->firstError();
    ASSERT_TRUE(b->scene);
    EXPECT_EQ(a->centres(), b->centres());
    EXPECT_EQ(a->centres().size(), 5u);
    for (const glm::dvec3& c : a->centres())
    {
        EXPECT_GE(c.x, 0.0);
        EXPECT_LE(c.x, 1.0);
    }
}

TEST(BuiltinFunctions, ConstantsAndPredeclaredIdentifiers)
{
    // povray without animation: clock_on, clock_delta, frame_number, initial_frame, final_frame,
    // initial_clock and final_clock all read 0; input_file_name is the scene's name.
    EXPECT_EQ(floats({"clock_on", "clock_delta", "frame_number", "initial_frame", "final_frame",
                      "initial_clock", "final_clock", "image_width", "true", "off"}),
              (std::vector<double>{0, 0, 0, 0, 0, 0, 0, 320, 1, 0}));
    EXPECT_EQ(strings({"input_file_name"}), (std::vector<std::string>{"test.pov"}));
    EXPECT_NEAR(floats({"tau"})[0], 2 * M_PI, eps);

    sdl::ParseOptions options;
    options.clock = 0.25;
    options.clockOn = true;
    options.clockDelta = 0.125;
    options.frameNumber = 3;
    options.initialFrame = 1;
    options.finalFrame = 9;
    options.initialClock = -1;
    options.finalClock = 2;
    auto r = run("sphere { <clock, clock_on, clock_delta>, 1 }\n"
                 "sphere { <frame_number, initial_frame, final_frame>, 1 }\n"
                 "sphere { <initial_clock, final_clock, 0>, 1 }\n",
                 options);
    ASSERT_TRUE(r->scene) << r->firstError();
    EXPECT_EQ(r->centres(), (std::vector<glm::dvec3>{{0.25, 1, 0.125}, {3, 1, 9}, {-1, 2, 0}}));
}

TEST(BuiltinFunctions, PredeclaredIdentifiersCanBeRedeclared)
{
    // povray: `#declare frame_number = 5;` is accepted (it is not a reserved word).
    EXPECT_EQ(floats({"frame_number", "tau"}, "#declare frame_number = 5;\n#declare tau = 1;\n"),
              (std::vector<double>{5, 1}));
}

TEST(BuiltinFunctions, ReservedWordsCannotBeDeclared)
{
    // povray: "Expected 'undeclared identifier', ratio found instead".
    for (const char* word : {"ratio", "radius", "normal", "rand", "function", "sum", "type"})
    {
        auto r = run(std::string("#declare ") + word + " = 1;\n");
        EXPECT_FALSE(r->scene) << word;
    }
}

TEST(BuiltinFunctions, DefinedAndArrayQueries)
{
    // povray: dimensions(A) = 2, dimension_size(A, 1) = 3, dimension_size(A, 2) = 4,
    // dimension_size(A, 3) = 0, dimension_size(A, 0) = 0, defined(A) = 1, defined(Nope) = 0.
    EXPECT_EQ(floats({"dimensions(A)", "dimension_size(A, 1)", "dimension_size(A, 2)",
                      "dimension_size(A, 3)", "dimension_size(A, 0)", "defined(A)", "defined(Nope)",
                      "defined(B[0])", "defined(B[1])", "defined(M)"},
                     "#declare A = array[3][4];\n#declare B = array[2];\n#declare B[0] = 1;\n"
                     "#macro M() 1 #end\n"),
              (std::vector<double>{2, 3, 4, 0, 0, 1, 0, 1, 0, 1}));
}

TEST(BuiltinFunctions, FileExistsSearchesLikeInclude)
{
    const std::filesystem::path file =
        std::filesystem::temp_directory_path() / "osgpov_builtin_exists.inc";
    std::ofstream(file) << "// empty\n";
    EXPECT_EQ(floats({"file_exists(\"" + file.string() + "\")",
                      "file_exists(\"/no/such/osgpov_file.inc\")"}),
              (std::vector<double>{1, 0}));
    std::filesystem::remove(file);
}

TEST(BuiltinFunctions, ErrorsPointAtTheCallOrArgument)
{
    expectError("sphere { 0, sqrt(-1) }", "1:18", "sqrt of a negative number");
    expectError("#declare A = rand(5);", "1:19", "not a random stream");
    expectError("#declare A = substr(\"abc\", 3, 2);", "1:14", "substr");
    expectError("#declare A = concat(\"a\", 5);", "1:26", "a string expected, found a float");
    expectError("#declare A = atan2(0, 0);", "1:14", "domain error in atan2");
    expectError("#declare A = pow(0, 0);", "1:14", "domain error in pow");
    expectError("#declare A = ln(0);", "1:17", "ln of a number that is not positive");
    expectError("#declare A = chr(70000);", "1:18", "not a character code");
    expectError("#declare A = abs(1, 2);", "1:14", "abs takes 1 argument, not 2");
    expectError("#declare A = select(1, 2);", "1:14", "select takes 3 or 4 arguments");
    expectError("#declare A = str(1, 2);", "1:14", "str takes 3 arguments, not 2");
    expectError("#declare A = vlength(\"s\");", "1:22", "a vector expected, found a string");
    expectError("#declare A = (\"a\" = 1);", "1:21", "a string compares only with a string");
    expectError("#declare A = sin 1;", "1:18", "'(' after sin");
    expectError("#declare A = datetime(0, \"\");", "1:26", "empty format string");
}

// trace, inside, min_extent and max_extent have their own tests (TraceTest.cpp).
TEST(BuiltinFunctions, VturbulenceIsPovRaysVectorTurbulence)
{
    // povray (#write of vstr(3, V, " ", 0, 15)): vturbulence(2, 0.5, 6, <3.3, -4.2, 5.7>) =
    // <0.143328021636208, -0.383116208068958, 0.136952371028445>; one octave at a lattice point
    // is half of three noise-table entries: <3, 4, 5> gives <-0.3268865, 0.447265, 0.4654385>.
    const std::vector<double> v = floats(
        {"vturbulence(2, 0.5, 6, <3.3, -4.2, 5.7>).x", "vturbulence(2, 0.5, 6, <3.3, -4.2, 5.7>).y",
         "vturbulence(2, 0.5, 6, <3.3, -4.2, 5.7>).z", "vturbulence(2, 0.5, 1, <3, 4, 5>).x",
         "vturbulence(2, 0.5, 1, <3, 4, 5>).y", "vturbulence(2, 0.5, 1, <3, 4, 5>).z"});
    const std::vector<double> expected = {0.143328021636208, -0.383116208068958, 0.136952371028445,
                                          -0.3268865,        0.447265,           0.4654385};
    ASSERT_EQ(v.size(), expected.size());
    for (std::size_t i = 0; i < v.size(); ++i)
    {
        EXPECT_NEAR(v[i], expected[i], 1e-14) << "value " << i;
    }
    expectError("#declare A = vturbulence(2, 0.5, 0, <0, 0, 0>);", "1:34", "at least 1");
}

TEST(BuiltinFunctions, FunctionNamesStartExpressions)
{
    // Builtins are values wherever a value may stand: a generic block, a vector, a colour.
    auto r = run("#declare S = seed(3);\n"
                 "sphere { <max(1, 2), int(rand(S) * 0), strlen(\"abc\")>, abs(-2)\n"
                 "  pigment { rgb <min(1, 0.5), 0, 0> } }\n"
                 "union { sphere { 0, 1 } sphere { x, sqrt(4) } }\n");
    ASSERT_TRUE(r->scene) << r->firstError();
    ASSERT_FALSE(r->centres().empty());
    EXPECT_EQ(r->centres()[0], glm::dvec3(2, 0, 3));
}

TEST(BuiltinFunctions, FormatStrDirectly)
{
    EXPECT_EQ(sdl::formatStr(1.0 / 3.0, 0, 4), "0.3333");
    EXPECT_EQ(sdl::formatStr(-2.0, -6, 1), "-002.0");
    EXPECT_EQ(sdl::formatStr(INFINITY, -6, 1), "   inf");
    EXPECT_EQ(sdl::truncateToInt(NAN), -2147483647 - 1);
    EXPECT_EQ(sdl::truncateToInt(-7.9), -7);
}

TEST(BuiltinFunctions, VectorLiteralCommasAsPovRay)
{
    // povray: <1, 2, 3,> is <1,2,3>; in <1 2 -3> the '-' subtracts: <1, -1>.
    EXPECT_EQ(strings({"vstr(3, <1, 2, 3,>, \",\", 0, 0)", "vstr(3, <1 2 -3>, \",\", 0, 0)"}),
              (std::vector<std::string>{"1,2,3", "1,-1,0"}));
}
