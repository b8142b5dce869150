// SPDX-License-Identifier: MIT
// sdl::parseSceneText() on in-memory scenes: the supported subset, its defaults and its errors.
#include "sdl/Parse.h"

#include "scene/Camera.h"
#include "scene/Diagnostics.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <variant>

using namespace osgPov;

namespace
{

constexpr double eps = 1e-12;

/// One parse of `text` as file "scene.pov"; keeps the sources so diagnostics can be formatted.
struct Parsed
{
    scene::SourceManager sources;
    scene::CollectingSink sink;
    std::optional<scene::Scene> scene;

    explicit Parsed(std::string text, const sdl::ParseOptions& options = {})
    {
        scene = sdl::parseSceneText("scene.pov", std::move(text), options, sources, sink);
    }

    std::string firstErrorText() const
    {
        const scene::Diagnostic* d = sink.firstError();
        return d ? scene::formatDiagnostic(sources, *d) : std::string("(no error)");
    }

    std::string allDiagnostics() const
    {
        std::string out;
        for (const scene::Diagnostic& d : sink.diagnostics())
        {
            out += scene::formatDiagnostic(sources, d) + "\n";
        }
        return out;
    }

    const scene::Object& object(std::size_t i) const { return scene->objects.at(i); }
};

bool startsWith(const std::string& text, const std::string& prefix)
{
    return text.rfind(prefix, 0) == 0;
}

/// Expects the parse to fail with its first error at `place` ("line:column").
void expectErrorAt(const Parsed& p, const std::string& place, const std::string& inMessage = "")
{
    EXPECT_FALSE(p.scene.has_value());
    EXPECT_TRUE(p.sink.hasErrors());
    const std::string text = p.firstErrorText();
    EXPECT_TRUE(startsWith(text, "scene.pov:" + place + ": error:")) << text;
    if (!inMessage.empty())
    {
        EXPECT_NE(text.find(inMessage), std::string::npos) << text;
    }
}

void expectVecNear(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance = eps)
{
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

void expectColorNear(const scene::Color& c, const glm::dvec3& rgb, double filter, double transmit,
                     double tolerance = eps)
{
    expectVecNear(c.rgb, rgb, tolerance);
    EXPECT_NEAR(c.filter, filter, tolerance);
    EXPECT_NEAR(c.transmit, transmit, tolerance);
}

const scene::Sphere& sphereOf(const scene::Object& o)
{
    return std::get<scene::Sphere>(o.shape);
}

/// The value of a float expression, read back as a sphere radius after `#declare`.
double floatOf(const std::string& expression, const sdl::ParseOptions& options = {})
{
    const Parsed p("#declare Value = " + expression + ";\nsphere { 0, Value }\n", options);
    EXPECT_TRUE(p.scene.has_value()) << expression << "\n" << p.allDiagnostics();
    if (!p.scene || p.scene->objects.size() != 1)
    {
        return std::numeric_limits<double>::quiet_NaN();
    }
    return sphereOf(p.object(0)).radius;
}

/// The value of a vector expression, read back as a sphere centre.
glm::dvec3 vectorOf(const std::string& expression)
{
    const Parsed p("sphere { " + expression + ", 1 }\n");
    EXPECT_TRUE(p.scene.has_value()) << expression << "\n" << p.allDiagnostics();
    if (!p.scene || p.scene->objects.size() != 1)
    {
        return glm::dvec3(std::numeric_limits<double>::quiet_NaN());
    }
    return sphereOf(p.object(0)).center;
}

/// The colour a pigment body gives, e.g. "rgb <1,0,0> filter 0.5"; `header` goes first.
scene::Color pigmentOf(const std::string& body, const std::string& header = "")
{
    const Parsed p(header + "\nsphere { 0, 1 pigment { " + body + " } }\n");
    EXPECT_TRUE(p.scene.has_value()) << body << "\n" << p.allDiagnostics();
    if (!p.scene || p.scene->objects.size() != 1)
    {
        scene::Color bad;
        bad.rgb = glm::dvec3(std::numeric_limits<double>::quiet_NaN());
        return bad;
    }
    return p.object(0).texture.pigment.color;
}

double srgbDecode(double v)
{
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

} // namespace

// --- Scene structure ---------------------------------------------------------------------------

TEST(Parser, EmptySceneHasPovRayDefaults)
{
    const Parsed p("");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    EXPECT_TRUE(p.sink.diagnostics().empty());
    EXPECT_FALSE(p.scene->camera.has_value());
    EXPECT_TRUE(p.scene->objects.empty());
    EXPECT_TRUE(p.scene->lights.empty());
    EXPECT_EQ(p.scene->version.value, 362);
    EXPECT_FALSE(p.scene->version.set);
    EXPECT_FALSE(p.scene->globals.assumedGamma.has_value());
    expectVecNear(p.scene->globals.ambientLight, {1, 1, 1});
    EXPECT_EQ(p.scene->globals.maxTraceLevel, 5);
    expectColorNear(p.scene->background, {0, 0, 0}, 0, 0);
}

TEST(Parser, VersionDirective)
{
    const Parsed v37("#version 3.7;\n");
    ASSERT_TRUE(v37.scene.has_value()) << v37.allDiagnostics();
    EXPECT_EQ(v37.scene->version.value, 370);
    EXPECT_TRUE(v37.scene->version.set);

    const Parsed v36("#version 3.6\nsphere { 0, 1 }");
    ASSERT_TRUE(v36.scene.has_value()) << v36.allDiagnostics();
    EXPECT_EQ(v36.scene->version.value, 360);
    EXPECT_EQ(v36.scene->objects.size(), 1u);
}

TEST(Parser, VersionKeywordReads37UntilSet)
{
    EXPECT_NEAR(floatOf("version"), 3.7, eps);
    const Parsed p("#version 3.5;\n#declare V = version;\nsphere { 0, V }\n");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    EXPECT_NEAR(sphereOf(p.object(0)).radius, 3.5, eps);
}

TEST(Parser, CommentsAndStraySemicolonsAreIgnored)
{
    const Parsed p("// line\n/* block /* nested */ */ sphere { 0, 1 } ;\n");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    EXPECT_EQ(p.scene->objects.size(), 1u);
}

// --- Declarations ------------------------------------------------------------------------------

TEST(Parser, DeclaresFloatsVectorsAndColours)
{
    const Parsed p("#declare R = 2;\n"
                   "#declare C = <1, 2, 3>;\n"
                   "#declare Red = rgb <1, 0, 0>;\n"
                   "#local L = R * 3;\n"
                   "sphere { C, L pigment { Red } }\n"
                   "#declare R = R + 1;\n" // redeclaring reads the old value first
                   "sphere { C + 1, R pigment { color Red } }\n");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    ASSERT_EQ(p.scene->objects.size(), 2u);
    expectVecNear(sphereOf(p.object(0)).center, {1, 2, 3});
    EXPECT_DOUBLE_EQ(sphereOf(p.object(0)).radius, 6.0);
    expectColorNear(p.object(0).texture.pigment.color, {1, 0, 0}, 0, 0);
    expectVecNear(sphereOf(p.object(1)).center, {2, 3, 4});
    EXPECT_DOUBLE_EQ(sphereOf(p.object(1)).radius, 3.0);
    expectColorNear(p.object(1).texture.pigment.color, {1, 0, 0}, 0, 0);
}

TEST(Parser, UndefRemovesIdentifier)
{
    const Parsed p("#declare A = 1;\n#undef A\nsphere { 0, A }\n");
    expectErrorAt(p, "3:13", "undeclared identifier 'A'");
}

TEST(Parser, UndefOfUnknownNameWarns)
{
    const Parsed p("#undef Nothing\n");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    ASSERT_EQ(p.sink.diagnostics().size(), 1u);
    EXPECT_EQ(p.sink.diagnostics()[0].severity, scene::Severity::Warning);
}

TEST(Parser, CommandLineDeclaresAreVisible)
{
    sdl::ParseOptions options;
    options.declares = {{"Size", 2.5}};
    EXPECT_DOUBLE_EQ(floatOf("Size * 2", options), 5.0);
}

TEST(Parser, ReservedWordCannotBeDeclared)
{
    const Parsed p("#declare sphere = 1;\n");
    expectErrorAt(p, "1:10", "reserved word");
}

TEST(Parser, DeclaredPigmentFinishAndTexture)
{
    const Parsed p("#declare P = pigment { rgb <0.1, 0.2, 0.3> }\n"
                   "#declare F = finish { phong 0.7 }\n"
                   "#declare T = texture { pigment { P } finish { F ambient 0.3 } }\n"
                   "sphere { 0, 1 texture { T } }\n"
                   "sphere { 0, 1 pigment { P } finish { F } }\n"
                   "sphere { 0, 1 texture { T pigment { rgb 1 } } }\n");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    ASSERT_EQ(p.scene->objects.size(), 3u);
    const scene::Texture& t0 = p.object(0).texture;
    expectColorNear(t0.pigment.color, {0.1, 0.2, 0.3}, 0, 0);
    EXPECT_DOUBLE_EQ(t0.finish.phong, 0.7);
    expectVecNear(t0.finish.ambient, {0.3, 0.3, 0.3});
    const scene::Texture& t1 = p.object(1).texture;
    expectColorNear(t1.pigment.color, {0.1, 0.2, 0.3}, 0, 0);
    EXPECT_DOUBLE_EQ(t1.finish.phong, 0.7);
    expectVecNear(t1.finish.ambient, {0.1, 0.1, 0.1}); // F alone keeps the default ambient
    const scene::Texture& t2 = p.object(2).texture;
    expectColorNear(t2.pigment.color, {1, 1, 1}, 0, 0);
    EXPECT_DOUBLE_EQ(t2.finish.phong, 0.7);
}

TEST(Parser, DeclaredFinishReusedWithOverrides)
{
    const Parsed p("#declare Shiny = finish { phong 0.9 phong_size 80 ambient 0.2 diffuse 0.7 }\n"
                   "sphere { 0, 1 finish { Shiny diffuse 0.3 } }\n"
                   "sphere { 0, 1 finish { Shiny } }\n");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    const scene::Finish& over = p.object(0).texture.finish;
    EXPECT_DOUBLE_EQ(over.phong, 0.9);
    EXPECT_DOUBLE_EQ(over.phongSize, 80.0);
    expectVecNear(over.ambient, {0.2, 0.2, 0.2});
    EXPECT_DOUBLE_EQ(over.diffuse, 0.3);
    // The override changed a copy: the declared finish is still as declared.
    EXPECT_DOUBLE_EQ(p.object(1).texture.finish.diffuse, 0.7);
}

// --- Textures ----------------------------------------------------------------------------------

TEST(Parser, UntexturedObjectGetsDefaultTexture)
{
    // pov-model.md §2.1
    const Parsed p("sphere { 0, 1 }\n");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    const scene::Texture& t = p.object(0).texture;
    expectColorNear(t.pigment.color, {0, 0, 0}, 0, 0);
    expectVecNear(t.finish.ambient, {0.1, 0.1, 0.1});
    expectVecNear(t.finish.emission, {0, 0, 0});
    EXPECT_DOUBLE_EQ(t.finish.diffuse, 0.6);
    EXPECT_DOUBLE_EQ(t.finish.backDiffuse, 0.0);
    EXPECT_DOUBLE_EQ(t.finish.brilliance, 1.0);
    EXPECT_DOUBLE_EQ(t.finish.phong, 0.0);
    EXPECT_DOUBLE_EQ(t.finish.phongSize, 40.0);
    EXPECT_DOUBLE_EQ(t.finish.specular, 0.0);
    EXPECT_DOUBLE_EQ(t.finish.roughnessExponent, 1.0 / 0.05);
    EXPECT_DOUBLE_EQ(t.finish.metallic, 0.0);
}

TEST(Parser, FinishWithOnlySomeValuesKeepsOtherDefaults)
{
    const Parsed p("sphere { 0, 1 finish { phong 1 } }\n");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    const scene::Finish& f = p.object(0).texture.finish;
    EXPECT_DOUBLE_EQ(f.phong, 1.0);
    EXPECT_DOUBLE_EQ(f.diffuse, 0.6);
    expectVecNear(f.ambient, {0.1, 0.1, 0.1});
    EXPECT_DOUBLE_EQ(f.phongSize, 40.0);
}

TEST(Parser, FinishKeywords)
{
    const Parsed p("sphere { 0, 1 finish { ambient rgb <0.1, 0.2, 0.3> emission 0.5\n"
                   "  diffuse 0.4, 0.2 brilliance 2 phong 0.5 phong_size 60 specular 0.3\n"
                   "  roughness 0.1 metallic } }\n"
                   "sphere { 0, 1 finish { metallic 0.25 diffuse 0.8 ambient 0.05 } }\n");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    const scene::Finish& f = p.object(0).texture.finish;
    expectVecNear(f.ambient, {0.1, 0.2, 0.3});
    expectVecNear(f.emission, {0.5, 0.5, 0.5});
    EXPECT_DOUBLE_EQ(f.diffuse, 0.4);
    EXPECT_DOUBLE_EQ(f.backDiffuse, 0.2);
    EXPECT_DOUBLE_EQ(f.brilliance, 2.0);
    EXPECT_DOUBLE_EQ(f.phong, 0.5);
    EXPECT_DOUBLE_EQ(f.phongSize, 60.0);
    EXPECT_DOUBLE_EQ(f.specular, 0.3);
    EXPECT_DOUBLE_EQ(f.metallic, 1.0); // the keyword alone means 1
    const scene::Finish& g = p.object(1).texture.finish;
    EXPECT_DOUBLE_EQ(g.metallic, 0.25);
    EXPECT_DOUBLE_EQ(g.diffuse, 0.8);
    EXPECT_DOUBLE_EQ(g.backDiffuse, 0.0);
    expectVecNear(g.ambient, {0.05, 0.05, 0.05});
}

TEST(Parser, RoughnessIsStoredAsItsReciprocal)
{
    for (const double r : {0.1, 0.02, 0.5, 1.0})
    {
        const Parsed p("sphere { 0, 1 finish { roughness " + std::to_string(r) + " } }\n");
        ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
        EXPECT_NEAR(p.object(0).texture.finish.roughnessExponent, 1.0 / r, 1e-9) << r;
    }
}

TEST(Parser, PigmentTransformsDoNotMoveObject)
{
    const Parsed p("sphere { 0, 1 pigment { rgb 1 scale 2 translate x } }\n");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    EXPECT_TRUE(p.object(0).transform.isIdentity());
    expectColorNear(p.object(0).texture.pigment.color, {1, 1, 1}, 0, 0);
}

// --- Colours -----------------------------------------------------------------------------------

TEST(Parser, ColourVectorKeywords)
{
    expectColorNear(pigmentOf("rgb <1, 0.5, 0.25>"), {1, 0.5, 0.25}, 0, 0);
    expectColorNear(pigmentOf("color rgb <1, 0.5, 0.25>"), {1, 0.5, 0.25}, 0, 0);
    expectColorNear(pigmentOf("colour rgbf <1, 0, 0, 0.3>"), {1, 0, 0}, 0.3, 0);
    expectColorNear(pigmentOf("rgbt <0, 1, 0, 0.4>"), {0, 1, 0}, 0, 0.4);
    expectColorNear(pigmentOf("rgbft <0, 0, 1, 0.2, 0.3>"), {0, 0, 1}, 0.2, 0.3);
    // A float after rgb is promoted to grey; after rgbf to all four values.
    expectColorNear(pigmentOf("rgb 0.5"), {0.5, 0.5, 0.5}, 0, 0);
    expectColorNear(pigmentOf("rgbf 0.5"), {0.5, 0.5, 0.5}, 0.5, 0);
    // A plain 4- or 5-vector is rgbf / rgbft.
    expectColorNear(pigmentOf("color <1, 0, 0, 0.5>"), {1, 0, 0}, 0.5, 0);
    expectColorNear(pigmentOf("color <1, 0, 0, 0.5, 0.25>"), {1, 0, 0}, 0.5, 0.25);
    expectColorNear(pigmentOf("color <0.2, 0.4, 0.6>"), {0.2, 0.4, 0.6}, 0, 0);
}

TEST(Parser, ColourComponentKeywords)
{
    expectColorNear(pigmentOf("color red 1 green 0.5 blue 0.25 filter 0.1 transmit 0.2"),
                    {1, 0.5, 0.25}, 0.1, 0.2);
    expectColorNear(pigmentOf("color gray 0.4"), {0.4, 0.4, 0.4}, 0, 0);
    expectColorNear(pigmentOf("color blue 1"), {0, 0, 1}, 0, 0);
    // After a colour expression the keywords change single channels.
    expectColorNear(pigmentOf("color rgb <1, 1, 1> green 0 filter 0.5"), {1, 0, 1}, 0.5, 0);
    expectColorNear(pigmentOf("C transmit 0.7", "#declare C = rgb <0.1, 0.2, 0.3>;"),
                    {0.1, 0.2, 0.3}, 0, 0.7);
}

TEST(Parser, ColourArithmeticAndMembers)
{
    expectColorNear(pigmentOf("rgb <1, 0.5, 0> * 0.5"), {0.5, 0.25, 0}, 0, 0);
    expectColorNear(pigmentOf("rgb <0.2, 0.2, 0.2> + rgb <0.1, 0.2, 0.3>"), {0.3, 0.4, 0.5}, 0, 0);
    const Parsed p("#declare C = rgbft <0.1, 0.5, 0.9, 0.2, 0.3>;\n"
                   "sphere { <C.red, C.green, C.blue>, C.filter + C.transmit }\n"
                   "sphere { 0, C.gray }\n");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    expectVecNear(sphereOf(p.object(0)).center, {0.1, 0.5, 0.9});
    EXPECT_NEAR(sphereOf(p.object(0)).radius, 0.5, eps);
    EXPECT_NEAR(sphereOf(p.object(1)).radius, 0.297 * 0.1 + 0.589 * 0.5 + 0.114 * 0.9, eps);
}

TEST(Parser, SrgbKeywordDecodesIntoWorkingSpace)
{
    // pov-model.md §3.1: srgb decodes sRGB into the working space of assumed_gamma G.
    const scene::Color linear =
        pigmentOf("srgb <0.5, 0.25, 1>", "#version 3.7; global_settings { assumed_gamma 1 }");
    expectColorNear(linear, {srgbDecode(0.5), srgbDecode(0.25), 1.0}, 0, 0);
    EXPECT_NEAR(linear.rgb.r, 0.214041, 1e-6);

    const scene::Color g22 =
        pigmentOf("srgb <0.5, 0.25, 1>", "#version 3.7; global_settings { assumed_gamma 2.2 }");
    expectColorNear(g22,
                    {std::pow(srgbDecode(0.5), 1 / 2.2), std::pow(srgbDecode(0.25), 1 / 2.2), 1.0},
                    0, 0, 1e-12);
}

// --- Global settings, background, camera, lights -----------------------------------------------

TEST(Parser, GlobalSettings)
{
    const Parsed p("#version 3.7;\n"
                   "global_settings { assumed_gamma 2.2 ambient_light rgb <0.5, 0.6, 0.7>\n"
                   "                  max_trace_level 10 }\n");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    ASSERT_TRUE(p.scene->globals.assumedGamma.has_value());
    EXPECT_DOUBLE_EQ(*p.scene->globals.assumedGamma, 2.2);
    EXPECT_FALSE(p.scene->globals.assumedGammaIsSrgb);
    expectVecNear(p.scene->globals.ambientLight, {0.5, 0.6, 0.7});
    EXPECT_EQ(p.scene->globals.maxTraceLevel, 10);

    const Parsed s("global_settings { assumed_gamma srgb ambient_light 0.25 }\n");
    ASSERT_TRUE(s.scene.has_value()) << s.allDiagnostics();
    EXPECT_TRUE(s.scene->globals.assumedGammaIsSrgb);
    EXPECT_TRUE(s.scene->globals.assumedGamma.has_value());
    expectVecNear(s.scene->globals.ambientLight, {0.25, 0.25, 0.25});
}

TEST(Parser, MaxTraceLevelIsClamped)
{
    const Parsed low("global_settings { max_trace_level 0 }\n");
    ASSERT_TRUE(low.scene.has_value()) << low.allDiagnostics();
    EXPECT_EQ(low.scene->globals.maxTraceLevel, 1);
    const Parsed high("global_settings { max_trace_level 1000 }\n");
    ASSERT_TRUE(high.scene.has_value()) << high.allDiagnostics();
    EXPECT_EQ(high.scene->globals.maxTraceLevel, 256);
}

TEST(Parser, Background)
{
    const Parsed p("background { color rgb <0.1, 0.2, 0.3> }\n");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    expectColorNear(p.scene->background, {0.1, 0.2, 0.3}, 0, 0);

    const Parsed later("background { rgb 1 }\nbackground { rgbt <0, 0, 1, 0.5> }\n");
    ASSERT_TRUE(later.scene.has_value()) << later.allDiagnostics();
    expectColorNear(later.scene->background, {0, 0, 1}, 0, 0.5); // the later one wins
}

TEST(Parser, CameraStatement)
{
    const Parsed p("camera {\n"
                   "  location <0, 1, -3>\n"
                   "  look_at <0, 0.5, 0>\n"
                   "  angle 60\n"
                   "  right x * 1.5\n"
                   "  up y * 1.1\n"
                   "  sky <0, 1, 0.1>\n"
                   "  direction <0, 0, 2>\n"
                   "}\n");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    ASSERT_TRUE(p.scene->camera.has_value());
    const scene::Camera& c = *p.scene->camera;
    EXPECT_EQ(c.type, scene::Camera::Type::Perspective);
    expectVecNear(c.location, {0, 1, -3});
    ASSERT_TRUE(c.lookAt.has_value());
    expectVecNear(*c.lookAt, {0, 0.5, 0});
    ASSERT_TRUE(c.angle.has_value());
    EXPECT_DOUBLE_EQ(*c.angle, 60.0);
    expectVecNear(c.right, {1.5, 0, 0});
    expectVecNear(c.up, {0, 1.1, 0});
    expectVecNear(c.sky, {0, 1, 0.1});
    expectVecNear(c.direction, {0, 0, 2});
    EXPECT_TRUE(c.rightGiven);
    EXPECT_TRUE(c.upGiven);
    EXPECT_EQ(c.loc.line, 1u);
    EXPECT_EQ(c.loc.column, 1u);

    // Resolved, the angle sets |D| from |right|.
    const scene::CameraRays rays = scene::resolveCamera(c);
    EXPECT_NEAR(glm::length(rays.direction), 1.5 / (2.0 * std::tan(glm::radians(30.0))), 1e-12);
}

TEST(Parser, CameraDefaultsWhenEmpty)
{
    const Parsed p("camera { }\n");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    ASSERT_TRUE(p.scene->camera.has_value());
    const scene::Camera& c = *p.scene->camera;
    expectVecNear(c.location, {0, 0, 0});
    expectVecNear(c.direction, {0, 0, 1});
    expectVecNear(c.right, {1.33, 0, 0});
    expectVecNear(c.up, {0, 1, 0});
    EXPECT_FALSE(c.lookAt.has_value());
    EXPECT_FALSE(c.angle.has_value());
    EXPECT_FALSE(c.rightGiven);
    EXPECT_FALSE(c.upGiven);
}

TEST(Parser, CameraItemOrderDoesNotMatter)
{
    const Parsed a("camera { location <1, 2, -5> look_at <0, 0, 0> angle 50 }\n");
    const Parsed b("camera { angle 50 look_at <0, 0, 0> location <1, 2, -5> }\n");
    ASSERT_TRUE(a.scene.has_value()) << a.allDiagnostics();
    ASSERT_TRUE(b.scene.has_value()) << b.allDiagnostics();
    const scene::CameraRays ra = scene::resolveCamera(*a.scene->camera);
    const scene::CameraRays rb = scene::resolveCamera(*b.scene->camera);
    expectVecNear(ra.location, rb.location);
    expectVecNear(ra.direction, rb.direction);
    expectVecNear(ra.right, rb.right);
    expectVecNear(ra.up, rb.up);
    expectVecNear(glm::normalize(ra.direction), glm::normalize(glm::dvec3(-1, -2, 5)));
}

TEST(Parser, OrthographicCameraAndTransforms)
{
    const Parsed p("camera { orthographic location <0, 0, -5> look_at 0 translate y }\n");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    const scene::Camera& c = *p.scene->camera;
    EXPECT_EQ(c.type, scene::Camera::Type::Orthographic);
    const scene::CameraRays rays = scene::resolveCamera(c);
    expectVecNear(rays.location, {0, 1, -5});
    EXPECT_NEAR(glm::length(rays.right), 6.65, 1e-12);
    EXPECT_NEAR(glm::length(rays.up), 5.0, 1e-12);
}

TEST(Parser, WideProjectionsKeepTheirAngles)
{
    // Only perspective and orthographic turn angle into the direction's length; the others read
    // it as written, up to 360 (tests/sdl/CameraRayTest.cpp checks their rays against povray).
    const Parsed p("camera { fisheye location <0, 0, -5> look_at 0 angle 270 }\n");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    EXPECT_EQ(p.scene->camera->type, scene::Camera::Type::Fisheye);
    const scene::CameraRays fisheye = scene::resolveCamera(*p.scene->camera);
    EXPECT_DOUBLE_EQ(fisheye.angle, 270.0);
    EXPECT_NEAR(glm::length(fisheye.direction), 1.0, 1e-12);

    const Parsed q("camera { spherical angle 300 }\n");
    ASSERT_TRUE(q.scene.has_value()) << q.allDiagnostics();
    EXPECT_EQ(q.scene->camera->type, scene::Camera::Type::Spherical);
    const scene::CameraRays spherical = scene::resolveCamera(*q.scene->camera);
    EXPECT_DOUBLE_EQ(spherical.angle, 300.0);
    EXPECT_DOUBLE_EQ(spherical.verticalAngle, 150.0); // half the horizontal one by default
    const Parsed r("camera { cylinder 3 }\n");
    EXPECT_EQ(r.scene->camera->type, scene::Camera::Type::Cylinder3);
    EXPECT_DOUBLE_EQ(scene::resolveCamera(*r.scene->camera).angle, 90.0);
}

TEST(Parser, WrongProjectionsAreErrors)
{
    expectErrorAt(Parsed("camera { cylinder 5 }\n"), "1:19", "cylinder camera type");
    expectErrorAt(Parsed("camera { cylinder 0 }\n"), "1:19", "cylinder camera type");
    // A plane image cannot be 180 degrees wide; a fisheye can.
    expectErrorAt(Parsed("camera { angle 200 }\n"), "1:10", "less than 180");
    EXPECT_TRUE(Parsed("camera { fisheye angle 200 }\n").scene.has_value());
}

TEST(Parser, SkyParallelToDirectionWarns)
{
    const Parsed p("camera { location 0 look_at <0, 5, 0> }\n");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    ASSERT_EQ(p.sink.diagnostics().size(), 1u);
    EXPECT_EQ(p.sink.diagnostics()[0].severity, scene::Severity::Warning);
    EXPECT_TRUE(startsWith(p.allDiagnostics(), "scene.pov:1:1: warning:")) << p.allDiagnostics();
}

TEST(Parser, LightSource)
{
    const Parsed p("light_source {\n"
                   "  <1, 2, 3> color rgb <1, 0.5, 0.25>\n"
                   "  fade_distance 4 fade_power 2\n"
                   "  parallel point_at <0, 1, 0>\n"
                   "  shadowless\n"
                   "}\n"
                   "light_source { <0, 10, 0>, 2 translate <1, 0, 0> }\n");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    ASSERT_EQ(p.scene->lights.size(), 2u);
    const scene::LightSource& a = p.scene->lights[0];
    EXPECT_EQ(a.type, scene::LightSource::Type::Point);
    expectVecNear(a.position, {1, 2, 3});
    expectVecNear(a.color, {1, 0.5, 0.25});
    EXPECT_DOUBLE_EQ(a.fadeDistance, 4.0);
    EXPECT_DOUBLE_EQ(a.fadePower, 2.0);
    EXPECT_TRUE(a.parallel);
    expectVecNear(a.pointAt, {0, 1, 0});
    EXPECT_TRUE(a.shadowless);
    EXPECT_EQ(a.loc.line, 1u);

    const scene::LightSource& b = p.scene->lights[1];
    expectVecNear(b.position, {1, 10, 0}); // the transform moves the light
    expectVecNear(b.pointAt, {1, 0, 1});   // and its point_at
    expectVecNear(b.color, {2, 2, 2});
    EXPECT_FALSE(b.parallel);
    EXPECT_FALSE(b.shadowless);
    EXPECT_DOUBLE_EQ(b.fadeDistance, 0.0);
    EXPECT_DOUBLE_EQ(b.fadePower, 0.0);
}

TEST(Parser, LightWithoutColourIsBlack)
{
    const Parsed p("light_source { <0, 1, 0> }\n");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    ASSERT_EQ(p.scene->lights.size(), 1u);
    expectVecNear(p.scene->lights[0].color, {0, 0, 0});
}

// --- Objects -----------------------------------------------------------------------------------

TEST(Parser, SphereBoxAndPlane)
{
    const Parsed p("sphere { <1, 2, 3>, 0.5 }\n"
                   "box { <-1, -2, -3>, <4, 5, 6> }\n"
                   "plane { y, -1 }\n"
                   "sphere { <0, 0, 0> 2 }\n"); // the comma is optional
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    ASSERT_EQ(p.scene->objects.size(), 4u);
    expectVecNear(sphereOf(p.object(0)).center, {1, 2, 3});
    EXPECT_DOUBLE_EQ(sphereOf(p.object(0)).radius, 0.5);
    const auto& box = std::get<scene::Box>(p.object(1).shape);
    expectVecNear(box.corner1, {-1, -2, -3});
    expectVecNear(box.corner2, {4, 5, 6});
    const auto& plane = std::get<scene::Plane>(p.object(2).shape);
    expectVecNear(plane.normal, {0, 1, 0});
    EXPECT_DOUBLE_EQ(plane.distance, -1.0);
    EXPECT_DOUBLE_EQ(sphereOf(p.object(3)).radius, 2.0);
    EXPECT_EQ(p.object(1).loc.line, 2u);
    EXPECT_EQ(p.object(1).loc.column, 1u);
}

TEST(Parser, PlaneNormalIsNormalisedAndDistanceKept)
{
    // The distance is measured along the unit normal: povray renders plane { <0, 2, 0>, 3 }
    // as plane { y, 3 } (checked with POV-Ray 3.7.0.10; an earlier reading divided by |n|).
    const Parsed p("plane { <0, 2, 0>, 3 }\nplane { <3, 4, 0>, 10 }\n");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    const auto& a = std::get<scene::Plane>(p.object(0).shape);
    expectVecNear(a.normal, {0, 1, 0});
    EXPECT_DOUBLE_EQ(a.distance, 3.0);
    const auto& b = std::get<scene::Plane>(p.object(1).shape);
    expectVecNear(b.normal, {0.6, 0.8, 0});
    EXPECT_DOUBLE_EQ(b.distance, 10.0);
}

TEST(Parser, ZeroPlaneNormalIsAnError)
{
    expectErrorAt(Parsed("plane { 0, 1 }\n"), "1:9", "zero vector");
}

TEST(Parser, ObjectTransformsApplyInOrder)
{
    const Parsed p("sphere { 0, 1 scale 2 translate y }\n"
                   "sphere { 0, 1 translate y scale 2 }\n"
                   "sphere { 0, 1 rotate <90, 90, 0> }\n"
                   "sphere { 0, 1 matrix <1, 1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0> }\n"
                   "sphere { 0, 1 scale <0, 2, 3> }\n");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    ASSERT_EQ(p.scene->objects.size(), 5u);
    expectVecNear(p.object(0).transform.point({1, 0, 0}), {2, 1, 0});
    expectVecNear(p.object(1).transform.point({1, 0, 0}), {2, 2, 0});
    expectVecNear(p.object(2).transform.point({0, 2, 0}), {2, 0, 0});
    expectVecNear(p.object(3).transform.point({1, 0, 0}), {1, 1, 0});
    expectVecNear(p.object(4).transform.point({1, 1, 1}), {1, 2, 3});
    // Scale by 0 warns.
    bool warned = false;
    for (const scene::Diagnostic& d : p.sink.diagnostics())
    {
        warned = warned || (d.severity == scene::Severity::Warning && d.loc.line == 5);
    }
    EXPECT_TRUE(warned) << p.allDiagnostics();
}

TEST(Parser, SingularMatrixIsAnError)
{
    expectErrorAt(Parsed("sphere { 0, 1\n  matrix <1,2,3, 2,4,6, 0,0,1, 0,0,0> }\n"), "2:3",
                  "singular");
}

TEST(Parser, ObjectFlags)
{
    const Parsed p("sphere { 0, 1 no_shadow double_illuminate hollow }\n"
                   "sphere { 0, 1 double_illuminate off hollow on }\n"
                   "sphere { 0, 1 }\n");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    EXPECT_TRUE(p.object(0).noShadow);
    EXPECT_TRUE(p.object(0).doubleIlluminate);
    EXPECT_FALSE(p.object(1).noShadow);
    EXPECT_FALSE(p.object(1).doubleIlluminate);
    EXPECT_FALSE(p.object(2).noShadow);
    EXPECT_FALSE(p.object(2).doubleIlluminate);
}

TEST(Parser, TextureAfterTransformIsNotMovedButKeepsOrder)
{
    const Parsed p("sphere { 0, 1 translate x pigment { rgb <1, 0, 0> } scale 3 }\n");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    expectVecNear(p.object(0).transform.point({0, 0, 0}), {3, 0, 0});
    expectColorNear(p.object(0).texture.pigment.color, {1, 0, 0}, 0, 0);
}

// --- Expressions -------------------------------------------------------------------------------

TEST(Parser, ArithmeticPrecedence)
{
    EXPECT_DOUBLE_EQ(floatOf("1 + 2 * 3"), 7.0);
    EXPECT_DOUBLE_EQ(floatOf("(1 + 2) * 3"), 9.0);
    EXPECT_DOUBLE_EQ(floatOf("1 + 2 * 3 - 4 / 2"), 5.0);
    EXPECT_DOUBLE_EQ(floatOf("2 - 3 - 4"), -5.0); // left associative
    EXPECT_DOUBLE_EQ(floatOf("16 / 4 / 2"), 2.0);
    EXPECT_DOUBLE_EQ(floatOf("-2 * -3"), 6.0);
    EXPECT_DOUBLE_EQ(floatOf("- (1 + 2)"), -3.0);
    EXPECT_DOUBLE_EQ(floatOf("+4"), 4.0);
    EXPECT_DOUBLE_EQ(floatOf("2 * <1, 2, 3>.y + 1"), 5.0);
    EXPECT_DOUBLE_EQ(floatOf("-<1, 2, 3>.z"), -3.0);
}

TEST(Parser, LogicalAndComparisonPrecedence)
{
    EXPECT_DOUBLE_EQ(floatOf("1 + 2 < 4"), 1.0); // additive binds tighter than '<'
    EXPECT_DOUBLE_EQ(floatOf("1 + 2 > 4"), 0.0);
    EXPECT_DOUBLE_EQ(floatOf("2 <= 2"), 1.0);
    EXPECT_DOUBLE_EQ(floatOf("3 >= 4"), 0.0);
    EXPECT_DOUBLE_EQ(floatOf("1 = 1"), 1.0);
    EXPECT_DOUBLE_EQ(floatOf("1 != 1"), 0.0);
    EXPECT_DOUBLE_EQ(floatOf("1 | 0 & 0"), 1.0); // '&' binds tighter than '|'
    EXPECT_DOUBLE_EQ(floatOf("(1 | 0) & 0"), 0.0);
    EXPECT_DOUBLE_EQ(floatOf("1 < 2 & 3 < 2"), 0.0);
    EXPECT_DOUBLE_EQ(floatOf("!0"), 1.0);
    EXPECT_DOUBLE_EQ(floatOf("!(2 > 1)"), 0.0);
    EXPECT_DOUBLE_EQ(floatOf("0 ? 1 : 2"), 2.0);
    EXPECT_DOUBLE_EQ(floatOf("1 ? 2 : 3"), 2.0);
    EXPECT_DOUBLE_EQ(floatOf("0 ? 1 : 0 ? 2 : 3"), 3.0); // right associative
    EXPECT_DOUBLE_EQ(floatOf("1 + 1 ? 10 : 20"), 10.0);
    EXPECT_DOUBLE_EQ(floatOf("true + yes + on - false - no - off"), 3.0);
}

TEST(Parser, ComparisonInsideVectorNeedsParentheses)
{
    expectVecNear(vectorOf("<(2 > 1), 0, 3>"), {1, 0, 3});
}

TEST(Parser, VectorsAndPromotion)
{
    expectVecNear(vectorOf("<1, 2, 3>"), {1, 2, 3});
    expectVecNear(vectorOf("2"), {2, 2, 2});             // float → vector
    expectVecNear(vectorOf("<1, 2, 3> + 1"), {2, 3, 4}); // float promoted in arithmetic
    expectVecNear(vectorOf("2 * <1, 2, 3>"), {2, 4, 6});
    expectVecNear(vectorOf("<2, 4, 6> / 2"), {1, 2, 3});
    expectVecNear(vectorOf("<1, 2, 3> * <2, 3, 4>"), {2, 6, 12}); // componentwise
    expectVecNear(vectorOf("x + y * 2 - z"), {1, 2, -1});
    expectVecNear(vectorOf("-x"), {-1, 0, 0});
    expectVecNear(vectorOf("<1, 2>"), {1, 2, 0}); // a 2-vector gets z = 0
    expectVecNear(vectorOf("<1 + 1, 2 * 3, -(4)>"), {2, 6, -4});

    const Parsed p("sphere { 0, 1 translate 2 }\nsphere { 0, 1 scale 3 }\n");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    expectVecNear(p.object(0).transform.point({0, 0, 0}), {2, 2, 2});
    expectVecNear(p.object(1).transform.point({1, 1, 1}), {3, 3, 3});
}

TEST(Parser, VectorMembers)
{
    const Parsed p("#declare V = <1, 2, 3>;\nsphere { <V.z, V.y, V.x>, V.x + V.y + V.z }\n");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    expectVecNear(sphereOf(p.object(0)).center, {3, 2, 1});
    EXPECT_DOUBLE_EQ(sphereOf(p.object(0)).radius, 6.0);
}

TEST(Parser, BuiltInFunctions)
{
    EXPECT_DOUBLE_EQ(floatOf("vlength(<3, 4, 0>)"), 5.0);
    EXPECT_DOUBLE_EQ(floatOf("min(3, 1, 2)"), 1.0);
    EXPECT_DOUBLE_EQ(floatOf("max(1, 5)"), 5.0);
    EXPECT_DOUBLE_EQ(floatOf("max(1, 5, 9, 2)"), 9.0);
    EXPECT_DOUBLE_EQ(floatOf("pow(2, 10)"), 1024.0);
    EXPECT_DOUBLE_EQ(floatOf("sqrt(16)"), 4.0);
    EXPECT_DOUBLE_EQ(floatOf("abs(-2.5)"), 2.5);
    EXPECT_NEAR(floatOf("sin(pi / 2)"), 1.0, eps);
    EXPECT_NEAR(floatOf("cos(pi)"), -1.0, eps);
    EXPECT_NEAR(floatOf("tan(pi / 4)"), 1.0, eps);
    EXPECT_NEAR(floatOf("radians(180)"), std::acos(-1.0), eps);
    EXPECT_NEAR(floatOf("degrees(pi / 2)"), 90.0, eps);
    EXPECT_DOUBLE_EQ(floatOf("vdot(<1, 2, 3>, <4, 5, 6>)"), 32.0);
    expectVecNear(vectorOf("vcross(x, y)"), {0, 0, 1});
    expectVecNear(vectorOf("vnormalize(<0, 3, 4>)"), {0, 0.6, 0.8});
    EXPECT_DOUBLE_EQ(floatOf("2 * pow(3, 2) + 1"), 19.0);
}

TEST(Parser, FunctionArgumentErrors)
{
    expectErrorAt(Parsed("#declare A = pow(2);\n"), "1:14", "pow");
    expectErrorAt(Parsed("#declare A = sqrt(-1);\n"), "1:19", "negative");
}

TEST(Parser, ImageSizeAndClockComeFromOptions)
{
    sdl::ParseOptions options;
    options.imageWidth = 640;
    options.imageHeight = 480;
    options.clock = 0.25;
    EXPECT_DOUBLE_EQ(floatOf("image_width", options), 640.0);
    EXPECT_DOUBLE_EQ(floatOf("image_height", options), 480.0);
    EXPECT_DOUBLE_EQ(floatOf("image_width / image_height", options), 640.0 / 480.0);
    EXPECT_DOUBLE_EQ(floatOf("clock", options), 0.25);
    EXPECT_DOUBLE_EQ(floatOf("image_width"), 320.0); // the ParseOptions default

    const Parsed p("camera { right x * image_width / image_height }\n", options);
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    expectVecNear(p.scene->camera->right, {640.0 / 480.0, 0, 0});
}

TEST(Parser, DirectivesRunInsideStatements)
{
    const Parsed p("sphere { 0,\n#declare R = 4;\n R }\n");
    ASSERT_TRUE(p.scene.has_value()) << p.allDiagnostics();
    EXPECT_DOUBLE_EQ(sphereOf(p.object(0)).radius, 4.0);
}

// --- Errors: the first error, with its place -----------------------------------------------------

TEST(Parser, UndeclaredIdentifierIsAnError)
{
    const Parsed p("sphere {\n  <0, 0, 0>, Radius\n}\n");
    expectErrorAt(p, "2:14", "Radius");
}

TEST(Parser, MissingCloseBraceNamesTheOpening)
{
    // Objects name their keyword, blocks their '{'.
    expectErrorAt(Parsed("\n  sphere { 0, 1\n  pigment { rgb 1 }\n"), "2:3", "'}'");
    expectErrorAt(Parsed("camera {\n  location <0, 0, -5>\n"), "1:8", "'}'");
    expectErrorAt(Parsed("sphere { 0, 1\n pigment { rgb 1\n"), "2:10", "'}'");
    expectErrorAt(Parsed("sphere { 0, 1 finish {\n phong 1"), "1:22", "'}'");
    expectErrorAt(Parsed("light_source { 0, 1\n"), "1:14", "'}'");
    expectErrorAt(Parsed("global_settings {"), "1:17", "'}'");
}

TEST(Parser, DivisionByZeroIsAnError)
{
    expectErrorAt(Parsed("#declare A = 1;\n#declare B = A / (A - 1);\n"), "2:16",
                  "division by zero");
    expectErrorAt(Parsed("sphere { <1, 2, 3> / <1, 0, 1>, 1 }\n"), "1:20", "division by zero");
}

TEST(Parser, FilesOutsideTheSceneFolderCannotBeRead)
{
    expectErrorAt(Parsed("sphere { 0, 1 }\n#fopen F \"/etc/passwd\" read\n"), "2:10",
                  "cannot open");
}

TEST(Parser, UnknownDirectiveNameIsAnError)
{
    expectErrorAt(Parsed("#frobnicate\n"), "1:1", "directive");
}

TEST(Parser, BadCharacterIsAnError)
{
    const Parsed p("sphere { 0, 1 }\n  @\n");
    expectErrorAt(p, "2:3", "@");
}

TEST(Parser, BadCharacterInsideStatementIsAnError)
{
    const Parsed p("sphere { 0, 1 $ }\n");
    expectErrorAt(p, "1:15", "$");
}

TEST(Parser, VectorUsedAsFloatIsAnError)
{
    expectErrorAt(Parsed("sphere { 0, <1, 2, 3> }\n"), "1:13", "vector");
    expectErrorAt(Parsed("#declare V = <1, 2, 3>;\nsphere { 0, V }\n"), "2:13", "vector");
    expectErrorAt(Parsed("camera { angle <1, 2, 3> }\n"), "1:16", "vector");
}

TEST(Parser, WrongKindsAreErrors)
{
    // A pigment is no number; a string is no vector.
    expectErrorAt(Parsed("#declare P = pigment { rgb 1 }\nsphere { 0, 1 + P }\n"), "2:17",
                  "pigment");
    expectErrorAt(Parsed("sphere { \"centre\", 1 }\n"), "1:10", "string");
}

TEST(Parser, UnexpectedTokenInStatementIsAnError)
{
    expectErrorAt(Parsed("sphere { 0, 1 }\nbogus\n"), "2:1");
    expectErrorAt(Parsed("sphere { 0, 1 sky y }\n"), "1:15", "sky");
    expectErrorAt(Parsed("camera { radius 2 }\n"), "1:10");
}

TEST(Parser, VectorLiteralErrors)
{
    expectErrorAt(Parsed("sphere { <1>, 1 }\n"), "1:10", "2 components");
    expectErrorAt(Parsed("sphere { <1, 2, 3, 4, 5, 6>, 1 }\n"), "1:26", "5 components");
    expectErrorAt(Parsed("sphere { <1, 2, 3, 1 }\n"), "1:22", "'>'");
}

TEST(Parser, CameraAngleMustBeBelow180)
{
    expectErrorAt(Parsed("camera { angle 180 }\n"), "1:10", "angle");
    expectErrorAt(Parsed("camera { angle 0 }\n"), "1:10", "angle");
}

TEST(Parser, ErrorStopsTheParseWithoutItems)
{
    // A failed parse hands back nothing, even the objects before the error.
    const Parsed p("sphere { 0, 1 }\nsphere { 0, Missing }\n");
    EXPECT_FALSE(p.scene.has_value());
    EXPECT_EQ(p.sink.errorCount(), 1u);
}

// --- Garbage: never a crash ----------------------------------------------------------------------

namespace
{

/// Parses `text`; a failure must come with an error that names a place in the file.
void expectCleanOutcome(const std::string& text)
{
    const Parsed p(text);
    if (!p.scene)
    {
        ASSERT_TRUE(p.sink.hasErrors()) << "failed without an error: " << text;
        const scene::Diagnostic* d = p.sink.firstError();
        EXPECT_TRUE(d->loc.valid()) << text;
        EXPECT_TRUE(startsWith(scene::formatDiagnostic(p.sources, *d), "scene.pov:"))
            << scene::formatDiagnostic(p.sources, *d);
    }
    else
    {
        EXPECT_FALSE(p.sink.hasErrors()) << "succeeded with an error: " << text;
    }
}

} // namespace

TEST(Parser, GarbageInputsFailCleanly)
{
    const Parsed empty("");
    EXPECT_TRUE(empty.scene.has_value());

    expectErrorAt(Parsed("#"), "1:1");
    expectErrorAt(Parsed("sphere {"), "1:9", "end of file");

    const char* garbage[] = {
        "#",
        "##",
        "# declare",
        "#declare",
        "#declare A",
        "#declare A =",
        "#declare A = ;",
        "#undef",
        "#undef 3",
        "#version",
        "#version ;",
        "#version 0.5;",
        "sphere",
        "sphere {",
        "sphere { 0,",
        "}",
        "}}}}",
        "{",
        "<<<<",
        ">>>>",
        "((((",
        "))))",
        "camera { look_at }",
        "box { 1 }",
        "plane { }",
        "light_source { }",
        "background { }",
        "global_settings { assumed_gamma }",
        "pigment { rgb 1 }",
        "sphere { 0, 1 pigment { } }",
        "sphere { 0, 1 finish { rgb 1 } }",
        "sphere { 0, 1 texture { sphere } }",
        "sphere { 0, 1 matrix <1,2,3> }",
        "sphere { 0, 1 rotate }",
        "\"unterminated",
        "/* unterminated",
        "1 2 3",
        "sphere { 0, vlength(1) }",
        "sphere { 0, min() }",
        "sphere { 0, 1 ? }",
        "sphere { 0, (1 ? 2) }",
        "sphere { 0, x. }",
        "sphere { 0, x.q }",
        "sphere { 0, u.z }",
        "sphere { 0, 1e999 }",
        "sphere { 0, -1e999 * 0 }",
        "#declare A = A;",
        "#declare A = #declare B = 1;",
        "sphere { 0, rgb }",
        "sphere { 0, rgbft <1,2> }",
        "\x01\x02\x03",
        "\xff\xfe",
    };
    for (const char* text : garbage)
    {
        SCOPED_TRACE(text);
        expectCleanOutcome(text);
    }
    expectCleanOutcome(std::string("sphere {\0 0, 1 }", 16));
}

TEST(Parser, EveryPrefixOfASceneFailsCleanly)
{
    const std::string scene = "#version 3.7;\n"
                              "global_settings { assumed_gamma 1.0 }\n"
                              "#declare F = finish { phong 0.5 roughness 0.1 }\n"
                              "camera { location <0, 1, -5> look_at 0 angle 60 }\n"
                              "light_source { <10, 10, -10> color rgb 1 fade_distance 5 }\n"
                              "sphere { <0, 1, 0>, 1 /* c */ pigment { rgbf <1, 0, 0, 0.2> }\n"
                              "  finish { F } scale <1, 2, 1> rotate y * 30 }\n"
                              "plane { y, 0 texture { pigment { color red 1 } } }\n";
    ASSERT_TRUE(Parsed(scene).scene.has_value()) << Parsed(scene).allDiagnostics();
    for (std::size_t n = 0; n < scene.size(); ++n)
    {
        SCOPED_TRACE("prefix of " + std::to_string(n) + " characters");
        expectCleanOutcome(scene.substr(0, n));
    }
}

namespace
{

/// Deep input must either parse to `expected` or fail with a located error, never overflow.
void expectValueOrError(const std::string& expression, double expected)
{
    const Parsed p("#declare A = " + expression + ";\nsphere { 0, A }\n");
    if (p.scene)
    {
        EXPECT_DOUBLE_EQ(sphereOf(p.object(0)).radius, expected);
    }
    else
    {
        EXPECT_TRUE(startsWith(p.firstErrorText(), "scene.pov:1:")) << p.firstErrorText();
    }
}

} // namespace

TEST(Parser, NestedParenthesesEvaluate)
{
    // Real scenes nest a few levels; a hundred must still work.
    EXPECT_DOUBLE_EQ(floatOf(std::string(100, '(') + "2" + std::string(100, ')') + " * 3"), 6.0);
    EXPECT_DOUBLE_EQ(floatOf(std::string(100, '-') + "2"), 2.0);
}

TEST(Parser, DeeplyNestedParenthesesDoNotCrash)
{
    const int depth = 5000;
    expectValueOrError(std::string(depth, '(') + "1" + std::string(depth, ')'), 1.0);
}

TEST(Parser, DeeplyNestedUnaryOperatorsDoNotCrash)
{
    // An even number of '-' or '!' before 1 gives 1 again.
    for (const char op : {'-', '!', '+'})
    {
        expectValueOrError(std::string(100000, op) + "1", 1.0);
    }
}

TEST(Parser, DeeplyNestedVectorsCallsAndTernariesDoNotCrash)
{
    std::string vectors = "1";
    std::string calls = "1";
    std::string colours;
    std::string ternaries;
    std::string elses;
    for (int i = 0; i < 20000; ++i)
    {
        if (i < 3000)
        {
            vectors = "<" + vectors + ", 0>.x";
            calls = "abs(" + calls + ")";
        }
        colours += "rgb ";
        ternaries += "1 ? ";
        elses += " : 0";
    }
    expectValueOrError(vectors, 1.0);
    expectValueOrError(calls, 1.0);
    expectValueOrError("(" + colours + "1).red", 1.0);
    expectValueOrError(ternaries + "1" + elses, 1.0);
    expectValueOrError(std::string(20000, '0') + "1", 1.0); // one long number, no nesting
}

TEST(Parser, LaterFinishAndPigmentBlocksEditTheObjectsOwn)
{
    // POV-Ray: a second finish {} on an object changes the finish it has, it does not restart
    // from the default, so the phong survives.
    scene::SourceManager sources;
    scene::CollectingSink sink;
    const auto s = sdl::parseSceneText(
        "edit.pov",
        "sphere { 0, 1 finish { phong 1 } finish { ambient 0.2 } pigment { rgbf <1,0,0,0.5> } "
        "pigment { rotate y*10 } }",
        sdl::ParseOptions{}, sources, sink);
    ASSERT_TRUE(s.has_value());
    const scene::Texture& t = s->objects.at(0).texture;
    EXPECT_DOUBLE_EQ(t.finish.phong, 1.0);
    EXPECT_DOUBLE_EQ(t.finish.ambient.r, 0.2);
    EXPECT_DOUBLE_EQ(t.pigment.color.rgb.r, 1.0);
    EXPECT_DOUBLE_EQ(t.pigment.color.filter, 0.5);
}
