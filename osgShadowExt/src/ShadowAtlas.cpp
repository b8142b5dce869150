// SPDX-License-Identifier: MIT
#include <osgShadowExt/ShadowAtlas>

#include "ShadowShaderSources.h"
#include "ShadowTiles.h"

#include <osg/BlendEquation>
#include <osg/BlendFunc>
#include <osg/Texture>
#include <osgShadow/ShadowedScene>
#include <osgUtil/CullVisitor>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <string>

namespace osgShadowExt
{

namespace
{

unsigned nextPowerOfTwo(unsigned v)
{
    unsigned p = 1;
    while (p < v)
    {
        p <<= 1;
    }
    return p;
}

void setVec4(osg::StateSet& ss, const char* name, unsigned index, const osg::Vec4& v)
{
    ss.getUniform(name)->setElement(index, v);
}

/// The samples one light's maps are made for, and how the receiver averages them.
struct LightSampling
{
    /// Offsets from the light's position and weights (shadowSamples()).
    std::vector<osg::Vec4d> samples{osg::Vec4d(0.0, 0.0, 0.0, 1.0)};
    /// povShadowGrid: n1, n2, adaptive, and 1 where adaptive is below the grid's depth.
    osg::Vec4 grid{1.0f, 1.0f, 100.0f, 0.0f};
    /// > 0: one filtered map for a disc light of this radius (LargeAreaMethod::Filtered).
    float filteredRadius = 0.0f;
};

LightSampling sampleLight(const ShadowLight& l, const ShadowSettings& settings,
                          const osg::BoundingBox& casters)
{
    LightSampling out;
    if (l.kind == ShadowLight::Kind::Parallel)
    {
        return out; // an area grid does not soften a parallel light: one map at its location
    }
    const unsigned count = static_cast<unsigned>(std::max(l.size1, 1) * std::max(l.size2, 1));
    if (count > settings.getMaxAreaSamples() &&
        settings.getLargeAreaMethod() == ShadowSettings::LargeAreaMethod::Filtered)
    {
        // The disc with the grid's RMS radius: a square of side a has a / √6, a disc of
        // radius r has r / √2.
        const double a2 = 0.5 * (l.axis1.length2() + l.axis2.length2());
        out.filteredRadius = static_cast<float>(std::sqrt(a2 / 3.0));
        return out;
    }
    ShadowLight facing = l;
    if (l.orient && casters.valid())
    {
        orientedAxes(osg::Vec3d(casters.center()) - l.position, l.axis1.length(), facing.axis1,
                     facing.axis2);
    }
    int n1 = 1;
    int n2 = 1;
    shadowGrid(facing, settings.getMaxAreaSamples(), n1, n2);
    out.samples = areaLightSamples(facing.axis1, facing.axis2, n1, n2, facing.circular);
    const bool partial = l.adaptive < subdivisionDepth(std::max(n1, n2));
    out.grid = osg::Vec4(float(n1), float(n2), float(l.adaptive), partial ? 1.0f : 0.0f);
    return out;
}

} // namespace

ShadowAtlas::ShadowAtlas() : _settings(new ShadowSettings) {}

ShadowAtlas::ShadowAtlas(const ShadowAtlas& other, const osg::CopyOp& copyop)
    : osgShadow::ShadowTechnique(other, copyop), _lights(other._lights),
      _casterBounds(other._casterBounds), _settings(other._settings),
      _transmitMask(other._transmitMask)
{
}

void ShadowAtlas::setTransmitsShadowTraversalMask(unsigned mask)
{
    _transmitMask = mask;
    dirty();
}

ShadowAtlas::~ShadowAtlas() = default;

void ShadowAtlas::addReceiverShader(osg::Program& program)
{
    for (unsigned i = 0; i < program.getNumShaders(); ++i)
    {
        if (program.getShader(i)->getName() == "osgShadowExt receiver")
        {
            return;
        }
    }
    osg::ref_ptr<osg::Shader> shader =
        new osg::Shader(osg::Shader::FRAGMENT, osgPovMaterial::shaders::pov_shadow_frag);
    shader->setName("osgShadowExt receiver");
    program.addShader(shader.get());
}

void ShadowAtlas::setLights(const std::vector<ShadowLight>& lights)
{
    _lights = lights;
    dirty();
}

void ShadowAtlas::setCasterBounds(const osg::BoundingBox& box)
{
    _casterBounds = box;
    dirty();
}

void ShadowAtlas::setSettings(ShadowSettings* settings)
{
    _settings = settings ? settings : new ShadowSettings;
    dirty();
}

osg::BoundingBox ShadowAtlas::casterBounds() const
{
    if (_casterBounds.valid() || !_shadowedScene)
    {
        return _casterBounds;
    }
    osg::BoundingBox box;
    box.expandBy(_shadowedScene->getBound());
    return box;
}

void ShadowAtlas::createCasterStates()
{
    const auto force =
        osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE | osg::StateAttribute::PROTECTED;
    auto program = [](const char* name, const char* fragment)
    {
        osg::ref_ptr<osg::Program> p = new osg::Program;
        p->setName(name);
        p->addShader(
            new osg::Shader(osg::Shader::VERTEX, osgPovMaterial::shaders::pov_shadow_caster_vert));
        p->addShader(new osg::Shader(osg::Shader::FRAGMENT, fragment));
        p->addShader(
            new osg::Shader(osg::Shader::FRAGMENT, osgPovMaterial::shaders::pov_impostor_glsl));
        p->addShader(new osg::Shader(osg::Shader::FRAGMENT,
                                     osgPovMaterial::shaders::pov_shadow_distance_glsl));
        // The same attribute slots as osgPovMaterial's surface program (infinite planes,
        // spheres' boxes).
        p->addBindAttribLocation("povVertexW", 6);
        p->addBindAttribLocation("povSphere", 7);
        return p;
    };
    _casterProgram =
        program("osgShadowExt caster", osgPovMaterial::shaders::pov_shadow_caster_frag);
    _transmitProgram =
        program("osgShadowExt transmitter", osgPovMaterial::shaders::pov_shadow_transmit_frag);
    // A patterned transparent caster filters by its pattern's colour where the light crosses.
    _transmitProgram->addShader(
        new osg::Shader(osg::Shader::FRAGMENT, osgPovMaterial::shaders::pov_pattern_frag));
    _transmitProgram->addShader(new osg::Shader(
        osg::Shader::FRAGMENT, osgPovMaterial::shaders::pov_shadow_transmit_stubs_frag));
    for (int ortho = 0; ortho < 2; ++ortho)
    {
        for (const bool transmit : {false, true})
        {
            osg::ref_ptr<osg::StateSet> ss = new osg::StateSet;
            ss->setAttributeAndModes(transmit ? _transmitProgram.get() : _casterProgram.get(),
                                     force);
            // The nearest caster wins by a MIN blend of exact float distances: no depth
            // buffer, so no depth precision limit at any near/far ratio. Transparent
            // surfaces multiply their transmittance into rgb and keep the nearest in alpha.
            ss->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF | osg::StateAttribute::OVERRIDE |
                                           osg::StateAttribute::PROTECTED);
            if (transmit)
            {
                ss->setAttributeAndModes(new osg::BlendEquation(osg::BlendEquation::FUNC_ADD,
                                                                osg::BlendEquation::RGBA_MIN),
                                         force);
                ss->setAttributeAndModes(new osg::BlendFunc(GL_DST_COLOR, GL_ZERO, GL_ONE, GL_ONE),
                                         force);
            }
            else
            {
                ss->setAttributeAndModes(new osg::BlendEquation(osg::BlendEquation::RGBA_MIN),
                                         force);
                ss->setAttributeAndModes(new osg::BlendFunc(GL_ONE, GL_ONE), force);
            }
            ss->setMode(GL_CULL_FACE, osg::StateAttribute::OFF | osg::StateAttribute::OVERRIDE);
            ss->addUniform(new osg::Uniform("povCasterOrthographic", ortho ? 1.0f : 0.0f));
            (transmit ? _transmitState : _casterState)[ortho] = ss;
        }
    }
}

void ShadowAtlas::init()
{
    _dirty = false;
    _mapsValid = false;
    _requestedEdge = 0; // the first cull lays the atlas out for its viewport
    if (!_shadowedScene)
    {
        return;
    }
    if (!_casterProgram)
    {
        createCasterStates();
    }

    const unsigned n = static_cast<unsigned>(_lights.size());
    unsigned samples = 0;
    bool any = false;
    bool anyFiltered = false;
    int gridMax = 1;
    _samples.clear();
    std::vector<LightSampling> sampling;
    for (const ShadowLight& l : _lights)
    {
        sampling.push_back(sampleLight(l, *_settings, casterBounds()));
        const LightSampling& ls = sampling.back();
        _samples.push_back(ls.samples);
        samples += static_cast<unsigned>(ls.samples.size());
        any = any || l.kind != ShadowLight::Kind::None;
        anyFiltered = anyFiltered || ls.filteredRadius > 0.0f;
        if (ls.grid.w() > 0.5f)
        {
            gridMax = std::max(gridMax, int(ls.grid.x() * ls.grid.y()));
        }
    }
    osg::StateSet* ss = _shadowedScene->getOrCreateStateSet();
    ss->removeDefine("POV_SHADOWS");
    ss->removeDefine("POV_SHADOW_SAMPLES");
    ss->removeDefine("POV_SHADOW_GRID_MAX");
    ss->removeDefine("POV_SHADOW_ADAPTIVE");
    ss->removeDefine("POV_SHADOW_TRANSMIT");
    ss->removeDefine("POV_SHADOW_FILTERED");
    if (!any || n == 0 || samples == 0)
    {
        return;
    }
    if (_transmitMask != 0)
    {
        ss->setDefine("POV_SHADOW_TRANSMIT");
        ss->removeUniform("povShadowTransmitAtlas");
        ss->addUniform(
            new osg::Uniform("povShadowTransmitAtlas", static_cast<int>(transmitAtlasUnit)));
    }
    ss->setDefine("POV_SHADOWS");
    ss->setDefine("POV_SHADOW_SAMPLES", std::to_string(samples));
    if (gridMax > 1)
    {
        // Only then the adaptive walk (a loop with local arrays, slow to compile) is linked in.
        ss->setDefine("POV_SHADOW_ADAPTIVE");
        ss->setDefine("POV_SHADOW_GRID_MAX", std::to_string(gridMax));
    }
    auto array = [&](const char* name, osg::Uniform::Type type, unsigned count)
    {
        ss->removeUniform(name);
        osg::ref_ptr<osg::Uniform> u = new osg::Uniform(type, name, static_cast<int>(count));
        u->setDataVariance(osg::Object::DYNAMIC);
        ss->addUniform(u.get());
    };
    array("povShadowLight", osg::Uniform::FLOAT_VEC4, n);
    array("povShadowRight", osg::Uniform::FLOAT_VEC4, n);
    array("povShadowUp", osg::Uniform::FLOAT_VEC4, n);
    array("povShadowForward", osg::Uniform::FLOAT_VEC4, n);
    array("povShadowSample", osg::Uniform::FLOAT_VEC4, samples);
    array("povShadowReach", osg::Uniform::FLOAT, samples);
    array("povShadowGrid", osg::Uniform::FLOAT_VEC4, n);
    for (unsigned i = 0; i < n; ++i)
    {
        ss->getUniform("povShadowGrid")->setElement(i, sampling[i].grid);
    }
    if (anyFiltered)
    {
        ss->setDefine("POV_SHADOW_FILTERED");
        array("povShadowArea", osg::Uniform::FLOAT_VEC4, n);
        for (unsigned i = 0; i < n; ++i)
        {
            ss->getUniform("povShadowArea")
                ->setElement(i, osg::Vec4(sampling[i].filteredRadius, 0, 0, 0));
        }
    }
    ss->removeUniform("povShadowLayout");
    osg::ref_ptr<osg::Uniform> layoutUniform = new osg::Uniform("povShadowLayout", osg::Vec4());
    layoutUniform->setDataVariance(osg::Object::DYNAMIC);
    ss->addUniform(layoutUniform.get());
    ss->removeUniform("povShadowAtlas");
    ss->addUniform(new osg::Uniform("povShadowAtlas", static_cast<int>(atlasUnit)));
}

void ShadowAtlas::layout(unsigned tileEdge)
{
    _cameras.clear();
    _mapsValid = false;
    _tileSize = tileEdge;
    _tileCount = 0;
    if (!_shadowedScene || !_shadowedScene->getStateSet() ||
        !_shadowedScene->getStateSet()->getUniform("povShadowLight"))
    {
        return;
    }
    // Plan once to count the tiles (the atlas decides the edge), again for that edge.
    const osg::BoundingBox box = casterBounds();
    const float tolerance = static_cast<float>(_settings->getTolerance());
    auto plan = [&](unsigned edge)
    {
        std::vector<LightMaps> maps;
        unsigned firstSample = 0;
        unsigned firstTile = 0;
        for (unsigned i = 0; i < _lights.size(); ++i)
        {
            maps.push_back(planLightMaps(_lights[i], _samples[i], box, edge, tolerance, firstSample,
                                         firstTile));
            firstSample += static_cast<unsigned>(_samples[i].size());
            firstTile += static_cast<unsigned>(maps.back().tiles.size());
        }
        return std::make_pair(maps, firstTile);
    };
    const unsigned count = plan(_tileSize).second;
    const unsigned maxEdge = 8192;
    const auto budget = _settings->getMaxAtlasTexels();
    auto columnsFor = [&](unsigned c)
    { return std::max(1u, static_cast<unsigned>(std::ceil(std::sqrt(double(c))))); };
    while (_tileSize > 16 && (double(_tileSize) * _tileSize * count > double(budget) ||
                              columnsFor(count) * _tileSize > maxEdge))
    {
        _tileSize /= 2;
    }

    osg::StateSet& ss = *_shadowedScene->getStateSet();
    std::vector<ShadowTile> tiles;
    const std::vector<LightMaps> maps = plan(_tileSize).first;
    unsigned firstSample = 0;
    for (unsigned i = 0; i < _lights.size(); ++i)
    {
        const LightMaps& m = maps[i];
        const ShadowLight& light = _lights[i];
        for (unsigned s = 0; s < _samples[i].size(); ++s)
        {
            const osg::Vec4d& sample = _samples[i][s];
            const osg::Vec3d p = light.position + osg::Vec3d(sample.x(), sample.y(), sample.z());
            // Where the sample's map measures from (the sample itself without a map).
            const osg::Vec4d origin = s < m.origins.size() ? m.origins[s] : osg::Vec4d(p, 0.0);
            ss.getUniform("povShadowSample")
                ->setElement(firstSample + s,
                             osg::Vec4(osg::Vec3(origin.x(), origin.y(), origin.z()),
                                       static_cast<float>(sample.w())));
            ss.getUniform("povShadowReach")
                ->setElement(firstSample + s, static_cast<float>(origin.w()));
        }
        firstSample += static_cast<unsigned>(_samples[i].size());
        setVec4(ss, "povShadowLight", i, m.info);
        setVec4(ss, "povShadowRight", i, m.right);
        setVec4(ss, "povShadowUp", i, m.up);
        setVec4(ss, "povShadowForward", i, m.forward);
        tiles.insert(tiles.end(), m.tiles.begin(), m.tiles.end());
    }
    _tileCount = static_cast<unsigned>(tiles.size());
    if (tiles.empty())
    {
        ss.getUniform("povShadowLayout")->set(osg::Vec4(float(_tileSize), 1.0f, 1.0f, 1.0f));
        return;
    }
    const unsigned columns = columnsFor(_tileCount);
    const unsigned rows = (_tileCount + columns - 1) / columns;
    const unsigned width = columns * _tileSize;
    const unsigned height = rows * _tileSize;
    ss.getUniform("povShadowLayout")
        ->set(
            osg::Vec4(float(_tileSize), float(columns), 1.0f / float(width), 1.0f / float(height)));

    auto createAtlas = [&](const char* name, GLint format, GLenum sourceFormat)
    {
        osg::ref_ptr<osg::Texture2D> t = new osg::Texture2D;
        t->setName(name);
        t->setTextureSize(static_cast<int>(width), static_cast<int>(height));
        t->setInternalFormat(format);
        t->setSourceFormat(sourceFormat);
        t->setSourceType(GL_FLOAT);
        t->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);
        t->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);
        t->setWrap(osg::Texture::WRAP_S, osg::Texture::CLAMP_TO_EDGE);
        t->setWrap(osg::Texture::WRAP_T, osg::Texture::CLAMP_TO_EDGE);
        t->setUseHardwareMipMapGeneration(false);
        t->setResizeNonPowerOfTwoHint(false);
        return t;
    };
    _atlas = createAtlas("osgShadowExt atlas", GL_R32F, GL_RED);
    ss.setTextureAttribute(atlasUnit, _atlas.get(), osg::StateAttribute::ON);
    _transmitAtlas = nullptr;
    if (_transmitMask != 0)
    {
        _transmitAtlas = createAtlas("osgShadowExt transmittance", GL_RGBA32F_ARB, GL_RGBA);
        ss.setTextureAttribute(transmitAtlasUnit, _transmitAtlas.get(), osg::StateAttribute::ON);
    }

    auto casterGroup = [&](osg::StateSet* state)
    {
        osg::ref_ptr<osg::Group> casters = new osg::Group;
        casters->setStateSet(state);
        for (unsigned c = 0; c < _shadowedScene->getNumChildren(); ++c)
        {
            casters->addChild(_shadowedScene->getChild(c));
        }
        return casters;
    };
    _perspectiveCasters = casterGroup(_casterState[0].get());
    _orthographicCasters = casterGroup(_casterState[1].get());
    _perspectiveTransmitters = casterGroup(_transmitState[0].get());
    _orthographicTransmitters = casterGroup(_transmitState[1].get());

    // One camera per tile and target: the opaque pass, and the transparent one when asked for.
    for (const bool transmit : {false, true})
    {
        if (transmit && !_transmitAtlas)
        {
            continue;
        }
        for (unsigned i = 0; i < _tileCount; ++i)
        {
            const ShadowTile& t = tiles[i];
            osg::ref_ptr<osg::Camera> camera = new osg::Camera;
            camera->setName(std::string("osgShadowExt ") + (transmit ? "transmittance " : "") +
                            "tile " + std::to_string(i));
            camera->setRenderOrder(osg::Camera::PRE_RENDER);
            camera->setRenderTargetImplementation(osg::Camera::FRAME_BUFFER_OBJECT);
            camera->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
            camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
            camera->setCullingMode(osg::CullSettings::VIEW_FRUSTUM_CULLING);
            camera->setCullMask(transmit ? _transmitMask
                                         : _shadowedScene->getCastsShadowTraversalMask());
            camera->setClearMask(GL_COLOR_BUFFER_BIT);
            camera->setClearColor(transmit ? osg::Vec4(1.0f, 1.0f, 1.0f, FLT_MAX)
                                           : osg::Vec4(FLT_MAX, 0.0f, 0.0f, 1.0f));
            camera->setViewport(static_cast<int>((i % columns) * _tileSize),
                                static_cast<int>((i / columns) * _tileSize),
                                static_cast<int>(_tileSize), static_cast<int>(_tileSize));
            camera->setViewMatrix(t.view);
            camera->setProjectionMatrix(t.projection);
            camera->getOrCreateStateSet()->addUniform(new osg::Uniform("povCasterReach", t.reach));
            camera->attach(osg::Camera::COLOR_BUFFER,
                           transmit ? _transmitAtlas.get() : _atlas.get());
            // No implicit depth buffer: it would be sized to the tile, not the atlas, and clip
            // the FBO to the first tile (the MIN blend needs none).
            camera->setImplicitBufferAttachmentMask(0, 0);
            // The camera's own StateSet holds its viewport (osg::Camera::setViewport puts it
            // there); the caster state sits one level down, shared by every tile.
            camera->addChild(transmit ? (t.orthographic ? _orthographicTransmitters.get()
                                                        : _perspectiveTransmitters.get())
                                      : (t.orthographic ? _orthographicCasters.get()
                                                        : _perspectiveCasters.get()));
            _cameras.push_back(camera);
        }
    }
}

void ShadowAtlas::update(osg::NodeVisitor& nv)
{
    _shadowedScene->osg::Group::traverse(nv);
}

void ShadowAtlas::cull(osgUtil::CullVisitor& cv)
{
    const osg::Viewport* viewport = cv.getViewport();
    const unsigned screen = std::max(
        viewport ? static_cast<unsigned>(std::max(viewport->width(), viewport->height())) : 512u,
        _settings->getViewEdge());
    // Four texels per pixel of the larger screen edge: measured on the shadow test scenes,
    // 2 → 4 gains 2–4 dB of PSNR against POV-Ray, 4 → 8 about 1 dB more.
    const unsigned edge = std::clamp(nextPowerOfTwo(4 * screen), 64u,
                                     std::max(64u, nextPowerOfTwo(_settings->getMapSize())));
    // Only a larger view lays the atlas out again: the smaller views of reflection passes
    // (cube mirror faces) culled in the same frame must not shrink the maps the main view
    // reads, nor have them re-rendered for each view (they flickered between two layouts).
    if (edge > _requestedEdge)
    {
        _requestedEdge = edge; // the atlas budget may give the tiles less
        layout(edge);
    }
    if (!_mapsValid || !_settings->getStaticScene())
    {
        for (const osg::ref_ptr<osg::Camera>& camera : _cameras)
        {
            camera->accept(cv);
        }
        if (!_cameras.empty())
        {
            ++_renderCount;
        }
        _mapsValid = true;
    }
    // The camera sees what receives shadows: no_image objects only cast them.
    const osg::Node::NodeMask saved = cv.getTraversalMask();
    cv.setTraversalMask(saved & _shadowedScene->getReceivesShadowTraversalMask());
    _shadowedScene->osg::Group::traverse(cv);
    cv.setTraversalMask(saved);
}

void ShadowAtlas::cleanSceneGraph()
{
    _cameras.clear();
    if (_shadowedScene && _shadowedScene->getStateSet())
    {
        osg::StateSet* ss = _shadowedScene->getStateSet();
        ss->removeDefine("POV_SHADOWS");
        ss->removeDefine("POV_SHADOW_SAMPLES");
        ss->removeDefine("POV_SHADOW_TRANSMIT");
        ss->removeDefine("POV_SHADOW_FILTERED");
        ss->removeTextureAttribute(atlasUnit, osg::StateAttribute::TEXTURE);
        ss->removeTextureAttribute(transmitAtlasUnit, osg::StateAttribute::TEXTURE);
    }
}

void ShadowAtlas::resizeGLObjectBuffers(unsigned maxSize)
{
    for (const osg::ref_ptr<osg::Camera>& camera : _cameras)
    {
        camera->resizeGLObjectBuffers(maxSize);
    }
    for (osg::Texture2D* t : {_atlas.get(), _transmitAtlas.get()})
    {
        if (t)
        {
            t->resizeGLObjectBuffers(maxSize);
        }
    }
}

void ShadowAtlas::releaseGLObjects(osg::State* state) const
{
    for (const osg::ref_ptr<osg::Camera>& camera : _cameras)
    {
        camera->releaseGLObjects(state);
    }
    for (const osg::Texture2D* t : {_atlas.get(), _transmitAtlas.get()})
    {
        if (t)
        {
            t->releaseGLObjects(state);
        }
    }
}

} // namespace osgShadowExt
