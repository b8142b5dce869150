// SPDX-License-Identifier: MIT
#pragma once

#include "Scene.h"

namespace osgPov::scene
{

/// What the SDL interpreter hands over: finished top-level items, in the order the scene
/// makes them. Implementations collect a Scene (SceneCollector), record calls in tests, or
/// stream items elsewhere.
class SceneSink
{
public:
    virtual ~SceneSink() = default;
    virtual void setVersion(const LanguageVersion& version) = 0;
    virtual void setGlobalSettings(const GlobalSettings& globals) = 0;
    virtual void setCamera(const Camera& camera) = 0;
    virtual void setBackground(const Color& color) = 0;
    virtual void setSkySphere(const SkySphere& sky) = 0;
    virtual void addFog(const Fog& fog) = 0;
    virtual void addLight(const LightSource& light) = 0;
    virtual void addObject(const Object& object) = 0;
    /// A statement, or the untyped part of one, that the scene model has no typed form for yet.
    virtual void addGenericItem(const GenericItemRef& item) = 0;
};

/// Collects the items into a Scene value. A later camera or background replaces an earlier one,
/// as in POV-Ray.
class SceneCollector : public SceneSink
{
public:
    void setVersion(const LanguageVersion& version) override { _scene.version = version; }
    void setGlobalSettings(const GlobalSettings& globals) override { _scene.globals = globals; }
    void setCamera(const Camera& camera) override { _scene.camera = camera; }
    void setBackground(const Color& color) override { _scene.background = color; }
    void setSkySphere(const SkySphere& sky) override { _scene.skySphere = sky; }
    void addFog(const Fog& fog) override { _scene.fogs.push_back(fog); }
    void addLight(const LightSource& light) override { _scene.lights.push_back(light); }
    void addObject(const Object& object) override { _scene.objects.push_back(object); }
    void addGenericItem(const GenericItemRef& item) override { _scene.unrendered.push_back(item); }

    const Scene& scene() const { return _scene; }
    Scene takeScene() { return std::move(_scene); }

private:
    Scene _scene;
};

} // namespace osgPov::scene
