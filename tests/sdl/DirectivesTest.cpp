// SPDX-License-Identifier: MIT
// The directives that make SDL a language: #include, conditionals, loops, #switch, macros,
// arrays, messages and the limits that stop runaway scenes. Expected behaviour was checked
// against POV-Ray 3.7.0.10 where noted (`povray -D +W1 +H1` with #debug output).
#include "TestScene.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace osgPov;

namespace
{

struct Result : sdltest::TestScene
{
    using TestScene::TestScene;

    /// The x of each sphere centre, a simple way to read values out of a scene.
    std::vector<double> sphereXs() const
    {
        std::vector<double> xs;
        for (const scene::Object& o : scene->objects)
        {
            if (const auto* s = std::get_if<scene::Sphere>(&o.shape))
            {
                xs.push_back(s->center.x);
            }
        }
        return xs;
    }
};

std::unique_ptr<Result> run(const std::string& text, sdl::ParseOptions options = {})
{
    return std::make_unique<Result>(text, options);
}

void expectSpheres(const std::string& text, const std::vector<double>& xs)
{
    auto r = run(text);
    ASSERT_TRUE(r->scene) << r->firstError();
    EXPECT_EQ(r->sphereXs(), xs);
}

} // namespace

TEST(Directives, IfElseifElse)
{
    expectSpheres("#declare A = 2;\n"
                  "#if (A = 1) sphere { 1*x, 1 } #elseif (A = 2) sphere { 2*x, 1 }\n"
                  "#else sphere { 3*x, 1 } #end\n"
                  "#if (0) sphere { 4*x, 1 } #else sphere { 5*x, 1 } #end\n"
                  "#if (1) #if (0) sphere { 6*x, 1 } #end sphere { 7*x, 1 } #end",
                  {2, 5, 7});
}

TEST(Directives, IfdefAndIfndef)
{
    expectSpheres("#declare D = 1;\n"
                  "#ifdef (D) sphere { 1*x, 1 } #end\n"
                  "#ifdef (U) sphere { 2*x, 1 } #else sphere { 3*x, 1 } #end\n"
                  "#ifndef (U) sphere { 4*x, 1 } #end\n"
                  "#undef D\n"
                  "#ifdef (D) sphere { 5*x, 1 } #end",
                  {1, 3, 4});
}

TEST(Directives, WhileLoops)
{
    expectSpheres("#declare I = 0;\n#while (I < 4) sphere { I*x, 1 } #declare I = I + 1; #end",
                  {0, 1, 2, 3});
    // A missing ';' before #end ends the expression, as in POV-Ray.
    expectSpheres("#declare I = 0;\n#while (I < 2) sphere { I*x, 1 } #declare I = I + 1 #end",
                  {0, 1});
}

TEST(Directives, NestedLoops)
{
    expectSpheres("#declare I = 0; #while (I < 2) #declare J = 0; #while (J < 2)\n"
                  "sphere { (I*10 + J)*x, 1 } #declare J = J + 1; #end #declare I = I + 1; #end",
                  {0, 1, 10, 11});
}

TEST(Directives, ForCountsUpAndDownAndLeavesTheVariableOneStepPast)
{
    // POV-Ray: #for (J, 0, 1, 0.25) runs 0 .. 1 and leaves J = 1.25.
    expectSpheres("#for (J, 0, 1, 0.25) sphere { J*x, 1 } #end sphere { J*x, 1 }",
                  {0, 0.25, 0.5, 0.75, 1.0, 1.25});
    expectSpheres("#for (K, 3, 1, -1) sphere { K*x, 1 } #end", {3, 2, 1});
    expectSpheres("#for (K, 1, 0) sphere { K*x, 1 } #end", {});
}

TEST(Directives, BreakLeavesTheLoopFromInsideAnIf)
{
    // POV-Ray prints w0 w1 for this loop.
    expectSpheres("#declare I = 0; #while (I < 5) #if (I = 2) #break #end sphere { I*x, 1 }\n"
                  "#declare I = I + 1; #end sphere { 9*x, 1 }",
                  {0, 1, 9});
}

TEST(Directives, SwitchFallsThroughUntilBreak)
{
    // POV-Ray prints case1 case2 for V = 1.
    const char* scene = "#switch (V)\n"
                        "#case (1) sphere { 1*x, 1 }\n"
                        "#case (2) sphere { 2*x, 1 } #break\n"
                        "#range (3, 5) sphere { 3*x, 1 } #break\n"
                        "#else sphere { 4*x, 1 }\n"
                        "#end";
    expectSpheres(std::string("#declare V = 1;") + scene, {1, 2});
    expectSpheres(std::string("#declare V = 2;") + scene, {2});
    expectSpheres(std::string("#declare V = 4.5;") + scene, {3});
    expectSpheres(std::string("#declare V = 7;") + scene, {4});
}

TEST(Directives, MacroAsStatementsWithLocalScope)
{
    expectSpheres("#macro Row(N, X0) #local I = 0; #while (I < N) sphere { (X0 + I)*x, 1 }\n"
                  "#local I = I + 1; #end #end\n"
                  "#declare I = 100; Row(2, 5) Row(1, 0) sphere { I*x, 1 }",
                  {5, 6, 0, 100});
}

TEST(Directives, MacroAsExpressionAndRecursion)
{
    expectSpheres("#macro Twice(A) (2*A) #end\n"
                  "#macro Fact(N) #if (N <= 1) 1 #else N*Fact(N - 1) #end #end\n"
                  "sphere { Twice(3)*x, 1 } sphere { Fact(5)*x, 1 }\n"
                  "#declare F = Fact(4); sphere { F*x, 1 }",
                  {6, 120, 24});
}

TEST(Directives, MacroOptionalParameters)
{
    expectSpheres("#macro M(A, optional B) #ifdef (B) sphere { B*x, 1 } #else sphere { A*x, 1 }"
                  " #end #end\n"
                  "M(1) M(1, 7) M(2, )",
                  {1, 7, 2});
}

TEST(Directives, MacroArgumentErrors)
{
    auto few = run("#macro M(A, B) #end M(1)");
    EXPECT_FALSE(few->scene);
    EXPECT_NE(few->firstError().find("needs its argument 'B'"), std::string::npos);
    auto many = run("#macro M(A) #end M(1, 2)");
    EXPECT_NE(many->firstError().find("takes 1 arguments, not 2"), std::string::npos);
}

TEST(Directives, ArraysWithInitialisersAndElementAssignment)
{
    expectSpheres("#declare A = array[3] { 1, 2, 3 };\n"
                  "#declare A[1] = 20;\n"
                  "#declare M = array[2][2] { {1, 2}, {3, 4} };\n"
                  "sphere { A[0]*x, 1 } sphere { A[1]*x, 1 } sphere { M[1][0]*x, 1 }\n"
                  "#declare B = A; #declare B[0] = 9; sphere { A[0]*x, 1 }",
                  {1, 20, 3, 1});
}

TEST(Directives, ArrayErrors)
{
    EXPECT_NE(run("#declare A = array[2]; sphere { A[5]*x, 1 }")->firstError().find("out of range"),
              std::string::npos);
    EXPECT_NE(run("#declare A = array[2]; sphere { A[1]*x, 1 }")->firstError().find("before it"),
              std::string::npos);
    EXPECT_NE(run("#declare A = array[2] {1, 2, 3};")->firstError().find("more elements"),
              std::string::npos);
    auto defined = run("#declare A = array[2]; #declare A[0] = 1;\n"
                       "#ifdef (A[0]) sphere { x, 1 } #end #ifdef (A[1]) sphere { y, 1 } #end");
    ASSERT_TRUE(defined->scene) << defined->firstError();
    EXPECT_EQ(defined->sphereXs(), std::vector<double>{1.0});
}

TEST(Directives, DebugWarningAndError)
{
    auto r = run("#debug \"hello\\n\" #warning \"careful\" sphere { 0, 1 }");
    ASSERT_TRUE(r->scene);
    EXPECT_EQ(r->debug(), std::vector<std::string>{"hello"});
    bool warned = false;
    for (const scene::Diagnostic& d : r->sink.diagnostics())
    {
        warned = warned || (d.severity == scene::Severity::Warning && d.message == "careful");
    }
    EXPECT_TRUE(warned);
    auto e = run("sphere { 0, 1 }\n  #error \"stop here\"\n");
    EXPECT_FALSE(e->scene);
    EXPECT_EQ(e->firstError(), "test.pov:2:3: error: #error: stop here");
}

TEST(Directives, UnbalancedBlocksNameTheirOpening)
{
    EXPECT_EQ(run("sphere { 0, 1 }\n#if (1)\nsphere { 0, 1 }\n")->firstError(),
              "test.pov:2:1: error: this directive has no matching #end");
    EXPECT_EQ(run("#if (0)\nsphere { 0, 1 }\n")->firstError(),
              "test.pov:1:1: error: #if has no matching #end");
    EXPECT_EQ(run("sphere { 0, 1 } #end")->firstError().substr(0, 22), "test.pov:1:17: error: ");
    EXPECT_NE(run("#else")->firstError().find("#else without #if"), std::string::npos);
    EXPECT_NE(run("#break")->firstError().find("#break outside"), std::string::npos);
}

TEST(Directives, EndlessLoopStopsAtTheLimit)
{
    sdl::ParseOptions options;
    options.limits.loopIterations = 1000;
    auto r = run("#while (1) #end", options);
    EXPECT_FALSE(r->scene);
    EXPECT_NE(r->firstError().find("loop ran more than 1000 times"), std::string::npos);
}

TEST(Directives, RunawayRecursionStopsAtTheLimit)
{
    auto r = run("#macro R(N) R(N + 1) #end R(0)");
    EXPECT_FALSE(r->scene);
    EXPECT_NE(r->firstError().find("macro calls nested more than 200 deep"), std::string::npos);
}

TEST(Directives, IncludeSearchesTheIncludingFilesFolderFirst)
{
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(OSGPOV_BINARY_DIR) / "tests" / "include-test";
    fs::create_directories(dir / "sub");
    std::ofstream(dir / "sub" / "inner.inc") << "#declare Inner = 3;\n";
    std::ofstream(dir / "sub" / "outer.inc")
        << "#include \"inner.inc\"\n#local L = 1; #declare Outer = Inner + 1;\n";
    std::ofstream(dir / "scene.pov") << "#include \"sub/outer.inc\"\nsphere { Outer*x, 1 }\n"
                                        "#ifdef (L) sphere { 99*x, 1 } #end\n";
    auto r = std::make_unique<Result>(sdltest::fromFile, (dir / "scene.pov").string());
    ASSERT_TRUE(r->scene) << r->firstError();
    EXPECT_EQ(r->sphereXs(), std::vector<double>{4.0}); // #local L stayed in outer.inc
}

TEST(Directives, IncludeErrorsCarryTheIncludeTrail)
{
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(OSGPOV_BINARY_DIR) / "tests" / "include-trail";
    fs::create_directories(dir);
    std::ofstream(dir / "bad.inc") << "\n#declare X = Nope;\n";
    std::ofstream(dir / "scene.pov") << "sphere { 0, 1 }\n#include \"bad.inc\"\n";
    auto r = std::make_unique<Result>(sdltest::fromFile, (dir / "scene.pov").string());
    EXPECT_FALSE(r->scene);
    const std::string text = r->firstError();
    EXPECT_NE(text.find("bad.inc:2:14: error: undeclared identifier 'Nope'"), std::string::npos)
        << text;
    EXPECT_NE(text.find("scene.pov:2:1: note:"), std::string::npos) << text;
    EXPECT_NE(run("#include \"no-such-file.inc\"")->firstError().find("cannot find include"),
              std::string::npos);
}

TEST(Directives, ColorsIncParses)
{
    auto r = run("#include \"colors.inc\"\nsphere { 0, 1 pigment { color Red } }");
    ASSERT_TRUE(r->scene) << r->firstError();
    EXPECT_EQ(r->scene->objects.at(0).texture.pigment.color.rgb, glm::dvec3(1, 0, 0));
    // colors.inc switches to #version 3.5 and restores the version it found.
    EXPECT_TRUE(r->scene->version.set);
    EXPECT_EQ(r->scene->version.value, 370);
}

TEST(Directives, WrittenFilesAreReadBackFromTheSandbox)
{
    // The disk is never written: the file lives in memory for the rest of the parse.
    const std::string name = "osgpov-sandbox-test.txt";
    auto r =
        run("#fopen Out \"" + name +
            "\" write\n"
            "#write (Out, 3, \",\", <4, 5, 6>, \",\\\"seven\\\"\\n\")\n"
            "#fclose Out\n"
            "#fopen In \"" +
            name +
            "\" read\n"
            "#read (In, A, V, S)\n"
            "sphere { A*x, 1 } sphere { V, 1 } #if (strcmp(S, \"seven\") = 0) sphere { 9*x, 1 }"
            " #end\n"
            "#read (In, B)\n"
            "#ifndef (In) sphere { 10*x, 1 } #end\n");
    ASSERT_TRUE(r->scene) << r->firstError();
    EXPECT_EQ(r->sphereXs(), (std::vector<double>{3, 4, 9, 10}));
    EXPECT_FALSE(std::filesystem::exists(name));
}

TEST(Directives, WriteWithoutCommasAsPovRayAllows)
{
    auto r = run("#fopen F \"f.txt\" write #write (F \"a\" 1) #fclose F\n"
                 "#fopen G \"f.txt\" read #read (G, X) sphere { 0, 1 }");
    EXPECT_FALSE(r->scene); // "a1" is no number: the error says where
    EXPECT_NE(r->firstError().find("#read: number expected in \"f.txt\""), std::string::npos)
        << r->firstError();
}

TEST(Directives, DeclaredCamerasAreUsedByName)
{
    auto r = run("#declare Cam = camera { location <0, 0, -5> look_at 0 angle 40 }\n"
                 "camera { Cam translate y }");
    ASSERT_TRUE(r->scene) << r->firstError();
    ASSERT_TRUE(r->scene->camera);
    EXPECT_EQ(r->scene->camera->location, glm::dvec3(0, 0, -5));
    EXPECT_EQ(*r->scene->camera->angle, 40.0);
    EXPECT_EQ(r->scene->camera->transform.point(glm::dvec3(0)), glm::dvec3(0, 1, 0));
}

TEST(Directives, WideAnglesOnlyForNonPlanarCameras)
{
    EXPECT_TRUE(run("camera { fisheye angle 270 }")->scene);
    EXPECT_NE(run("camera { angle 200 }")->firstError().find("less than 180"), std::string::npos);
}

TEST(Directives, LookingPastADeclaredItemRunsNoDirective)
{
    // After a texture the parser looks for another layer; the #declare and #ifdef that follow
    // must still run in order (woods.inc's layered T_Wood textures).
    auto r = run("#declare T1 = texture { pigment { rgb 1 } }\n texture { pigment { rgb 0.5 } }\n"
                 "#declare T2 = texture { pigment { rgb 1 } }\n"
                 "#ifdef (T1) sphere { 1*x, 1 } #end #ifdef (T2) sphere { 2*x, 1 } #end");
    ASSERT_TRUE(r->scene) << r->firstError();
    EXPECT_EQ(r->sphereXs(), (std::vector<double>{1, 2}));
}

TEST(Directives, DirectivesRunInsideADeclaredItemsBraces)
{
    auto r = run("#declare U = union { #local R = 2; sphere { R*x, 1 } }\n"
                 "object { U } sphere { 5*x, 1 }");
    ASSERT_TRUE(r->scene) << r->firstError();
    EXPECT_EQ(r->sphereXs(), (std::vector<double>{5}));
    ASSERT_EQ(r->scene->objects.size(), 2u);
    const auto& u = std::get<scene::Csg>(r->scene->objects[0].shape);
    ASSERT_EQ(u.children->size(), 1u);
    EXPECT_EQ(std::get<scene::Sphere>(u.children->at(0).shape).center.x, 2.0);
}

TEST(Directives, CachedLoopExpressionsFollowChangingTypes)
{
    // The second round finds V a vector: the cache declines and the parser reads it as usual.
    auto r = run("#declare V = 1;\n"
                 "#for (I, 0, 1) #declare W = V * 2; sphere { W, 1 } #declare V = <1, 2, 3>; #end");
    ASSERT_TRUE(r->scene) << r->firstError();
    ASSERT_EQ(r->scene->objects.size(), 2u);
    EXPECT_EQ(std::get<scene::Sphere>(r->scene->objects[0].shape).center, glm::dvec3(2, 2, 2));
    EXPECT_EQ(std::get<scene::Sphere>(r->scene->objects[1].shape).center, glm::dvec3(2, 4, 6));
}

TEST(Directives, CachedLoopExpressionsStillReportErrors)
{
    auto r =
        run("#declare D = 2;\n#while (D > -1)\n  #declare Q = 1 / D;\n  #declare D = D - 1;\n#end");
    EXPECT_FALSE(r->scene);
    EXPECT_EQ(r->firstError(), "test.pov:3:18: error: division by zero");
}

TEST(Directives, MacroBodiesThatEndInAnExpressionGoOnAfterTheCall)
{
    expectSpheres("#macro Twice(A) (2*A) #end\n#for (I, 1, 2) #declare Q = Twice(I)*10;"
                  " sphere { Q*x, 1 } #end",
                  {20, 40});
}

TEST(Directives, MacroReturnsTheValueOfItsLastLocal)
{
    // The value is read before the macro's scope closes (it was once read after).
    expectSpheres("#macro Make() #local A = array[2] { 3, 4 }; A #end\n"
                  "#macro Half(X) #local H = X / 2; H #end\n"
                  "#declare B = Make(); sphere { B[1]*x, 1 } sphere { Half(10)*x, 1 }",
                  {4, 5});
}

TEST(Directives, VectorsWithoutCommasInAnArray)
{
    // lemon.inc writes its array of 2-D points this way; POV-Ray reads it.
    auto r = run("#declare P = array[3] { <1, 2>, <3, 4>\n <5, 6> }\nsphere { <P[2].x, 0, 0>, 1 }");
    ASSERT_TRUE(r->scene) << r->firstError();
    EXPECT_EQ(r->sphereXs(), std::vector<double>{5});
}

TEST(Directives, ADirectivesParenthesesEndItsValue)
{
    // cloth.inc: a vector right after `#if (...)` is the branch's first value, not a comparison.
    auto r = run("#declare V = array[1];\n#if ((1 < 2) & (2 < 3))\n<4, 5>\n#end\n");
    EXPECT_FALSE(r->scene); // the bare vector is no statement: the error is at the vector
    EXPECT_EQ(r->firstError().substr(0, 17), "test.pov:3:1: err");
    expectSpheres("#declare S = 2;\n#switch (S) #case (2) sphere { x, 1 } #end", {1});
}

TEST(Directives, LocalLandsInTheScopeItWasWrittenIn)
{
    // advanced/tracevines: the macro giving the value is still open when the value ends, since
    // its body ends in an #if; POV-Ray still declares R in G, where #local was written.
    expectSpheres("#macro F(A) #local Q = A + 1; #if (1) Q #end #end\n"
                  "#macro G() #local R = F(1); sphere { R*x, 1 } #end\n"
                  "G()\n"
                  "#ifdef (R) sphere { 9*x, 1 } #end\n",
                  {2});
}

TEST(Directives, BareIdentifierArgumentsArePassedByReference)
{
    // povray 3.7.0.10 prints "2 6": a macro that reassigns its parameter (by #local or
    // #declare) changes the caller's identifier; an expression argument stays a copy.
    auto r = run("#macro Inc(A) #local A = A + 1; #end\n"
                 "#macro Set(A, B) #declare A = B * 2; #end\n"
                 "#declare X = 1;\n"
                 "Inc(X)\n"
                 "Inc(X + 0)\n"
                 "#local Y = 5;\n"
                 "Set(Y, 3)\n"
                 "#debug concat(str(X, 0, 0), \" \", str(Y, 0, 0))\n");
    ASSERT_TRUE(r->scene) << r->firstError();
    EXPECT_EQ(r->debug(), std::vector<std::string>{"2 6"});
}

// povray 3.7.0.10 prints "0.50 -1.00" (language/macros/macro2.pov): the object declared last
// in the macro, with no ';' after it, still changes the caller's identifier, though looking for
// the ';' reads the macro's #end.
TEST(Directives, AnObjectDeclaredLastInAMacroReachesTheCaller)
{
    auto r = run("#macro Turn(Stuff, Degrees, Axis)\n"
                 "  #declare Stuff = object { Stuff rotate Axis * Degrees }\n"
                 "#end\n"
                 "#declare Thing = cone { 0, 1/2, y, 0 }\n"
                 "Turn(Thing, -90, x)\n"
                 "#debug concat(str(max_extent(Thing).y, 0, 2), \" \",\n"
                 "              str(min_extent(Thing).z, 0, 2))\n");
    ASSERT_TRUE(r->scene) << r->firstError();
    EXPECT_EQ(r->debug(), std::vector<std::string>{"0.50 -1.00"});
}

TEST(Directives, CommaAfterAnObjectArgumentIsOptional)
{
    // povray 3.7.0.10 prints B=2.0 and B=-3.0 (incdemo/shapes.pov writes such a call).
    auto r = run("#macro M(A, B) #debug str(B, 0, 1) #end\n"
                 "#declare S = sphere { 0, 1 }\n"
                 "M(S 2)\n"
                 "M(sphere { 0, 1 } -3)\n");
    ASSERT_TRUE(r->scene) << r->firstError();
    EXPECT_EQ(r->debug(), (std::vector<std::string>{"2.0", "-3.0"}));
    // After a number the next token continues its expression: 1 -3 is one argument.
    EXPECT_NE(run("#macro N(A, B) #end\nN(1 -3)\n")->firstError().find("needs its argument 'B'"),
              std::string::npos);
}
