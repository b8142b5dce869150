// SPDX-License-Identifier: MIT
#include "SceneBuilder.h"

#include "Convert.h"
#include "scene/OutputEncoding.h"

#include <osg/Geode>
#include <osg/MatrixTransform>
#include <osg/ValueObject>

#include <glm/geometric.hpp>

#include <algorithm>
#include <limits>
#include <variant>

namespace osgPov::builder
{

namespace
{

template <class... Ts> struct Overloaded : Ts...
{
    using Ts::operator()...;
};
template <class... Ts> Overloaded(Ts...) -> Overloaded<Ts...>;

/// A sphere around every finite object (infinite planes are left out), in world space.
void finiteBounds(const scene::Scene& scene, glm::dvec3& center, double& radius)
{
    glm::dvec3 lo(std::numeric_limits<double>::max());
    glm::dvec3 hi(-std::numeric_limits<double>::max());
    auto add = [&](const scene::Transform& t, const glm::dvec3& a, const glm::dvec3& b)
    {
        for (int i = 0; i < 8; ++i)
        {
            const glm::dvec3 corner(i & 1 ? b.x : a.x, i & 2 ? b.y : a.y, i & 4 ? b.z : a.z);
            const glm::dvec3 p = t.point(corner);
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    };
    for (const scene::Object& o : scene.objects)
    {
        std::visit(Overloaded{[&](const scene::Sphere& s) {
                                  add(o.transform, s.center - glm::dvec3(s.radius),
                                      s.center + glm::dvec3(s.radius));
                              },
                              [&](const scene::Box& b) { add(o.transform, b.corner1, b.corner2); },
                              [&](const scene::Plane& p)
                              {
                                  const glm::dvec3 point = p.normal * p.distance;
                                  add(o.transform, point, point);
                              }},
                   o.shape);
    }
    if (lo.x > hi.x)
    {
        center = glm::dvec3(0.0);
        radius = 1.0;
        return;
    }
    center = 0.5 * (lo + hi);
    radius = std::max(0.5 * glm::length(hi - lo), 1e-6);
}

} // namespace

SceneBuilder::SceneBuilder(const BuildOptions& options, scene::DiagnosticSink& diagnostics)
    : _options(options), _diagnostics(diagnostics), _materials(new osgPovMaterial::MaterialLibrary)
{
}

BuildResult SceneBuilder::build(const scene::Scene& scene)
{
    BuildResult result;
    const scene::OutputEncoding encoding = scene::outputEncodingFor(scene);

    osgPovMaterial::SceneShading shading;
    for (const scene::LightSource& light : scene.lights)
    {
        shading.lights.push_back(createLight(light));
    }
    shading.ambientLight = toOsg(scene.globals.ambientLight);
    shading.gammaHandling = encoding.gammaHandling;
    shading.workingGamma = static_cast<float>(encoding.powerBeforeSrgb());
    shading.workingIsSrgb = encoding.workingIsSrgb;
    shading.legacyTransparency = encoding.legacyTransparency;

    result.root = new osg::ClearNode;
    result.root->setName("povScene");
    result.root->setStateSet(_materials->createSceneStateSet(shading).get());
    // A missed ray sees the background, composed over black without alpha output (§8).
    const double keep = scene.version.value >= 370 ? 1.0 - scene.background.transmit : 1.0;
    const glm::dvec3 bg = scene.background.rgb * keep;
    result.root->setClearColor(osg::Vec4(encoding.encode8(bg.r) / 255.0f,
                                         encoding.encode8(bg.g) / 255.0f,
                                         encoding.encode8(bg.b) / 255.0f, 1.0f));
    result.root->setClearMask(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    for (const scene::Object& object : scene.objects)
    {
        result.root->addChild(createObject(object));
    }
    // One warning per keyword the scene model has no typed form for yet (sdl #3).
    for (const scene::GenericItemRef& item : scene.unrendered)
    {
        if (!item->supplementsTyped)
        {
            warnNotRendered(item->keyword, item->loc);
            continue;
        }
        for (const scene::GenericEntry& entry : item->entries)
        {
            warnNotRendered(item->keyword + " " + entry.keyword, entry.loc);
        }
    }
    result.camera = createCamera(scene);
    result.triangles = _triangles;
    result.lights = static_cast<unsigned>(scene.lights.size());

    // Any OSG application can pick the exact POV-Ray camera up from the graph.
    result.root->setUserValue("povViewMatrix", result.camera.view);
    result.root->setUserValue("povProjectionMatrix", result.camera.projection);
    return result;
}

CameraMatrices SceneBuilder::createCamera(const scene::Scene& scene)
{
    const scene::CameraRays rays = scene::resolveCamera(scene.camera.value_or(scene::Camera{}));
    glm::dvec3 center;
    double radius = 1.0;
    finiteBounds(scene, center, radius);
    const double nearDistance = chooseNearDistance(rays, center, radius);
    const double farDistance = glm::length(center - rays.location) + radius * 1e3;
    return cameraMatrices(rays, nearDistance, farDistance);
}

void SceneBuilder::warnUntyped(const scene::GenericItemRef& untyped)
{
    if (!untyped)
    {
        return;
    }
    for (const scene::GenericEntry& entry : untyped->entries)
    {
        if (!entry.keyword.empty())
        {
            warnNotRendered(untyped->keyword + " " + entry.keyword, entry.loc);
        }
    }
}

osg::ref_ptr<osg::Node> SceneBuilder::createObject(const scene::Object& object)
{
    warnUntyped(object.texture.unrendered);
    warnUntyped(object.texture.pigment.unrendered);
    warnUntyped(object.texture.finish.unrendered);
    const scene::Color& pigment = object.texture.pigment.color;
    if (pigment.filter != 0.0 || pigment.transmit != 0.0)
    {
        warnNotRendered("transparency (filter/transmit) of what lies behind", object.loc);
    }
    osg::ref_ptr<osg::Geometry> geometry = createShape(object.shape);
    _triangles += countTriangles(*geometry);
    geometry->setStateSet(_materials->getOrCreateMaterialStateSet(createMaterial(object)));

    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(geometry.get());
    if (hasVertexW(*geometry))
    {
        geode->setStateSet(_materials->vertexWStateSet());
    }
    if (!geometry->getCullingActive())
    {
        geode->setCullingActive(false);
    }
    if (object.transform.isIdentity())
    {
        return geode;
    }
    osg::ref_ptr<osg::MatrixTransform> transform =
        new osg::MatrixTransform(toOsg(object.transform.matrix));
    transform->addChild(geode.get());
    if (!geode->getCullingActive())
    {
        transform->setCullingActive(false);
    }
    return transform;
}

osg::ref_ptr<osg::Geometry> SceneBuilder::createShape(const scene::Shape& shape)
{
    return std::visit(Overloaded{[&](const scene::Sphere& s)
                                 { return createSphereGeometry(s, _options.tessellation); },
                                 [&](const scene::Box& b) { return createBoxGeometry(b); },
                                 [&](const scene::Plane& p) { return createPlaneGeometry(p); }},
                      shape);
}

osgPovMaterial::MaterialParams SceneBuilder::createMaterial(const scene::Object& object)
{
    const scene::Texture& t = object.texture;
    osgPovMaterial::MaterialParams m;
    m.pigment = toOsg(t.pigment.color.rgb);
    m.filter = static_cast<float>(t.pigment.color.filter);
    m.transmit = static_cast<float>(t.pigment.color.transmit);
    m.ambient = toOsg(t.finish.ambient);
    m.emission = toOsg(t.finish.emission);
    m.diffuse = static_cast<float>(t.finish.diffuse);
    m.backDiffuse = static_cast<float>(t.finish.backDiffuse);
    m.brilliance = static_cast<float>(t.finish.brilliance);
    m.phong = static_cast<float>(t.finish.phong);
    m.phongSize = static_cast<float>(t.finish.phongSize);
    m.specular = static_cast<float>(t.finish.specular);
    m.specularExponent = static_cast<float>(t.finish.roughnessExponent);
    m.metallic = static_cast<float>(t.finish.metallic);
    m.doubleIlluminate = object.doubleIlluminate;
    return m;
}

osgPovMaterial::LightParams SceneBuilder::createLight(const scene::LightSource& light)
{
    if (!light.shadowless)
    {
        warnNotRendered("shadows", light.loc);
    }
    osgPovMaterial::LightParams l;
    l.position = toOsg(light.position);
    l.color = toOsg(light.color);
    l.pointAt = toOsg(light.pointAt);
    l.parallel = light.parallel;
    l.shadowless = light.shadowless;
    l.fadeDistance = static_cast<float>(light.fadeDistance);
    l.fadePower = static_cast<float>(light.fadePower);
    return l;
}

void SceneBuilder::warnNotRendered(const std::string& feature, const scene::SourceLoc& loc)
{
    if (_warned.insert(feature).second)
    {
        _diagnostics.report(
            scene::Diagnostic{scene::Severity::Warning, loc, "not rendered yet: " + feature, {}});
    }
}

} // namespace osgPov::builder
