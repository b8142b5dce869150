// SPDX-License-Identifier: MIT
#pragma once

#include "Camera.h"
#include "Color.h"
#include "GenericItem.h"
#include "Light.h"
#include "Object.h"

#include <optional>
#include <vector>

namespace osgPov::scene
{

/// `global_settings { ... }` (pov-model.md §2.2).
struct GlobalSettings
{
    std::optional<double> assumedGamma; // unset: decided by the language version (§3)
    bool assumedGammaIsSrgb = false;    // `assumed_gamma srgb`: the working space is sRGB
    glm::dvec3 ambientLight{1.0};
    int maxTraceLevel = 5;
    int noiseGenerator = 2; ///< `noise_generator N`: 1, 2 or 3 (scene::NoiseGenerator)
};

/// The language version the scene asked for, as POV-Ray tracks it (pov-model.md §3.3).
struct LanguageVersion
{
    /// Version × 100 (3.7 → 370). POV-Ray uses 362 when no #version was ever executed.
    int value = 362;
    bool set = false;
};

/// `sky_sphere { pigment {...}... [emission C] TRANSFORM... }`: what a ray that hits nothing
/// sees, evaluated at the ray's unit direction (pov-model.md §8).
struct SkySphere
{
    /// In the order written: the last is on top.
    std::vector<Pigment> pigments;
    glm::dvec3 emission{1.0};
    /// Sky space → world; the pigments are evaluated at directions taken through its inverse.
    Transform transform;
    SourceLoc loc;
};

/// Everything a parse produced: the contract between the front end, the builder and the
/// exporter. Plain values, no OSG.
struct Scene
{
    LanguageVersion version;
    GlobalSettings globals;
    std::optional<Camera> camera; // none written: POV-Ray's default camera
    std::vector<LightSource> lights;
    std::vector<Object> objects;
    Color background; // black by default
    std::optional<SkySphere> skySphere;
    /// Statements other than objects that have no typed form yet, in the order written (fog,
    /// sky_sphere, ...), and the untyped parts of typed ones (GenericItem::supplementsTyped).
    /// An object's untyped parts stay with it (Object::unrendered, UnrenderedShape).
    std::vector<GenericItemRef> unrendered;
};

} // namespace osgPov::scene
