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
#include <string>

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
osg::ref_ptr<osg::Texture2D> createBlackAtlas()
{
    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(1, 1, 1, GL_RGBA, GL_FLOAT);
    std::fill_n(reinterpret_cast<float*>(image->data()), 4, 0.0f);
    osg::ref_ptr<osg::Texture2D> atlas = new osg::Texture2D(image.get());
    atlas->setInternalFormat(GL_RGBA16F_ARB);
    atlas->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);
    atlas->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);
    return atlas;
}

/// A bounce's irradiance: a row of six faces per probe, half floats, linear within a face (the
/// reader keeps to a face's texel centres).
osg::ref_ptr<osg::Texture2D> createIrradianceAtlas(int probes)
{
    osg::ref_ptr<osg::Texture2D> atlas = new osg::Texture2D;
    atlas->setTextureSize(6 * RadiosityGather::irradianceFaceSize,
                          probes * RadiosityGather::irradianceFaceSize);
    setReflectionTarget(*atlas);
    atlas->setResizeNonPowerOfTwoHint(false);
    return atlas;
}

/// A pass that writes face `k` of `target`: each texel the gathered light along its direction
/// from the scene cube bound on unit 0.
osg::ref_ptr<osg::Camera> createGatherCamera(osg::Texture2D& target, int probe, unsigned k,
                                             osg::Program& program, osg::TextureCubeMap& source,
                                             const RadiosityGather::Settings& settings)
{
    osg::ref_ptr<osg::Camera> camera = new osg::Camera;
    camera->setName("osgPovMaterial radiosity gather");
    camera->setRenderOrder(osg::Camera::PRE_RENDER);
    camera->setRenderTargetImplementation(osg::Camera::FRAME_BUFFER_OBJECT);
    camera->attach(osg::Camera::COLOR_BUFFER, &target);
    // No implicit depth buffer: it would be sized to the viewport and clip the atlas.
    camera->setImplicitBufferAttachmentMask(0, 0);
    const int size = RadiosityGather::irradianceFaceSize;
    camera->setViewport(static_cast<int>(k) * size, probe * size, size, size);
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

RadiosityGather::RadiosityGather(const std::vector<osg::Vec3d>& centres, double nearDistance,
                                 double farDistance, const Settings& settings)
    : _centres(centres)
{
    if (_centres.empty())
    {
        _centres.emplace_back(0.0, 0.0, 0.0);
    }
    if (_centres.size() > static_cast<std::size_t>(maxProbes))
    {
        _centres.resize(maxProbes);
    }
    // The probes blend over their mean distance to the nearest other probe.
    double spacing = 0.0;
    for (std::size_t i = 0; i < _centres.size() && _centres.size() > 1; ++i)
    {
        double nearest = HUGE_VAL;
        for (std::size_t j = 0; j < _centres.size(); ++j)
        {
            if (i != j)
            {
                nearest = std::min(nearest, (_centres[i] - _centres[j]).length());
            }
        }
        spacing += nearest / static_cast<double>(_centres.size());
    }
    _blend = static_cast<float>(spacing > 0.0 ? spacing : 1.0);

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

    const int probes = static_cast<int>(_centres.size());
    osg::ref_ptr<osg::Texture2D> previous = createBlackAtlas();
    const int bounces = std::clamp(settings.bounces, 1, 20);
    for (int bounce = 0; bounce < bounces; ++bounce)
    {
        // The scene as a radiosity ray sees it from each probe, lit by the previous bounce.
        osg::ref_ptr<osg::Group> scenePasses = new osg::Group;
        bind(*scenePasses->getOrCreateStateSet(), previous.get());
        osg::ref_ptr<osg::Texture2D> irradiance = createIrradianceAtlas(probes);
        std::vector<osg::ref_ptr<osg::Camera>> gathers;
        for (int probe = 0; probe < probes; ++probe)
        {
            osg::ref_ptr<osg::TextureCubeMap> scene = createFloatCube(sceneFaceSize);
            for (const CubeFace& f : cubeFaces)
            {
                osg::ref_ptr<osg::Camera> camera = createCubeFaceCamera(
                    *scene, f, _centres[probe], nearDistance, farDistance, sceneFaceSize);
                camera->setName("osgPovMaterial radiosity pass");
                camera->setUserValue(radiosityPassKey, true);
                scenePasses->addChild(camera.get());
                _sceneCameras.push_back(camera);
            }
            // Its light gathered along every direction.
            for (unsigned k = 0; k < 6; ++k)
            {
                gathers.push_back(
                    createGatherCamera(*irradiance, probe, k, *gather, *scene, settings));
            }
        }
        _passes->addChild(scenePasses.get());
        for (const osg::ref_ptr<osg::Camera>& camera : gathers)
        {
            _passes->addChild(camera.get());
        }
        _irradiance.push_back(irradiance);
        previous = irradiance;
    }
}

void RadiosityGather::bind(osg::StateSet& ss, osg::Texture2D* irradiance) const
{
    ss.setTextureAttribute(MaterialLibrary::radiosityUnit, irradiance, osg::StateAttribute::ON);
    ss.removeUniform("povRadiosity");
    ss.addUniform(
        new osg::Uniform("povRadiosity", static_cast<int>(MaterialLibrary::radiosityUnit)));
    ss.removeUniform("povRadiosityProbe");
    osg::ref_ptr<osg::Uniform> probes = new osg::Uniform(
        osg::Uniform::FLOAT_VEC4, "povRadiosityProbe", static_cast<int>(_centres.size()));
    for (std::size_t i = 0; i < _centres.size(); ++i)
    {
        probes->setElement(static_cast<unsigned>(i), osg::Vec4(osg::Vec3(_centres[i]), _blend));
    }
    ss.addUniform(probes.get());
}

void RadiosityGather::applyTo(osg::StateSet& ss) const
{
    ss.setDefine("POV_RADIOSITY");
    ss.setDefine("POV_RADIOSITY_PROBES", std::to_string(_centres.size()));
    bind(ss, irradiance());
}

void RadiosityGather::setDynamic(bool dynamic)
{
    _passes->setCullCallback(dynamic ? nullptr : _once.get());
}

} // namespace osgPovMaterial
