// SPDX-License-Identifier: MIT
#include "TextureExport.h"

#include "SdlText.h"

#include <osg/BlendFunc>
#include <osg/Image>
#include <osg/Material>
#include <osg/StateSet>
#include <osg/Texture>
#include <osgDB/FileNameUtils>

#include <algorithm>
#include <cmath>

namespace osgPov::writer
{

using osgPovMaterial::MaterialParams;
using osgPovMaterial::NormalParams;
using osgPovMaterial::PatternParams;
using Kind = PatternParams::Kind;

void ExportWarnings::add(const std::string& what)
{
    if (std::find(_all.begin(), _all.end(), what) == _all.end())
    {
        _all.push_back(what);
    }
}

namespace
{

osg::Vec3d toD(const osg::Vec3& v)
{
    return {v.x(), v.y(), v.z()};
}

/// The SDL keyword of a pattern kind; null for kinds the writer cannot say.
const char* patternKeyword(Kind kind)
{
    switch (kind)
    {
    case Kind::Checker:
        return "checker";
    case Kind::Hexagon:
        return "hexagon";
    case Kind::Brick:
        return "brick";
    case Kind::Gradient:
        return "gradient";
    case Kind::Radial:
        return "radial";
    case Kind::Onion:
        return "onion";
    case Kind::Spherical:
        return "spherical";
    case Kind::Cylindrical:
        return "cylindrical";
    case Kind::Boxed:
        return "boxed";
    case Kind::Planar:
        return "planar";
    case Kind::Bozo:
        return "bozo";
    case Kind::Spotted:
        return "spotted";
    case Kind::Bumps:
        return "bumps";
    case Kind::Dents:
        return "dents";
    case Kind::Granite:
        return "granite";
    case Kind::Leopard:
        return "leopard";
    case Kind::Marble:
        return "marble";
    case Kind::Wood:
        return "wood";
    case Kind::Agate:
        return "agate";
    case Kind::Wrinkles:
        return "wrinkles";
    case Kind::Ripples:
        return "ripples";
    case Kind::Waves:
        return "waves";
    case Kind::Crackle:
        return "crackle";
    case Kind::Average:
        return "average";
    case Kind::Spiral1:
        return "spiral1";
    case Kind::Spiral2:
        return "spiral2";
    case Kind::Quilted:
        return "quilted";
    case Kind::Mandel:
        return "mandel";
    case Kind::Julia:
        return "julia";
    case Kind::Slope:
        return "slope";
    case Kind::None:
    case Kind::Function:
    case Kind::Image:
        break;
    }
    return nullptr;
}

std::string entryColour(const PatternParams& p, std::size_t i)
{
    const osg::Vec4& c = p.colors[i];
    const float transmit = i < p.transmits.size() ? p.transmits[i] : 0.0f;
    return colour(osg::Vec3d(c.r(), c.g(), c.b()), c.a(), transmit);
}

/// The pattern's keyword and the arguments that follow it at once.
std::string patternHead(const PatternParams& p)
{
    std::string text = patternKeyword(p.kind);
    if (p.fractalMagnet != 0 && (p.kind == Kind::Mandel || p.kind == Kind::Julia))
    {
        text = "magnet " + std::to_string(p.fractalMagnet) + " " + text;
    }
    switch (p.kind)
    {
    case Kind::Mandel:
        text += " " + std::to_string(p.fractalIterations);
        break;
    case Kind::Julia:
        text += " <" + number(p.vector.x()) + ", " + number(p.vector.y()) + ">, " +
                std::to_string(p.fractalIterations);
        break;
    case Kind::Slope:
        // The vectors' lengths carry the weights; each range as its low and high values.
        if (p.slopePointAt)
        {
            text += " { point_at " + vec3(toD(p.vector)) + ", " + number(p.slopeLow) + ", " +
                    number(p.slopeLow + p.slopeRange) + " }";
            break;
        }
        text += " { " + vec3(toD(p.vector * p.slopeWeight)) + ", " + number(p.slopeLow) + ", " +
                number(p.slopeLow + p.slopeRange);
        if (p.altitudeWeight != 0.0f)
        {
            text += " altitude " + vec3(toD(p.altitude * p.altitudeWeight)) + ", " +
                    number(p.altitudeLow) + ", " + number(p.altitudeLow + p.altitudeRange);
        }
        text += " }";
        break;
    case Kind::Gradient:
        text += " " + vec3(toD(p.vector));
        break;
    case Kind::Spiral1:
    case Kind::Spiral2:
        text += " " + number(p.vector.x());
        break;
    default:
        break;
    }
    return text;
}

/// `turbulence` with its fractal sum, and the noise generator where noise is read.
std::string turbulenceText(const PatternParams& p)
{
    std::string text;
    if (p.turbulence != osg::Vec3())
    {
        text += " turbulence " + vec3(toD(p.turbulence)) + " octaves " + std::to_string(p.octaves) +
                " lambda " + number(p.lambda) + " omega " + number(p.omega);
    }
    if (PatternParams::readsNoise(p.kind) || p.turbulence != osg::Vec3())
    {
        text += " noise_generator " + std::to_string(p.noiseGenerator);
    }
    return text;
}

/// The modifiers of the pattern's value, written after its colours or map.
std::string valueModifiers(const PatternParams& p)
{
    std::string text;
    switch (p.kind)
    {
    case Kind::Brick:
        text += " brick_size " + vec3(toD(p.vector)) + " mortar " + number(p.mortar);
        break;
    case Kind::Crackle:
        text += " form " + vec3(toD(p.vector)) + " metric " + number(p.crackleMetric) + " offset " +
                number(p.crackleOffset) + (p.crackleSolid ? " solid" : "");
        break;
    case Kind::Agate:
        text += " agate_turb " + number(p.agateTurb);
        break;
    case Kind::Quilted:
        text += " control0 " + number(p.vector.x()) + " control1 " + number(p.vector.y());
        break;
    case Kind::Mandel:
    case Kind::Julia:
        if (p.fractalMagnet == 0)
        {
            text += " exponent " + std::to_string(p.fractalExponent);
        }
        text += " interior " + std::to_string(p.interiorType) + ", " + number(p.interiorFactor) +
                " exterior " + std::to_string(p.exteriorType) + ", " + number(p.exteriorFactor);
        break;
    default:
        break;
    }
    if (!p.isList())
    {
        switch (p.wave)
        {
        case PatternParams::Wave::Ramp:
            break;
        case PatternParams::Wave::Triangle:
            text += " triangle_wave";
            break;
        case PatternParams::Wave::Sine:
            text += " sine_wave";
            break;
        case PatternParams::Wave::Scallop:
            text += " scallop_wave";
            break;
        case PatternParams::Wave::Cubic:
            text += " cubic_wave";
            break;
        case PatternParams::Wave::Poly:
            text += " poly_wave " + number(p.waveExponent);
            break;
        }
        if (p.frequency != 1.0f)
        {
            text += " frequency " + number(p.frequency);
        }
        if (p.phase != 0.0f)
        {
            text += " phase " + number(p.phase);
        }
    }
    return text + turbulenceText(p);
}

/// The pattern's transform: POV-Ray moves the pattern by it, so it is toPattern's inverse.
std::string patternTransform(const osg::Matrixf& toPattern)
{
    const osg::Matrixd m(toPattern);
    if (m.isIdentity())
    {
        return {};
    }
    return " " + matrix(osg::Matrixd::inverse(m));
}

/// The picture of an image map, 16 bits a channel, rows bottom first as OSG writes them.
osg::ref_ptr<osg::Image> pictureOf(const osg::Image& texels)
{
    const int w = texels.s(), h = texels.t();
    osg::ref_ptr<osg::Image> out = new osg::Image;
    out->allocateImage(w, h, 1, GL_RGBA, GL_UNSIGNED_SHORT);
    for (int row = 0; row < h; ++row)
    {
        // The node kit's texels start with the picture's top row.
        const auto* from = reinterpret_cast<const float*>(texels.data(0, row));
        auto* to = reinterpret_cast<unsigned short*>(out->data(0, h - 1 - row));
        for (int i = 0; i < w * 4; ++i)
        {
            to[i] = static_cast<unsigned short>(
                std::lround(std::clamp(from[i], 0.0f, 1.0f) * 65535.0f));
        }
    }
    return out;
}

/// `image_map { … }` text, or "" when the picture cannot be saved (nor a PNG say each pixel's
/// own filter: imageFilterRows).
std::string imageMapText(const PatternParams& p, ExportContext& context)
{
    const osg::Image* texels = p.image && p.image->getImage() ? p.image->getImage() : nullptr;
    if (!texels || texels->getPixelFormat() != GL_RGBA || texels->getDataType() != GL_FLOAT ||
        !context.saveImage || p.imageFilterRows)
    {
        return {};
    }
    const std::string file = context.saveImage(*pictureOf(*texels));
    if (file.empty())
    {
        return {};
    }
    std::string text = "image_map { png \"" + file + "\" gamma " + context.imageGamma +
                       " map_type " + std::to_string(p.imageMapping);
    if (p.imageOnce)
    {
        text += " once";
    }
    if (p.imageInterpolate != 0)
    {
        text += " interpolate " + std::to_string(p.imageInterpolate);
    }
    if (p.imageFilter != 0.0f)
    {
        text += " filter all " + number(p.imageFilter);
    }
    if (p.imageTransmit != 0.0f)
    {
        text += " transmit all " + number(p.imageTransmit);
    }
    return text + " }";
}

bool sayable(const PatternParams& p, ExportContext& context)
{
    if (!patternKeyword(p.kind))
    {
        context.warnings.add(p.kind == Kind::Image
                                 ? "image_map pigments where no picture can be "
                                   "saved (their solid stand-in is written)"
                                 : "function patterns (their solid stand-in is written)");
        return false;
    }
    if (p.kind == Kind::Ripples || p.kind == Kind::Waves)
    {
        // A global setting: one number for the whole scene, which a pattern cannot carry.
        if (context.waveCount == 0)
        {
            context.waveCount = p.waveCount;
        }
        else if (context.waveCount != p.waveCount)
        {
            context.warnings.add("ripples or waves over different numbers of wave sources (the "
                                 "first number is written)");
        }
    }
    return true;
}

std::string patternBody(const PatternParams& p, ExportContext& context);

/// `warp { … }` of one warp.
std::string warpText(const osgPovMaterial::WarpParams& w)
{
    using WarpKind = osgPovMaterial::WarpParams::Kind;
    std::string text = "warp { ";
    switch (w.kind)
    {
    case WarpKind::Turbulence:
        text += "turbulence " + vec3(toD(w.vector)) + " octaves " + std::to_string(w.octaves) +
                " lambda " + number(w.lambda) + " omega " + number(w.omega);
        break;
    case WarpKind::Repeat:
    {
        osg::Vec3d along;
        along[w.axis] = w.width;
        const osg::Vec3d flip(w.flip.x() < 0.0f ? 1 : 0, w.flip.y() < 0.0f ? 1 : 0,
                              w.flip.z() < 0.0f ? 1 : 0);
        text += "repeat " + vec3(along) + " offset " + vec3(toD(w.vector)) + " flip " + vec3(flip);
        break;
    }
    case WarpKind::Planar:
        text += "planar " + vec3(toD(w.vector)) + ", " + number(w.width);
        break;
    case WarpKind::Cylindrical:
    case WarpKind::Spherical:
    case WarpKind::Toroidal:
        text += w.kind == WarpKind::Cylindrical ? "cylindrical"
                : w.kind == WarpKind::Spherical ? "spherical"
                                                : "toroidal major_radius " + number(w.width);
        text += " orientation " + vec3(toD(w.vector)) + " dist_exp " + number(w.lambda);
        break;
    case WarpKind::Cubic:
        text += "cubic";
        break;
    case WarpKind::BlackHole:
        text += "black_hole " + vec3(toD(w.vector)) + ", " + number(w.width) + " falloff " +
                number(w.lambda) + " strength " + number(w.omega) + (w.axis == 1 ? " inverse" : "");
        break;
    }
    return text + " }";
}

/// The warps in the order written, each after the transforms written before it: POV-Ray
/// undoes them last first, as the node kit does (WarpParams::toBefore).
std::string warpsText(const PatternParams& p)
{
    std::string text;
    for (const osgPovMaterial::WarpParams& w : p.warps)
    {
        text += patternTransform(w.toBefore) + " " + warpText(w);
    }
    return text;
}

/// A pigment map's entry: a pigment's body, without the `pigment` keyword and braces.
std::string entryPigment(const PatternParams& entry, const PatternParams& outer, std::size_t i,
                         ExportContext& context)
{
    if (entry.kind == Kind::Image)
    {
        const std::string map = imageMapText(entry, context);
        if (!map.empty())
        {
            return map + turbulenceText(entry) + warpsText(entry) +
                   patternTransform(entry.toPattern);
        }
    }
    if (entry.kind == Kind::None || !sayable(entry, context))
    {
        return entryColour(outer, i);
    }
    return patternBody(entry, context) + patternTransform(entry.toPattern);
}

std::string patternBody(const PatternParams& p, ExportContext& context)
{
    std::string text = patternHead(p);
    if (p.isList())
    {
        // A list of colours, or of whole pigments where its entries have patterns.
        const std::size_t n = p.pigmentMap.empty() ? p.colors.size() : p.pigmentMap.size();
        for (std::size_t i = 0; i < n; ++i)
        {
            text += i ? ", " : " ";
            text += p.pigmentMap.empty()
                        ? entryColour(p, i)
                        : "pigment { " + entryPigment(p.pigmentMap[i], p, i, context) + " }";
        }
    }
    else if (!p.pigmentMap.empty())
    {
        text += " pigment_map {";
        for (std::size_t i = 0; i < p.pigmentMap.size(); ++i)
        {
            const float value = i < p.values.size() ? p.values[i] : 0.0f;
            text += " [" + number(value) + " " + entryPigment(p.pigmentMap[i], p, i, context) + "]";
        }
        text += " }";
    }
    else if (!p.colors.empty())
    {
        text += " color_map {";
        for (std::size_t i = 0; i < p.colors.size(); ++i)
        {
            const float value = i < p.values.size() ? p.values[i] : 0.0f;
            text += " [" + number(value) + " " + entryColour(p, i) + "]";
        }
        text += " }";
    }
    return text + valueModifiers(p) + warpsText(p);
}

/// What a normal block holds (its pattern, amount, modifiers and transform), or empty where the
/// normal cannot be said; a normal map's entries each as such a body.
std::string normalBody(const NormalParams& n, ExportContext& context)
{
    const PatternParams& p = n.pattern;
    if (p.kind == Kind::None)
    {
        return {};
    }
    const bool map = !n.map.empty();
    if (!sayable(p, context) || (!map && (p.isList() || p.kind == Kind::Average)))
    {
        context.warnings.add("normals of list, average, image or function patterns");
        return {};
    }
    // A map's entries: a list pattern's as normal blocks after its word, the rest in a map. An
    // entry that tilts nothing is a bump of no size.
    std::string entries;
    for (std::size_t i = 0; i < n.map.size(); ++i)
    {
        std::string body = n.map[i].tilts() ? normalBody(n.map[i], context) : "";
        if (body.empty())
        {
            body = "bumps 0";
        }
        entries += p.isList() ? " normal { " + body + " }"
                              : " [" + number(n.mapValues[i]) + " " + body + "]";
    }
    if (map)
    {
        const std::string transform = patternTransform(p.toPattern);
        return p.isList() ? patternHead(p) + entries + warpsText(p) + transform
                          : patternHead(p) + valueModifiers(p) + warpsText(p) + " normal_map {" +
                                entries + " }" + transform;
    }
    std::string slopeMap;
    if (!n.slopeMap.empty())
    {
        slopeMap = " slope_map {";
        for (const osg::Vec3& e : n.slopeMap)
        {
            slopeMap += " [" + number(e.x()) + " <" + number(e.y()) + ", " + number(e.z()) + ">]";
        }
        slopeMap += " }";
    }
    return patternHead(p) + " " + number(n.amount) + valueModifiers(p) + slopeMap + warpsText(p) +
           " accuracy " + number(n.accuracy) + patternTransform(p.toPattern);
}

std::string normalText(const NormalParams& n, ExportContext& context)
{
    const std::string body = normalBody(n, context);
    return body.empty() ? body : " normal { " + body + " }";
}

std::string reflectionText(const MaterialParams& m)
{
    if (m.reflectionMin == osg::Vec3() && m.reflectionMax == osg::Vec3())
    {
        return {};
    }
    std::string text = " reflection { ";
    text += m.reflectionMin == m.reflectionMax
                ? colour(toD(m.reflectionMax))
                : colour(toD(m.reflectionMin)) + ", " + colour(toD(m.reflectionMax));
    if (m.reflectionFresnelIor > 0.0f)
    {
        text += " fresnel on";
    }
    if (m.reflectionFalloff != 1.0f)
    {
        text += " falloff " + number(m.reflectionFalloff);
    }
    if (m.reflectionPower != 1.0f && m.reflectionPower > 0.0f)
    {
        text += " exponent " + number(1.0 / m.reflectionPower);
    }
    if (m.reflectionMetallic != 0.0f)
    {
        text += " metallic " + number(m.reflectionMetallic);
    }
    return text + " }";
}

std::string finishText(const MaterialParams& m, ExportContext& context)
{
    // Every value written out, so no #default of the reading scene changes it.
    std::string text = " finish { ambient " + colour(toD(m.ambient)) + " emission " +
                       colour(toD(m.emission)) + " diffuse " + number(m.diffuse);
    if (m.backDiffuse != 0.0f)
    {
        text += ", " + number(m.backDiffuse);
    }
    text += " brilliance " + number(m.brilliance) + " phong " + number(m.phong) + " phong_size " +
            number(m.phongSize) + " specular " + number(m.specular);
    if (m.specularExponent > 0.0f)
    {
        text += " roughness " + number(1.0 / m.specularExponent);
    }
    if (m.metallic != 0.0f)
    {
        text += " metallic " + number(m.metallic);
    }
    if (m.crand != 0.0f)
    {
        text += " crand " + number(m.crand);
    }
    if (m.irid > 0.0f)
    {
        text += " irid { " + number(m.irid) + " thickness " + number(m.iridThickness) +
                " turbulence " + number(m.iridTurbulence) + " }";
        if (!context.iridWavelength)
        {
            context.iridWavelength = m.iridWavelength;
        }
        else if (*context.iridWavelength != m.iridWavelength)
        {
            context.warnings.add("films of two irid_wavelength (the first written)");
        }
    }
    if (m.conserveEnergy)
    {
        text += " conserve_energy";
    }
    return text + reflectionText(m) + " }";
}

osg::Vec3d rgbOf(const osg::Vec4& c)
{
    return {c.r(), c.g(), c.b()};
}

/// a / b per channel, where b is not zero (what POV-Ray multiplies by the pigment).
osg::Vec3d over(const osg::Vec3d& a, const osg::Vec3d& b)
{
    auto q = [](double x, double y) { return y > 1e-6 ? std::min(x / y, 1e3) : 0.0; };
    return {q(a.x(), b.x()), q(a.y(), b.y()), q(a.z(), b.z())};
}

osg::Vec3d times(const osg::Vec3d& a, const osg::Vec3d& b)
{
    return {a.x() * b.x(), a.y() * b.y(), a.z() * b.z()};
}

/// A map entry is a texture's body: `texture { BODY }` without its keyword and braces.
std::string bodyOf(const std::string& texture)
{
    const std::string open = "texture { ";
    if (texture.compare(0, open.size(), open) == 0 && texture.size() >= open.size() + 2)
    {
        return texture.substr(open.size(), texture.size() - open.size() - 2);
    }
    return texture;
}

} // namespace

std::string pigmentText(const osg::Vec3& rgb, float filter, float transmit,
                        const PatternParams& pattern, ExportContext& context)
{
    // uv_mapping must come first, as povray requires.
    const std::string head = pattern.uvMapping ? "pigment { uv_mapping " : "pigment { ";
    if (pattern.kind == Kind::Image)
    {
        const std::string map = imageMapText(pattern, context);
        if (!map.empty())
        {
            return head + map + turbulenceText(pattern) + warpsText(pattern) +
                   patternTransform(pattern.toPattern) + " }";
        }
    }
    if (pattern.kind == Kind::None || !sayable(pattern, context))
    {
        return "pigment { " + colour(toD(rgb), filter, transmit) + " }";
    }
    return head + patternBody(pattern, context) + patternTransform(pattern.toPattern) + " }";
}

std::string textureText(const MaterialParams& m, ExportContext& context)
{
    return "texture { " + pigmentText(m.pigment, m.filter, m.transmit, m.pattern, context) +
           normalText(m.normal, context) + finishText(m, context) + " }";
}

namespace
{

/// ` texture_map { [value BODY] … }`.
std::string textureMapBlock(const std::vector<std::pair<float, std::string>>& entries)
{
    std::string text = " texture_map {";
    for (const auto& [value, texture] : entries)
    {
        text += "\n    [" + number(value) + " " + bodyOf(texture) + "]";
    }
    return text + " }";
}

} // namespace

std::string textureMapText(const PatternParams& map, const osg::Matrixf& geometryToMap,
                           const std::vector<std::pair<float, std::string>>& entries)
{
    std::string text = "texture { " + patternHead(map);
    if (map.isList())
    {
        for (std::size_t i = 0; i < entries.size(); ++i)
        {
            text += (i ? ", " : " ") + entries[i].second;
        }
    }
    else
    {
        text += textureMapBlock(entries);
    }
    return text + valueModifiers(map) + warpsText(map) + patternTransform(geometryToMap) + " }";
}

std::string averageTextureText(const std::vector<std::pair<float, std::string>>& entries)
{
    return "texture { average" + textureMapBlock(entries) + " }";
}

MaterialParams inSpaceOf(const MaterialParams& m, const osg::Matrixf& toGeometry)
{
    MaterialParams moved = m;
    // A uv-mapped pattern lies in uv space, which no placement moves.
    if (moved.pattern.kind != Kind::None && !moved.pattern.uvMapping)
    {
        moved.pattern.toPattern = toGeometry * m.pattern.toPattern;
    }
    if (moved.normal.pattern.kind != Kind::None)
    {
        moved.normal.pattern.toPattern = toGeometry * m.normal.pattern.toPattern;
    }
    return moved;
}

std::string interiorText(const MaterialParams& m)
{
    std::string text;
    const bool refracts = m.ior != 1.0f && m.seeThrough();
    if (refracts)
    {
        text += " ior " + number(m.ior);
    }
    else if (m.reflectionFresnelIor > 0.0f)
    {
        text += " ior " + number(m.reflectionFresnelIor);
    }
    if (m.fadeDistance > 0.0f)
    {
        text += " fade_distance " + number(m.fadeDistance) + " fade_power " + number(m.fadePower) +
                " fade_color " + colour(toD(m.fadeColor));
    }
    return text.empty() ? std::string() : "interior {" + text + " }";
}

FixedFunctionState fixedFunctionStateOf(const std::vector<const osg::StateSet*>& path)
{
    FixedFunctionState state;
    for (const osg::StateSet* ss : path)
    {
        if (!ss)
        {
            continue;
        }
        if (const auto* m =
                dynamic_cast<const osg::Material*>(ss->getAttribute(osg::StateAttribute::MATERIAL)))
        {
            state.material = m;
        }
        // A mode a StateSet does not set (INHERIT) leaves what is above it.
        const osg::StateAttribute::GLModeValue lighting = ss->getMode(GL_LIGHTING);
        if (!(lighting & osg::StateAttribute::INHERIT))
        {
            state.lighting = (lighting & osg::StateAttribute::ON) != 0;
        }
        const osg::StateAttribute::GLModeValue blend = ss->getMode(GL_BLEND);
        if (!(blend & osg::StateAttribute::INHERIT))
        {
            state.blending = (blend & osg::StateAttribute::ON) != 0;
        }
        if (const auto* texture = dynamic_cast<const osg::Texture*>(
                ss->getTextureAttribute(0, osg::StateAttribute::TEXTURE)))
        {
            const osg::Image* image = texture->getNumImages() ? texture->getImage(0) : nullptr;
            state.imageFile = image ? image->getFileName() : std::string();
            state.imageNearest =
                texture->getFilter(osg::Texture::MAG_FILTER) == osg::Texture::NEAREST;
            std::string ext = osgDB::getLowerCaseFileExtension(state.imageFile);
            if (ext == "jpg")
            {
                ext = "jpeg";
            }
            else if (ext == "tif")
            {
                ext = "tiff";
            }
            static const char* types[] = {"png", "jpeg", "tga", "ppm", "pgm",
                                          "gif", "tiff", "bmp", "exr", "hdr"};
            state.imageType.clear();
            for (const char* t : types)
            {
                if (ext == t)
                {
                    state.imageType = ext == "bmp" ? "sys" : ext;
                }
            }
            if (state.imageType.empty())
            {
                state.imageFile.clear();
            }
        }
    }
    return state;
}

bool followsVertexColour(const FixedFunctionState& state)
{
    if (!state.material)
    {
        return true; // osgViewer's default material follows the colour for ambient and diffuse
    }
    const osg::Material::ColorMode mode = state.material->getColorMode();
    return mode == osg::Material::DIFFUSE || mode == osg::Material::AMBIENT_AND_DIFFUSE;
}

std::string fixedFunctionTextureText(const FixedFunctionState& state, const osg::Vec4& rgba,
                                     const osg::Vec3& sceneAmbient, bool uvMapped)
{
    const osg::Material* m = state.material;
    const osg::Material::Face front = osg::Material::FRONT;
    const osg::Material::ColorMode mode =
        m ? m->getColorMode() : osg::Material::AMBIENT_AND_DIFFUSE;
    const bool diffuseFollows = followsVertexColour(state);
    const bool ambientFollows =
        mode == osg::Material::AMBIENT || mode == osg::Material::AMBIENT_AND_DIFFUSE;
    // Without a material both follow the colour (osgviewer's default material).
    const osg::Vec4 diffuse = diffuseFollows || !m ? rgba : m->getDiffuse(front);
    const osg::Vec4 ambient = ambientFollows || !m ? rgba : m->getAmbient(front);
    const osg::Vec3d emission = m ? rgbOf(m->getEmission(front)) : osg::Vec3d();
    const osg::Vec3d pigment = srgbToLinear(rgbOf(diffuse));
    const double alpha = diffuse.a();
    const double transmit = state.blending && alpha < 1.0 ? 1.0 - alpha : 0.0;

    std::string text = "texture { pigment { ";
    if (!state.imageFile.empty() && uvMapped)
    {
        text += "uv_mapping image_map { " + state.imageType + " \"" + state.imageFile + "\"" +
                (state.imageNearest ? "" : " interpolate 2") + " } }";
    }
    else
    {
        text += colour(pigment, 0.0, transmit) + " }";
    }
    if (!state.lighting)
    {
        // Unlit: the colour itself, as OSG draws it.
        return text + " finish { ambient 0 diffuse 0 emission 1 } }";
    }
    // POV-Ray multiplies ambient and emission by the pigment; OSG adds them on their own.
    const osg::Vec3d ambientTerm = srgbToLinear(
        times(rgbOf(ambient), osg::Vec3d(sceneAmbient.x(), sceneAmbient.y(), sceneAmbient.z())));
    text += " finish { ambient " + colour(over(ambientTerm, pigment)) + " emission " +
            colour(over(srgbToLinear(emission), pigment)) + " diffuse 1";
    if (m && m->getShininess(front) >= 1.0f)
    {
        const osg::Vec4 s = m->getSpecular(front);
        const double amount = srgbToLinear((s.r() + s.g() + s.b()) / 3.0);
        if (amount > 0.0)
        {
            text += " specular " + number(amount) + " roughness " +
                    number(1.0 / m->getShininess(front));
        }
    }
    return text + " } }";
}

} // namespace osgPov::writer
