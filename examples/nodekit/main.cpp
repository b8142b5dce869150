// SPDX-License-Identifier: MIT
// nodekit_example: a scene built in C++ with the osgPovMaterial node kit, no .pov file: a
// phong-shaded sphere over a checkered floor under one point light, in POV-Ray's finish and
// light model, rendered headless into a PNG.
//
//   nodekit_example OUT.png [WIDTH HEIGHT]
#include "OffscreenRenderer.h"

#include <osgPovMaterial/MaterialLibrary>

#include <osg/ClearNode>
#include <osg/Geode>
#include <osg/Shape>
#include <osg/ShapeDrawable>
#include <osgDB/WriteFile>

#include <cstdlib>
#include <iostream>
#include <string>

namespace
{

/// A shape's triangles, with the normals the surface program reads.
osg::ref_ptr<osg::Geometry> shapeGeometry(osg::Shape* shape)
{
    osg::ref_ptr<osg::TessellationHints> hints = new osg::TessellationHints;
    hints->setDetailRatio(4.0f);
    osg::ref_ptr<osg::ShapeDrawable> drawable = new osg::ShapeDrawable(shape, hints.get());
    drawable->setUseDisplayList(false);
    drawable->setUseVertexBufferObjects(true);
    return drawable;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 2 && argc != 4)
    {
        std::cerr << "usage: nodekit_example OUT.png [WIDTH HEIGHT]\n";
        return 2;
    }
    const int width = argc == 4 ? std::atoi(argv[2]) : 320;
    const int height = argc == 4 ? std::atoi(argv[3]) : 240;

    osg::ref_ptr<osgPovMaterial::MaterialLibrary> materials = new osgPovMaterial::MaterialLibrary;
    osgPovMaterial::SceneShading shading;
    osgPovMaterial::LightParams light;
    light.position.set(-4.0f, -6.0f, 8.0f); // OSG's axes here: z up
    shading.lights.push_back(light);

    osg::ref_ptr<osg::ClearNode> root = new osg::ClearNode;
    root->setClearColor(osg::Vec4(0.1f, 0.1f, 0.1f, 1.0f));
    root->setStateSet(materials->createSceneStateSet(shading).get());
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    root->addChild(geode.get());

    osgPovMaterial::MaterialParams red;
    red.pigment.set(0.9f, 0.2f, 0.1f);
    red.phong = 0.8f;
    red.phongSize = 60.0f;
    osg::ref_ptr<osg::Geometry> sphere =
        shapeGeometry(new osg::Sphere(osg::Vec3(0.0f, 0.0f, 0.5f), 1.0f));
    materials->applyMaterial(*sphere, red);
    geode->addDrawable(sphere.get());

    osgPovMaterial::MaterialParams floor;
    floor.pattern.kind = osgPovMaterial::PatternParams::Kind::Checker;
    floor.pattern.colors = {osg::Vec4(0.9f, 0.9f, 0.9f, 0.0f), osg::Vec4(0.2f, 0.4f, 0.2f, 0.0f)};
    floor.pattern.transmits = {0.0f, 0.0f};
    osg::ref_ptr<osg::Geometry> ground =
        shapeGeometry(new osg::Box(osg::Vec3(0.0f, 0.0f, -0.55f), 12.0f, 12.0f, 0.1f));
    materials->applyMaterial(*ground, floor);
    geode->addDrawable(ground.get());

    osgPov::headless::RenderRequest request;
    request.scene = root;
    request.view = osg::Matrixd::lookAt(osg::Vec3d(0.0, -6.0, 2.0), osg::Vec3d(0.0, 0.0, 0.3),
                                        osg::Vec3d(0.0, 0.0, 1.0));
    request.projection = osg::Matrixd::perspective(40.0, double(width) / height, 0.1, 100.0);
    request.width = width;
    request.height = height;
    request.frames = 1;
    const osgPov::headless::RenderOutput out = osgPov::headless::renderOffscreen(request);
    if (!out.image)
    {
        std::cerr << "nodekit_example: " << out.error << '\n';
        return 1;
    }
    if (!osgDB::writeImageFile(*out.image, argv[1]))
    {
        std::cerr << "nodekit_example: cannot write " << argv[1] << '\n';
        return 1;
    }
    std::cout << "wrote " << argv[1] << " (" << width << "x" << height << ", "
              << materials->materialCount() << " materials)\n";
    return 0;
}
