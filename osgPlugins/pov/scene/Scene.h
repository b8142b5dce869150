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

/// `global_settings { radiosity { ... } }`: what the gathered light depends on here; the
/// rest of POV-Ray's settings tune its sampling (pov-model.md §1.3).
struct RadiositySettings
{
    double brightness = 1.0;    ///< scales what is gathered
    int recursionLimit = 2;     ///< bounces: 1 to 20
    double grayThreshold = 0.0; ///< 0 keeps the gathered colour, 1 makes it grey
    SourceLoc loc;
};

/// `global_settings { ... }` (pov-model.md §2.2).
struct GlobalSettings
{
    std::optional<double> assumedGamma; // unset: decided by the language version (§3)
    bool assumedGammaIsSrgb = false;    // `assumed_gamma srgb`: the working space is sRGB
    glm::dvec3 ambientLight{1.0};
    int maxTraceLevel = 5;
    int noiseGenerator = 2; ///< `noise_generator N`: 1, 2 or 3 (scene::NoiseGenerator)
    /// `number_of_waves N`: how many of POV-Ray's wave sources ripples and waves sum.
    int numberOfWaves = 10;
    /// `irid_wavelength`: the wavelengths irid's film interferes at, POV-Ray 3.7's default <0.70,
    /// 0.52, 0.48> (checked with povray renders).
    glm::dvec3 iridWavelength{0.70, 0.52, 0.48};
    /// Set when the scene turns radiosity on.
    std::optional<RadiositySettings> radiosity;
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

/// `fog { ... }` as POV-Ray 3.7 stores it (docs/fog.md): constant or ground fog, blended into
/// every camera ray by its length in linear colour.
struct Fog
{
    int type = 1;          ///< 1 constant, 2 ground (any other value draws as constant)
    double distance = 0.0; ///< as written; |distance| ≤ 1e-10 means no fog at all
    Color color;           ///< filter tints what lies behind, transmit is a least transmittance
    double offset = 0.0;   ///< ground fog: the height where its density starts to fall
    double alt = 0.0;      ///< ground fog: the height scale of that fall
    glm::dvec3 up{0.0, 1.0, 0.0}; ///< unit; rotate, scale and matrix turn it
    /// `turbulence` and its parameters (docs/fog.md): the field's scale, POV-Ray's fractal sum
    /// and how deep it thins the fog. Made by any of the words.
    glm::dvec3 turbulence{0.0};
    TurbulenceParams turbulenceParams;
    double turbDepth = 0.5;
    bool turbulent = false;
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
    std::vector<Fog> fogs;
    /// Statements other than objects that have no typed form yet, in the order written (fog,
    /// sky_sphere, ...), and the untyped parts of typed ones (GenericItem::supplementsTyped).
    /// An object's untyped parts stay with it (Object::unrendered, UnrenderedShape).
    std::vector<GenericItemRef> unrendered;
};

} // namespace osgPov::scene
