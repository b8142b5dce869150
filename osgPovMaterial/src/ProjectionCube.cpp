// SPDX-License-Identifier: MIT
#include <osgPovMaterial/ProjectionCube>

#include "CubeFaces.h"
#include "ScreenTriangle.h"
#include "ShaderSources.h"

#include <osgPovMaterial/ParamsRecord>

#include <osg/Depth>
#include <osg/Geode>
#include <osg/Program>
#include <osg/Texture2D>

namespace osgPovMaterial
{

ProjectionCube::ProjectionCube(const osg::Vec3d& eye, osg::Image* rays, unsigned faces, int size,
                               double nearDistance, double farDistance, const osg::Vec4& background,
                               bool floatFaces)
{
    // The faces hold what the framebuffer would.
    _texture = new osg::TextureCubeMap;
    _texture->setTextureSize(size, size);
    _texture->setInternalFormat(floatFaces ? GL_RGBA32F_ARB : GL_RGBA8);
    _texture->setSourceFormat(GL_RGBA);
    _texture->setSourceType(floatFaces ? GL_FLOAT : GL_UNSIGNED_BYTE);
    // A ray between texel centres reads their blend: 1.5 to 2 dB nearer POV-Ray's single ray
    // per pixel than the nearest texel is (tests/image/CameraImageTest.cpp, 2 texels a pixel).
    _texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::LINEAR);
    _texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::LINEAR);
    _texture->setWrap(osg::Texture::WRAP_S, osg::Texture::CLAMP_TO_EDGE);
    _texture->setWrap(osg::Texture::WRAP_T, osg::Texture::CLAMP_TO_EDGE);
    _texture->setWrap(osg::Texture::WRAP_R, osg::Texture::CLAMP_TO_EDGE);

    _passes = new osg::Group;
    _passes->setName("osgPovMaterial projection cube");
    for (unsigned k = 0; k < 6; ++k)
    {
        if ((faces & (1u << k)) == 0)
        {
            continue;
        }
        osg::ref_ptr<osg::Camera> camera =
            createCubeFaceCamera(*_texture, cubeFaces[k], eye, nearDistance, farDistance, size);
        camera->setName("osgPovMaterial projection face");
        camera->setUserValue(projectionFaceKey, true);
        camera->setClearColor(background);
        _passes->addChild(camera.get());
        _cameras.push_back(camera);
    }

    osg::ref_ptr<osg::Texture2D> directions = new osg::Texture2D(rays);
    directions->setInternalFormat(GL_RGBA32F_ARB);
    directions->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);
    directions->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);
    directions->setWrap(osg::Texture::WRAP_S, osg::Texture::CLAMP_TO_EDGE);
    directions->setWrap(osg::Texture::WRAP_T, osg::Texture::CLAMP_TO_EDGE);
    directions->setResizeNonPowerOfTwoHint(false);

    osg::ref_ptr<osg::Program> program = new osg::Program;
    program->setName("osgPovMaterial projection");
    program->addShader(new osg::Shader(osg::Shader::VERTEX, shaders::pov_projection_vert));
    program->addShader(new osg::Shader(osg::Shader::FRAGMENT, shaders::pov_projection_frag));
    osg::ref_ptr<osg::Geometry> triangle = createScreenTriangle();
    osg::StateSet* ss = triangle->getOrCreateStateSet();
    ss->setAttributeAndModes(program.get(), osg::StateAttribute::ON);
    ss->setTextureAttributeAndModes(0, directions.get(), osg::StateAttribute::ON);
    ss->setTextureAttributeAndModes(1, _texture.get(), osg::StateAttribute::ON);
    ss->addUniform(new osg::Uniform("povRayDirections", 0));
    ss->addUniform(new osg::Uniform("povProjectionCube", 1));
    ss->setAttributeAndModes(new osg::Depth(osg::Depth::ALWAYS, 0.0, 1.0, false),
                             osg::StateAttribute::ON);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->setName("osgPovMaterial projection screen");
    geode->addDrawable(triangle.get());
    geode->setCullingActive(false);
    _screen = geode;
}

} // namespace osgPovMaterial
