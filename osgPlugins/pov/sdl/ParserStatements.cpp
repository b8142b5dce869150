// SPDX-License-Identifier: MIT
#include "Parser.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <optional>

namespace osgPov::sdl
{

namespace
{

/// What POV-Ray 3.7 accepts in these statements beyond what their typed form holds.
const std::initializer_list<std::string_view> untypedCameraWords = {
    "aperture",     "blur_samples", "bokeh",   "confidence", "focal_point",
    "user_defined", "variance",     "h_angle", "v_angle",    "transform"};

const std::initializer_list<std::string_view> untypedLightWords = {"photons", "projected_through"};
const std::initializer_list<std::string_view> untypedGlobalWords = {
    "adc_bailout", "charset", "hf_gray_16", "max_intersections",
    "mm_per_unit", "photons", "radiosity",  "subsurface",
    "ascii",       "sys",     "utf8"};

/// The projection a camera keyword names (`cylinder` takes its number after it).
std::optional<scene::Camera::Type> cameraType(const Token& t)
{
    using Type = scene::Camera::Type;
    static const std::pair<Keyword, Type> types[] = {
        {Keyword::Perspective, Type::Perspective}, {Keyword::Orthographic, Type::Orthographic},
        {Keyword::Fisheye, Type::Fisheye},         {Keyword::UltraWideAngle, Type::UltraWideAngle},
        {Keyword::Omnimax, Type::Omnimax},         {Keyword::Panoramic, Type::Panoramic},
        {Keyword::Cylinder, Type::Cylinder1},      {Keyword::Spherical, Type::Spherical}};
    for (const auto& [keyword, type] : types)
    {
        if (t.is(keyword))
        {
            return type;
        }
    }
    return std::nullopt;
}

} // namespace

/// statement := camera | light_source | global_settings | background | OBJECT | fog |
///              sky_sphere | rainbow | media | MACRO_CALL
void Parser::parseStatement()
{
    const Token& t = peek();
    if (t.is(Keyword::Camera))
    {
        parseCamera();
    }
    else if (t.is(Keyword::LightSource))
    {
        parseLightSource();
    }
    else if (t.is(Keyword::GlobalSettings))
    {
        parseGlobalSettings();
    }
    else if (t.is(Keyword::Background))
    {
        parseBackground();
    }
    else if (t.is(Keyword::SkySphere))
    {
        parseSkySphere();
    }
    else if (t.is(Keyword::Fog))
    {
        parseFog();
    }
    else if (t.is(Keyword::Default))
    {
        next(); // `default { ... }`: the old spelling of #default
        parseDefaultDirective();
    }
    else if (startsObject(t))
    {
        parseObjectStatement();
    }
    else if (startsGenericStatement(t))
    {
        parseGenericStatement();
    }
    else if (t.is(TokenKind::Identifier) && isMacroCall())
    {
        invokeMacro(); // its body is read as statements
    }
    else if (t.is(TokenKind::Semicolon))
    {
        next(); // a stray ';' after a declaration is harmless
    }
    else
    {
        unexpected(t, "the scene (a camera, light, object or directive was expected)");
    }
}

/// camera { [CAMERA_ID] [perspective | orthographic | TYPE] { location V | look_at V | angle F |
///          right V | up V | sky V | direction V | TRANSFORM | UNTYPED_ENTRY } }
void Parser::parseCamera()
{
    scene::GenericItem untyped;
    const scene::Camera camera = parseCameraBlock(untyped);
    _sink.setCamera(camera);
    emitUntyped(std::move(untyped));
}

scene::Camera Parser::parseCameraBlock(scene::GenericItem& untyped)
{
    scene::Camera camera;
    camera.loc = next().loc;
    untyped.keyword = "camera";
    untyped.loc = camera.loc;
    const Token open = expect(TokenKind::LBrace, "'{' after camera");
    scene::SourceLoc angleLoc;
    for (;;)
    {
        const Token& t = peek();
        if (accept(TokenKind::RBrace))
        {
            break;
        }
        if (t.is(TokenKind::End))
        {
            fail(open.loc, "'}' expected to close 'camera {'");
        }
        if (t.is(TokenKind::Identifier))
        {
            const Value* v = _symbols.find(std::string(t.text));
            if (v && std::holds_alternative<Boxed<scene::Camera>>(*v))
            {
                const scene::SourceLoc loc = camera.loc;
                camera = std::get<Boxed<scene::Camera>>(*v).get();
                camera.loc = loc;
                next();
                continue;
            }
        }
        if (const std::optional<scene::Camera::Type> type = cameraType(t))
        {
            next();
            camera.type = *type;
            if (t.is(Keyword::Cylinder))
            {
                const Token& number = peek();
                const double n = parseFloat();
                if (!(n >= 1.0 && n < 5.0))
                {
                    fail(number.loc, "invalid cylinder camera type: valid are types 1 to 4");
                }
                camera.type = static_cast<scene::Camera::Type>(
                    static_cast<int>(scene::Camera::Type::Cylinder1) + static_cast<int>(n) - 1);
            }
        }
        else if (t.is(Keyword::MeshCamera))
        {
            camera.type = scene::Camera::Type::Mesh;
            camera.mesh = parseMeshCamera();
        }
        else if (accept(Keyword::Location))
        {
            camera.location = parseVector3();
        }
        else if (accept(Keyword::LookAt))
        {
            camera.lookAt = parseVector3();
        }
        else if (t.is(Keyword::Angle))
        {
            angleLoc = next().loc;
            camera.angle = parseFloat();
            // `angle H, V`: a spherical camera's vertical angle.
            if (peek().is(TokenKind::Comma) && startsExpression(_tokens.peekSecond()))
            {
                next();
                camera.verticalAngle = parseFloat();
            }
        }
        else if (accept(Keyword::Right))
        {
            camera.right = parseVector3();
            camera.rightGiven = true;
        }
        else if (accept(Keyword::Up))
        {
            camera.up = parseVector3();
            camera.upGiven = true;
        }
        else if (accept(Keyword::Sky))
        {
            camera.sky = parseVector3();
        }
        else if (accept(Keyword::Direction))
        {
            camera.direction = parseVector3();
        }
        else if (t.is(Keyword::Normal))
        {
            // The lens's perturbation: a normal as a surface takes it; what its typed form
            // lacks (a normal_map, ...) stays untyped, warned where the camera is drawn.
            const scene::SourceLoc loc = t.loc;
            const scene::Normal normal = parseNormal(scene::Normal{});
            camera.normal = normal.pattern;
            if (normal.unrendered)
            {
                scene::GenericEntry entry;
                entry.keyword = "normal";
                entry.loc = loc;
                untyped.entries.push_back(std::move(entry));
            }
        }
        else if (!parseTransform(camera.transform) &&
                 !parseUntypedEntry(t, untyped, untypedCameraWords))
        {
            unexpected(t, "camera");
        }
    }
    // Fisheye, spherical and the other wide projections take angles up to 360.
    const bool planarProjection =
        scene::isPlanarProjection(camera.type) &&
        std::none_of(untyped.entries.begin(), untyped.entries.end(),
                     [](const scene::GenericEntry& e) { return e.keyword == "user_defined"; });
    if (camera.angle && planarProjection && !(*camera.angle > 0.0 && *camera.angle < 180.0))
    {
        fail(angleLoc, "camera angle must be more than 0 and less than 180 degrees");
    }
    if (camera.angle && !(*camera.angle > 0.0))
    {
        fail(angleLoc, "camera angle must be more than 0 degrees");
    }
    bool skyParallel = false;
    scene::resolveCamera(camera, &skyParallel);
    if (skyParallel)
    {
        warn(camera.loc, "camera sky vector is parallel to the viewing direction; the right "
                         "vector is kept as written");
    }
    return camera;
}

/// mesh_camera { RAYS [,] DISTRIBUTION [,] [MAX_DISTANCE] (MESH | MESH2)... [smooth] }, with
/// POV-Ray's checks of what goes together.
std::shared_ptr<const scene::MeshCamera> Parser::parseMeshCamera()
{
    const Token keyword = next();
    const Token open = expect(TokenKind::LBrace, "'{' after mesh_camera");
    auto camera = std::make_shared<scene::MeshCamera>();
    const scene::SourceLoc raysLoc = peek().loc;
    const double rays = parseFloat();
    if (!(rays >= 1.0))
    {
        fail(raysLoc, "mesh_camera: rays per pixel may not be 0");
    }
    camera->raysPerPixel = static_cast<int>(std::min(rays, 1e6));
    accept(TokenKind::Comma);
    const scene::SourceLoc distributionLoc = peek().loc;
    const double distribution = parseFloat();
    if (!(distribution >= 0.0 && distribution < 4.0))
    {
        fail(distributionLoc, "mesh_camera: unrecognized distribution method (0 to 3)");
    }
    camera->distribution = static_cast<int>(distribution);
    if (camera->distribution >= 2 && camera->raysPerPixel != 1)
    {
        fail(raysLoc, "mesh_camera: rays per pixel must be 1 for distribution method 2 or 3");
    }
    accept(TokenKind::Comma);
    if (startsExpression(peek()))
    {
        camera->maxDistance = parseFloat();
    }
    while (peek().is(Keyword::Mesh) || peek().is(Keyword::Mesh2))
    {
        scene::Object mesh = peek().is(Keyword::Mesh) ? parseMesh() : parseMesh2();
        camera->meshes.push_back(std::make_shared<const scene::Object>(std::move(mesh)));
    }
    const scene::SourceLoc smoothLoc = peek().loc;
    camera->smooth = accept(Keyword::Smooth);
    if (camera->smooth && camera->distribution != 3)
    {
        fail(smoothLoc, "mesh_camera: smooth can only be used with distribution method 3");
    }
    if (camera->meshes.empty())
    {
        unexpected(peek(), "mesh_camera (a mesh or mesh2 was expected)");
    }
    if (!peek().is(TokenKind::RBrace))
    {
        fail(peek().loc, "'}' expected to close 'mesh_camera {' at line " +
                             std::to_string(open.loc.line) + ", found " + describeToken(peek()));
    }
    next();
    if (camera->distribution == 0 &&
        static_cast<std::size_t>(camera->raysPerPixel) > camera->meshes.size())
    {
        fail(raysLoc, "mesh_camera: rays per pixel (" + std::to_string(camera->raysPerPixel) +
                          ") must not exceed the number of meshes (" +
                          std::to_string(camera->meshes.size()) + ") for distribution method 0");
    }
    if (camera->distribution == 3 && camera->meshes.size() > 1)
    {
        warn(keyword.loc, "mesh_camera: the meshes after the first are not used by "
                          "distribution method 3");
    }
    return camera;
}

/// light_source { (V [,] COLOUR | LIGHT_IDENTIFIER) { shadowless | parallel | point_at V |
///                fade_distance F | fade_power F | spotlight | cylinder | radius F |
///                falloff F | tightness F |
///                area_light V, V, F, F | adaptive F | jitter | circular | orient |
///                area_illumination [BOOL] | looks_like { OBJECT } | TRANSFORM } }
/// POV-Ray's keyword order rules hold: radius, falloff, tightness and point_at need the light's
/// type (spotlight, cylinder or parallel) first, and shadowless sets the type back to a point
/// light (pov-model.md §4.8).
void Parser::parseLightSource()
{
    parseLightSourceStatement(false);
}

/// The light statement, sent to the scene, or (`declaring`) kept for #declare: then the light
/// and its looks_like object, placed, are what `light_source { L ... }` copies and moves on.
ItemRef Parser::parseLightSourceStatement(bool declaring)
{
    scene::LightSource light;
    light.loc = next().loc;
    scene::GenericItem untyped;
    untyped.keyword = "light_source";
    untyped.loc = light.loc;
    const Token open = expect(TokenKind::LBrace, "'{' after light_source");
    // A declared light's looks_like object, placed where that light is.
    std::optional<scene::Object> declaredLooksLike;
    const Value* v =
        peek().is(TokenKind::Identifier) ? _symbols.find(std::string(peek().text)) : nullptr;
    const ItemRef* declared = v ? std::get_if<ItemRef>(v) : nullptr;
    if (declared && (*declared)->keyword == "light_source" && !(*declared)->light)
    {
        // light_source { L modifiers } of a light declared generically: a copy, extended.
        auto item = std::make_shared<scene::GenericItem>(**declared);
        item->loc = light.loc;
        next();
        parseGenericEntries(*item, TokenKind::RBrace, open);
        if (declaring)
        {
            return item;
        }
        _sink.addGenericItem(item);
        return nullptr;
    }
    if (declared && (*declared)->keyword == "light_source")
    {
        // light_source { L modifiers } of a declared light: a copy, moved on.
        next();
        light = *(*declared)->light;
        light.loc = untyped.loc;
        for (const scene::GenericEntry& entry : (*declared)->entries)
        {
            const auto* object =
                entry.keyword == "looks_like" && !entry.values.empty()
                    ? std::get_if<std::shared_ptr<const scene::Object>>(&entry.values[0])
                    : nullptr;
            if (object)
            {
                declaredLooksLike = **object;
            }
            else
            {
                untyped.entries.push_back(entry);
            }
        }
    }
    else
    {
        light.position = parseVector3();
        accept(TokenKind::Comma);
        if (startsColor(peek()))
        {
            light.color = parseColor().rgb; // filter and transmit of a light colour are dropped
        }
    }
    scene::Transform transform;
    std::optional<scene::Object> looksLike;
    scene::Transform beforeLooksLike;
    auto needType = [&](const Token& t, bool allowed)
    {
        if (!allowed)
        {
            fail(t.loc, "'" + std::string(t.text) +
                            "' cannot be used with a standard light source: write spotlight, "
                            "cylinder or parallel before it");
        }
    };
    for (;;)
    {
        const Token& t = peek();
        if (accept(TokenKind::RBrace))
        {
            break;
        }
        if (t.is(TokenKind::End))
        {
            fail(open.loc, "'}' expected to close 'light_source {'");
        }
        const Token word = t;
        if (accept(Keyword::Shadowless))
        {
            light.shadowless = true;
            light.type = scene::LightSource::Type::Point;
        }
        else if (accept(Keyword::Parallel))
        {
            light.parallel = true;
        }
        else if (accept(Keyword::MediaInteraction))
        {
            light.mediaInteraction = parseOptionalBool();
        }
        else if (accept(Keyword::MediaAttenuation))
        {
            light.mediaAttenuation = parseOptionalBool();
        }
        else if (accept(Keyword::Spotlight))
        {
            light.type = scene::LightSource::Type::Spot;
            light.radius = 30.0;
            light.falloff = 45.0;
            light.tightness = 0.0;
        }
        else if (accept(Keyword::Cylinder))
        {
            light.type = scene::LightSource::Type::Cylinder;
            light.radius = 0.75;
            light.falloff = 1.0;
            light.tightness = 0.0;
        }
        else if (accept(Keyword::PointAt))
        {
            needType(word, light.type != scene::LightSource::Type::Point || light.parallel);
            light.pointAt = parseVector3();
        }
        else if (accept(Keyword::Radius))
        {
            needType(word, light.type != scene::LightSource::Type::Point);
            light.radius = parseFloat();
        }
        else if (accept(Keyword::Falloff))
        {
            needType(word, light.type != scene::LightSource::Type::Point);
            light.falloff = parseFloat();
        }
        else if (accept(Keyword::Tightness))
        {
            needType(word, light.type != scene::LightSource::Type::Point);
            light.tightness = parseFloat();
        }
        else if (accept(Keyword::FadeDistance))
        {
            light.fadeDistance = parseFloat();
        }
        else if (accept(Keyword::FadePower))
        {
            light.fadePower = parseFloat();
        }
        else if (accept(Keyword::AreaLight))
        {
            parseAreaLight(light);
        }
        else if (accept(Keyword::Adaptive))
        {
            light.area.adaptive = std::max(0, static_cast<int>(parseFloat()));
        }
        else if (accept(Keyword::Jitter))
        {
            light.area.jitter = true;
        }
        else if (accept(Keyword::Circular))
        {
            light.area.circular = true;
        }
        else if (accept(Keyword::Orient))
        {
            light.area.orient = true;
        }
        else if (accept(Keyword::AreaIllumination))
        {
            light.area.areaIllumination = startsExpression(peek()) ? parseFloat() != 0.0 : true;
        }
        else if (t.is(Keyword::LooksLike))
        {
            // looks_like { IDENTIFIER | OBJECT  OBJECT_MODIFIERS }, read as object { ... } is.
            const Value object = parseObjectReference();
            const Boxed<scene::Object>* boxed = std::get_if<Boxed<scene::Object>>(&object);
            if (!boxed)
            {
                fail(word.loc, "looks_like needs an object");
            }
            looksLike = boxed->get();
            beforeLooksLike = transform;
        }
        else if (!parseTransform(transform) && !parseUntypedEntry(t, untyped, untypedLightWords))
        {
            unexpected(t, "light_source");
        }
    }
    if (light.area.orient &&
        !(light.area.circular && light.area.size1 == light.area.size2 && light.area.size1 > 1))
    {
        // As POV-Ray: orient needs a circular light with a square grid.
        warn(light.loc, "orient needs circular and equal area_light sizes; it is ignored");
        light.area.orient = false;
    }
    if (light.area.circular && (light.area.size1 < 2 || light.area.size2 < 2))
    {
        light.area.circular = false;
    }
    if (looksLike)
    {
        // Moved to where the light is when looks_like is read; the light's later transforms
        // move it further (pov-model.md §4.8). It never blocks the light.
        scene::Transform after = beforeLooksLike.inverted();
        after.append(transform);
        looksLike->transform.append(scene::translation(beforeLooksLike.point(light.position)));
        looksLike->transform.append(after);
        looksLike->noShadow = true;
    }
    else if (declaredLooksLike)
    {
        looksLike = std::move(declaredLooksLike);
        looksLike->transform.append(transform);
    }
    scene::transformLight(light, transform);
    if (declaring)
    {
        auto item = std::make_shared<scene::GenericItem>(std::move(untyped));
        if (looksLike)
        {
            scene::GenericEntry entry;
            entry.keyword = "looks_like";
            entry.loc = looksLike->loc;
            entry.values.emplace_back(std::make_shared<const scene::Object>(*looksLike));
            item->entries.push_back(std::move(entry));
        }
        item->light = std::make_shared<const scene::LightSource>(light);
        return item;
    }
    if (looksLike)
    {
        _sink.addObject(*looksLike);
    }
    _sink.addLight(light);
    emitUntyped(std::move(untyped));
    return nullptr;
}

/// area_light V [,] V [,] F [,] F: the axes and the sample counts (at least 1 each).
void Parser::parseAreaLight(scene::LightSource& light)
{
    light.isArea = true;
    light.area.axis1 = parseVector3();
    accept(TokenKind::Comma);
    light.area.axis2 = parseVector3();
    accept(TokenKind::Comma);
    const scene::SourceLoc loc = peek().loc;
    const double n1 = parseFloat();
    accept(TokenKind::Comma);
    const double n2 = parseFloat();
    if (!(n1 >= 1.0 && n2 >= 1.0 && n1 < 1e4 && n2 < 1e4))
    {
        fail(loc, "area_light sizes must be between 1 and 10000");
    }
    light.area.size1 = static_cast<int>(n1);
    light.area.size2 = static_cast<int>(n2);
}

/// What the gathered light depends on in `radiosity { ... }` (read as written, generically).
scene::RadiositySettings Parser::radiositySettings(const scene::GenericEntry& entry,
                                                   const scene::SourceLoc& loc)
{
    scene::RadiositySettings settings;
    settings.loc = loc;
    const scene::GenericItem* block = entry.block();
    if (!block)
    {
        return settings;
    }
    const auto number = [&](std::string_view keyword) -> std::optional<double>
    {
        const scene::GenericEntry* e = block->find(keyword);
        if (!e)
        {
            return std::nullopt;
        }
        const double* value = e->values.empty() ? nullptr : std::get_if<double>(&e->values[0]);
        if (!value)
        {
            fail(e->loc, std::string(keyword) + " needs a number");
        }
        return *value;
    };
    if (const std::optional<double> v = number("brightness"))
    {
        settings.brightness = *v;
    }
    if (const std::optional<double> v = number("recursion_limit"))
    {
        if (!(*v >= 1.0 && *v <= 20.0))
        {
            fail(block->find("recursion_limit")->loc, "recursion_limit must be 1 to 20");
        }
        settings.recursionLimit = static_cast<int>(*v);
    }
    if (const std::optional<double> v = number("gray_threshold"))
    {
        settings.grayThreshold = std::clamp(*v, 0.0, 1.0);
    }
    return settings;
}

/// global_settings { assumed_gamma (F | srgb) | ambient_light COLOUR | max_trace_level F }
void Parser::parseGlobalSettings()
{
    scene::GenericItem untyped;
    untyped.keyword = "global_settings";
    untyped.loc = next().loc;
    const Token open = expect(TokenKind::LBrace, "'{' after global_settings");
    for (;;)
    {
        const Token& t = peek();
        if (accept(TokenKind::RBrace))
        {
            break;
        }
        if (t.is(TokenKind::End))
        {
            fail(open.loc, "'}' expected to close 'global_settings {'");
        }
        if (t.is(Keyword::AssumedGamma))
        {
            const scene::SourceLoc loc = next().loc;
            if (accept(Keyword::Srgb))
            {
                _globals.assumedGamma = 2.2; // what `version`-dependent code reads back
                _globals.assumedGammaIsSrgb = true;
            }
            else
            {
                const double gamma = parseFloat();
                if (!(gamma > 0.0))
                {
                    fail(loc, "assumed_gamma must be positive");
                }
                _globals.assumedGamma = gamma;
                _globals.assumedGammaIsSrgb = false;
            }
        }
        else if (accept(Keyword::AmbientLight))
        {
            _globals.ambientLight = parseColor().rgb;
        }
        else if (t.is(Keyword::NoiseGenerator))
        {
            _globals.noiseGenerator = parseNoiseGenerator();
        }
        else if (accept(Keyword::IridWavelength))
        {
            _globals.iridWavelength = parseColor().rgb;
        }
        else if (t.is(Keyword::NumberOfWaves))
        {
            next();
            const scene::SourceLoc loc = peek().loc;
            const double n = parseFloat();
            if (!(n >= 1.0) || n > static_cast<double>(maxWaveSources))
            {
                fail(loc, "number_of_waves must be 1 to " + std::to_string(maxWaveSources));
            }
            _globals.numberOfWaves = static_cast<int>(n);
        }
        else if (t.is(Keyword::MaxTraceLevel))
        {
            next();
            const double level = parseFloat();
            _globals.maxTraceLevel = !(level >= 1) ? 1
                                     : level > 256 ? 256
                                                   : static_cast<int>(level);
        }
        else if (t.is(Keyword::Radiosity))
        {
            // Kept whole as written too: most of its settings tune POV-Ray's sampling.
            const scene::SourceLoc loc = t.loc;
            parseUntypedEntry(t, untyped, untypedGlobalWords);
            _globals.radiosity = radiositySettings(untyped.entries.back(), loc);
        }
        else if (!parseUntypedEntry(t, untyped, untypedGlobalWords))
        {
            unexpected(t, "global_settings");
        }
    }
    emitUntyped(std::move(untyped));
}

/// sky_sphere { [SKY_IDENTIFIER] pigment {...}... | emission COLOUR | TRANSFORM }
/// (pov-model.md §8). A sky with parts of no typed form is kept whole, untyped.
void Parser::parseSkySphere()
{
    ItemRef untyped;
    if (std::optional<scene::SkySphere> sky = parseSkySphereBlock(untyped))
    {
        _sink.setSkySphere(*sky);
    }
    else
    {
        _sink.addGenericItem(untyped);
    }
}

std::optional<scene::SkySphere> Parser::parseSkySphereBlock(ItemRef& untyped)
{
    const Token word = next();
    const Token open = expect(TokenKind::LBrace, "'{' after sky_sphere");
    scene::SkySphere sky;
    sky.loc = word.loc;
    for (;;)
    {
        const Token& t = peek();
        if (accept(TokenKind::RBrace))
        {
            return sky;
        }
        if (t.is(TokenKind::End))
        {
            fail(open.loc, "'}' expected to close 'sky_sphere {'");
        }
        const Value* declared =
            t.is(TokenKind::Identifier) ? _symbols.find(std::string(t.text)) : nullptr;
        if (declared && std::holds_alternative<Boxed<scene::SkySphere>>(*declared))
        {
            // A declared sky, then what this block adds to it.
            sky = std::get<Boxed<scene::SkySphere>>(*declared).get();
            sky.loc = word.loc;
            next();
        }
        else if (t.is(Keyword::Pigment))
        {
            // The sky's transforms move all its pigments, wherever they are written.
            sky.pigments.push_back(parsePigment(_defaultTexture.pigment));
        }
        else if (accept(Keyword::Emission))
        {
            sky.emission = parseColor().rgb;
        }
        else if (!parseTransform(sky.transform))
        {
            auto item = std::make_shared<scene::GenericItem>();
            item->keyword = "sky_sphere";
            item->loc = word.loc;
            parseGenericEntries(*item, TokenKind::RBrace, open);
            untyped = item;
            return std::nullopt;
        }
    }
}

/// background { COLOUR }
void Parser::parseBackground()
{
    next();
    expect(TokenKind::LBrace, "'{' after background");
    const scene::Color color = parseColor();
    expect(TokenKind::RBrace, "'}' to close 'background {'");
    _sink.setBackground(color);
}

bool Parser::parseUntypedEntry(const Token& token, scene::GenericItem& untyped,
                               std::initializer_list<std::string_view> words)
{
    const std::string word = genericWord(token);
    if (word.empty() || std::find(words.begin(), words.end(), word) == words.end())
    {
        return false;
    }
    parseGenericEntry(untyped);
    return true;
}

void Parser::emitUntyped(scene::GenericItem untyped)
{
    if (!untyped.entries.empty())
    {
        untyped.supplementsTyped = true;
        _sink.addGenericItem(std::make_shared<const scene::GenericItem>(std::move(untyped)));
    }
}

} // namespace osgPov::sdl
