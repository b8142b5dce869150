// SPDX-License-Identifier: MIT
// The SDL's geometry queries trace(), inside(), min_extent() and max_extent()
// (sdl/ParserGeometry.cpp over scene/Intersect.h), read back through #debug lines. Expected
// values marked "povray" are what POV-Ray 3.7.0.10 printed for the same SDL
// (`povray +W1 +H1 -D -F test.pov` with the same #debug lines), as were the error cases that
// POV-Ray rejects (a float or colour normal variable, an undeclared one, an inline object).
#include "TestScene.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

using namespace osgPov;

namespace
{

using Result = sdltest::TestScene;

std::unique_ptr<Result> run(const std::string& text)
{
    return std::make_unique<Result>(text);
}

/// `Show(V)` prints a vector as POV-Ray's vstr(3, V, ", ", 0, 9) does.
const std::string prelude =
    "#macro Show(V) #debug concat(vstr(3, V, \", \", 0, 9), \"\\n\") #end\n";

/// The #debug lines of `text` (after the prelude) as vectors, each compared with `expected`
/// to POV-Ray's nine printed decimals.
/// `tolerance`: how far a component may be from POV-Ray's (its isosurfaces find roots and
/// normals only to their `accuracy`).
void expectVectors(const std::string& text, const std::vector<glm::dvec3>& expected,
                   double tolerance = 2e-9)
{
    auto r = run(prelude + text);
    ASSERT_TRUE(r->scene) << r->firstError();
    const std::vector<std::string> lines = r->debug();
    ASSERT_EQ(lines.size(), expected.size());
    for (std::size_t i = 0; i < lines.size(); ++i)
    {
        glm::dvec3 v(0.0);
        ASSERT_EQ(std::sscanf(lines[i].c_str(), "%lf, %lf, %lf", &v.x, &v.y, &v.z), 3) << lines[i];
        EXPECT_NEAR(v.x, expected[i].x, tolerance) << "line " << i << ": " << lines[i];
        EXPECT_NEAR(v.y, expected[i].y, tolerance) << "line " << i << ": " << lines[i];
        EXPECT_NEAR(v.z, expected[i].z, tolerance) << "line " << i << ": " << lines[i];
    }
}

/// Expects the parse to fail with its first error at `place` ("line:column") naming `text`.
void expectError(const std::string& scene, const std::string& place, const std::string& text)
{
    run(scene)->expectFirstError(place, text);
}

} // namespace

TEST(Trace, ReturnsThePointAndSetsTheNormal)
{
    // povray: <1,4,3> and <0,1,0>; a miss gives <0,0,0> for both
    expectVectors("#declare O = sphere { <1,2,3>, 2 }\n"
                  "#declare N = <9,9,9>;\n"
                  "#declare P = trace(O, <1,10,3>, -y, N);\n"
                  "Show(P) Show(N)\n"
                  "#declare P = trace(O, <10,10,10>, x, N);\n"
                  "Show(P) Show(N)\n"
                  "Show(trace(O, <1,10,3>, -y) + 1)\n",
                  {{1, 4, 3}, {0, 1, 0}, {0, 0, 0}, {0, 0, 0}, {2, 5, 4}});
}

TEST(Trace, WorksOnEveryTypedShapeAsPovRay)
{
    // povray: every value below
    expectVectors(
        "#declare N = <0,0,0>;\n"
        "#declare C = cylinder { <1,1,1>, <3,4,5>, 0.5 }\n"
        "#declare P = trace(C, <7,2.5,3>, -x, N); Show(P) Show(N)\n"
        "#declare D = difference { sphere { 0, 1 } box { 0, <3,0.5,0.5> } rotate 90*y "
        "translate <1,2,3> }\n"
        "#declare P = trace(D, <1.25,2.25,-10>, z, N); Show(P) Show(N)\n"
        "#declare M = merge { sphere { 0, 1 } box { 0, <3,0.5,0.5> } scale <2,1,1> }\n"
        "#declare P = trace(M, <0,0.25,0.25>, x, N); Show(P) Show(N)\n"
        "#declare T = torus { 2, 0.5 rotate 90*x translate <1,2,3> }\n"
        "#declare P = trace(T, <1,12,3>, -y, N); Show(P) Show(N)\n"
        "#declare S = smooth_triangle { <0,0,0>, <0,1,0>, <2,0,0>, <1,1,0>, <0,0,2>, <0,1,1> "
        "scale <1,3,1> }\n"
        "#declare P = trace(S, <0.5,10,0.5>, -y, N); Show(P) Show(N)\n",
        {{2.538516481, 2.5, 3},
         {0.928476691, -0.222834406, -0.297112541},
         {1.25, 2.25, 3},
         {0, 0, -1},
         {6, 0.25, 0.25},
         {1, 0, 0},
         {1, 4.5, 3},
         {0, 1, 0},
         {0.5, 0, 0.5},
         {0.321083921, 0.890960286, 0.321083921}});
}

TEST(Trace, OvusAsPovRay)
{
    // povray: a hit on the lemon and one on the top sphere, the inside of both, and the box
    // (single precision digits included).
    expectVectors("#declare O = ovus { 1, 0.65 rotate <0, 0, 20> translate <0.1, 0, 0> }\n"
                  "#declare N = <0, 0, 0>;\n"
                  "#declare P = trace(O, <3, 0.9, -2>, <-1, 0, 0.6>, N); Show(P) Show(N)\n"
                  "#declare P = trace(O, <0.1, 5, 0.05>, -y, N); Show(P) Show(N)\n"
                  "Show(<inside(O, <0.3, 1.2, 0>), inside(O, <0.9, 1.2, 0>), 0>)\n"
                  "Show(min_extent(O)) Show(max_extent(O))\n",
                  {{0.558157802, 0.9, -0.534894681},
                   {0.623246457, 0.546242369, -0.559627670},
                   {0.1, 1.491675491, 0.05},
                   {0.480937987, 0.873661969, 0.073575930},
                   {1, 0, 0},
                   {-1.407734036, -1.283062339, -1.003946066},
                   {1.385420680, 1.893862844, 1.003946066}});
}

TEST(Trace, SphereSweepAsPovRay)
{
    // povray: on the cone between two spheres of a linear sweep, on a sphere at a corner, on
    // the far sphere, and twice on a rotated Catmull-Rom sweep (found here by sphere tracing
    // the union of the spheres).
    expectVectors(
        "#declare W = sphere_sweep { linear_spline 3, <0,0,0>, 0.5, <2,0,0>, 0.25, <2,2,1>, "
        "0.4 }\n"
        "#declare C = sphere_sweep { cubic_spline 5, <-1,0,0>, 0.2, <0,0,0>, 0.3, <1,1,0>, 0.5, "
        "<2,0,0>, 0.2, <3,1,0>, 0.2 rotate 20*y }\n"
        "#declare N = <0,0,0>;\n"
        "#declare P = trace(W, <1, 5, 0.1>, -y, N); Show(P) Show(N)\n"
        "#declare P = trace(W, <2.2, 1, -5>, z, N); Show(P) Show(N)\n"
        "#declare P = trace(W, <5, 1.9, 0.9>, -x, N); Show(P) Show(N)\n"
        "#declare P = trace(C, <0.5, 5, 0.1>, <0.1, -1, 0>, N); Show(P) Show(N)\n"
        "#declare P = trace(C, <1.2, 0.6, -5>, z, N); Show(P) Show(N)\n",
        {{1.0, 0.364495738, 0.1},
         {0.125, 0.956801312, 0.2625},
         {2.2, 1.0, 0.224381853},
         {0.628608231, 0.286511671, -0.723023343},
         {2.389322584, 1.9, 0.9},
         {0.991229239, -0.009079284, -0.131841432},
         {0.873474419, 1.265255809, 0.1},
         {0.026654476, 0.563997499, 0.825346206},
         {1.2, 0.6, -0.862025543},
         {-0.235706658, -0.188230513, -0.953421022}},
        5e-8); // points within 2e-9, normals (the nearest sphere's u, by golden section) 3e-8
}

TEST(Trace, SorAsPovRay)
{
    // povray: two hits on a turned, moved sor's surface, one on an open one, the base and the
    // cap disc of a closed one, and a ray down the open one's axis that meets nothing.
    expectVectors(
        "#declare S = sor { 6, <0, -0.5>, <0.6, 0>, <0.3, 0.5>, <0.5, 1.0>, <0.2, 1.5>, "
        "<0.4, 2> rotate 20*z translate <0.5, 0, 0> }\n"
        "#declare O = sor { 5, <0, 0>, <0.5, 0.2>, <0.8, 0.7>, <0.4, 1.2>, <0.4, 1.5> open }\n"
        "#declare C = sor { 5, <0, 0>, <0.5, 0.2>, <0.8, 0.7>, <0.4, 1.2>, <0.4, 1.5> }\n"
        "#declare N = <0,0,0>;\n"
        "#declare P = trace(S, <-3, 0.6, 0.1>, x, N); Show(P) Show(N)\n"
        "#declare P = trace(S, <0.4, 5, 0.05>, -y, N); Show(P) Show(N)\n"
        "#declare P = trace(O, <3, 0.9, -2>, <-1, 0, 0.7>, N); Show(P) Show(N)\n"
        "#declare P = trace(C, <0.1, -3, 0.1>, y, N); Show(P) Show(N)\n"
        "#declare P = trace(C, <0.1, 5, 0.2>, -y, N); Show(P) Show(N)\n"
        "#declare P = trace(O, <0.1, 5, 0.2>, -y, N); Show(P) Show(N)\n",
        {{-0.176971055, 0.6, 0.1},
         {-0.630811763, -0.750480352, 0.197118649},
         {0.4, 1.315466785, 0.05},
         {0.502984693, 0.857572062, 0.107594416},
         {0.609815800, 0.9, -0.326871060},
         {0.657524041, 0.665917229, -0.352443443},
         {0.1, 0.2, 0.1},
         {0, -1, 0},
         {0.1, 1.2, 0.2},
         {0, 1, 0},
         {0, 0, 0},
         {0, 0, 0}});
}

TEST(Trace, PrismAsPovRay)
{
    // povray: a linear prism's wall and face, a cubic one's wall and its lower face (whose
    // normal POV-Ray gives as +y, as the upper one's), a conic prism's wall and face, a Bézier
    // one's walls (whose normals POV-Ray turns inwards).
    expectVectors(
        "#declare L = prism { linear_sweep linear_spline 0, 1, 5, <0,0>, <1,0>, <1,1>, <0,1>, "
        "<0,0> rotate 10*y }\n"
        "#declare Q = prism { cubic_spline -0.5, 0.8, 8, <0,0>, <1,0>, <1.5,1>, <0.5,1.5>, "
        "<-0.5,0.8>, <0,0>, <1,0>, <1.5,1> }\n"
        "#declare K = prism { conic_sweep linear_spline 0.5, 1, 5, <-1,-1>, <1,-1>, <1,1>, "
        "<-1,1>, <-1,-1> }\n"
        "#declare B = prism { bezier_spline 0, 1, 8, <0,0>, <1,-0.5>, <1.5,0.5>, <1,1>, <1,1>, "
        "<0.5,1.5>, <-0.5,0.5>, <0,0> }\n"
        "#declare N = <0,0,0>;\n"
        "#declare P = trace(L, <-3, 0.5, 0.4>, x, N); Show(P) Show(N)\n"
        "#declare P = trace(L, <0.5, 5, 0.5>, -y, N); Show(P) Show(N)\n"
        "#declare P = trace(Q, <3, 0.2, 0.6>, -x, N); Show(P) Show(N)\n"
        "#declare P = trace(Q, <0.6, -3, 0.7>, <0.1, 1, 0>, N); Show(P) Show(N)\n"
        "#declare P = trace(K, <3, 0.8, 0.2>, -x, N); Show(P) Show(N)\n"
        "#declare P = trace(K, <0.2, 5, 0.1>, -y, N); Show(P) Show(N)\n"
        "#declare P = trace(B, <0.5, 0.3, -3>, z, N); Show(P) Show(N)\n"
        "#declare P = trace(B, <3, 0.3, 0.5>, -x, N); Show(P) Show(N)\n"
        "#declare P = trace(B, <-3, 0.3, 0.6>, x, N); Show(P) Show(N)\n",
        {{0.070530792, 0.5, 0.4},
         {-0.984807753, 0, 0.173648178},
         {0.5, 1, 0.5},
         {0, 1, 0},
         {1.437080822, 0.2, 0.6},
         {0.922571686, 0, -0.385825717},
         {0.85, -0.5, 0.7},
         {0, 1, 0},
         {0.8, 0.8, 0.2},
         {0.707106781, -0.707106781, 0},
         {0.2, 1, 0.1},
         {0, 1, 0},
         {0.5, 0.3, -0.136142233},
         {0.017436748, 0, 0.999847968},
         {1.195536193, 0.3, 0.5},
         {-0.999089364, 0, 0.042666655},
         {-0.070662521, 0.3, 0.6},
         {0.906213941, 0, -0.422819458}});
}

TEST(Trace, NormalVariableIsAssignedWhereItLives)
{
    // povray: the macro's local gets the normal and does not leak, a global set from inside
    // a macro changes, and so does an array element
    auto r = run("#declare S = sphere { 0, 1 }\n"
                 "#macro M() #local NN = x; #local P = trace(S, <0,5,0>, -y, NN); NN #end\n"
                 "#declare R = M();\n"
                 "#declare G = x;\n"
                 "#macro M2() #local P = trace(S, <0,5,0>, -y, G); #end\n"
                 "M2()\n"
                 "#declare A = array[2] { x, x };\n"
                 "#declare P = trace(S, <0,5,0>, -y, A[1]);\n"
                 "#debug concat(vstr(3, R, \",\", 0, 0), \" \", str(defined(NN), 0, 0), \" \",\n"
                 "  vstr(3, A[0], \",\", 0, 0), \" \", vstr(3, A[1], \",\", 0, 0), \" \",\n"
                 "  vstr(3, G, \",\", 0, 0), \"\\n\")\n");
    ASSERT_TRUE(r->scene) << r->firstError();
    ASSERT_EQ(r->debug().size(), 1u);
    EXPECT_EQ(r->debug()[0], "0,1,0 0 1,0,0 0,1,0 0,1,0");
}

TEST(Trace, ObjectMayComeFromAnArrayAndPointsArePromoted)
{
    // povray: trace(Q[1], ...) hits the radius-2 sphere; a float start is <5,5,5> and misses
    expectVectors("#declare S = sphere { 0, 1 }\n"
                  "#declare Q = array[2] { S, sphere { 0, 2 } }\n"
                  "Show(trace(Q[1], <0,5,0>, -y))\n"
                  "Show(min_extent(Q[1]))\n"
                  "Show(trace(S, 5, -y))\n"
                  "Show(trace(S, <0,5>, -y))\n"
                  "Show(trace(S, <0,5,0>, 0))\n",
                  {{0, 2, 0}, {-2, -2, -2}, {0, 0, 0}, {0, 1, 0}, {0, 0, 0}});
}

TEST(Trace, InsideIsOneOrZero)
{
    // povray: "10" for the difference and "10" for the disc (inside behind its normal)
    auto r = run("#declare O = sphere { <1,2,3>, 2 }\n"
                 "#declare D = difference { sphere { 0, 1 } box { 0, <3,0.5,0.5> } rotate 90*y "
                 "translate <1,2,3> }\n"
                 "#declare Di = disc { <1,2,3>, <1,1,1>, 2 }\n"
                 "#declare C = cylinder { 0, y, 1 open }\n"
                 "#debug concat(str(inside(O, <1,2,3>), 0, 0), str(inside(O, <1,4.5,3>), 0, 0),\n"
                 "  \" \", str(inside(D, <0.75,2.25,3.25>), 0, 0), str(inside(D, <1.5,2,3>), 0, "
                 "0),\n"
                 "  \" \", str(inside(Di, <0,0,0>), 0, 0), str(inside(Di, <5,5,5>), 0, 0),\n"
                 "  \" \", str(inside(C, <0,0.5,0>), 0, 0), \"\\n\")\n");
    ASSERT_TRUE(r->scene) << r->firstError();
    ASSERT_EQ(r->debug().size(), 1u);
    EXPECT_EQ(r->debug()[0], "10 10 10 1");
}

TEST(Trace, ExtentsArePovRaysBoundingBox)
{
    // povray: all of them, single precision digits included
    expectVectors("#declare C = cylinder { <1,1,1>, <3,4,5>, 0.5 }\n"
                  "Show(min_extent(C)) Show(max_extent(C))\n"
                  "#declare T = torus { 2, 0.5 rotate 90*x translate <1,2,3> }\n"
                  "Show(min_extent(T)) Show(max_extent(T))\n"
                  "#declare P = plane { <1,1,0>, 1 }\n"
                  "Show(min_extent(P)) Show(max_extent(P))\n"
                  "#declare X = intersection { plane { y, 0.5 } sphere { 0, 1 } }\n"
                  "Show(min_extent(X)) Show(max_extent(X))\n"
                  "#declare K = cone { <1,1,1>, 0.5, <3,4,5>, 1 }\n"
                  "Show(min_extent(K)) Show(max_extent(K))\n"
                  "#declare D = disc { <1,2,3>, <1,1,1>, 2 }\n"
                  "Show(min_extent(D)) Show(max_extent(D))\n",
                  {{0.365939885, 0.494549215, 0.535761654},
                   {3.634060144, 4.505450726, 5.464238644},
                   {-1.5, -0.5, 2.5},
                   {3.5, 4.5, 3.5},
                   glm::dvec3(-1e10),
                   glm::dvec3(1e10),
                   {-1, -1, -1},
                   {1, 0.5, 1},
                   {-0.039572101, 0.059358150, 0.071523309},
                   {4.039571762, 4.940641880, 5.928476334},
                   {-1.000577331, -0.000577350, 0.690021574},
                   {3.000577450, 4.000577450, 5.309978485}});
}

TEST(Trace, ArgumentsPovRayRejectsAreErrors)
{
    const std::string s = "#declare S = sphere { 0, 1 }\n";
    // povray: "Object identifier expected." for an object written in place
    expectError("#declare P = trace(sphere { 0, 1 }, <0,5,0>, -y);", "1:20",
                "trace needs an object identifier");
    expectError("#declare P = inside(5, x);", "1:21",
                "inside: object identifier expected, found a float");
    // povray: the normal variable must be a declared vector: not new, a float or a colour
    expectError(s + "#declare P = trace(S, <0,5,0>, -y, Undeclared);", "2:36",
                "a declared vector identifier expected for the normal");
    expectError(s + "#declare F = 2;\n#declare P = trace(S, <0,5,0>, -y, F);", "3:36",
                "the normal variable 'F' must be a vector, not a float");
    expectError(s + "#declare C = rgb <1,0,0>;\n#declare P = trace(S, <0,5,0>, -y, C);", "3:36",
                "must be a vector, not a colour");
    expectError(s + "#declare P = trace(S, <0,5,0>, -y, 7);", "2:36",
                "a declared vector identifier expected");
    // povray: "Solid object identifier expected." for a triangle, alone or in a CSG
    expectError("#declare T = union { sphere { 0, 1 } triangle { 0, x, y } }\n"
                "#declare A = inside(T, 0);",
                "2:21", "inside: a triangle has no inside");
}

TEST(Trace, ShapesWithoutATypedFormAreReported)
{
    const std::string iso = "#declare I = light_group { sphere { 0, 1 } }\n";
    expectError(iso + "#declare P = trace(I, <0,5,0>, -y);", "2:20",
                "trace: 'light_group' has no ray intersection yet");
    expectError(iso + "#declare U = union { sphere { 0, 1 } object { I } }\n"
                      "#declare A = inside(U, 0);",
                "3:21", "inside: 'light_group' has no inside test yet");
    expectError(iso + "#declare A = max_extent(I);", "2:25",
                "max_extent: 'light_group' has no bounding box yet");
    expectError(iso + "#declare C = sphere { 0, 1 clipped_by { object { I } } }\n"
                      "#declare A = inside(C, 0);",
                "3:21", "inside: 'light_group' has no inside test yet");
    // A parametric has neither rays nor an inside yet.
    const std::string surface =
        "#declare W = parametric { function { u } function { v } function { 0 } <0, 0>, "
        "<1, 1> }\n";
    expectError(surface + "#declare P = trace(W, <0,5,0>, -y);", "2:20",
                "trace: 'parametric' has no ray intersection yet");
}

TEST(Trace, PolynomialsAndClippedObjectsAsPovRay)
{
    // povray: every value below. A clipping object's box replaces a larger one (E), a plane's
    // does not (C); a quadric ellipsoid has its box, an infinite quadric and a quartic have
    // none; hits outside the clipping objects do not count (the top of C).
    const std::string shapes =
        "#declare N = <0,0,0>;\n"
        "#declare C = sphere { 0, 1 clipped_by { plane { y, 0 } } }\n"
        "#declare E = sphere { 0, 1 translate x clipped_by { box { -0.5, 0.5 } } translate y }\n"
        "#declare Q = quadric { <1,4,1>, <0,0,0>, <-2,0,0>, -3 }\n"
        "#declare QC = quadric { <1,1,0>, <0,0,0>, <0,0,0>, -1 }\n"
        "#declare Q2 = quartic { <1,0,0,0,0,0,0,0,0,0, 0,0,0,0,0,0,0,0,0,0, "
        "1,0,0,0,0,0,0,0,0,0, 1,0,0,0,-1> }\n"
        "#declare CP = cubic { <0,0,0,0,0,0,0,0,0,0, 0,0,0,0,0,0,0,1,0,-1> }\n"
        "#declare PL = polynomial { 4, xyz(4,0,0):1, xyz(0,4,0):1, xyz(0,0,4):1, "
        "xyz(0,0,0):-1 }\n";
    expectVectors(shapes + "Show(min_extent(C)) Show(max_extent(C))\n"
                           "Show(min_extent(E)) Show(max_extent(E))\n"
                           "Show(min_extent(Q)) Show(max_extent(Q))\n"
                           "Show(min_extent(QC)) Show(max_extent(Q2))\n",
                  {{-1, -1, -1},
                   {1, 1, 1},
                   {-0.5, 0.5, -0.5},
                   {0.5, 1.5, 0.5},
                   {-1, -1, -2},
                   {3, 1, 2},
                   glm::dvec3(-1e10),
                   glm::dvec3(1e10)});
    expectVectors(shapes + "#declare P = trace(C, <0,5,0>, -y, N); Show(P) Show(N)\n"
                           "#declare P = trace(Q2, <3,0.2,0.1>, -x, N); Show(P) Show(N)\n"
                           "#declare P = trace(CP, <0.3,0.2,5>, -z, N); Show(P) Show(N)\n"
                           "#declare P = trace(PL, <0.2,3,0.1>, -y, N); Show(P) Show(N)\n"
                           "#declare P = trace(Q, <1,5,0.5>, -y, N); Show(P) Show(N)\n",
                  {{0, -1, 0},
                   {0, -1, 0},
                   {0.999574729, 0.2, 0.1},
                   {0.999967419, 0.008009954, 0.001001244},
                   {0.3, 0.2, 1},
                   {0, 0, 1},
                   {0.2, 0.999574729, 0.1},
                   {0.008009954, 0.999967419, 0.001001244},
                   {1, 0.968245837, 0.5},
                   {0, 0.991769407, 0.128036880}});
    expectVectors(shapes + "Show(<inside(Q, <2,0,0>), inside(Q, <-2,0,0>), inside(C, <0,0.5,0>)>)\n"
                           "Show(<inside(C, <0,-0.5,0>), inside(PL, <0.9,0,0>), "
                           "inside(PL, <1.1,0,0>)>)\n",
                  {{1, 0, 0}, {1, 1, 0}});
}

TEST(Trace, SuperellipsoidsAsPovRay)
{
    // povray: every value below (its box has a margin of 1e-4)
    expectVectors("#declare N = <0,0,0>;\n"
                  "#declare S = superellipsoid { <0.3, 0.6> scale <1, 2, 1> }\n"
                  "#declare P = trace(S, <0.4, 5, 0.3>, -y, N); Show(P) Show(N)\n"
                  "#declare P = trace(S, <5, 0.5, 0.2>, <-1, -0.2, 0.1>, N); Show(P) Show(N)\n"
                  "Show(min_extent(S)) Show(max_extent(S))\n"
                  "Show(<inside(S, <0.9, 0, 0.9>), inside(S, <0.8, 1.5, 0.5>), 0>)\n",
                  {{0.4, 1.988397089, 0.3},
                   {0.011405233, 0.992541322, 0.121373985},
                   {0.939296004, -0.312140799, 0.606070400},
                   {0.940958558, -0.000018008, 0.338521774},
                   {-1.000100017, -2.000200033, -1.000100017},
                   {1.000100017, 2.000200033, 1.000100017},
                   {0, 1, 0}});
}

TEST(Trace, BlobsAsPovRay)
{
    // povray: every value below; the second ray passes where the field stays under the
    // threshold. The box bounds the scaled sphere by a sphere of radius 0.7 · 2.
    expectVectors(
        "#declare N = <0,0,0>;\n"
        "#declare B = blob { threshold 0.5 sphere { <0,0,0>, 1, 1 }\n"
        "  sphere { <0.8,0,0>, 0.7, strength 1 scale <1, 2, 1> }\n"
        "  cylinder { <0,-1,0>, <0,1,0>, 0.4, -0.5 } }\n"
        "#declare P = trace(B, <0.1, 5, 0.3>, -y, N); Show(P) Show(N)\n"
        "#declare P = trace(B, <5, 0.5, 0.2>, <-1, -0.2, 0.1>, N); Show(P) Show(N)\n"
        "Show(min_extent(B)) Show(max_extent(B))\n"
        "Show(<inside(B, <0.5, 0, 0.3>), inside(B, <0, 0, 0>), inside(B, <0.8, 0.9, 0>)>)\n",
        {{0.1, 0.380538601, 0.3},
         {-0.131800633, 0.909002713, -0.395401898},
         {0, 0, 0},
         {0, 0, 0},
         {-1, -1.399999976, -1.399999976},
         {2.200000048, 1.399999976, 1.399999976},
         {1, 1, 0}});
}

TEST(Trace, IsosurfacesAsPovRay)
{
    // povray: every value below, to its accuracy of 0.001 (it finds the sphere at y = 0.499023,
    // its normal <0.001002, 0.999999, 0.001002>; here both are exact). A closed isosurface is
    // hit on its container where the function is below the threshold there; an open one not.
    expectVectors(
        "#declare N = <0,0,0>;\n"
        "#declare A = isosurface { function { sqrt(x*x+y*y+z*z) - 0.5 } }\n"
        "#declare P = trace(A, <0,5,0>, -y, N); Show(P) Show(N)\n"
        "#declare B = isosurface { function { y } }\n"
        "#declare P = trace(B, <5,-0.5,0>, -x, N); Show(P) Show(N)\n"
        "#declare N = <0,0,0>;\n"
        "#declare C = isosurface { function { y } open }\n"
        "#declare P = trace(C, <5,-0.5,0>, -x, N); Show(P) Show(N)\n"
        "#declare D = isosurface { function { x } threshold 0.3 contained_by { sphere { 0, 1 } } "
        "translate <0,0,2> }\n"
        "#declare P = trace(D, <0,0,-5>, z, N); Show(P) Show(N)\n"
        "#declare P = trace(D, <5,0,2>, -x, N); Show(P) Show(N)\n"
        "Show(<inside(A, <0,0,0>), inside(A, <0.6,0,0>), inside(D, <0.2,0,2>)>)\n"
        "Show(<inside(D, <0.4,0,2>), inside(D, <0,0.99,2.99>), 0>)\n"
        "#declare G = isosurface { function { x } contained_by { box { <-1,-2,-3>, <3,2,1> } } "
        "scale 2 }\n"
        "Show(min_extent(D)) Show(max_extent(D)) Show(max_extent(G))\n",
        {{0, 0.499023, 0},
         {0.001002, 0.999999, 0.001002},
         {1, -0.5, 0},
         {1, 0, 0},
         {0, 0, 0},
         {0, 0, 0},
         {0, 0, 1},
         {0, 0, -1},
         {0.299805, 0, 2},
         {1, 0, 0},
         {1, 0, 1},
         {0, 0, 0},
         {-1, -1, 1},
         {1, 1, 3},
         {6, 4, 2}},
        2e-3);
}

TEST(Trace, JuliaFractalsAsPovRay)
{
    // povray: every value below, to its nine printed decimals: the march (steps of at least
    // 1 / precision, distance estimates, bisection to 1e-7) is POV-Ray's step for step, so the
    // hits are the same points, not just the same surface. A quaternion z², a scaled z³, a
    // hypercomplex z² (scaled unevenly) and a sliced one; the box is the bounding sphere's.
    expectVectors(
        "#declare N = <0,0,0>;\n"
        "#declare A = julia_fractal { <-0.083,0.0,-0.83,-0.025> quaternion sqr max_iteration 8 "
        "precision 15 }\n"
        "#declare P = trace(A, <0.1,5,0.2>, -y, N); Show(P) Show(N)\n"
        "#declare P = trace(A, <-5,0.3,0.1>, x, N); Show(P) Show(N)\n"
        "#declare B = julia_fractal { <-0.03,0.5,-0.2,-0.5> quaternion cube max_iteration 8 "
        "precision 15 scale 1.5 translate <1,0,0> }\n"
        "#declare P = trace(B, <1.1,5,0.2>, -y, N); Show(P) Show(N)\n"
        "#declare P = trace(B, <1.2,-0.1,-5>, z, N); Show(P) Show(N)\n"
        "#declare C = julia_fractal { <-.745,0,.113,.05> max_iteration 9 precision 20 "
        "hypercomplex scale <1,2,1> }\n"
        "#declare P = trace(C, <0.3,5,0.1>, -y, N); Show(P) Show(N)\n"
        "#declare P = trace(C, <-5,0.2,0.05>, x, N); Show(P) Show(N)\n"
        "#declare D = julia_fractal { <0.2,0.1,0.59,-0.2> hypercomplex sqr max_iteration 7 "
        "precision 20 slice <0.1,0.2,0.3,1>, 0.1 }\n"
        "#declare P = trace(D, <0.1,5,0.05>, -y, N); Show(P) Show(N)\n"
        "Show(<inside(A, <0,0,0>), inside(A, <0.5,0.5,0.5>), inside(B, <1,0,0>)>)\n"
        "Show(<inside(C, <0,0,0>), inside(C, <0.9,0.9,0>), inside(D, <0,0,0>)>)\n"
        "Show(min_extent(A)) Show(max_extent(A)) Show(min_extent(B)) Show(max_extent(C))\n",
        {{0.1, 0.962490145, 0.2},
         {-0.047445549, 0.980486458, 0.190775326},
         {-0.494185292, 0.3, 0.1},
         {-0.906364058, -0.347298994, 0.240598426},
         {1.1, 1.445883763, 0.2},
         {0.849202120, 0.505042676, 0.154232469},
         {1.2, -0.1, -1.200405001},
         {0.865157993, -0.089084561, -0.493523644},
         {0.3, 0.951127860, 0.1},
         {-0.039109782, 0.446871582, 0.893742812},
         {-1.320269812, 0.2, 0.05},
         {-0.904824251, 0.190416485, -0.380834133},
         {0.1, 0.804839269, 0.05},
         {0.911771633, 0.290406662, 0.290407404},
         {1, 1, 1},
         {1, 0, 1},
         {-1.834514380, -1.834514380, -1.834514380},
         {1.834514380, 1.834514380, 1.834514380},
         {-1.603188634, -2.603188515, -2.603188515},
         {4, 8, 4}});
}

TEST(Trace, HypercomplexJuliaFunctionsAsPovRay)
{
    // povray: every value below. sin, reciprocal, "cube" (POV-Ray 3.7 iterates z² for it, with
    // its own normal) and pwr; inside() of a complex function reads z from y, as povray's does.
    expectVectors(
        "#declare N = <0,0,0>;\n"
        "#declare E = julia_fractal { <-0.2,0.1,0.3,0> hypercomplex sin max_iteration 6 "
        "precision 30 }\n"
        "#declare P = trace(E, <0.1,5,0.2>, -y, N); Show(P) Show(N)\n"
        "#declare F = julia_fractal { <-0.2,0.1,0.3,0> hypercomplex reciprocal max_iteration 6 "
        "precision 30 }\n"
        "#declare P = trace(F, <0.1,5,0.2>, -y, N); Show(P) Show(N)\n"
        "#declare G = julia_fractal { <0.2,0.1,0.59,-0.2> hypercomplex cube max_iteration 7 "
        "precision 20 }\n"
        "#declare P = trace(G, <0.1,5,0.05>, -y, N); Show(P) Show(N)\n"
        "#declare H = julia_fractal { <-0.2,0.1,0.3,0> hypercomplex pwr(2.5,0.3) max_iteration 6 "
        "precision 30 }\n"
        "#declare P = trace(H, <0.1,5,0.2>, -y, N); Show(P) Show(N)\n"
        "Show(<inside(E, <0.2,0.3,0>), inside(E, <0.2,0.3,1.4>), inside(F, <0.1, 0.2, 0.3>)>)\n"
        "Show(<inside(E, <0.1,0.07,0.2>), inside(E, <0.1,0.07,0.07>), inside(E, <0.1,0.2,0.07>)>)\n"
        "Show(<inside(F, <0.1,2.4,0.2>), inside(H, <0.1,0.8,0.2>), inside(G, <0.1,1.0,0.05>)>)\n",
        {{0.1, 0.077074503, 0.2},
         {-0.939262339, 0.244286864, 0.241060543},
         {0.1, 2.470120362, 0.2},
         {-0.663152112, 0.744066023, 0.081209795},
         {0.1, 1.073274410, 0.05},
         {0.554590473, 0.589920443, -0.586875862},
         {0.1, 0.827078443, 0.2},
         {-0.788317076, 0.435061013, 0.435061033},
         {0, 0, 0},
         {1, 1, 0},
         {0, 0, 1}});
}

TEST(Trace, HeightFieldsAsPovRay)
{
    // povray: every value below. A function's samples are the integer part of F · 65535, at
    // x = i / (W − 1) and y = 1 − z; plasma2.png's palette indices × 256 are its heights; the
    // smoothed normals blend POV-Ray's 16-bit vertex normals; the water level raises the box.
    expectVectors("#declare N = <0,0,0>;\n"
                  "#declare H = height_field { function 3, 3 { x * 0.5 + y * 0.25 } }\n"
                  "#declare P = trace(H, <0.3, 5, 0.6>, -y, N); Show(P) Show(N)\n"
                  "Show(min_extent(H)) Show(max_extent(H))\n"
                  "#declare G = height_field { png \"plasma2.png\" smooth water_level 0.3 }\n"
                  "#declare P = trace(G, <0.3, 5, 0.6>, -y, N); Show(P) Show(N)\n"
                  "#declare P = trace(G, <0.71, 5, 0.13>, -y, N); Show(P) Show(N)\n"
                  "Show(min_extent(G)) Show(max_extent(G))\n"
                  "Show(<inside(G, <0.3, 0.1, 0.6>), inside(G, <0.3, 0.99, 0.6>), 0>)\n"
                  "Show(<inside(H, <0.5, 0.3, 0.5>), inside(H, <0.5, 0.45, 0.5>), 0>)\n",
                  {{0.3, 0.249987793, 0.6},
                   {-0.436438317, 0.872876635, 0.218192521},
                   {0, -0.000000015, 0},
                   {1, 0.749984801, 1},
                   {0.3, 0.571484375, 0.6},
                   {0.699897186, 0.261272382, 0.664741056},
                   {0.71, 0.485859375, 0.13},
                   {0.603965404, 0.421305380, -0.676555664},
                   {0, 0.299999982, 0},
                   {1, 0.988281250, 1},
                   {1, 0, 0},
                   {1, 0, 0}});
}

TEST(Trace, BicubicPatchesAsPovRay)
{
    // povray: every value below. POV-Ray draws a patch as the triangles of its halvings (here
    // as flat as 0.05, or 3 and 2 halvings at most), normals blended from the patch's own; with
    // no steps it is two triangles.
    expectVectors("#declare N = <0,0,0>;\n"
                  "#declare B = bicubic_patch { type 1 flatness 0.05 u_steps 3 v_steps 2\n"
                  "   < 0.0, 0.0, 2.0>, < 1.0, 0.0, 0.0>, < 2.0, 0.0, 0.0>, < 3.0, 0.0, -2.0>,\n"
                  "   < 0.0, 1.0, 0.0>, < 1.0, 1.0, 0.0>, < 2.0, 1.0, 0.0>, < 3.0, 1.0,  0.0>,\n"
                  "   < 0.0, 2.0, 0.0>, < 1.0, 2.0, 0.0>, < 2.0, 2.0, 0.0>, < 3.0, 2.0,  0.0>,\n"
                  "   < 0.0, 3.0, 2.0>, < 1.0, 3.0, 0.0>, < 2.0, 3.0, 0.0>, < 3.0, 3.0, -2.0> }\n"
                  "#declare P = trace(B, <1.3, 0.7, -5>, z, N); Show(P) Show(N)\n"
                  "#declare P = trace(B, <0.2, 2.9, 5>, -z, N); Show(P) Show(N)\n"
                  "#declare C = bicubic_patch { type 0 u_steps 0 v_steps 0\n"
                  "   < 0.0, 0.0, 2.0>, < 1.0, 0.0, 0.0>, < 2.0, 0.0, 0.0>, < 3.0, 0.0, -2.0>,\n"
                  "   < 0.0, 1.0, 0.0>, < 1.0, 1.0, 0.0>, < 2.0, 1.0, 0.0>, < 3.0, 1.0,  0.0>,\n"
                  "   < 0.0, 2.0, 0.0>, < 1.0, 2.0, 0.0>, < 2.0, 2.0, 0.0>, < 3.0, 2.0,  0.0>,\n"
                  "   < 0.0, 3.0, 2.0>, < 1.0, 3.0, 0.0>, < 2.0, 3.0, 0.0>, < 3.0, 3.0, -2.0> }\n"
                  "#declare P = trace(C, <1.3, 0.7, -5>, z, N); Show(P) Show(N)\n",
                  {{1.3, 0.7, 0.120182292},
                   {-0.440432566, -0.103145503, -0.891840883},
                   {0.2, 2.9, 1.508333333},
                   {-0.662498026, 0.615591378, -0.426782873},
                   {1.3, 0.7, 0.266666667},
                   {-0.788110406, -0.472866244, -0.394055203}});
}

TEST(Trace, JpegHeightFieldsCloseToPovRay)
{
    // povray's values; libjpeg here decodes some pixels a level off from POV-Ray's reader, and
    // a level of red is 255 / 65536 of height (HeightGrid.h), hence the tolerance.
    const std::string dir = "/usr/share/povray-3.7/scenes/textures/patterns/";
    expectVectors("#declare N = <0,0,0>;\n"
                  "#declare H = height_field { jpeg \"" +
                      dir +
                      "slopemt_dat_36.jpg\" smooth }\n"
                      "#declare P = trace(H, <0.3, 5, 0.6>, -y, N); Show(P)\n"
                      "#declare P = trace(H, <0.77, 5, 0.21>, -y, N); Show(P) Show(N)\n"
                      "Show(max_extent(H))\n",
                  {{0.3, 0.187448120, 0.6},
                   {0.77, 0.105959167, 0.21},
                   {0.243034475, 0.534744990, 0.809309607},
                   {1, 0.968612731, 1}},
                  0.004);
}

TEST(Trace, LatheExtentsAsPovRay)
{
    // povray: a cubic spline bulges past its points (1.000506639); the first and last points
    // only steer it. trace and inside are not answered for lathes yet.
    expectVectors("#declare L = lathe { cubic_spline 6, <0, -1>, <0.5, 0>, <1, 0.5>, <0.6, 1.2>,\n"
                  "  <0.9, 2>, <0, 3> }\n"
                  "#declare Q = lathe { quadratic_spline 4, <0, 0>, <1, 0>, <1.5, 1>, <0.5, 2> "
                  "translate x }\n"
                  "#declare B = lathe { bezier_spline 4, <0, 0>, <2, 0.5>, <0.2, 1>, <0.5, 2> }\n"
                  "Show(min_extent(L)) Show(max_extent(L))\n"
                  "Show(min_extent(Q)) Show(max_extent(Q))\n"
                  "Show(min_extent(B)) Show(max_extent(B))\n",
                  {{-1.000506639, 0, -1.000506639},
                   {1.000506639, 2, 1.000506639},
                   {-0.5, 0, -1.5},
                   {2.5, 2, 1.5},
                   {-2, 0, -2},
                   {2, 2, 2}});
}

TEST(Trace, PrismExtentsAsPovRay)
{
    // povray: every value below (a conic prism's section at height 1 is the points as written)
    expectVectors(
        "#declare A = prism { linear_sweep linear_spline -1, 2, 4, <-1, 0>, <1, 0>, <0, 3>, "
        "<-1, 0> }\n"
        "#declare B = prism { cubic_spline 0, 1, 7, <0, 1>, <1, 0>, <0, -1>, <-1, 0>, <0, 1>, "
        "<1, 0>, <0, -1> }\n"
        "#declare C = prism { conic_sweep linear_spline 0.5, 1, 4, <-1, 0>, <1, 0>, <0, 3>, "
        "<-1, 0> }\n"
        "#declare D = prism { quadratic_spline 0, 1, 6, <0, 1>, <1, 0>, <0, -1>, <-1, 0>, "
        "<0, 1>, <1, 0> }\n"
        "Show(min_extent(A)) Show(max_extent(A)) Show(min_extent(B)) Show(max_extent(B))\n"
        "Show(min_extent(C)) Show(max_extent(C)) Show(min_extent(D)) Show(max_extent(D))\n",
        {{-1, -1, 0},
         {1, 2, 3},
         {-1, 0, -1},
         {1, 1, 1},
         {-1, 0.5, 0},
         {1, 1, 3},
         {-1, 0, -1},
         {1, 1, 1}});
}

TEST(Trace, SorExtentsAsPovRay)
{
    // povray: the fitted cubic bulges past the middle point's radius 1.5
    expectVectors("#declare S = sor { 5, <0.5, -1>, <1, 0>, <1.5, 1>, <1.2, 2>, <1.4, 3> }\n"
                  "Show(min_extent(S)) Show(max_extent(S))\n",
                  {{-1.502663612, 0, -1.502663612}, {1.502663612, 2, 1.502663612}});
}

TEST(Trace, PolygonsAsPovRay)
{
    // povray: a flat box gets a thickness of 2e-3; the normal is the points' turn, whichever
    // side the ray comes from; a polygon has no inside.
    expectVectors(
        "#declare N = <0,0,0>;\n"
        "#declare P = polygon { 4, <0, 0>, <1, 0>, <1, 1>, <0, 1> }\n"
        "#declare Q = polygon { 5, <0, 0, 0>, <2, 0, 1>, <2, 1, 1>, <0, 1, 0>, <0, 0, 0> "
        "translate y }\n"
        "Show(min_extent(P)) Show(max_extent(P)) Show(min_extent(Q)) Show(max_extent(Q))\n"
        "#declare T = trace(Q, <1, 1.5, -5>, z, N); Show(T) Show(N)\n"
        "Show(<inside(P, <0.5, 0.5, 0>), 0, 0>)\n",
        {{0, 0, -0.001},
         {1, 1, 0.001},
         {0, 1, 0},
         {2, 2, 1},
         {1, 1.5, 0.5},
         {-0.447213595, 0, 0.894427191},
         {0, 0, 0}});
}

TEST(Trace, LightSourcesInsideCsgArePassedThrough)
{
    // povray: the sphere's top; the light makes the union's box infinite; inside() refuses it
    const std::string u = "#declare U = union { sphere { 0, 1 } light_source { <0,5,0> rgb 1 } }\n";
    expectVectors(u + "Show(trace(U, <0,10,0>, -y)) Show(min_extent(U)) Show(max_extent(U))\n",
                  {{0, 1, 0}, glm::dvec3(-1e10), glm::dvec3(1e10)});
    expectError(u + "#declare A = inside(U, 0);", "2:21", "inside: a light_source has no inside");
}

TEST(Trace, TextExtentsAreTheGlyphBoxesAsPovRayLaysThemOut)
{
    // povray 3.7.0.10 printed (to 1e-5, its own margin): kerning in "AV", the offset added per
    // glyph after the first, the first glyph's left side bearing taken off ("oV").
    auto r = run("#declare A = text { ttf \"timrom.ttf\" \"AV\" 1, 0 }\n"
                 "#declare B = text { ttf \"timrom.ttf\" \"AAA\" 0.3, <0.5, 0.25, 0> }\n"
                 "#declare C = text { ttf \"timrom.ttf\" \"oV\" 1, 0 translate x }\n"
                 "#debug vstr(3, max_extent(A), \" \", 0, 4)\n"
                 "#debug vstr(3, max_extent(B), \" \", 0, 4)\n"
                 "#debug vstr(3, min_extent(C), \" \", 0, 4)\n"
                 "#debug vstr(3, max_extent(C), \" \", 0, 4)\n");
    ASSERT_TRUE(r->scene) << r->firstError();
    EXPECT_EQ(r->debug(),
              (std::vector<std::string>{"1.2780 0.6960 1.0000", "3.2360 1.1960 0.3000",
                                        "1.0000 -0.0160 0.0000", "2.1950 0.6800 1.0000"}));
    // Rays through text are not answered yet: a clear error, not a wrong point.
    auto t = run("#declare A = text { ttf \"timrom.ttf\" \"A\" 1, 0 }\n"
                 "#declare P = trace(A, <0.3, 0.3, -5>, z);\n");
    EXPECT_NE(t->firstError().find("trace: 'text' has no ray intersection yet"), std::string::npos)
        << t->firstError();
}

TEST(Trace, InsideOfLathesPrismsAndSorsAsPovRay)
{
    // povray 3.7.0.10 printed these (1 inside, 0 outside), three to a line: a cubic lathe, a
    // linear one closed into a ring, a quadratic prism, a conic one, a linear one with a hole
    // (its second curve), a sor. A point level with a prism joint counts that crossing twice.
    const std::string shapes =
        "#declare L = lathe { cubic_spline 6, <0.1, -0.2>, <0, 0>, <1, 0.2>, <0.5, 1>, "
        "<0.8, 1.5>, <0.2, 2> }\n"
        "#declare LQ = lathe { linear_spline 5, <0.2, 0>, <1, 0>, <1, 1>, <0.4, 1>, <0.2, 0> }\n"
        "#declare P = prism { quadratic_spline 0, 1, 6, <0, -1>, <1, 0>, <0, 1>, <-1, 0>, "
        "<0, -1>, <1, 0> }\n"
        "#declare PC = prism { conic_sweep linear_spline 0.5, 1, 5, <-1, -1>, <1, -1>, <1, 1>, "
        "<-1, 1>, <-1, -1> }\n"
        "#declare PH = prism { linear_spline -1, 1, 10, <-2, -2>, <2, -2>, <2, 2>, <-2, 2>, "
        "<-2, -2>, <-1, -1>, <1, -1>, <1, 1>, <-1, 1>, <-1, -1> }\n"
        "#declare S = sor { 5, <0, 0>, <1, 0>, <0.5, 1>, <0.8, 2>, <0, 3> }\n";
    expectVectors(shapes + "Show(<inside(L, <0.3, 0.1, 0.2>), inside(L, <0.9, 0.25, 0>), "
                           "inside(L, <0.5, 1.2, 0.3>)>)\n"
                           "Show(<inside(L, <0, 1.9, 0>), inside(L, <0.1, 2.5, 0>), "
                           "inside(L, <0.6, 0.6, 0>)>)\n"
                           "Show(<inside(LQ, <0.5, 0.5, 0>), inside(LQ, <0.1, 0.5, 0>), "
                           "inside(LQ, <0, 0.9, 0.9>)>)\n"
                           "Show(<inside(LQ, <0.3, 0.05, 0.1>), inside(LQ, <0.3, 0.9, 0>), "
                           "inside(P, <0, 0.5, 0>)>)\n"
                           "Show(<inside(P, <0.1, 0.5, 0.15>), inside(P, <0.6, 0.5, 0.6>), "
                           "inside(P, <0.2, 1.5, 0>)>)\n"
                           "Show(<inside(PC, <0.4, 0.6, 0.4>), inside(PC, <0.4, 0.3, 0.4>), "
                           "inside(PC, <0.7, 0.6, 0>)>)\n"
                           "Show(<inside(PC, <0.7, 0.9, 0>), inside(PC, <-0.45, 0.5, 0.45>), "
                           "inside(PH, <0, 0, 0>)>)\n"
                           "Show(<inside(PH, <1.5, 0, 0>), inside(PH, <1.5, 0.9, -1.5>), "
                           "inside(PH, <0.5, -1.2, 0>)>)\n"
                           "Show(<inside(S, <0.5, 0.5, 0>), inside(S, <0.75, 0.5, 0>), "
                           "inside(S, <0.7, 1.5, 0>)>)\n",
                  {{1, 1, 1},
                   {0, 0, 1},
                   {1, 0, 1},
                   {1, 0, 0},
                   {1, 1, 0},
                   {1, 0, 0},
                   {1, 1, 0},
                   {1, 1, 0},
                   {1, 1, 0}});
}

TEST(Trace, LathesAsPovRay)
{
    // povray 3.7.0.10: each hit point, then its normal (the curve's (y', -r') turned about y:
    // the inner wall of a ring faces the axis); a miss inside a lathe's smallest radius.
    const std::string shapes =
        "#declare L = lathe { cubic_spline 6, <0.1, -0.2>, <0.3, 0>, <1, 0.2>, <0.5, 1>, "
        "<0.8, 1.5>, <0.2, 2> }\n"
        "#declare LQ = lathe { linear_spline 5, <0.2, 0>, <1, 0>, <1, 1>, <0.4, 1>, <0.2, 0> }\n"
        "#declare B = lathe { bezier_spline 4, <0, 0>, <2, 0.5>, <0.2, 1>, <0.5, 2> }\n"
        "#macro T(O, P, D)\n"
        "  #local N = <0, 0, 0>;\n"
        "  #local H = trace(O, P, D, N);\n"
        "  Show(H) Show(N)\n"
        "#end\n";
    expectVectors(shapes + "T(L, <5, 0.6, 0>, <-1, 0, 0>)\n"
                           "T(L, <5, 1.3, 0.2>, <-1, 0, 0>)\n"
                           "T(L, <0, 5, 0.1>, <0, -1, 0>)\n"
                           "T(LQ, <5, 0.5, 0>, <-1, 0, 0>)\n"
                           "T(LQ, <0.5, 5, 0.1>, <0, -1, 0>)\n"
                           "T(LQ, <0, 0.5, 0>, <1, 0, 0.2>)\n"
                           "T(B, <3, 0.7, 1>, <-1, 0, -0.3>)\n",
                  {{0.759578340, 0.600000000, 0.000000000},
                   {0.772218602, 0.635356932, 0.000000000},
                   {0.661241870, 1.300000000, 0.200000000},
                   {0.645685712, -0.738207204, 0.195294866},
                   {0, 0, 0},
                   {0, 0, 0},
                   {1.000000000, 0.500000000, 0.000000000},
                   {1.000000000, 0.000000000, 0.000000000},
                   {0.500000000, 1.000000000, 0.100000000},
                   {0.000000000, 1.000000000, 0.000000000},
                   {0.294174203, 0.500000000, 0.058834841},
                   {-0.961538462, 0.196116135, -0.192307692},
                   {0.864695338, 0.700000000, 0.359408601},
                   {0.876227561, 0.315566485, 0.364201943}},
                  5e-8);
}
