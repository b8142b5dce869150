// SPDX-License-Identifier: MIT
// The shadow-map atlas as an osgShadow technique, rendered headless (OSMesa): maps of a static
// scene are rendered once; a shadowless light gets none; the atlas fits its budget.
#include "HeadlessContext.h"
#include "OffscreenRenderer.h"
#include "builder/SceneBuilder.h"
#include "sdl/Parse.h"

#include <osgShadow/ShadowedScene>
#include <osgShadowExt/ShadowAtlas>

#include <gtest/gtest.h>

#include <functional>

using namespace osgPov;

namespace
{

struct Rendered
{
    scene::CollectingSink diagnostics;
    builder::BuildResult result;
    headless::RenderOutput output;
    osgShadowExt::ShadowAtlas* atlas = nullptr;
};

const char* sceneText = "#version 3.7;\n"
                        "camera { location <0, 2, -5> look_at 0 }\n"
                        "light_source { %s }\n"
                        "plane { y, 0 pigment { rgb 1 } }\n"
                        "sphere { <0, 1, 0>, 1 pigment { rgb 1 } }\n";

/// The same with a reflecting sphere: a CubeMirror's six smaller views cull the shadowed scene
/// in the first frame too.
const char* mirrorSceneText =
    "#version 3.7;\n"
    "camera { location <0, 2, -5> look_at 0 }\n"
    "light_source { %s }\n"
    "plane { y, 0 pigment { rgb 1 } }\n"
    "sphere { <0, 1, 0>, 1 pigment { rgb 1 } finish { reflection 0.5 } }\n";

/// The light outside the casters' bounding sphere (the sphere's box: centre <0, 1, 0>, radius √3).
const std::string outside = "<-3, 5, -2> rgb 1 ";
/// The light inside it, beside the sphere.
const std::string inside = "<1.2, 1, 0.8> rgb 1 ";

/// Builds the scene with this light and renders 1 + `frames` frames; `beforeFrames` may change
/// the atlas's settings first.
std::unique_ptr<Rendered>
render(const std::string& lightModifiers, int frames, builder::BuildOptions options = {},
       const std::function<void(osgShadowExt::ShadowAtlas&)>& beforeFrames = {},
       const char* scene = sceneText)
{
    auto r = std::make_unique<Rendered>();
    char text[1024];
    std::snprintf(text, sizeof text, scene, lightModifiers.c_str());
    scene::SourceManager sources;
    std::optional<scene::Scene> s =
        sdl::parseSceneText("test.pov", text, sdl::ParseOptions{}, sources, r->diagnostics);
    EXPECT_TRUE(s.has_value());
    if (!s)
    {
        return r;
    }
    // The image the builder sizes things for (the shadow maps' view edge) is the one rendered.
    options.imageWidth = 64;
    options.imageHeight = 48;
    builder::SceneBuilder builder(options, r->diagnostics);
    r->result = builder.build(*s);
    if (auto* shadowed = dynamic_cast<osgShadow::ShadowedScene*>(r->result.objects))
    {
        r->atlas = dynamic_cast<osgShadowExt::ShadowAtlas*>(shadowed->getShadowTechnique());
    }
    if (r->atlas && beforeFrames)
    {
        beforeFrames(*r->atlas);
    }
    headless::RenderRequest request;
    request.scene = r->result.root;
    request.view = r->result.camera.view;
    request.projection = r->result.camera.projection;
    request.width = 64;
    request.height = 48;
    request.frames = frames;
    r->output = headless::renderOffscreen(request);
    EXPECT_TRUE(r->output.image) << r->output.error;
    return r;
}

} // namespace

TEST(ShadowAtlas, StaticSceneRendersItsMapsOnce)
{
    const auto r = render(outside, 3);
    ASSERT_NE(r->atlas, nullptr);
    EXPECT_EQ(r->atlas->renderCount(), 1u);
}

TEST(ShadowAtlas, ReflectionPassesDoNotLayTheMapsOutAgain)
{
    // The cube's six views cull the shadowed scene too: the atlas is laid out in the first
    // frame and keeps its maps after.
    const auto once = render(outside, 0, {}, {}, mirrorSceneText);
    const auto later = render(outside, 3, {}, {}, mirrorSceneText);
    ASSERT_NE(once->atlas, nullptr);
    ASSERT_NE(later->atlas, nullptr);
    EXPECT_EQ(later->atlas->renderCount(), once->atlas->renderCount());
    EXPECT_EQ(later->atlas->tileSize(), once->atlas->tileSize());
}

TEST(ShadowAtlas, PointLightOutsideTheCastersGetsOneMapAimedAtThem)
{
    const auto r = render(outside, 0);
    ASSERT_NE(r->atlas, nullptr);
    EXPECT_EQ(r->atlas->tileCount(), 1u);
}

TEST(ShadowAtlas, PointLightAmidTheCastersGetsACube)
{
    const auto r = render(inside, 0);
    ASSERT_NE(r->atlas, nullptr);
    EXPECT_EQ(r->atlas->tileCount(), 6u);
}

TEST(ShadowAtlas, DynamicSceneRendersEveryFrame)
{
    const auto r = render(outside, 3, {},
                          [](osgShadowExt::ShadowAtlas& atlas)
                          { atlas.getSettings()->setStaticScene(false); });
    ASSERT_NE(r->atlas, nullptr);
    EXPECT_EQ(r->atlas->renderCount(), 4u);
}

TEST(ShadowAtlas, SpotlightGetsOnePerspectiveMap)
{
    const auto r = render(inside + "spotlight point_at <0, 1, 0> radius 20 falloff 30", 0);
    ASSERT_NE(r->atlas, nullptr);
    EXPECT_EQ(r->atlas->tileCount(), 1u);
}

TEST(ShadowAtlas, WideSpotlightFallsBackToACube)
{
    const auto r = render(inside + "spotlight point_at <0, 1, 0> radius 85 falloff 88", 0);
    ASSERT_NE(r->atlas, nullptr);
    EXPECT_EQ(r->atlas->tileCount(), 6u);
}

TEST(ShadowAtlas, AreaLightGetsAMapPerSampleWithinTheBudget)
{
    const auto r = render(inside + "area_light <0.2, 0, 0>, <0, 0, 0.2>, 3, 2", 0);
    ASSERT_NE(r->atlas, nullptr);
    EXPECT_EQ(r->atlas->tileCount(), 36u);
    // 36 tiles of 256² (4 × the 64-pixel viewport) fit the default budget.
    EXPECT_EQ(r->atlas->tileSize(), 256u);

    builder::BuildOptions small;
    small.maxAreaSamples = 2;
    const auto coarse = render(inside + "area_light <0.2, 0, 0>, <0, 0, 0.2>, 3, 2", 0, small);
    ASSERT_NE(coarse->atlas, nullptr);
    EXPECT_EQ(coarse->atlas->tileCount(), 12u);
}

TEST(ShadowAtlas, LargeAreaLightByACoarseGridOrOneFilteredMap)
{
    const std::string light = outside + "area_light <2, 0, 0>, <0, 0, 2>, 9, 9";
    const auto grid = render(light, 0);
    ASSERT_NE(grid->atlas, nullptr);
    EXPECT_EQ(grid->atlas->tileCount(), 64u); // 8×8 of the 9×9, one fitted map each
    builder::BuildOptions filtered;
    filtered.filteredLargeAreas = true;
    const auto one = render(light, 0, filtered);
    ASSERT_NE(one->atlas, nullptr);
    EXPECT_EQ(one->atlas->tileCount(), 1u);
}

TEST(ShadowAtlas, ParallelLightGetsOneOrthographicMap)
{
    const auto r = render(outside + "parallel point_at 0", 0);
    ASSERT_NE(r->atlas, nullptr);
    EXPECT_EQ(r->atlas->tileCount(), 1u);
}

TEST(ShadowAtlas, ShadowlessLightsAndShadowsOffBuildNoTechnique)
{
    const auto r = render(outside + "shadowless", 0);
    EXPECT_EQ(r->atlas, nullptr);
    EXPECT_EQ(r->result.objects, r->result.root.get());
    builder::BuildOptions off;
    off.shadows = false;
    const auto o = render(outside, 0, off);
    EXPECT_EQ(o->atlas, nullptr);
}
