// SPDX-License-Identifier: MIT
#pragma once

#include "CameraMatrices.h"
#include "ShapeGeometry.h"
#include "scene/Diagnostics.h"
#include "scene/Scene.h"

#include <osgPovMaterial/MaterialLibrary>

#include <osg/ClearNode>
#include <osg/ref_ptr>

#include <set>
#include <string>

namespace osgPov::builder
{

/// Options of the scene model → OSG step.
struct BuildOptions
{
    Tessellation tessellation;
    /// The viewport POV-Ray's camera is matched to (only its shape matters, see CameraMatrices).
    int imageWidth = 320;
    int imageHeight = 240;
};

/// What a build produces: the graph, which carries its own programs, uniforms, lights and
/// clear colour (so stock viewers show it shaded), and the exact POV-Ray camera.
struct BuildResult
{
    /// The root clears to the scene's background and holds the scene StateSet.
    osg::ref_ptr<osg::ClearNode> root;
    CameraMatrices camera;
    unsigned triangles = 0;
    unsigned lights = 0;
};

/// scene::Scene → OSG graph. Subclass and override a create* hook to change one step.
class SceneBuilder
{
public:
    explicit SceneBuilder(const BuildOptions& options, scene::DiagnosticSink& diagnostics);
    virtual ~SceneBuilder() = default;

    BuildResult build(const scene::Scene& scene);

protected:
    virtual osg::ref_ptr<osg::Node> createObject(const scene::Object& object);
    virtual osg::ref_ptr<osg::Geometry> createShape(const scene::Shape& shape);
    virtual osgPovMaterial::MaterialParams createMaterial(const scene::Object& object);
    virtual osgPovMaterial::LightParams createLight(const scene::LightSource& light);

    /// Warns once per feature the renderer does not show yet, at the first place it is used.
    void warnNotRendered(const std::string& feature, const scene::SourceLoc& loc);
    /// One warning per keyword of an untyped part of a texture.
    void warnUntyped(const scene::GenericItemRef& untyped);

private:
    CameraMatrices createCamera(const scene::Scene& scene);

    BuildOptions _options;
    scene::DiagnosticSink& _diagnostics;
    osg::ref_ptr<osgPovMaterial::MaterialLibrary> _materials;
    std::set<std::string> _warned;
    unsigned _triangles = 0;
};

} // namespace osgPov::builder
