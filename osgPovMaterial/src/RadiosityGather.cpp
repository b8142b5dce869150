// SPDX-License-Identifier: MIT
#include <osgPovMaterial/RadiosityGather>

#include "CubeFaces.h"
#include "MirrorPass.h"
#include "ScreenTriangle.h"
#include "ShaderSources.h"

#include <osgPovMaterial/MaterialLibrary>
#include <osgPovMaterial/ParamsRecord>

#include <osg/Depth>
#include <osg/Geode>
#include <osg/Image>
#include <osg/Program>
#include <osg/Uniform>

#include <algorithm>
#include <cmath>

namespace osgPovMaterial
{

namespace
{

/// A cube of half floats, linear and clamped: the scene cube and the irradiance cubes.
osg::ref_ptr<osg::TextureCubeMap> createFloatCube(int size)
{
    osg::ref_ptr<osg::TextureCubeMap> cube = new osg::TextureCubeMap;
    cube->setTextureSize(size, size);
    setReflectionTarget(*cube);
    return cube;
}

/// What the first bounce's surfaces gather: nothing.
osg::ref_ptr<osg::TextureCubeMap> createBlackCube()
{
    osg::ref_ptr<osg::TextureCubeMap> cube = new osg::TextureCubeMap;
    for (unsigned face = 0; face < 6; ++face)
    {
        osg::ref_ptr<osg::Image> image = new osg::Image;
        image->allocateImage(1, 1, 1, GL_RGBA, GL_FLOAT);
        std::fill_n(reinterpret_cast<float*>(image->data()), 4, 0.0f);
        cube->setImage(face, image.get());
    }
    cube->setInternalFormat(GL_RGBA16F_ARB);
    cube->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);
    cube->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);
    return cube;
}

/// A pass that writes face `k` of `target`: each texel the gathered light along its direction
/// from the scene cube bound on unit 0.
osg::ref_ptr<osg::Camera> createGatherCamera(osg::TextureCubeMap& target, unsigned k,
                                             osg::Program& program, osg::TextureCubeMap& source,
                                             const RadiosityGather::Settings& settings)
{
    osg::ref_ptr<osg::Camera> camera = new osg::Camera;
    camera->setName("osgPovMaterial radiosity gather");
    camera->setRenderOrder(osg::Camera::PRE_RENDER);
    camera->setRenderTargetImplementation(osg::Camera::FRAME_BUFFER_OBJECT);
    camera->attach(osg::Camera::COLOR_BUFFER, &target, 0, cubeFaces[k].face);
    camera->setViewport(0, 0, RadiosityGather::irradianceFaceSize,
                        RadiosityGather::irradianceFaceSize);
    camera->setClearMask(0); // every texel is written
    camera->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
    camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(createScreenTriangle().get());
    geode->setCullingActive(false);
    camera->addChild(geode.get());
    osg::StateSet* ss = camera->getOrCreateStateSet();
    ss->setAttributeAndModes(&program, osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE);
    ss->setAttributeAndModes(new osg::Depth(osg::Depth::ALWAYS, 0.0, 1.0, false),
                             osg::StateAttribute::ON);
    ss->setTextureAttribute(0, &source, osg::StateAttribute::ON);
    ss->addUniform(new osg::Uniform("povGatherSource", 0));
    // The texel at (s, t) of a face lies along axis + (2s − 1)·(axis × up) + (2t − 1)·up
    // (OpenGL 4.6 Table 8.19, the frame cubeFaces renders the faces with).
    const CubeFace& f = cubeFaces[k];
    ss->addUniform(new osg::Uniform("povGatherAxis", osg::Vec3(f.axis)));
    ss->addUniform(new osg::Uniform("povGatherS", osg::Vec3(f.axis ^ f.up)));
    ss->addUniform(new osg::Uniform("povGatherT", osg::Vec3(f.up)));
    // The mean over a cosine-weighted hemisphere is the irradiance over π.
    ss->addUniform(
        new osg::Uniform("povGatherScale", static_cast<float>(settings.brightness / M_PI)));
    ss->addUniform(new osg::Uniform("povGatherGray", settings.grayThreshold));
    return camera;
}

} // namespace

RadiosityGather::RadiosityGather(const osg::Vec3d& centre, double nearDistance, double farDistance,
                                 const Settings& settings)
    : _centre(centre)
{
    _passes = new osg::Group;
    _passes->setName("osgPovMaterial radiosity");
    _once = new FirstFrameOnly;
    _passes->setCullCallback(_once.get());
    // The scene passes read working colours and start their rays at the centre (no plane).
    osg::StateSet* ss = _passes->getOrCreateStateSet();
    ss->setDefine("POV_MIRROR");
    ss->addUniform(new osg::Uniform("povMirrorPlane", osg::Vec4(0.0f, 0.0f, 0.0f, -1.0f)));

    osg::ref_ptr<osg::Program> gather = new osg::Program;
    gather->setName("osgPovMaterial radiosity gather");
    gather->addShader(new osg::Shader(osg::Shader::VERTEX, shaders::pov_projection_vert));
    gather->addShader(new osg::Shader(osg::Shader::FRAGMENT, shaders::pov_radiosity_gather_frag));

    osg::ref_ptr<osg::TextureCubeMap> previous = createBlackCube();
    const int bounces = std::clamp(settings.bounces, 1, 20);
    for (int bounce = 0; bounce < bounces; ++bounce)
    {
        // The scene as a radiosity ray sees it, lit by the previous bounce.
        osg::ref_ptr<osg::TextureCubeMap> scene = createFloatCube(sceneFaceSize);
        osg::ref_ptr<osg::Group> scenePasses = new osg::Group;
        scenePasses->getOrCreateStateSet()->setTextureAttribute(MaterialLibrary::radiosityUnit,
                                                                previous.get());
        for (const CubeFace& f : cubeFaces)
        {
            osg::ref_ptr<osg::Camera> camera =
                createCubeFaceCamera(*scene, f, centre, nearDistance, farDistance, sceneFaceSize);
            camera->setName("osgPovMaterial radiosity pass");
            camera->setUserValue(radiosityPassKey, true);
            scenePasses->addChild(camera.get());
            _sceneCameras.push_back(camera);
        }
        _passes->addChild(scenePasses.get());
        // Its light gathered along every direction.
        osg::ref_ptr<osg::TextureCubeMap> irradiance = createFloatCube(irradianceFaceSize);
        for (unsigned k = 0; k < 6; ++k)
        {
            _passes->addChild(createGatherCamera(*irradiance, k, *gather, *scene, settings));
        }
        _irradiance.push_back(irradiance);
        previous = irradiance;
    }
}

void RadiosityGather::applyTo(osg::StateSet& ss) const
{
    ss.setDefine("POV_RADIOSITY");
    ss.setTextureAttribute(MaterialLibrary::radiosityUnit, irradiance(), osg::StateAttribute::ON);
    ss.addUniform(
        new osg::Uniform("povRadiosity", static_cast<int>(MaterialLibrary::radiosityUnit)));
}

void RadiosityGather::setDynamic(bool dynamic)
{
    _passes->setCullCallback(dynamic ? nullptr : _once.get());
}

} // namespace osgPovMaterial
