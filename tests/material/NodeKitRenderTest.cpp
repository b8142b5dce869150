// SPDX-License-Identifier: MIT
// The node kit used from C++ alone: a MaterialLibrary scene rendered headless gives, at a
// pixel whose geometry is known, the colour of POV-Ray's formulas (pov-model.md §1): a
// sphere seen nearly head-on with the light at the eye, whose pixel is traced here on the CPU:
// P·(ambient + diffuse·N·L) + phong·(R·L)^phong_size, encoded as sRGB. Media volumes likewise:
// the background through an absorbing box, e^(−σ·length), and an emitting sphere under a scale.
#include "OffscreenRenderer.h"

#include <osgPovMaterial/MaterialLibrary>
#include <osgPovMaterial/ProjectionCube>

#include <osg/ClearNode>
#include <osg/Geode>
#include <osg/ShapeDrawable>

#include <gtest/gtest.h>

#include <cmath>

namespace
{

double srgb(double linear)
{
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

/// The image's pixel (x, y from the top), channel c, in 8-bit levels.
int level(const osg::Image& image, int x, int y, int c)
{
    return image.data(x, image.t() - 1 - y)[c];
}

/// The scene from (0, −5, 0) towards the origin, 30° wide, at 64×64.
osg::ref_ptr<osg::Image> renderRoot(osg::Node* root)
{
    osgPov::headless::RenderRequest request;
    request.scene = root;
    request.view =
        osg::Matrixd::lookAt(osg::Vec3d(0.0, -5.0, 0.0), osg::Vec3d(), osg::Vec3d(0.0, 0.0, 1.0));
    request.projection = osg::Matrixd::perspective(30.0, 1.0, 0.5, 50.0);
    request.width = 64;
    request.height = 64;
    request.frames = 1;
    const osgPov::headless::RenderOutput out = osgPov::headless::renderOffscreen(request);
    EXPECT_TRUE(out.image) << out.error;
    return out.image;
}

osg::ref_ptr<osg::Image> render(const osgPovMaterial::MaterialParams& material)
{
    osg::ref_ptr<osgPovMaterial::MaterialLibrary> lib = new osgPovMaterial::MaterialLibrary;
    osgPovMaterial::SceneShading shading;
    osgPovMaterial::LightParams light;
    light.position.set(0.0f, -5.0f, 0.0f); // at the eye
    shading.lights.push_back(light);
    osg::ref_ptr<osg::ClearNode> root = new osg::ClearNode;
    root->setClearColor(osg::Vec4(0.2f, 0.4f, 0.6f, 1.0f));
    root->setStateSet(lib->createSceneStateSet(shading).get());
    osg::ref_ptr<osg::ShapeDrawable> sphere =
        new osg::ShapeDrawable(new osg::Sphere(osg::Vec3(), 1.0f));
    sphere->setUseDisplayList(false);
    sphere->setUseVertexBufferObjects(true);
    lib->applyMaterial(*sphere, material);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(sphere.get());
    root->addChild(geode.get());
    return renderRoot(root);
}

} // namespace

TEST(NodeKitRender, SpherePixelHasPovRaysColour)
{
    osgPovMaterial::MaterialParams m;
    m.pigment.set(0.5f, 0.25f, 0.125f);
    m.phong = 0.2f;
    const osg::ref_ptr<osg::Image> image = render(m);
    ASSERT_TRUE(image);
    // The ray through the centre of pixel (32, 32) from the top, traced here: eye (0, −5, 0),
    // 30° vertical field, square image; it meets the unit sphere a little off head-on.
    const double t = std::tan(osg::DegreesToRadians(15.0));
    osg::Vec3d D(t * (32.5 / 32.0 - 1.0), 1.0, t * (1.0 - 32.5 / 32.0));
    D.normalize();
    const osg::Vec3d eye(0.0, -5.0, 0.0);
    const double b = eye * D;
    const double along = -b - std::sqrt(b * b - (eye * eye - 1.0));
    const osg::Vec3d N = eye + D * along; // on the unit sphere: its own normal
    osg::Vec3d L = eye - N;
    L.normalize();
    const osg::Vec3d R = D - N * (2.0 * (D * N));
    const double diffuse = N * L;
    const double phong = m.phong * std::pow(R * L, m.phongSize);
    for (int c = 0; c < 3; ++c)
    {
        const double linear = m.pigment[c] * (m.ambient[c] + m.diffuse * diffuse) + phong;
        EXPECT_NEAR(level(*image, 32, 32, c), 255.0 * srgb(linear), 1.0) << "channel " << c;
    }
    // The clear colour where no surface is, as it was set (it is the root's, not encoded).
    EXPECT_NEAR(level(*image, 0, 0, 0), 0.2 * 255.0, 1.0);
    EXPECT_NEAR(level(*image, 0, 0, 2), 0.6 * 255.0, 1.0);
}

TEST(NodeKitRender, TransparentSurfaceShowsTheClearColourThrough)
{
    // Its far and near sides each let half through: C_far·½ + C_near + ¼·background.
    osgPovMaterial::MaterialParams glass;
    glass.pigment.set(1.0f, 1.0f, 1.0f);
    glass.transmit = 0.5f;
    glass.diffuse = 0.0f;
    glass.ambient.set(0.2f, 0.2f, 0.2f);
    const osg::ref_ptr<osg::Image> image = render(glass);
    ASSERT_TRUE(image);
    // Each side: ambient 0.2 × opacity 0.5 = 0.1; the background is decoded from its levels.
    const double background[3] = {0.2, 0.4, 0.6};
    for (int c = 0; c < 3; ++c)
    {
        const double bg = std::pow((background[c] + 0.055) / 1.055, 2.4);
        const double linear = 0.1 + 0.5 * (0.1 + 0.5 * bg);
        EXPECT_NEAR(level(*image, 32, 32, c), 255.0 * srgb(linear), 2.0) << "channel " << c;
    }
}

namespace
{

/// The background's working value behind pixel levels set as the clear colour (0.2, 0.4, 0.6).
double clearColourLinear(int c)
{
    const double background[3] = {0.2, 0.4, 0.6};
    return std::pow((background[c] + 0.055) / 1.055, 2.4);
}

osg::ref_ptr<osg::Image> renderMedia(const osgPovMaterial::MediaVolumeParams& volume)
{
    osg::ref_ptr<osgPovMaterial::MaterialLibrary> lib = new osgPovMaterial::MaterialLibrary;
    osgPovMaterial::SceneShading shading;
    osg::ref_ptr<osg::ClearNode> root = new osg::ClearNode;
    root->setClearColor(osg::Vec4(0.2f, 0.4f, 0.6f, 1.0f));
    root->setStateSet(lib->createSceneStateSet(shading).get());
    root->addChild(lib->createMedia(volume).get());
    return renderRoot(root);
}

} // namespace

TEST(NodeKitRender, AbsorbingMediaDimWhatLiesBehind)
{
    // A box 2 deep along the view: the background through e^(−σ·2), channel by channel.
    osgPovMaterial::MediaVolumeParams volume;
    volume.solids.front().shape = osgPovMaterial::MediaSolid::Shape::Box;
    osgPovMaterial::MediaParams media;
    media.absorption.set(0.25f, 0.5f, 1.0f);
    volume.media.push_back(media);
    const osg::ref_ptr<osg::Image> image = renderMedia(volume);
    ASSERT_TRUE(image);
    for (int c = 0; c < 3; ++c)
    {
        const double linear = clearColourLinear(c) * std::exp(-2.0 * media.absorption[c]);
        EXPECT_NEAR(level(*image, 32, 32, c), 255.0 * srgb(linear), 1.0) << "channel " << c;
        // Outside the box the background is untouched.
        EXPECT_NEAR(level(*image, 0, 0, c), 255.0 * srgb(clearColourLinear(c)), 1.0);
    }
}

TEST(NodeKitRender, EmittingMediaFollowTheirContainersTransform)
{
    // A unit sphere scaled by 2: the central ray crosses 4 units of density 0.5.
    osgPovMaterial::MediaVolumeParams volume;
    volume.toWorld = osg::Matrixd::scale(2.0, 2.0, 2.0);
    volume.solids.front().toWorld = volume.toWorld;
    osgPovMaterial::MediaParams media;
    media.emission.set(0.05f, 0.1f, 0.025f);
    osgPovMaterial::MediaParams::Density half;
    half.solid.set(0.5f, 0.5f, 0.5f);
    media.densities.push_back(half);
    volume.media.push_back(media);
    const osg::ref_ptr<osg::Image> image = renderMedia(volume);
    ASSERT_TRUE(image);
    for (int c = 0; c < 3; ++c)
    {
        const double linear = clearColourLinear(c) + 0.5 * media.emission[c] * 4.0;
        EXPECT_NEAR(level(*image, 32, 32, c), 255.0 * srgb(linear), 1.5) << "channel " << c;
    }
}

TEST(NodeKitRender, MediaInADifferenceSkipWhatIsTakenAway)
{
    // A box 2 deep less a sphere of radius 0.5 at its centre: the central ray crosses 1 unit.
    osgPovMaterial::MediaVolumeParams volume;
    volume.combine = osgPovMaterial::MediaVolumeParams::Combine::Difference;
    volume.solids.front().shape = osgPovMaterial::MediaSolid::Shape::Box;
    osgPovMaterial::MediaSolid hole;
    hole.radius = 0.5f;
    volume.solids.push_back(hole);
    osgPovMaterial::MediaParams media;
    media.absorption.set(1.0f, 0.5f, 2.0f);
    volume.media.push_back(media);
    const osg::ref_ptr<osg::Image> image = renderMedia(volume);
    ASSERT_TRUE(image);
    for (int c = 0; c < 3; ++c)
    {
        const double linear = clearColourLinear(c) * std::exp(-1.0 * media.absorption[c]);
        EXPECT_NEAR(level(*image, 32, 32, c), 255.0 * srgb(linear), 1.0) << "channel " << c;
    }
}

namespace
{

/// An unlit sphere (ambient 1, diffuse 0) of `colour` under the scene's state.
osg::ref_ptr<osg::Geode> glowingSphere(osgPovMaterial::MaterialLibrary& lib,
                                       const osg::Vec3& centre, const osg::Vec3& colour)
{
    osg::ref_ptr<osg::ShapeDrawable> sphere = new osg::ShapeDrawable(new osg::Sphere(centre, 3.0f));
    sphere->setUseDisplayList(false);
    sphere->setUseVertexBufferObjects(true);
    osgPovMaterial::MaterialParams m;
    m.pigment = colour;
    m.ambient.set(1.0f, 1.0f, 1.0f);
    m.diffuse = 0.0f;
    lib.applyMaterial(*sphere, m);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(sphere.get());
    return geode;
}

} // namespace

TEST(NodeKitRender, ProjectionCubeAveragesAPixelsRaysAndLeavesOtherPassesPixels)
{
    // Around the origin: a red sphere along +x and a blue one along −x. A 2 × 2 image of two
    // rays a pixel (two layers, row 0 the image's bottom): top left both +x, top right +x and
    // −x, bottom left another pass's pixel (alpha −1), bottom right no ray at all.
    osg::ref_ptr<osgPovMaterial::MaterialLibrary> lib = new osgPovMaterial::MaterialLibrary;
    osgPovMaterial::SceneShading shading;
    osg::ref_ptr<osg::ClearNode> root = new osg::ClearNode;
    root->setClearColor(osg::Vec4(0.2f, 0.4f, 0.6f, 1.0f));
    root->setStateSet(lib->createSceneStateSet(shading).get());
    osg::ref_ptr<osg::Image> rays = new osg::Image;
    rays->allocateImage(2, 4, 1, GL_RGBA, GL_FLOAT);
    const auto set = [&](int column, int row, int layer, const osg::Vec4& ray)
    {
        auto* texel = reinterpret_cast<float*>(rays->data(column, layer * 2 + (1 - row)));
        for (int c = 0; c < 4; ++c)
        {
            texel[c] = ray[c];
        }
    };
    const osg::Vec4 plusX(1, 0, 0, 1), minusX(-1, 0, 0, 1), elsewhere(0, 0, 0, -1),
        none(0, 0, 0, 0);
    for (int layer = 0; layer < 2; ++layer)
    {
        set(0, 0, layer, plusX);
        set(1, 0, layer, layer == 0 ? plusX : minusX);
        set(0, 1, layer, elsewhere);
        set(1, 1, layer, none);
    }
    osg::ref_ptr<osgPovMaterial::ProjectionCube> cube = new osgPovMaterial::ProjectionCube(
        osg::Vec3d(), rays.get(), 64, 0.1, 100.0, osg::Vec4(0, 0, 0, 1), false, 2);
    const osg::ref_ptr<osg::Geode> red = glowingSphere(*lib, {8, 0, 0}, {1.0f, 0.0f, 0.0f});
    const osg::ref_ptr<osg::Geode> blue = glowingSphere(*lib, {-8, 0, 0}, {0.0f, 0.0f, 1.0f});
    for (const osg::ref_ptr<osg::Camera>& face : cube->cameras())
    {
        face->addChild(red.get());
        face->addChild(blue.get());
    }
    // Only the two faces some ray reads are rendered.
    EXPECT_EQ(cube->cameras().size(), 2u);
    root->addChild(cube->passes());
    root->addChild(cube->screen());
    const osg::ref_ptr<osg::Image> image = renderRoot(root);
    ASSERT_TRUE(image);
    EXPECT_NEAR(level(*image, 16, 16, 0), 255.0, 1.0); // red
    EXPECT_NEAR(level(*image, 16, 16, 2), 0.0, 1.0);
    EXPECT_NEAR(level(*image, 48, 16, 0), 127.5, 1.0); // half red, half blue
    EXPECT_NEAR(level(*image, 48, 16, 2), 127.5, 1.0);
    EXPECT_NEAR(level(*image, 16, 48, 0), 0.2 * 255.0, 1.0); // left to the clear colour
    EXPECT_NEAR(level(*image, 16, 48, 2), 0.6 * 255.0, 1.0);
    for (int c = 0; c < 3; ++c)
    {
        EXPECT_NEAR(level(*image, 48, 48, c), 0.0, 1.0) << "no ray: black";
    }
}
