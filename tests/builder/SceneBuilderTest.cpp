// SPDX-License-Identifier: MIT
#include "builder/SceneBuilder.h"
#include "sdl/Parse.h"

#include <osgPovMaterial/ProgramStats>

#include <osg/Geode>
#include <osg/NodeVisitor>
#include <osg/MatrixTransform>
#include <osg/Program>
#include <osgShadow/ShadowedScene>
#include <osgShadowExt/ShadowAtlas>

#include <gtest/gtest.h>

#include <algorithm>

using namespace osgPov;

namespace
{

struct Built
{
    scene::CollectingSink diagnostics;
    builder::BuildResult result;
};

std::unique_ptr<Built> buildText(const std::string& text, const builder::BuildOptions& options = {})
{
    auto built = std::make_unique<Built>();
    scene::SourceManager sources;
    std::optional<scene::Scene> s =
        sdl::parseSceneText("test.pov", text, sdl::ParseOptions{}, sources, built->diagnostics);
    EXPECT_TRUE(s.has_value());
    if (!s)
    {
        return built;
    }
    builder::SceneBuilder builder(options, built->diagnostics);
    built->result = builder.build(*s);
    return built;
}

const osg::Geometry* geometryOf(osg::Node* node)
{
    if (auto* t = dynamic_cast<osg::MatrixTransform*>(node))
    {
        node = t->getChild(0);
    }
    auto* geode = dynamic_cast<osg::Geode*>(node);
    return geode ? geode->getDrawable(0)->asGeometry() : nullptr;
}

std::string defineValue(const osg::StateSet* ss, const std::string& name)
{
    const auto& defines = ss->getDefineList();
    const auto it = defines.find(name);
    return it == defines.end() ? "<unset>" : it->second.first;
}

} // namespace

TEST(SceneBuilder, RootCarriesProgramLightsAndSceneDefines)
{
    auto b = buildText("#version 3.7; light_source { <1,2,3> color rgb <1,0.5,0.25> }\n"
                       "sphere { 0, 1 pigment { rgb 1 } }");
    osg::StateSet* ss = b->result.root->getStateSet();
    ASSERT_NE(ss, nullptr);
    EXPECT_NE(ss->getAttribute(osg::StateAttribute::PROGRAM), nullptr);
    EXPECT_EQ(defineValue(ss, "POV_LIGHT_COUNT"), "1");
    EXPECT_EQ(defineValue(ss, "POV_GAMMA"), "");
    EXPECT_EQ(defineValue(ss, "POV_LEGACY_TRANSPARENCY"), "<unset>");
    osg::Uniform* position = ss->getUniform("povLightPosition");
    ASSERT_NE(position, nullptr);
    osg::Vec3 p;
    position->getElement(0, p);
    EXPECT_EQ(p, osg::Vec3(1, 2, 3));
    EXPECT_EQ(b->result.lights, 1u);
}

TEST(SceneBuilder, LegacySceneWithoutGammaGetsNoEncoding)
{
    auto b = buildText("sphere { 0, 1 pigment { rgb 1 } }"); // no #version: 3.62 rules
    osg::StateSet* ss = b->result.root->getStateSet();
    EXPECT_EQ(defineValue(ss, "POV_GAMMA"), "<unset>");
    EXPECT_EQ(defineValue(ss, "POV_LEGACY_TRANSPARENCY"), "");
    EXPECT_EQ(defineValue(ss, "POV_LIGHT_COUNT"), "<unset>");
}

TEST(SceneBuilder, ClearColourIsTheEncodedBackground)
{
    auto b = buildText("#version 3.7; background { rgb <0.5, 0, 1> }");
    const osg::Vec4 c = b->result.root->getClearColor();
    EXPECT_NEAR(c.r(), 188.0 / 255.0, 1e-6); // sRGB(0.5) = 0.7354 → 188
    EXPECT_NEAR(c.g(), 0.0, 1e-6);
    EXPECT_NEAR(c.b(), 1.0, 1e-6);
}

TEST(SceneBuilder, BackgroundTransmitDarkensIn37Only)
{
    auto v37 = buildText("#version 3.7; global_settings { assumed_gamma 1 } "
                         "background { rgbt <1,1,1,0.5> }");
    EXPECT_NEAR(v37->result.root->getClearColor().r(), 188.0 / 255.0, 1e-6);
    auto v36 = buildText("#version 3.6; background { rgbt <1,1,1,0.5> }");
    EXPECT_NEAR(v36->result.root->getClearColor().r(), 1.0, 1e-6);
}

TEST(SceneBuilder, EqualMaterialsShareOneStateSet)
{
    auto b = buildText("#version 3.7; light_source { <0,5,-5> rgb 1 }\n"
                       "sphere { 0, 1 pigment { rgb <1,0,0> } finish { phong 1 } }\n"
                       "sphere { x*3, 1 pigment { rgb <1,0,0> } finish { phong 1 } }\n"
                       "box { -1, 1 pigment { rgb <0,1,0> } finish { phong 1 } }\n"
                       "box { -1, 1 pigment { rgb <0,1,0> } }");
    ASSERT_EQ(b->result.objects->getNumChildren(), 4u);
    const osg::StateSet* s0 = geometryOf(b->result.objects->getChild(0))->getStateSet();
    const osg::StateSet* s1 = geometryOf(b->result.objects->getChild(1))->getStateSet();
    const osg::StateSet* s2 = geometryOf(b->result.objects->getChild(2))->getStateSet();
    const osg::StateSet* s3 = geometryOf(b->result.objects->getChild(3))->getStateSet();
    EXPECT_EQ(s0, s1);
    EXPECT_NE(s0, s2);
    EXPECT_EQ(defineValue(s2, "POV_PHONG"), "");
    EXPECT_EQ(defineValue(s3, "POV_PHONG"), "<unset>");
    EXPECT_EQ(defineValue(s3, "POV_DIFFUSE"), "");
    // Two keys (diffuse+phong, diffuse), and the spheres' boxes cast rays → three program
    // variants, whatever the colours.
    EXPECT_EQ(osgPovMaterial::countProgramVariants(*b->result.root), 3u);
}

TEST(SceneBuilder, WithoutLightsOnlyAmbientCodeIsCompiled)
{
    auto b = buildText("#version 3.7; sphere { 0, 1 finish { phong 1 specular 1 } }");
    const osg::StateSet* ss = geometryOf(b->result.objects->getChild(0))->getStateSet();
    EXPECT_TRUE(ss->getDefineList().empty());
}

TEST(SceneBuilder, ObjectTransformBecomesMatrixTransform)
{
    auto b = buildText("sphere { 0, 1 scale 2 translate <1,2,3> }");
    auto* t = dynamic_cast<osg::MatrixTransform*>(b->result.objects->getChild(0));
    ASSERT_NE(t, nullptr);
    const osg::Vec3d p = osg::Vec3d(1, 0, 0) * t->getMatrix(); // OSG row vectors, as POV-Ray
    EXPECT_NEAR(p.x(), 3.0, 1e-12);
    EXPECT_NEAR(p.y(), 2.0, 1e-12);
    EXPECT_NEAR(p.z(), 3.0, 1e-12);
}

TEST(SceneBuilder, PlaneReachesInfinityAndIsNeverCulled)
{
    auto b = buildText("plane { y, -1 }");
    osg::Node* node = b->result.objects->getChild(0);
    const osg::Geometry* g = geometryOf(node);
    ASSERT_NE(g, nullptr);
    // Vec3 positions (OSG's intersectors read only those), w apart: 1 centre, 0 directions.
    const auto* vertices = dynamic_cast<const osg::Vec3Array*>(g->getVertexArray());
    const auto* w =
        dynamic_cast<const osg::FloatArray*>(g->getVertexAttribArray(builder::vertexWAttribute));
    ASSERT_NE(vertices, nullptr);
    ASSERT_NE(w, nullptr);
    ASSERT_EQ(vertices->size(), w->size());
    int atInfinity = 0;
    for (std::size_t i = 0; i < vertices->size(); ++i)
    {
        const osg::Vec3& v = (*vertices)[i];
        atInfinity += (*w)[i] == 0.0f ? 1 : 0;
        // The finite vertex lies on the plane; the directions run along it.
        EXPECT_FLOAT_EQ(v.y(), (*w)[i] == 0.0f ? 0.0f : -1.0f);
    }
    EXPECT_EQ(atInfinity, 4);
    EXPECT_EQ(defineValue(node->getStateSet(), "POV_VERTEX_W"), "");
    EXPECT_FALSE(node->getCullingActive());
    EXPECT_TRUE(g->getBoundingBox().valid());
}

// POV-Ray's rays end at 10^7. A floor seen from 2.5 units above shows that end only in a band
// 2.5e-7 rad under its horizon, far below a pixel: no per-pixel test (a discard) for it. Seen
// from 10^6 above, the band is 0.1 rad wide and the test stays.
TEST(SceneBuilder, PlanesTestTheRayLengthOnlyWhereAPixelCanSeeThatFar)
{
    auto low = buildText("camera { location <0, 2.5, -5> look_at 0 } plane { y, 0 }");
    const osg::StateSet* lowState = low->result.objects->getChild(0)->getStateSet();
    EXPECT_EQ(defineValue(lowState, "POV_VERTEX_W"), "");
    EXPECT_EQ(defineValue(lowState, "POV_FAR_CUT"), "<unset>");
    auto high = buildText("camera { location <0, 1e6, -5e6> look_at 0 } plane { y, 0 }");
    EXPECT_EQ(defineValue(high->result.objects->getChild(0)->getStateSet(), "POV_FAR_CUT"), "");
}

TEST(SceneBuilder, ShadowCastingLightsPutTheObjectsUnderAShadowedScene)
{
    auto b = buildText("light_source { <0,5,0> rgb 1 } light_source { <0,5,1> rgb 1 shadowless }\n"
                       "sphere { 0, 1 } sphere { <0, 3, 0>, 1 no_shadow }\n"
                       "sphere { <0, -3, 0>, 1 no_image }");
    auto* shadowed = dynamic_cast<osgShadow::ShadowedScene*>(b->result.objects);
    ASSERT_NE(shadowed, nullptr);
    EXPECT_EQ(b->result.root->getChild(0), shadowed);
    ASSERT_EQ(shadowed->getNumChildren(), 3u);
    const unsigned casts = shadowed->getCastsShadowTraversalMask();
    const unsigned receives = shadowed->getReceivesShadowTraversalMask();
    EXPECT_EQ(casts & receives, 0u);
    // A plain object casts and is seen; no_shadow is only seen; no_image only casts.
    EXPECT_NE(shadowed->getChild(0)->getNodeMask() & casts, 0u);
    EXPECT_NE(shadowed->getChild(0)->getNodeMask() & receives, 0u);
    EXPECT_EQ(shadowed->getChild(1)->getNodeMask() & casts, 0u);
    EXPECT_NE(shadowed->getChild(1)->getNodeMask() & receives, 0u);
    EXPECT_NE(shadowed->getChild(2)->getNodeMask() & casts, 0u);
    EXPECT_EQ(shadowed->getChild(2)->getNodeMask() & receives, 0u);
    for (const scene::Diagnostic& d : b->diagnostics.diagnostics())
    {
        EXPECT_EQ(d.message.find("shadows"), std::string::npos) << d.message;
    }

    auto shadowless = buildText("light_source { <0,5,0> rgb 1 shadowless } sphere { 0, 1 }");
    EXPECT_EQ(shadowless->result.objects, shadowless->result.root.get());
    EXPECT_TRUE(shadowless->diagnostics.diagnostics().empty());
}

TEST(SceneBuilder, ShadowMapsFitTheBoxAScaledIntersectionOfPlanesCloses)
{
    // POV-Ray's box of an intersection of planes is infinite; scaled by 0.4 it reads 4·10^9
    // units, which the maps fitted before: every shadow was lost (objectmods/no_image.pov).
    auto b = buildText("light_source { <40, 50, 13> rgb 1 }\n"
                       "intersection { plane { x, 1 } plane { -x, 1 } plane { y, 2 }\n"
                       "  plane { -y, 0 } plane { z, 1 } plane { -z, 1 } scale 0.4 }\n"
                       "sphere { <3, 1, 0>, 1 }");
    auto* shadowed = dynamic_cast<osgShadow::ShadowedScene*>(b->result.objects);
    ASSERT_NE(shadowed, nullptr);
    auto* atlas = dynamic_cast<osgShadowExt::ShadowAtlas*>(shadowed->getShadowTechnique());
    ASSERT_NE(atlas, nullptr);
    const osg::BoundingBox box = atlas->casterBounds();
    EXPECT_NEAR(box.xMin(), -0.4, 1e-6);
    EXPECT_NEAR(box.yMin(), 0.0, 1e-6);
    EXPECT_NEAR(box.zMin(), -1.0, 1e-6); // the sphere's
    EXPECT_NEAR(box.xMax(), 4.0, 1e-6);
    EXPECT_NEAR(box.yMax(), 2.0, 1e-6);
    EXPECT_NEAR(box.zMax(), 1.0, 1e-6);
}

TEST(SceneBuilder, NoImageObjectsStayInMirrors)
{
    // With a mirror, a no_image object is drawn for it and for the shadow maps; a cull callback
    // keeps it out of the camera's own view.
    auto b = buildText("global_settings { max_trace_level 5 }\n"
                       "camera { location <0, 2, -5> look_at 0 } light_source { <0,5,0> rgb 1 }\n"
                       "plane { z, 3 finish { reflection 0.5 } }\n"
                       "sphere { 0, 1 no_image }");
    auto* shadowed = dynamic_cast<osgShadow::ShadowedScene*>(b->result.objects);
    ASSERT_NE(shadowed, nullptr);
    const osg::Node* hidden = nullptr;
    for (unsigned i = 0; i < shadowed->getNumChildren(); ++i)
    {
        if (shadowed->getChild(i)->getCullCallback())
        {
            hidden = shadowed->getChild(i);
        }
    }
    ASSERT_NE(hidden, nullptr);
    EXPECT_NE(hidden->getNodeMask() & shadowed->getCastsShadowTraversalMask(), 0u);
    EXPECT_NE(hidden->getNodeMask() & shadowed->getReceivesShadowTraversalMask(), 0u);
}

TEST(SceneBuilder, RadiosityGathersAtSeveralProbesOfTheView)
{
    const std::string room = "global_settings { radiosity { brightness 1 } }\n"
                             "camera { location <0, 2, -5> look_at <0, 1, 0> }\n"
                             "light_source { <0, 5, 0> rgb 1 }\n"
                             "plane { y, 0 } box { <-4, 0, 3>, <4, 4, 3.5> }\n"
                             "sphere { <-2, 1, 0>, 1 } box { <1, 0, -1>, <3, 2, 1> }\n";
    auto b = buildText(room);
    const osg::StateSet* ss = b->result.root->getStateSet();
    ASSERT_NE(ss, nullptr);
    const int probes = std::stoi(defineValue(ss, "POV_RADIOSITY_PROBES"));
    EXPECT_GE(probes, 2);
    EXPECT_LE(probes, 8);
    const osg::Uniform* places = ss->getUniform("povRadiosityProbe");
    ASSERT_NE(places, nullptr);
    EXPECT_EQ(places->getNumElements(), static_cast<unsigned>(probes));
    // Each probe in the room, off its surfaces: above the floor, before the back wall.
    for (unsigned i = 0; i < places->getNumElements(); ++i)
    {
        osg::Vec4 p;
        places->getElement(i, p);
        EXPECT_GT(p.y(), 0.0f);
        EXPECT_LT(p.z(), 3.0f);
        EXPECT_GT(p.w(), 0.0f); // the blending distance
    }

    builder::BuildOptions one;
    one.radiosityProbes = 1;
    auto single = buildText(room, one);
    EXPECT_EQ(defineValue(single->result.root->getStateSet(), "POV_RADIOSITY_PROBES"), "1");
}

TEST(SceneBuilder, CountsTriangles)
{
    auto b = buildText("box { 0, 1 } plane { y, 0 }");
    EXPECT_EQ(b->result.triangles, 12u + 4u);
}

TEST(SceneBuilder, GraphCarriesTheExactCameraForOtherApplications)
{
    auto b = buildText("camera { location <0,0,-3> look_at 0 }");
    osg::Matrixd view;
    ASSERT_TRUE(b->result.root->getUserValue("povViewMatrix", view));
    EXPECT_EQ(view, b->result.camera.view);
}

// advanced/float5.pov puts one sphere at 6e14 among objects 120 units away: the near plane must
// stay in front of the near ones, not follow the huge scene's bounding sphere.
TEST(SceneBuilder, NearPlaneStaysInFrontOfTheNearestObjectDespiteAFarOne)
{
    auto b = buildText("camera { location <0, 0, -120> look_at 0 angle 7 }\n"
                       "sphere { 0, 1 }\n"
                       "sphere { <0, 6e14, 0>, 1 }\n");
    EXPECT_GT(b->result.camera.nearDistance, 0.0);
    EXPECT_LT(b->result.camera.nearDistance, 119.0);
}

TEST(SceneBuilder, NearPlaneStaysInsideASmallObjectAroundTheEye)
{
    // advanced/bwstripe.pov wraps the camera in a see-through sphere of radius 0.001 that
    // amplifies the contrast of everything behind it: the near plane must not cut it away.
    auto b = buildText("camera { location <0, 6, -10> look_at <0, 4, 0> }\n"
                       "sphere { <0, 6, -10>, 0.001 hollow pigment { rgb 0.5 transmit 100 } }\n"
                       "box { <-8, 0, -12>, <8, 12, 8> }\n");
    EXPECT_GT(b->result.camera.nearDistance, 0.0);
    EXPECT_LT(b->result.camera.nearDistance, 0.001);
    // A sky sphere around the eye leaves the near plane to the objects in front of it.
    auto sky = buildText("camera { location <0, 0, -10> look_at 0 }\n"
                         "sphere { 0, 1e5 hollow }\n"
                         "sphere { 0, 1 }\n");
    EXPECT_GT(sky->result.camera.nearDistance, 1.0);
}

TEST(SceneBuilder, NearPlaneStaysInFrontOfAPlaneFarFromItsCentre)
{
    // The floor passes 1 unit under the eye, 100 units from the point its box is drawn at
    // (textures/pigments/skies/s_cloud5.pov lost its foreground to the near plane).
    auto b = buildText("camera { location <0, 1, -100> look_at <0, 20, 0> angle 57 }\n"
                       "plane { y, 0 }\n");
    EXPECT_GT(b->result.camera.nearDistance, 0.0);
    EXPECT_LE(b->result.camera.nearDistance, 1.0);
    // Turned and moved, the plane's own distance counts: here 3 units under the eye.
    auto moved = buildText("camera { location <0, 1, -100> look_at <0, 20, 0> angle 57 }\n"
                           "plane { y, 0.5 translate -y*1.5 scale 2 }\n");
    EXPECT_LE(moved->result.camera.nearDistance, 3.0);
    EXPECT_GT(moved->result.camera.nearDistance, 1.0);
}

TEST(SceneBuilder, MeshDrawsOneGeometryPerTextureAndSharesDeclaredCopies)
{
    auto b = buildText("#version 3.7;\n"
                       "#declare R = texture { pigment { rgb x } }\n"
                       "#declare M = mesh { triangle { <0,0,0>, <1,0,0>, <0,1,0> texture { R } }\n"
                       "  triangle { <0,0,0>, <1,0,0>, <0,-1,0> } pigment { rgb 1 } }\n"
                       "object { M } object { M translate x }");
    ASSERT_EQ(b->result.objects->getNumChildren(), 2u);
    auto* geode = dynamic_cast<osg::Geode*>(b->result.objects->getChild(0));
    ASSERT_NE(geode, nullptr);
    ASSERT_EQ(geode->getNumDrawables(), 2u);
    EXPECT_NE(geode->getDrawable(0)->getStateSet(), geode->getDrawable(1)->getStateSet());
    auto* moved = dynamic_cast<osg::MatrixTransform*>(b->result.objects->getChild(1));
    ASSERT_NE(moved, nullptr);
    EXPECT_EQ(moved->getChild(0), geode);
    EXPECT_EQ(b->result.triangles, 2u);
    EXPECT_TRUE(b->diagnostics.diagnostics().empty());
}

TEST(SceneBuilder, Mesh2PerCornerTexturesWarnOnce)
{
    auto b = buildText("#version 3.7;\n"
                       "mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> }\n"
                       "  texture_list { 2, texture { pigment { rgb x } } texture { pigment { rgb y"
                       " } } }\n"
                       "  face_indices { 2, <0,1,2>, 0, 1, 1, <0,2,1>, 1, 0, 0 } }");
    std::size_t warnings = 0;
    for (const scene::Diagnostic& d : b->diagnostics.diagnostics())
    {
        warnings +=
            d.message == "not rendered yet: mesh2 per-vertex textures (drawn with the first)";
    }
    EXPECT_EQ(warnings, 1u);
    auto* geode = dynamic_cast<osg::Geode*>(b->result.objects->getChild(0));
    ASSERT_NE(geode, nullptr);
    EXPECT_EQ(geode->getNumDrawables(), 2u); // by each face's first corner
}

TEST(SceneBuilder, SmallOnScreenMeansFewerSegments)
{
    const std::string camera = "camera { location 0 look_at z }\n";
    builder::BuildOptions meshes;
    meshes.sphereImpostors = false;
    auto near = buildText(camera + "sphere { <0, 0, 3>, 1 }", meshes);
    auto far = buildText(camera + "sphere { <0, 0, 300>, 0.5 }", meshes);
    auto behind = buildText(camera + "sphere { <0, 0, -300>, 0.5 }", meshes);
    // 96 segments for the sphere that fills the view; a few pixels' worth for the far one.
    EXPECT_GT(near->result.triangles, 8000u);
    EXPECT_LT(far->result.triangles, near->result.triangles / 4);
    EXPECT_GT(far->result.triangles, 0u);
    EXPECT_EQ(behind->result.triangles, near->result.triangles); // not seen: left as it is
}

// An untyped pattern warns once by its word, not once per colour map or transform; a typed
// pattern's untyped modifiers warn one by one.
TEST(SceneBuilder, UntypedPatternsWarnByTheirWord)
{
    auto b = buildText(
        "sphere { 0, 1 pigment { cells color_map { [0 rgb 0] [1 rgb 1] } scale 2 } }\n"
        "sphere { x, 1 pigment { gradient x warp { black_hole 0, 0.5 turbulence 0.2 } } }\n");
    std::vector<std::string> messages;
    for (const scene::Diagnostic& d : b->diagnostics.diagnostics())
    {
        messages.push_back(d.message);
    }
    EXPECT_EQ(messages, (std::vector<std::string>{"not rendered yet: pigment cells",
                                                  "not rendered yet: pigment warp"}));
}

TEST(SceneBuilder, UvMappedPigmentsReadTheMeshesUvCoordinates)
{
    auto b = buildText(
        "light_source { <0, 9, -9> rgb 1 }\n"
        "mesh { triangle { <0,0,0>, <1,0,0>, <0,1,0> uv_vectors <0.25,0>, <1,0.5>, <0,1> }\n"
        "  triangle { <1,0,0>, <1,1,0>, <0,1,0> } pigment { uv_mapping gradient x } }\n"
        "cylinder { 0, y, 1 pigment { uv_mapping gradient x } }\n"
        "sphere { 0, 1 pigment { uv_mapping gradient x } }\n");
    // Every vertex of the mesh has its uv, <0, 0> for the face written without; the shader
    // reads them.
    const osg::Geometry* mesh = geometryOf(b->result.objects->getChild(0));
    ASSERT_NE(mesh, nullptr);
    const auto* uvs = dynamic_cast<const osg::Vec2Array*>(mesh->getTexCoordArray(0));
    ASSERT_NE(uvs, nullptr);
    ASSERT_EQ(uvs->size(), mesh->getVertexArray()->getNumElements());
    const auto* vertices = dynamic_cast<const osg::Vec3Array*>(mesh->getVertexArray());
    std::size_t atOrigin = 0;
    for (std::size_t i = 0; i < uvs->size(); ++i)
    {
        if ((*vertices)[i] == osg::Vec3(1, 0, 0) && (*uvs)[i] == osg::Vec2(1.0f, 0.5f))
        {
            continue;
        }
        atOrigin += (*uvs)[i] == osg::Vec2(0.0f, 0.0f);
    }
    EXPECT_EQ(atOrigin, 3u);
    EXPECT_EQ(defineValue(mesh->getStateSet(), "POV_UV_MAPPING"), "");
    // A cylinder has no uv coordinates in povray either: its points are read, silently. A
    // sphere has them there, not here: said.
    const osg::Geometry* cylinder = geometryOf(b->result.objects->getChild(1));
    EXPECT_EQ(defineValue(cylinder->getStateSet(), "POV_UV_MAPPING"), "<unset>");
    std::vector<std::string> warnings;
    for (const scene::Diagnostic& d : b->diagnostics.diagnostics())
    {
        warnings.push_back(d.message);
    }
    EXPECT_EQ(warnings, (std::vector<std::string>{"not rendered yet: pigment uv_mapping on a "
                                                  "sphere (its points are read)"}));
}

TEST(SceneBuilder, NormalsAndNoisePatternsBindOnlyWhatTheyRead)
{
    auto b = buildText("light_source { <0, 9, -9> rgb 1 }\n"
                       "sphere { 0, 1 pigment { granite } normal { bumps 0.4 scale 0.2 } }\n"
                       "sphere { 0, 1 pigment { checker } normal { ripples } }\n"
                       "sphere { 0, 1 pigment { rgb 1 } normal { granite 0 } }\n"
                       "global_settings { noise_generator 3 }\n");
    const osg::StateSet* bumpy = geometryOf(b->result.objects->getChild(0))->getStateSet();
    EXPECT_EQ(defineValue(bumpy, "POV_NORMAL"), "");
    EXPECT_EQ(defineValue(bumpy, "POVN_PATTERN_BUMPS"), "");
    EXPECT_EQ(defineValue(bumpy, "POVN_NOISE"), "");
    EXPECT_EQ(defineValue(bumpy, "POV_NOISE"), "");
    EXPECT_NE(bumpy->getTextureAttribute(4, osg::StateAttribute::TEXTURE), nullptr);
    EXPECT_NE(bumpy->getUniform("povNNoiseHash"), nullptr);
    // Ripples read POV-Ray's wave sources, not noise; checker reads none either.
    const osg::StateSet* rippled = geometryOf(b->result.objects->getChild(1))->getStateSet();
    EXPECT_EQ(defineValue(rippled, "POVN_PATTERN_RIPPLES"), "");
    EXPECT_EQ(defineValue(rippled, "POVN_NOISE"), "<unset>");
    EXPECT_EQ(defineValue(rippled, "POV_NOISE"), "<unset>");
    EXPECT_EQ(rippled->getTextureAttribute(4, osg::StateAttribute::TEXTURE), nullptr);
    // The sources are the normal pattern copy's (povN), as many as number_of_waves says.
    EXPECT_EQ(rippled->getUniform("povWaveSources"), nullptr);
    ASSERT_NE(rippled->getUniform("povNWaveSources"), nullptr);
    EXPECT_EQ(rippled->getUniform("povNWaveSources")->getNumElements(), 10u);
    EXPECT_EQ(defineValue(rippled, "POVN_WAVE_SOURCES"), "10");
    // A zero amount tilts nothing: no normal code.
    const osg::StateSet* flat = geometryOf(b->result.objects->getChild(2))->getStateSet();
    EXPECT_EQ(defineValue(flat, "POV_NORMAL"), "<unset>");
    // Generator 3 is drawn as itself (Perlin's noise, povNoiseParams.w 3), not warned.
    ASSERT_NE(bumpy->getUniform("povNNoiseParams"), nullptr);
    osg::Vec4 noiseParams;
    bumpy->getUniform("povNNoiseParams")->get(noiseParams);
    EXPECT_EQ(noiseParams.w(), 3.0f);
    for (const scene::Diagnostic& d : b->diagnostics.diagnostics())
    {
        EXPECT_EQ(d.message.find("noise_generator 3"), std::string::npos) << d.message;
    }
}

TEST(SceneBuilder, FogOnlyWherePovRayDrawsIt)
{
    const auto fogCount = [](const std::string& text)
    {
        auto b = buildText("camera { location <0, 1, -5> look_at 0 }\n" + text);
        return defineValue(b->result.root->getStateSet(), "POV_FOG_COUNT");
    };
    EXPECT_EQ(fogCount("fog { distance 10 rgb 1 } fog { distance 5 rgb 0.5 }"), "2");
    // No distance: POV-Ray skips the fog.
    EXPECT_EQ(fogCount("fog { rgb 1 }"), "<unset>");
    // A camera inside a solid that is not hollow sees no fog; hollow lets it through.
    EXPECT_EQ(fogCount("fog { distance 10 rgb 1 } sphere { 0, 100 }"), "<unset>");
    EXPECT_EQ(fogCount("fog { distance 10 rgb 1 } sphere { 0, 100 hollow }"), "1");
    EXPECT_EQ(fogCount("fog { distance 10 rgb 1 } sphere { 0, 1 }"), "1");
}

TEST(SceneBuilder, LongColourMapsGetTheLongArraysWithEveryEntry)
{
    const auto build = [](int entries)
    {
        std::string map;
        for (int i = 0; i < entries; ++i)
        {
            map += "[" + std::to_string(i / double(entries - 1)) + " rgb " +
                   std::to_string(i / 1000.0) + "] ";
        }
        return buildText("sphere { 0, 1 pigment { gradient y color_map { " + map + "} } }");
    };
    auto shortMap = build(64);
    const osg::StateSet* ss = geometryOf(shortMap->result.objects->getChild(0))->getStateSet();
    EXPECT_EQ(defineValue(ss, "POV_LONG_MAP"), "<unset>");
    ASSERT_NE(ss->getUniform("povMapColor"), nullptr);
    EXPECT_EQ(ss->getUniform("povMapColor")->getNumElements(), 64u);
    EXPECT_EQ(ss->getUniform("povMapValueTransmit")->getNumElements(), 32u);

    auto longMap = build(256);
    EXPECT_TRUE(longMap->diagnostics.diagnostics().empty());
    ss = geometryOf(longMap->result.objects->getChild(0))->getStateSet();
    EXPECT_EQ(defineValue(ss, "POV_LONG_MAP"), "");
    const osg::Uniform* colours = ss->getUniform("povMapColor");
    const osg::Uniform* values = ss->getUniform("povMapValueTransmit");
    ASSERT_NE(colours, nullptr);
    ASSERT_NE(values, nullptr);
    ASSERT_EQ(colours->getNumElements(), 256u);
    ASSERT_EQ(values->getNumElements(), 128u);
    // The last entry is there: its colour, and its value in the odd half of the last pair.
    osg::Vec4 last;
    colours->getElement(255, last);
    EXPECT_NEAR(last.x(), 0.255, 1e-6);
    osg::Vec4 pair;
    values->getElement(127, pair);
    EXPECT_NEAR(pair.z(), 1.0, 1e-6);
    values->getElement(0, pair);
    EXPECT_NEAR(pair.z(), 1.0 / 255.0, 1e-6);
}

TEST(SceneBuilder, SkyLayersGetOneRenamedPatternCopyEach)
{
    auto b = buildText("#version 3.7;\n"
                       "sky_sphere { pigment { gradient y color_map { [0 rgb 1] [1 rgb 0] } }\n"
                       "  pigment { rgbt <1, 0, 0, 0.5> }\n"
                       "  pigment { bozo color_map { [0 rgbf 1] [1 rgb 0.5] } } }\n");
    const osg::Node* sky = b->result.root->getChild(0);
    ASSERT_EQ(sky->getName(), "sky_sphere");
    const osg::StateSet* ss = sky->asGeode()->getDrawable(0)->getStateSet();
    EXPECT_EQ(defineValue(ss, "POV_SKY_LAYERS"), "3");
    EXPECT_EQ(defineValue(ss, "POV_SKY_LEGACY"), "<unset>");
    EXPECT_EQ(defineValue(ss, "POVS0_PATTERN_GRADIENT"), "");
    EXPECT_EQ(defineValue(ss, "POVS1_PATTERN"), "<unset>");
    EXPECT_EQ(defineValue(ss, "POVS2_PATTERN_BOZO"), "");
    EXPECT_EQ(defineValue(ss, "POVS2_NOISE"), "");
    EXPECT_NE(ss->getUniform("povS2NoiseHash"), nullptr);
    EXPECT_NE(ss->getUniform("povS1Pigment"), nullptr);
    EXPECT_NE(ss->getUniform("povS0MapColor"), nullptr);
    bool warned = false;
    for (const scene::Diagnostic& d : b->diagnostics.diagnostics())
    {
        warned = warned || d.message.find("sky_sphere") != std::string::npos;
    }
    EXPECT_FALSE(warned);
    // Before 3.7 several pigments compose another way.
    auto legacy = buildText("#version 3.6;\nsky_sphere { pigment { rgbt 0.5 } pigment { rgb 1 } }");
    const osg::Node* legacySky = legacy->result.root->getChild(0);
    EXPECT_EQ(defineValue(legacySky->asGeode()->getDrawable(0)->getStateSet(), "POV_SKY_LEGACY"),
              "");
}

// A function pattern's program holds its GLSL and a copy of the pattern code for each pigment
// or pattern function it reads, once however often it calls it; what has no GLSL form warns.
TEST(SceneBuilder, FunctionPatternsGetTheirCodeAndOneCopyPerPatternRead)
{
    auto b = buildText(
        "#declare F = function { pigment { onion color_map { [0 rgb 0] [1 rgb 1] } } }\n"
        "#declare C = function { pattern { checker } }\n"
        "sphere { 0, 1 pigment { function { F(x, y, z).x * F(x, y, z).y + C(x, y, z) } } }\n");
    for (const scene::Diagnostic& d : b->diagnostics.diagnostics())
    {
        ADD_FAILURE() << d.message;
    }
    const osg::Geometry* g = geometryOf(b->result.root->getChild(0));
    ASSERT_NE(g, nullptr);
    const osg::StateSet* ss = g->getStateSet();
    EXPECT_EQ(defineValue(ss, "POV_PATTERN_FUNCTION"), "");
    EXPECT_EQ(defineValue(ss, "POVC0_PATTERN_ONION"), "");
    EXPECT_EQ(defineValue(ss, "POVC1_PATTERN_CHECKER"), "");
    EXPECT_EQ(defineValue(ss, "POVC2_PATTERN"), "<unset>");
    EXPECT_NE(ss->getUniform("povC0PatternMatrix"), nullptr);
    const auto* program =
        dynamic_cast<const osg::Program*>(ss->getAttribute(osg::StateAttribute::PROGRAM));
    ASSERT_NE(program, nullptr);
    int functions = 0;
    for (unsigned i = 0; i < program->getNumShaders(); ++i)
    {
        functions += program->getShader(i)->getShaderSource().find(
                         "float povFunctionPattern(vec3 p)\n{") != std::string::npos;
    }
    EXPECT_EQ(functions, 1);

    auto unsupported = buildText("#include \"functions.inc\"\n"
                                 "sphere { 0, 1 pigment { function { f_sphere(x, y, z, 1) } } }\n"
                                 "sphere { 0, 1 pigment { function { Nowhere(x) } } }\n");
    std::vector<std::string> messages;
    for (const scene::Diagnostic& d : unsupported->diagnostics.diagnostics())
    {
        messages.push_back(d.message);
    }
    EXPECT_EQ(messages,
              (std::vector<std::string>{
                  "not rendered yet: pigment function (internal function f_sphere)",
                  "not rendered yet: pigment function ('Nowhere' is not a function here)"}))
        << unsupported->diagnostics.diagnostics().size();
}

// pigment_pattern is a function of its pigment: its program reads the pigment's pattern through
// a copy of the pattern code. A normal's function or pigment_pattern gets its code too, in the
// normal's names (povN...), with the copies of what it reads.
TEST(SceneBuilder, PigmentPatternsAndFunctionNormalsGetTheirCode)
{
    auto b = buildText("light_source { <0, 5, -5> rgb 1 }\n"
                       "sphere { 0, 1 pigment { pigment_pattern { onion scale 0.5 } } }\n"
                       "sphere { 0, 1 normal { pigment_pattern { crackle } 2 } }\n"
                       "sphere { 0, 1 normal { function { sin(x * 9) } } }\n"
                       "sphere { 0, 1 pigment { pigment_pattern { rgb <1, 0.5, 0> } } }\n");
    for (const scene::Diagnostic& d : b->diagnostics.diagnostics())
    {
        ADD_FAILURE() << d.message;
    }
    const auto shaderHolding = [](const osg::StateSet* ss, const std::string& text)
    {
        const auto* program =
            dynamic_cast<const osg::Program*>(ss->getAttribute(osg::StateAttribute::PROGRAM));
        for (unsigned i = 0; program && i < program->getNumShaders(); ++i)
        {
            if (program->getShader(i)->getShaderSource().find(text) != std::string::npos)
            {
                return true;
            }
        }
        return false;
    };
    const auto stateOf = [](osg::Node* node) -> const osg::StateSet*
    {
        const osg::Geometry* g = geometryOf(node);
        EXPECT_NE(g, nullptr);
        static const osg::ref_ptr<osg::StateSet> none = new osg::StateSet;
        return g && g->getStateSet() ? g->getStateSet() : none.get();
    };
    const osg::StateSet* pigment = stateOf(b->result.objects->getChild(0));
    EXPECT_EQ(defineValue(pigment, "POV_PATTERN_FUNCTION"), "");
    EXPECT_EQ(defineValue(pigment, "POVC0_PATTERN_ONION"), "");
    EXPECT_NE(pigment->getUniform("povC0PatternMatrix"), nullptr);
    EXPECT_TRUE(shaderHolding(pigment, "float povFunctionPattern(vec3 p)"));

    const osg::StateSet* normal = stateOf(b->result.objects->getChild(1));
    EXPECT_EQ(defineValue(normal, "POVN_PATTERN_FUNCTION"), "");
    EXPECT_EQ(defineValue(normal, "POVNC0_PATTERN_CRACKLE"), "");
    EXPECT_NE(normal->getUniform("povNC0PatternMatrix"), nullptr);
    EXPECT_TRUE(shaderHolding(normal, "float povNFunctionPattern(vec3 p)"));
    EXPECT_TRUE(shaderHolding(normal, "povNC0PatternPigmentAt"));

    const osg::StateSet* function = stateOf(b->result.objects->getChild(2));
    EXPECT_EQ(defineValue(function, "POVN_PATTERN_FUNCTION"), "");
    EXPECT_TRUE(shaderHolding(function, "float povNFunctionPattern(vec3 p)"));

    // A solid pigment's grey is a constant: no copy of the pattern code.
    const osg::StateSet* solid = stateOf(b->result.objects->getChild(3));
    EXPECT_EQ(defineValue(solid, "POVC0_PATTERN"), "<unset>");
    EXPECT_TRUE(shaderHolding(solid, "return 0.5915;"));
}

// A lens perturbed by a bump_map is not drawn yet: said, not silently flat.
TEST(SceneBuilder, ACameraBumpMapWarns)
{
    auto b = buildText("camera { location -5*z look_at 0 normal { bump_map { png \"plasma2.png\" "
                       "bump_size 2 } } }\nsphere { 0, 1 pigment { rgb 1 } }\n");
    std::vector<std::string> messages;
    for (const scene::Diagnostic& d : b->diagnostics.diagnostics())
    {
        messages.push_back(d.message);
    }
    EXPECT_EQ(messages, std::vector<std::string>{
                            "not rendered yet: camera normal bump_map (drawn without it)"});
}

TEST(SceneBuilder, AGlassTorusIsDrawnStraightThroughAndSaysSo)
{
    // Its cubes would sit in its hole, outside it; a sphere beside it bends the rays through
    // its own.
    auto b = buildText("#version 3.7;\nglobal_settings { max_trace_level 5 }\n"
                       "camera { location -5*z look_at 0 }\nlight_source { <2, 4, -3> rgb 1 }\n"
                       "torus { 1, 0.2 pigment { rgbf 1 } interior { ior 1.3 } }\n"
                       "sphere { 2*x, 0.5 pigment { rgbf 1 } interior { ior 1.3 } }\n");
    std::vector<std::string> messages;
    for (const scene::Diagnostic& d : b->diagnostics.diagnostics())
    {
        messages.push_back(d.message);
    }
    EXPECT_EQ(messages, std::vector<std::string>{
                            "not rendered yet: refraction through a torus (drawn straight "
                            "through: cubes in its hole see neither side of its tube)"});
}

namespace
{

/// The root's child named `name`, or null.
osg::Node* childNamed(osg::Group& root, const std::string& name)
{
    for (unsigned i = 0; i < root.getNumChildren(); ++i)
    {
        if (root.getChild(i)->getName() == name)
        {
            return root.getChild(i);
        }
    }
    return nullptr;
}

} // namespace

// A projection that forms no plane image draws the view into the cube faces its rays read, and
// the root itself draws only the screen pass; a reflecting plane gets a cube mirror seen from
// the eye's mirror image, its passes clipped at the plane.
TEST(SceneBuilder, WideProjectionsDrawTheViewIntoTheCubeFacesTheirRaysRead)
{
    const std::string room = "sky_sphere { pigment { rgb <0.2, 0.3, 0.8> } }\n"
                             "light_source { <5, 5, -5> rgb 1 }\n"
                             "sphere { <0, 1, 0>, 1 pigment { rgb 1 } }\n"
                             "plane { y, 0 pigment { rgb 0.5 } finish { reflection 0.3 } }\n";
    auto narrow = buildText(room + "camera { cylinder 1 angle 100 location <0, 1, -5> "
                                   "look_at <0, 1, 0> }\n");
    osg::ClearNode& root = *narrow->result.root;
    auto* faces = dynamic_cast<osg::Group*>(childNamed(root, "osgPovMaterial projection cube"));
    ASSERT_NE(faces, nullptr);
    // 100 degrees around +z: +z and, 50 degrees to either side, ±x; half a unit up and down
    // a unit direction, less than 27 degrees, never ±y; nothing looks back to −z.
    EXPECT_EQ(faces->getNumChildren(), 3u);
    for (unsigned k = 0; k < faces->getNumChildren(); ++k)
    {
        auto* face = dynamic_cast<osg::Camera*>(faces->getChild(k));
        ASSERT_NE(face, nullptr);
        EXPECT_EQ(face->getRenderOrder(), osg::Camera::PRE_RENDER);
        EXPECT_EQ(face->getNumChildren(), 2u); // the sky and the shadowed scene
    }
    EXPECT_NE(childNamed(root, "osgPovMaterial projection screen"), nullptr);
    EXPECT_EQ(childNamed(root, "sky_sphere"), nullptr);
    for (unsigned i = 0; i < root.getNumChildren(); ++i)
    {
        EXPECT_EQ(dynamic_cast<osgShadow::ShadowedScene*>(root.getChild(i)), nullptr);
    }
    // The plane's mirror: a cube mirror whose passes clip at the plane, none drawn flat.
    auto* mirror = dynamic_cast<osg::Group*>(childNamed(root, "osgPovMaterial cube mirror"));
    ASSERT_NE(mirror, nullptr);
    osg::Vec4 plane;
    ASSERT_TRUE(mirror->getStateSet()->getUniform("povMirrorPlane")->get(plane));
    EXPECT_EQ(plane, osg::Vec4(0.0f, 1.0f, 0.0f, 0.0f));

    auto all = buildText(room + "camera { fisheye angle 360 location <0, 1, -5> "
                                "look_at <0, 1, 0> }\n");
    auto* allFaces =
        dynamic_cast<osg::Group*>(childNamed(*all->result.root, "osgPovMaterial projection cube"));
    ASSERT_NE(allFaces, nullptr);
    EXPECT_EQ(allFaces->getNumChildren(), 6u); // a full sphere of rays
    // A plane image keeps the plane's flat mirror pass and draws its objects itself.
    auto flat = buildText(room + "camera { location <0, 1, -5> look_at <0, 1, 0> }\n");
    EXPECT_EQ(childNamed(*flat->result.root, "osgPovMaterial projection cube"), nullptr);
    EXPECT_EQ(childNamed(*flat->result.root, "osgPovMaterial cube mirror"), nullptr);
    EXPECT_NE(childNamed(*flat->result.root, "sky_sphere"), nullptr);
}

// Each reflecting object of finite size gets its cube, up to 32, each face 2 to 4 texels for a
// pixel of the object's radius on screen, not the image's height when it is small.
TEST(SceneBuilder, CubeMirrorsAreSizedByTheirObjectOnScreen)
{
    std::string scene = "camera { location <0, 0, -20> look_at 0 angle 60 }\n"
                        "light_source { <5, 5, -5> rgb 1 }\n"
                        "sphere { <0, 0, 0>, 4 pigment { rgb 1 } finish { reflection 0.5 } }\n";
    for (int k = 0; k < 11; ++k)
    {
        scene += "sphere { <" + std::to_string(k - 5) +
                 ", 6, 0>, 0.2 pigment { rgb 1 } finish { reflection 0.5 } }\n";
    }
    auto b = buildText(scene);
    std::vector<int> sizes;
    osg::ClearNode& root = *b->result.root;
    for (unsigned i = 0; i < root.getNumChildren(); ++i)
    {
        if (root.getChild(i)->getName() != "osgPovMaterial cube mirror")
        {
            continue;
        }
        auto* face = dynamic_cast<osg::Camera*>(root.getChild(i)->asGroup()->getChild(0));
        ASSERT_NE(face, nullptr);
        sizes.push_back(static_cast<int>(face->getViewport()->width()));
    }
    ASSERT_EQ(sizes.size(), 12u);
    // 320 pixels across 2·20·tan 30° = 23.1 units: 13.9 pixels a unit. The big sphere's box
    // has a half diagonal of 4·√3 = 6.9 units, 96 pixels: the largest face at 240 pixels high,
    // 256, is less than 4 · 96; a small one's 4.8 pixels: 16, the least.
    EXPECT_EQ(sizes.front(), 256);
    for (std::size_t k = 1; k < sizes.size(); ++k)
    {
        EXPECT_EQ(sizes[k], 16) << k;
    }
}

// A plane reflects where any texture it wears does: a layer, or an entry of a checker of
// textures or of a texture map, gets the plane's mirror pass.
TEST(SceneBuilder, PlanesMirrorWhereAnEntryOfTheirTextureReflects)
{
    const std::string scene = "camera { location <0, 1, -5> look_at <0, 1, 0> }\n"
                              "light_source { <5, 5, -5> rgb 1 }\n"
                              "sphere { <0, 1, 0>, 1 pigment { rgb 1 } }\n";
    const std::string shiny = "texture { pigment { rgb 1 } finish { reflection 0.4 } }";
    const std::string dull = "texture { pigment { rgb 0.2 } }";
    for (const std::string& texture :
         {"texture { checker " + dull + " " + shiny + " }",
          "texture { gradient x texture_map { [0 " + dull.substr(10, dull.size() - 12) + "] [1 " +
              shiny.substr(10, shiny.size() - 12) + "] } }",
          dull + " texture { pigment { rgbt 1 } finish { reflection 0.4 } }"})
    {
        auto built = buildText(scene + "plane { y, 0 " + texture + " }\n");
        EXPECT_NE(childNamed(*built->result.root, "osgPovMaterial mirror pass"), nullptr)
            << texture;
    }
    auto none = buildText(scene + "plane { y, 0 texture { checker " + dull + " " + dull + " } }\n");
    EXPECT_EQ(childNamed(*none->result.root, "osgPovMaterial mirror pass"), nullptr);
}

namespace
{

/// Every geometry under `node`.
std::vector<const osg::Geometry*> geometriesUnder(osg::Node& node)
{
    struct Collect : osg::NodeVisitor
    {
        Collect() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
        void apply(osg::Geode& geode) override
        {
            for (unsigned i = 0; i < geode.getNumDrawables(); ++i)
            {
                if (const osg::Geometry* g = geode.getDrawable(i)->asGeometry())
                {
                    found.push_back(g);
                }
            }
        }
        std::vector<const osg::Geometry*> found;
    } collect;
    node.accept(collect);
    return collect.found;
}

} // namespace

// A sphere is a box whose fragments cast rays at it: 12 triangles around it, its centre and
// radius in every vertex, under the define that switches the ray casting on.
TEST(SceneBuilder, SpheresAreRayCastBoxes)
{
    auto b = buildText("sphere { <1, 2, 3>, -0.5 pigment { rgb 1 } }");
    ASSERT_EQ(b->result.objects->getNumChildren(), 1u);
    osg::Node* node = b->result.objects->getChild(0);
    const osg::Geometry* box = geometryOf(node);
    ASSERT_NE(box, nullptr);
    EXPECT_TRUE(builder::isSphereImpostor(*box));
    EXPECT_EQ(builder::countTriangles(*box), 12u);
    EXPECT_EQ(b->result.triangles, 12u);
    EXPECT_EQ(defineValue(node->getStateSet(), "POV_IMPOSTOR_SPHERE"), "");
    const auto* spheres =
        dynamic_cast<const osg::Vec4Array*>(box->getVertexAttribArray(builder::sphereAttribute));
    ASSERT_NE(spheres, nullptr);
    ASSERT_EQ(spheres->size(), box->getVertexArray()->getNumElements());
    for (const osg::Vec4& s : *spheres)
    {
        EXPECT_EQ(s, osg::Vec4(1, 2, 3, 0.5f)); // a negative radius is its size, as in POV-Ray
    }
    // The box holds the sphere, and only just.
    const osg::BoundingBox bound = box->getBoundingBox();
    for (int a = 0; a < 3; ++a)
    {
        EXPECT_GE(bound._max[a] - (a + 1), 0.5f) << a;
        EXPECT_LE(bound._max[a] - (a + 1), 0.501f) << a;
        EXPECT_LE(bound._min[a] - (a + 1), -0.5f) << a;
    }
    // Each face's own normal points out of it (the vertex stage drops the far faces by it).
    const auto* vertices = dynamic_cast<const osg::Vec3Array*>(box->getVertexArray());
    const auto* normals = dynamic_cast<const osg::Vec3Array*>(box->getNormalArray());
    ASSERT_TRUE(vertices && normals && normals->size() == vertices->size());
    for (std::size_t i = 0; i < vertices->size(); ++i)
    {
        const osg::Vec3 out = (*vertices)[i] - osg::Vec3(1, 2, 3);
        EXPECT_NEAR(out * (*normals)[i], 0.5005f, 1e-4f) << i;
    }
    builder::BuildOptions meshes;
    meshes.sphereImpostors = false;
    auto tessellated = buildText("sphere { <1, 2, 3>, 0.5 pigment { rgb 1 } }", meshes);
    const osg::Geometry* mesh = geometryOf(tessellated->result.objects->getChild(0));
    ASSERT_NE(mesh, nullptr);
    EXPECT_FALSE(builder::isSphereImpostor(*mesh));
    EXPECT_GT(builder::countTriangles(*mesh), 12u);
}

// Where the same surface is drawn again at its own depth (texture layers, texture maps), cut
// (clipped_by, intersection, difference), or is no surface (radius 0), a sphere stays a mesh;
// union members, transformed spheres and object copies are boxes.
TEST(SceneBuilder, SpheresThatAreCutOrDrawnAgainStayMeshes)
{
    const std::string dull = "texture { pigment { rgb 0.2 } }";
    for (const std::string& text : std::vector<std::string>{
             "sphere { 0, 1 " + dull + " texture { pigment { rgbt <1, 0, 0, 0.5> } } }",
             "sphere { 0, 1 texture { checker " + dull + " " + dull + " } }",
             "sphere { 0, 1 clipped_by { plane { y, 0 } } }",
             "intersection { sphere { 0, 1 } sphere { x, 1 } }",
             "difference { sphere { 0, 1 } sphere { x, 1 } }", "sphere { 0, 0 }"})
    {
        auto b = buildText(text);
        for (const osg::Geometry* g : geometriesUnder(*b->result.root))
        {
            EXPECT_FALSE(builder::isSphereImpostor(*g)) << text;
        }
    }
    auto boxes = buildText("#declare S = sphere { 0, 1 }\n"
                           "union { sphere { 0, 1 } sphere { x, 1 scale <2, 1, 1> } }\n"
                           "object { S rotate x*30 } merge { sphere { 0, 1 } sphere { x, 1 } }");
    const std::vector<const osg::Geometry*> all = geometriesUnder(*boxes->result.root);
    EXPECT_EQ(std::count_if(all.begin(), all.end(),
                            [](const osg::Geometry* g) { return builder::isSphereImpostor(*g); }),
              5);
}
