// SPDX-License-Identifier: MIT
#include "Parser.h"

#include <glm/geometric.hpp>

namespace osgPov::sdl
{

/// statement := camera | light_source | global_settings | background | object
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
    else if (startsObject(t))
    {
        parseObjectStatement();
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

/// camera { [perspective | orthographic] { location V | look_at V | angle F | right V | up V |
///          sky V | direction V | translate V | rotate V | scale V | matrix <..> } }
void Parser::parseCamera()
{
    scene::Camera camera;
    camera.loc = next().loc;
    const Token open = expect(TokenKind::LBrace, "'{' after camera");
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
        if (accept(Keyword::Perspective))
        {
            camera.type = scene::Camera::Type::Perspective;
        }
        else if (accept(Keyword::Orthographic))
        {
            camera.type = scene::Camera::Type::Orthographic;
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
            const scene::SourceLoc loc = next().loc;
            const double angle = parseFloat();
            if (!(angle > 0.0 && angle < 180.0))
            {
                fail(loc, "camera angle must be more than 0 and less than 180 degrees");
            }
            camera.angle = angle;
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
        else if (!parseTransform(camera.transform))
        {
            unexpected(t, "camera");
        }
    }
    bool skyParallel = false;
    scene::resolveCamera(camera, &skyParallel);
    if (skyParallel)
    {
        warn(camera.loc, "camera sky vector is parallel to the viewing direction; the right "
                         "vector is kept as written");
    }
    _sink.setCamera(camera);
}

/// light_source { V [,] COLOUR { shadowless | parallel | point_at V | fade_distance F |
///                fade_power F | translate V | rotate V | scale V | matrix <..> } }
void Parser::parseLightSource()
{
    scene::LightSource light;
    light.loc = next().loc;
    const Token open = expect(TokenKind::LBrace, "'{' after light_source");
    light.position = parseVector3();
    accept(TokenKind::Comma);
    if (startsColor(peek()))
    {
        light.color = parseColor().rgb; // filter and transmit of a light colour are dropped
    }
    scene::Transform transform;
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
        if (accept(Keyword::Shadowless))
        {
            light.shadowless = true;
        }
        else if (accept(Keyword::Parallel))
        {
            light.parallel = true;
        }
        else if (accept(Keyword::PointAt))
        {
            light.pointAt = parseVector3();
        }
        else if (accept(Keyword::FadeDistance))
        {
            light.fadeDistance = parseFloat();
        }
        else if (accept(Keyword::FadePower))
        {
            light.fadePower = parseFloat();
        }
        else if (!parseTransform(transform))
        {
            unexpected(t, "light_source");
        }
    }
    // Transforms move the light's points (pov-model.md §4).
    light.position = transform.point(light.position);
    light.pointAt = transform.point(light.pointAt);
    _sink.addLight(light);
}

/// global_settings { assumed_gamma (F | srgb) | ambient_light COLOUR | max_trace_level F }
void Parser::parseGlobalSettings()
{
    next();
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
        else if (t.is(Keyword::MaxTraceLevel))
        {
            next();
            const double level = parseFloat();
            _globals.maxTraceLevel = level < 1 ? 1 : level > 256 ? 256 : static_cast<int>(level);
        }
        else
        {
            unexpected(t, "global_settings");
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

} // namespace osgPov::sdl
