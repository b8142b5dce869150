// SPDX-License-Identifier: MIT
#include <osgPovMaterial/MaterialLibrary>
#include <osgPovMaterial/ParamsRecord>

#include "BackToFrontBin.h"
#include "NoiseTextures.h"
#include "NormalMapCode.h"
#include "PigmentMapCode.h"
#include "ScreenTriangle.h"
#include "ShaderPrefix.h"
#include "ShaderSources.h"
#include "TransparencyDraw.h"
#include "scene/Noise.h"

#include <osg/Depth>
#include <osg/Geometry>
#include <osg/Shader>
#include <osg/Uniform>

#include <algorithm>
#include <string>

namespace osgPovMaterial
{

namespace
{

osg::ref_ptr<osg::Program> createSurfaceProgram()
{
    osg::ref_ptr<osg::Program> program = new osg::Program;
    program->setName("osgPovMaterial surface");
    program->addShader(new osg::Shader(osg::Shader::VERTEX, shaders::pov_surface_vert));
    program->addShader(new osg::Shader(osg::Shader::FRAGMENT, shaders::pov_surface_frag));
    // What both stages share, compiled once for each.
    program->addShader(new osg::Shader(osg::Shader::VERTEX, shaders::pov_common_glsl));
    program->addShader(new osg::Shader(osg::Shader::FRAGMENT, shaders::pov_common_glsl));
    program->addShader(new osg::Shader(osg::Shader::FRAGMENT, shaders::pov_light_glsl));
    program->addShader(MaterialLibrary::createImpostorShader(osg::Shader::VERTEX));
    program->addShader(MaterialLibrary::createImpostorShader(osg::Shader::FRAGMENT));
    program->addShader(new osg::Shader(osg::Shader::FRAGMENT, shaders::pov_pattern_frag));
    program->addShader(new osg::Shader(osg::Shader::FRAGMENT, shaders::pov_normal_frag));
    program->addShader(new osg::Shader(osg::Shader::FRAGMENT, shaders::pov_normal_pattern_frag));
    program->addShader(
        new osg::Shader(osg::Shader::FRAGMENT, withPrefix(shaders::pov_normal_tilt_frag, "povN")));
    program->addShader(new osg::Shader(osg::Shader::FRAGMENT, shaders::pov_transparency_frag));
    program->addShader(fogNoiseShader());
    program->addBindAttribLocation("povVertexW", MaterialLibrary::vertexWAttribute);
    program->addBindAttribLocation("povSphere", MaterialLibrary::sphereAttribute);
    return program;
}

void addLightUniforms(osg::StateSet& ss, const std::vector<LightParams>& lights)
{
    const unsigned n = static_cast<unsigned>(lights.size());
    osg::ref_ptr<osg::Uniform> position =
        new osg::Uniform(osg::Uniform::FLOAT_VEC3, "povLightPosition", n);
    osg::ref_ptr<osg::Uniform> color =
        new osg::Uniform(osg::Uniform::FLOAT_VEC3, "povLightColor", n);
    osg::ref_ptr<osg::Uniform> direction =
        new osg::Uniform(osg::Uniform::FLOAT_VEC3, "povLightDirection", n);
    osg::ref_ptr<osg::Uniform> params =
        new osg::Uniform(osg::Uniform::FLOAT_VEC4, "povLightParams", n);
    osg::ref_ptr<osg::Uniform> cone = new osg::Uniform(osg::Uniform::FLOAT_VEC4, "povLightCone", n);
    for (unsigned i = 0; i < n; ++i)
    {
        const LightParams& l = lights[i];
        osg::Vec3 axis = l.pointAt - l.position;
        if (axis.length2() > 0.0f)
        {
            axis.normalize();
        }
        else
        {
            axis.set(0.0f, 0.0f, 1.0f);
        }
        position->setElement(i, l.position);
        color->setElement(i, l.color);
        direction->setElement(i, axis);
        const bool parallel = l.parallel || l.cone == LightParams::Cone::Cylinder;
        params->setElement(i, osg::Vec4(parallel ? 1.0f : 0.0f, l.shadowless ? 0.0f : 1.0f,
                                        l.fadeDistance, l.fadePower));
        // A spotlight made parallel has no cone (pov-model.md §4.2).
        const float kind = l.cone == LightParams::Cone::Cylinder              ? 2.0f
                           : l.cone == LightParams::Cone::Spot && !l.parallel ? 1.0f
                                                                              : 0.0f;
        cone->setElement(i, osg::Vec4(kind, l.radius, l.falloff, l.tightness));
    }
    ss.addUniform(position);
    ss.addUniform(color);
    ss.addUniform(direction);
    ss.addUniform(params);
    ss.addUniform(cone);
    if (std::any_of(lights.begin(), lights.end(),
                    [](const LightParams& l) { return l.extinction != osg::Vec3(); }))
    {
        ss.setDefine("POV_LIGHT_EXTINCTION");
        osg::ref_ptr<osg::Uniform> extinction =
            new osg::Uniform(osg::Uniform::FLOAT_VEC3, "povLightExtinction", n);
        for (unsigned i = 0; i < n; ++i)
        {
            extinction->setElement(i, lights[i].extinction);
        }
        ss.addUniform(extinction);
    }
    if (std::any_of(lights.begin(), lights.end(),
                    [](const LightParams& l) { return l.fogAttenuation; }))
    {
        ss.setDefine("POV_LIGHT_FOG");
        osg::ref_ptr<osg::Uniform> fog = new osg::Uniform(osg::Uniform::FLOAT, "povLightFog", n);
        for (unsigned i = 0; i < n; ++i)
        {
            fog->setElement(i, lights[i].fogAttenuation ? 1.0f : 0.0f);
        }
        ss.addUniform(fog);
    }
}

/// A pattern's warps: POV_WARPS (their count) and their arrays, under `prefix`. A turbulence
/// warp reads the noise (POV_NOISE) whether or not the pattern does.
void addWarpUniforms(osg::StateSet& ss, const PatternParams& p, const std::string& prefix)
{
    const unsigned n =
        std::min<unsigned>(static_cast<unsigned>(p.warps.size()), PatternParams::maxWarps);
    ss.setDefine(defineWithPrefix("POV_WARPS", prefix), std::to_string(n));
    if (p.warpsReadNoise())
    {
        ss.setDefine(defineWithPrefix("POV_NOISE", prefix));
    }
    osg::ref_ptr<osg::Uniform> matrix =
        new osg::Uniform(osg::Uniform::FLOAT_MAT4, (prefix + "WarpMatrix").c_str(), n);
    osg::ref_ptr<osg::Uniform> a =
        new osg::Uniform(osg::Uniform::FLOAT_VEC4, (prefix + "WarpA").c_str(), n);
    osg::ref_ptr<osg::Uniform> b =
        new osg::Uniform(osg::Uniform::FLOAT_VEC4, (prefix + "WarpB").c_str(), n);
    osg::ref_ptr<osg::Uniform> c =
        new osg::Uniform(osg::Uniform::FLOAT_VEC4, (prefix + "WarpC").c_str(), n);
    for (unsigned i = 0; i < n; ++i)
    {
        const WarpParams& w = p.warps[i];
        matrix->setElement(i, w.toBefore);
        a->setElement(i, osg::Vec4(static_cast<float>(w.kind), static_cast<float>(w.axis), w.width,
                                   static_cast<float>(w.octaves)));
        b->setElement(i, osg::Vec4(w.vector, 0.0f));
        c->setElement(i, w.kind == WarpParams::Kind::Repeat
                             ? osg::Vec4(w.flip, 0.0f)
                             : osg::Vec4(w.lambda, w.omega, 0.0f, 0.0f));
    }
    ss.addUniform(matrix);
    ss.addUniform(a);
    ss.addUniform(b);
    ss.addUniform(c);
}

/// An image map's picture on the first unit from `firstImageUnit` that the StateSet leaves free
/// (a pigment map or a function may read several), and its uniforms under `prefix`.
void bindImage(osg::StateSet& ss, const PatternParams& p, const std::string& prefix)
{
    unsigned unit = MaterialLibrary::firstImageUnit;
    while (ss.getTextureAttribute(unit, osg::StateAttribute::TEXTURE))
    {
        ++unit;
    }
    ss.setTextureAttribute(unit, p.image.get(), osg::StateAttribute::ON);
    ss.addUniform(new osg::Uniform((prefix + "Image").c_str(), static_cast<int>(unit)));
    ss.addUniform(
        new osg::Uniform((prefix + "ImageParams").c_str(),
                         osg::Vec4(static_cast<float>(p.imageMapping), p.imageOnce ? 1.0f : 0.0f,
                                   static_cast<float>(p.imageInterpolate),
                                   p.imageIndexHeights ? 1.0f
                                   : p.imageFilterRows ? 2.0f
                                                       : 0.0f)));
    const osg::Image* picture = p.image->getImage();
    const int rows = picture ? (p.imageFilterRows ? picture->t() / 2 : picture->t()) : 1;
    ss.addUniform(
        new osg::Uniform((prefix + "ImageSizeFT").c_str(),
                         osg::Vec4(picture ? static_cast<float>(picture->s()) : 1.0f,
                                   static_cast<float>(rows), p.imageFilter, p.imageTransmit)));
}

/// The uniforms of pov_pattern.frag (prefix "pov") or of its normal copy ("povN").
/// ripples' and waves' sources (pov_pattern.frag's povWaveSources, in the copy of `prefix`):
/// centre and (w) frequency of each of POV-Ray's first `count`.
void addWaveSources(osg::StateSet& ss, int count, const std::string& prefix)
{
    const std::vector<osgPov::scene::WaveSource> sources =
        osgPov::scene::waveSources(std::max(count, 1));
    ss.setDefine(defineWithPrefix("POV_WAVE_SOURCES", prefix), std::to_string(sources.size()));
    osg::ref_ptr<osg::Uniform> u =
        new osg::Uniform(osg::Uniform::FLOAT_VEC4, (prefix + "WaveSources").c_str(),
                         static_cast<unsigned>(sources.size()));
    for (unsigned i = 0; i < sources.size(); ++i)
    {
        const osgPov::scene::WaveSource& w = sources[i];
        u->setElement(i,
                      osg::Vec4(static_cast<float>(w.center.x), static_cast<float>(w.center.y),
                                static_cast<float>(w.center.z), static_cast<float>(w.frequency)));
    }
    ss.addUniform(u.get());
}

void addPatternUniforms(osg::StateSet& ss, const PatternParams& p, const std::string& prefix)
{
    if (p.kind == PatternParams::Kind::Function && p.functionReadsNoise)
    {
        ss.setDefine(defineWithPrefix("POV_NOISE", prefix)); // the function's noise calls
    }
    ss.addUniform(new osg::Uniform((prefix + "PatternMatrix").c_str(), p.toPattern));
    ss.addUniform(new osg::Uniform(
        (prefix + "PatternWave").c_str(),
        osg::Vec4(p.frequency, p.phase, static_cast<float>(p.wave), p.waveExponent)));
    ss.addUniform(
        new osg::Uniform((prefix + "PatternShape").c_str(), osg::Vec4(p.vector, p.mortar)));
    if (p.kind == PatternParams::Kind::Crackle)
    {
        ss.addUniform(new osg::Uniform(
            (prefix + "PatternCrackle").c_str(),
            osg::Vec4(p.crackleMetric, p.crackleOffset, p.crackleSolid ? 1.0f : 0.0f, 0.0f)));
    }
    if (p.kind == PatternParams::Kind::Slope)
    {
        ss.addUniform(new osg::Uniform(
            (prefix + "PatternSlope").c_str(),
            osg::Vec4(p.slopeLow, p.slopeRange, p.slopeWeight, p.slopePointAt ? 1.0f : 0.0f)));
        ss.addUniform(new osg::Uniform((prefix + "PatternAltitude").c_str(),
                                       osg::Vec4(p.altitude, p.altitudeWeight)));
        ss.addUniform(new osg::Uniform((prefix + "PatternAltitudeRange").c_str(),
                                       osg::Vec2(p.altitudeLow, p.altitudeRange)));
    }
    if (p.kind == PatternParams::Kind::Ripples || p.kind == PatternParams::Kind::Waves)
    {
        addWaveSources(ss, p.waveCount, prefix);
    }
    if (p.kind == PatternParams::Kind::Mandel || p.kind == PatternParams::Kind::Julia)
    {
        ss.addUniform(new osg::Uniform((prefix + "PatternFractal").c_str(),
                                       osg::Vec4(static_cast<float>(p.fractalIterations),
                                                 static_cast<float>(p.fractalExponent),
                                                 static_cast<float>(p.fractalMagnet), 0.0f)));
        ss.addUniform(
            new osg::Uniform((prefix + "PatternFractalValue").c_str(),
                             osg::Vec4(static_cast<float>(p.interiorType), p.interiorFactor,
                                       static_cast<float>(p.exteriorType), p.exteriorFactor)));
    }
    if (!p.warps.empty())
    {
        addWarpUniforms(ss, p, prefix);
    }
    if (p.needsNoise())
    {
        ss.addUniform(
            new osg::Uniform((prefix + "NoiseParams").c_str(),
                             osg::Vec4(p.lambda, p.omega, p.agateTurb,
                                       static_cast<float>(std::clamp(p.noiseGenerator, 1, 3)))));
        ss.addUniform(new osg::Uniform((prefix + "Turbulence").c_str(),
                                       osg::Vec4(p.turbulence, static_cast<float>(p.octaves))));
    }
    const unsigned n =
        std::min<unsigned>(static_cast<unsigned>(p.colors.size()), PatternParams::maxEntries);
    if (n == 0)
    {
        return; // a normal's pattern: no colours
    }
    ss.addUniform(new osg::Uniform((prefix + "MapCount").c_str(), static_cast<float>(n)));
    // The array sizes of the variant: pov_pattern.frag's POV_MAP_ENTRIES.
    const unsigned slots = n > PatternParams::shortMapEntries ? PatternParams::maxEntries
                                                              : PatternParams::shortMapEntries;
    osg::ref_ptr<osg::Uniform> colors =
        new osg::Uniform(osg::Uniform::FLOAT_VEC4, (prefix + "MapColor").c_str(), slots);
    osg::ref_ptr<osg::Uniform> valueTransmit = new osg::Uniform(
        osg::Uniform::FLOAT_VEC4, (prefix + "MapValueTransmit").c_str(), slots / 2);
    // Slots past the last entry repeat it, so no index can read an unset colour.
    auto entry = [&](unsigned i) { return std::min(i, n - 1); };
    auto valueAndTransmit = [&](unsigned i)
    {
        const unsigned k = entry(i);
        return osg::Vec2(k < p.values.size() ? p.values[k] : 0.0f, p.transmits[k]);
    };
    for (unsigned i = 0; i < slots; ++i)
    {
        colors->setElement(i, p.colors[entry(i)]);
    }
    for (unsigned i = 0; i < slots / 2; ++i)
    {
        const osg::Vec2 even = valueAndTransmit(2 * i);
        const osg::Vec2 odd = valueAndTransmit(2 * i + 1);
        valueTransmit->setElement(i, osg::Vec4(even.x(), even.y(), odd.x(), odd.y()));
    }
    ss.addUniform(colors.get());
    ss.addUniform(valueTransmit.get());
}

/// pov_common.glsl's fog: POV_FOG_COUNT and one entry per fog in three arrays.
void addFogUniforms(osg::StateSet& ss, const std::vector<FogParams>& fogs)
{
    const unsigned n =
        std::min<unsigned>(static_cast<unsigned>(fogs.size()), SceneShading::maxFogs);
    ss.setDefine("POV_FOG_COUNT", std::to_string(n));
    osg::ref_ptr<osg::Uniform> color = new osg::Uniform(osg::Uniform::FLOAT_VEC4, "povFogColor", n);
    osg::ref_ptr<osg::Uniform> params =
        new osg::Uniform(osg::Uniform::FLOAT_VEC4, "povFogParams", n);
    osg::ref_ptr<osg::Uniform> up = new osg::Uniform(osg::Uniform::FLOAT_VEC4, "povFogUp", n);
    for (unsigned i = 0; i < n; ++i)
    {
        const FogParams& f = fogs[i];
        color->setElement(i, osg::Vec4(f.color, f.filter));
        params->setElement(i, osg::Vec4(f.ground ? 2.0f : 1.0f, f.distance, f.transmit, f.alt));
        up->setElement(i, osg::Vec4(f.up, f.offset));
    }
    ss.addUniform(color.get());
    ss.addUniform(params.get());
    ss.addUniform(up.get());
    if (std::none_of(fogs.begin(), fogs.begin() + n,
                     [](const FogParams& f) { return f.turbulent; }))
    {
        return;
    }
    ss.setDefine("POV_FOG_TURBULENCE");
    osg::ref_ptr<osg::Uniform> turbulence =
        new osg::Uniform(osg::Uniform::FLOAT_VEC4, "povFogTurbulence", n);
    osg::ref_ptr<osg::Uniform> vector =
        new osg::Uniform(osg::Uniform::FLOAT_VEC4, "povFogTurbulenceVector", n);
    for (unsigned i = 0; i < n; ++i)
    {
        const FogParams& f = fogs[i];
        turbulence->setElement(
            i, osg::Vec4(f.lambda, f.omega, static_cast<float>(f.octaves), f.turbDepth));
        vector->setElement(i, osg::Vec4(f.turbulence, f.turbulent ? 1.0f : 0.0f));
    }
    ss.addUniform(turbulence.get());
    ss.addUniform(vector.get());
}

/// A normal's uniforms under `prefix` ("povN" for pov_normal.frag's, normalMapEntryPrefix for a
/// map's entry): its pattern's, the inverse transpose of its matrix for normals, and the amount
/// and accuracy of pov_normal_tilt.frag. A slope map, or a normal map's values, ride in the
/// pattern copy's colour map arrays.
void addNormalUniforms(osg::StateSet& ss, const NormalParams& n, const std::string& prefix)
{
    PatternParams withMap = n.pattern;
    const auto addEntry = [&](float value, const osg::Vec4& colour)
    {
        withMap.values.push_back(value);
        withMap.colors.push_back(colour);
        withMap.transmits.push_back(0.0f);
    };
    if (!n.map.empty())
    {
        // The entries' values (pov_pattern.frag's povMapBlend picks between them).
        for (std::size_t i = 0; i < n.map.size() && i < NormalParams::maxMapEntries; ++i)
        {
            addEntry(n.mapValues[i], osg::Vec4());
        }
    }
    else if (!n.slopeMap.empty() && n.takesSlope())
    {
        // Value, and height and slope as the colour's red and green (povSlopeMapped).
        const std::size_t count =
            std::min<std::size_t>(n.slopeMap.size(), PatternParams::shortMapEntries);
        for (std::size_t i = 0; i < count; ++i)
        {
            const osg::Vec3& e = n.slopeMap[i];
            addEntry(e.x(), osg::Vec4(e.y(), e.z(), 0.0f, 0.0f));
        }
    }
    addPatternUniforms(ss, withMap, prefix);
    const osg::Matrixf& m = n.pattern.toPattern;
    // GLSL reads OSG's row-vector matrices transposed: PREFIXPatternMatrix is mᵀ, so the
    // inverse transpose GLSL needs is m⁻¹, stored so that GLSL reads it untransposed.
    osg::Matrixf inverse = osg::Matrixf::inverse(m);
    ss.addUniform(new osg::Uniform((prefix + "NormalToPattern").c_str(),
                                   osg::Matrix3(inverse(0, 0), inverse(1, 0), inverse(2, 0),
                                                inverse(0, 1), inverse(1, 1), inverse(2, 1),
                                                inverse(0, 2), inverse(1, 2), inverse(2, 2))));
    ss.addUniform(
        new osg::Uniform((prefix + "TiltAmount").c_str(), osg::Vec2(n.amount, n.accuracy)));
}

bool anyLight(const std::vector<LightParams>& lights, bool (*test)(const LightParams&))
{
    for (const LightParams& l : lights)
    {
        if (test(l))
        {
            return true;
        }
    }
    return false;
}

} // namespace

MaterialLibrary::MaterialLibrary() : _program(createSurfaceProgram()) {}

MaterialLibrary::~MaterialLibrary() = default;

void MaterialLibrary::bindNoise(osg::StateSet& ss, const std::string& prefix)
{
    if (!_noise)
    {
        _noise = std::make_unique<NoiseTextures>();
    }
    _noise->bind(ss, prefix);
}

void MaterialLibrary::bindPlainNoise(osg::StateSet& ss, int noiseGenerator)
{
    for (const char* define : {"POVF_PATTERN", "POVF_NOISE", "POVF_NO_VARYING"})
    {
        ss.setDefine(define);
    }
    ss.addUniform(new osg::Uniform(
        "povFNoiseParams",
        osg::Vec4(2.0f, 0.5f, 1.0f, static_cast<float>(std::clamp(noiseGenerator, 1, 3)))));
    bindNoise(ss, "povF");
}

std::vector<std::string> MaterialLibrary::addPattern(osg::StateSet& ss,
                                                     const PatternParams& pattern,
                                                     const std::string& prefix)
{
    addPatternUniforms(ss, pattern, prefix);
    if (pattern.needsNoise())
    {
        bindNoise(ss, prefix);
    }
    if (pattern.kind == PatternParams::Kind::Image && pattern.image)
    {
        bindImage(ss, pattern, prefix);
    }
    std::vector<std::string> sources = addFunction(ss, pattern, prefix);
    if (pattern.pigmentMap.empty())
    {
        return sources;
    }
    for (std::size_t i = 0; i < pattern.pigmentMap.size(); ++i)
    {
        if (pattern.pigmentMap[i].kind != PatternParams::Kind::None)
        {
            const std::vector<std::string> entry =
                addPatternCopy(ss, pattern.pigmentMap[i], prefix + "P" + std::to_string(i));
            sources.insert(sources.end(), entry.begin(), entry.end());
        }
    }
    sources.push_back(pigmentMapDispatcher(pattern, prefix));
    return sources;
}

std::vector<std::string> MaterialLibrary::addFunction(osg::StateSet& ss,
                                                      const PatternParams& pattern,
                                                      const std::string& prefix)
{
    std::vector<std::string> sources;
    if (pattern.kind != PatternParams::Kind::Function)
    {
        return sources;
    }
    // The function's code, and a copy of the pattern code for each pattern it reads.
    for (std::size_t i = 0; i < pattern.functionPatterns.size(); ++i)
    {
        const std::vector<std::string> callee =
            addPatternCopy(ss, pattern.functionPatterns[i], prefix + "C" + std::to_string(i));
        sources.insert(sources.end(), callee.begin(), callee.end());
    }
    sources.push_back(withPrefix(pattern.function, prefix));
    return sources;
}

std::vector<std::string> MaterialLibrary::addPatternCopy(osg::StateSet& ss,
                                                         const PatternParams& pattern,
                                                         const std::string& prefix)
{
    std::vector<std::string> sources{withPrefix(shaders::pov_pattern_frag, prefix)};
    ss.setDefine(defineWithPrefix("POV_NO_VARYING", prefix));
    MaterialParams pigment;
    pigment.pattern = pattern;
    for (const std::string& define : MaterialKey::fromParams(pigment).forLightCount(0).defines())
    {
        ss.setDefine(defineWithPrefix(define, prefix));
    }
    const std::vector<std::string> more = addPattern(ss, pattern, prefix);
    sources.insert(sources.end(), more.begin(), more.end());
    return sources;
}

std::vector<std::string> MaterialLibrary::addNormalMap(osg::StateSet& ss,
                                                       const NormalParams& normal)
{
    std::vector<std::string> sources;
    for (std::size_t i = 0; i < normal.map.size() && i < NormalParams::maxMapEntries; ++i)
    {
        const NormalParams& entry = normal.map[i];
        if (!entry.tilts())
        {
            continue;
        }
        // The entry's copies of the pattern and tilt code, switched on by the defines a
        // material's normal would have, under the entry's prefix.
        const std::string prefix = normalMapEntryPrefix(i);
        const std::string upper = "POVN" + std::to_string(i) + "_";
        sources.push_back(withPrefix(shaders::pov_pattern_frag, prefix));
        sources.push_back(withPrefix(shaders::pov_normal_tilt_frag, prefix));
        ss.setDefine(upper + "NO_VARYING");
        MaterialParams alone;
        alone.normal = entry;
        alone.normal.map.clear();
        const MaterialKey key = MaterialKey::fromParams(alone);
        for (const std::string& define : key.defines())
        {
            if (define.rfind("POVN_", 0) == 0)
            {
                ss.setDefine(upper + define.substr(5));
            }
        }
        addNormalUniforms(ss, alone.normal, prefix);
        if (entry.pattern.needsNoise())
        {
            bindNoise(ss, prefix);
        }
        if (entry.pattern.kind == PatternParams::Kind::Image && entry.pattern.image)
        {
            bindImage(ss, entry.pattern, prefix);
        }
        const std::vector<std::string> function = addFunction(ss, entry.pattern, prefix);
        sources.insert(sources.end(), function.begin(), function.end());
    }
    sources.push_back(normalMapDispatcher(normal));
    return sources;
}

osg::Program* MaterialLibrary::surfaceProgramWith(const std::vector<std::string>& sources)
{
    osg::ref_ptr<osg::Program>& program = _mapPrograms[sources];
    if (!program)
    {
        program = new osg::Program;
        program->setName("osgPovMaterial surface with a pigment map");
        for (unsigned i = 0; i < _program->getNumShaders(); ++i)
        {
            program->addShader(_program->getShader(i));
        }
        for (const auto& [name, index] : _program->getAttribBindingList())
        {
            program->addBindAttribLocation(name, index);
        }
        for (const std::string& source : sources)
        {
            program->addShader(new osg::Shader(osg::Shader::FRAGMENT, source));
        }
    }
    return program.get();
}

std::vector<osg::Program*> MaterialLibrary::programs() const
{
    std::vector<osg::Program*> out{_program.get()};
    for (const auto& [sources, program] : _mapPrograms)
    {
        out.push_back(program.get());
    }
    return out;
}

osg::ref_ptr<osg::Geode> MaterialLibrary::createSky(const SkyParams& sky)
{
    osg::ref_ptr<osg::Program> program = new osg::Program;
    program->setName("osgPovMaterial sky");
    program->addShader(new osg::Shader(osg::Shader::VERTEX, shaders::pov_sky_vert));
    program->addShader(new osg::Shader(osg::Shader::FRAGMENT, shaders::pov_sky_frag));
    program->addShader(new osg::Shader(osg::Shader::FRAGMENT, shaders::pov_common_glsl));
    program->addShader(fogNoiseShader());

    osg::ref_ptr<osg::StateSet> ss = new osg::StateSet;
    ss->setUserData(new SkyRecord(sky));
    ss->setAttributeAndModes(program.get(), osg::StateAttribute::ON);
    const std::vector<SkyLayer> layers =
        sky.layers.empty() ? std::vector<SkyLayer>{SkyLayer{}} : sky.layers;
    ss->setDefine("POV_SKY_LAYERS", std::to_string(layers.size()));
    if (sky.legacy)
    {
        ss->setDefine("POV_SKY_LEGACY");
    }
    // Layer k's code under the prefix povS<k>, and the dispatcher pov_sky.frag calls.
    std::string dispatcher = "#version 120\n";
    std::string calls;
    for (std::size_t k = 0; k < layers.size(); ++k)
    {
        const SkyLayer& layer = layers[k];
        const std::string prefix = "povS" + std::to_string(k);
        program->addShader(new osg::Shader(osg::Shader::FRAGMENT,
                                           withPrefix(shaders::pov_sky_layer_frag, prefix)));
        ss->addUniform(new osg::Uniform((prefix + "Pigment").c_str(), layer.pigment));
        ss->addUniform(new osg::Uniform((prefix + "FilterTransmit").c_str(),
                                        osg::Vec2(layer.filter, layer.transmit)));
        if (layer.pattern.kind != PatternParams::Kind::None)
        {
            for (const std::string& source : addPatternCopy(*ss, layer.pattern, prefix))
            {
                program->addShader(new osg::Shader(osg::Shader::FRAGMENT, source));
            }
        }
        dispatcher += "void " + prefix + "SkyLayerPigment(vec3 d, out vec3 rgb, out vec2 ft);\n";
        calls += (k == 0 ? "    if" : "    else if") + std::string(" (k == ") + std::to_string(k) +
                 ") " + prefix + "SkyLayerPigment(d, rgb, ft);\n";
    }
    dispatcher += "void povSkyPigment(int k, vec3 d, out vec3 rgb, out vec2 ft)\n{\n" + calls +
                  "    else { rgb = vec3(0.0); ft = vec2(0.0); }\n}\n";
    program->addShader(new osg::Shader(osg::Shader::FRAGMENT, dispatcher));
    ss->addUniform(new osg::Uniform("povSkyEmission", sky.emission));
    ss->addUniform(new osg::Uniform("povSkyBackground", sky.background));
    // After the surfaces, only where none is: depth 1 passes LEQUAL against the cleared depth.
    ss->setRenderBinDetails(10, "RenderBin");
    ss->setAttributeAndModes(new osg::Depth(osg::Depth::LEQUAL, 0.0, 1.0, false),
                             osg::StateAttribute::ON);

    osg::ref_ptr<osg::Geometry> triangle = createScreenTriangle();
    triangle->setStateSet(ss.get());

    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->setName("sky_sphere");
    geode->addDrawable(triangle.get());
    geode->setCullingActive(false);
    return geode;
}

osg::ref_ptr<osg::StateSet> MaterialLibrary::createSceneStateSet(const SceneShading& shading)
{
    osg::ref_ptr<osg::StateSet> ss = new osg::StateSet;
    ss->setUserData(new SceneShadingRecord(shading));
    ss->setAttributeAndModes(_program.get(), osg::StateAttribute::ON);
    // POV-Ray shades both sides of every surface.
    ss->setMode(GL_CULL_FACE, osg::StateAttribute::OFF);
    ss->addUniform(new osg::Uniform("povAmbientLight", shading.ambientLight));
    ss->addUniform(new osg::Uniform("povWorkingGamma", shading.workingGamma));

    _lightCount = static_cast<int>(shading.lights.size());
    if (_lightCount > 0)
    {
        ss->setDefine("POV_LIGHT_COUNT", std::to_string(_lightCount));
        addLightUniforms(*ss, shading.lights);
    }
    if (anyLight(shading.lights, [](const LightParams& l)
                 { return l.parallel || l.cone == LightParams::Cone::Cylinder; }))
    {
        ss->setDefine("POV_LIGHT_PARALLEL");
    }
    if (anyLight(shading.lights, [](const LightParams& l)
                 { return l.cone == LightParams::Cone::Spot && !l.parallel; }))
    {
        ss->setDefine("POV_LIGHT_SPOT");
    }
    if (anyLight(shading.lights,
                 [](const LightParams& l) { return l.cone == LightParams::Cone::Cylinder; }))
    {
        ss->setDefine("POV_LIGHT_CYLINDER");
    }
    if (anyLight(shading.lights, [](const LightParams& l) { return l.fadePower > 0.0f; }))
    {
        ss->setDefine("POV_LIGHT_FADE");
    }
    if (shading.gammaHandling)
    {
        ss->setDefine("POV_GAMMA");
        if (shading.workingIsSrgb)
        {
            ss->setDefine("POV_GAMMA_NEUTRAL");
        }
        else if (shading.workingGamma == 1.0f)
        {
            ss->setDefine("POV_WORKING_GAMMA_ONE"); // no pow per pixel
        }
    }
    if (shading.farGeometry)
    {
        ss->setDefine("POV_FAR_CUT");
    }
    if (!shading.fogs.empty())
    {
        addFogUniforms(*ss, shading.fogs);
        if (ss->getDefineList().count("POV_FOG_TURBULENCE"))
        {
            bindPlainNoise(*ss, shading.noiseGenerator); // the fog's noise
        }
    }
    if (shading.legacyTransparency)
    {
        ss->setDefine("POV_LEGACY_TRANSPARENCY");
    }
    if (shading.rawOutput)
    {
        ss->setDefine("POV_RAW_OUTPUT");
    }
    return ss;
}

osg::ref_ptr<osg::Shader> MaterialLibrary::createImpostorShader(osg::Shader::Type stage)
{
    return new osg::Shader(stage, shaders::pov_impostor_glsl);
}

osg::StateSet* MaterialLibrary::impostorStateSet()
{
    if (!_impostor)
    {
        _impostor = new osg::StateSet;
        _impostor->setDefine("POV_IMPOSTOR_SPHERE");
    }
    return _impostor.get();
}

osg::StateSet* MaterialLibrary::vertexWStateSet(bool rayLengthCut)
{
    osg::ref_ptr<osg::StateSet>& ss = _vertexW[rayLengthCut ? 1 : 0];
    if (!ss)
    {
        ss = new osg::StateSet;
        ss->setDefine("POV_VERTEX_W");
        if (rayLengthCut)
        {
            ss->setDefine("POV_FAR_CUT");
        }
    }
    return ss.get();
}

MaterialKey MaterialLibrary::keyFor(const MaterialParams& params) const
{
    return MaterialKey::fromParams(params).forLightCount(_lightCount);
}

osg::StateSet* MaterialLibrary::getOrCreateMaterialStateSet(const MaterialParams& p)
{
    osg::ref_ptr<osg::StateSet>& slot = _materials[p];
    if (slot)
    {
        return slot.get();
    }
    slot = new osg::StateSet;
    slot->setUserData(new MaterialRecord(p));
    const MaterialKey key = keyFor(p);
    for (const std::string& define : key.defines())
    {
        slot->setDefine(define);
    }
    slot->addUniform(new osg::Uniform("povPigment", p.pigment));
    slot->addUniform(new osg::Uniform("povFilterTransmit", osg::Vec2(p.filter, p.transmit)));
    slot->addUniform(new osg::Uniform("povAmbient", p.ambient));
    slot->addUniform(new osg::Uniform("povEmission", p.emission));
    slot->addUniform(new osg::Uniform("povDiffuse", p.diffuse));
    slot->addUniform(new osg::Uniform("povBackDiffuse", p.backDiffuse));
    slot->addUniform(new osg::Uniform("povBrilliance", p.brilliance));
    slot->addUniform(new osg::Uniform("povPhong", p.phong));
    slot->addUniform(new osg::Uniform("povPhongSize", p.phongSize));
    slot->addUniform(new osg::Uniform("povSpecular", p.specular));
    slot->addUniform(new osg::Uniform("povSpecularExponent", p.specularExponent));
    slot->addUniform(new osg::Uniform("povMetallic", p.metallic));
    slot->addUniform(new osg::Uniform("povDrawSide", p.drawSide));
    if (key.has(MaterialKey::Crand))
    {
        slot->addUniform(new osg::Uniform("povCrand", p.crand));
    }
    if (key.has(MaterialKey::Irid))
    {
        slot->addUniform(new osg::Uniform(
            "povIrid", osg::Vec4(p.irid, p.iridThickness, p.iridTurbulence, 0.0f)));
        slot->addUniform(new osg::Uniform("povIridWavelength", p.iridWavelength));
        if (p.iridTurbulence != 0.0f)
        {
            // The film's thickness varies by the noise, as the fog's density does.
            slot->setDefine("POV_IRID_TURBULENCE");
            bindPlainNoise(*slot, p.iridNoiseGenerator);
        }
    }
    // Code beyond the surface program's: a pigment map's entries, a texture map's pattern.
    std::vector<std::string> moreSources;
    if (p.pattern.kind != PatternParams::Kind::None)
    {
        moreSources = addPattern(*slot, p.pattern, "pov");
    }
    if (key.has(MaterialKey::SelectMap) && p.selectMap.kind != PatternParams::Kind::None)
    {
        const std::vector<std::string> select = addPatternCopy(*slot, p.selectMap, "povS");
        moreSources.insert(moreSources.end(), select.begin(), select.end());
    }
    if (key.has(MaterialKey::SelectMap) && p.selectGate.kind != PatternParams::Kind::None)
    {
        const std::vector<std::string> gate = addPatternCopy(*slot, p.selectGate, "povG");
        moreSources.insert(moreSources.end(), gate.begin(), gate.end());
    }
    if (key.normal() != 0)
    {
        // A function normal's code and callees (the normal's pattern copy is in every program).
        const std::vector<std::string> normal = addFunction(*slot, p.normal.pattern, "povN");
        moreSources.insert(moreSources.end(), normal.begin(), normal.end());
        if (key.has(MaterialKey::NormalMap))
        {
            const std::vector<std::string> map = addNormalMap(*slot, p.normal);
            moreSources.insert(moreSources.end(), map.begin(), map.end());
        }
    }
    if (!moreSources.empty())
    {
        slot->setAttributeAndModes(surfaceProgramWith(moreSources), osg::StateAttribute::ON);
    }
    if (key.has(MaterialKey::Reflection))
    {
        slot->addUniform(new osg::Uniform("povReflectionMin", p.reflectionMin));
        slot->addUniform(new osg::Uniform("povReflectionMax", p.reflectionMax));
        slot->addUniform(new osg::Uniform("povReflectionParams",
                                          osg::Vec4(p.reflectionFalloff, p.reflectionPower,
                                                    p.reflectionMetallic, p.reflectionFresnelIor)));
        if (!key.has(MaterialKey::ReflectionCube))
        {
            slot->setTextureAttribute(mirrorUnit, p.mirror, osg::StateAttribute::ON);
            slot->addUniform(new osg::Uniform("povMirrorMap", static_cast<int>(mirrorUnit)));
        }
    }
    // A cube mirror of the surroundings: what curved reflection and refraction both read.
    if (key.has(MaterialKey::ReflectionCube) || key.has(MaterialKey::Refraction))
    {
        slot->setTextureAttribute(mirrorUnit, p.mirrorCube, osg::StateAttribute::ON);
        slot->addUniform(new osg::Uniform("povReflectionCube", static_cast<int>(mirrorUnit)));
        slot->addUniform(new osg::Uniform("povReflectionCubeCentre", p.mirrorCubeCentre));
    }
    if (key.has(MaterialKey::Select))
    {
        slot->addUniform(new osg::Uniform("povSelectMatrix", p.selectMatrix));
        slot->addUniform(new osg::Uniform("povSelectCell", static_cast<float>(p.selectCell)));
        slot->addUniform(new osg::Uniform("povSelectWeight", p.selectWeight));
    }
    if (key.has(MaterialKey::Refraction))
    {
        slot->setTextureAttribute(insideUnit, p.insideCube, osg::StateAttribute::ON);
        slot->addUniform(new osg::Uniform("povInsideCube", static_cast<int>(insideUnit)));
        slot->addUniform(new osg::Uniform("povIor", p.ior));
        slot->addUniform(new osg::Uniform("povFadeColor", p.fadeColor));
        slot->addUniform(new osg::Uniform("povFade", osg::Vec2(p.fadeDistance, p.fadePower)));
    }
    if (key.has(MaterialKey::Transparent))
    {
        slot->addUniform(new osg::Uniform("povBehindMap", static_cast<int>(behindUnit)));
        if (p.layer == 0)
        {
            // A see-through inside (interior_texture) lies behind the outsides of its bin.
            slot->setRenderBinDetails(p.drawSide < 0.0f ? transparentBin - 1 : transparentBin,
                                      backToFrontBinName());
        }
        else
        {
            // Drawn only where the layers below are the nearest surface: at their depth. A
            // texture map's entry is also the first drawn where no entry before it weighs:
            // there it keeps its depth, so that its far sides do not show.
            slot->setAttributeAndModes(
                new osg::Depth(osg::Depth::LEQUAL, 0.0, 1.0, key.has(MaterialKey::SelectMap)),
                osg::StateAttribute::ON);
            if (p.belowSeeThrough)
            {
                slot->setRenderBinDetails(transparentBin + p.layer, backToFrontBinName());
            }
            else
            {
                slot->setRenderBinDetails(std::min(p.layer, 9), "RenderBin");
            }
        }
    }
    if (key.normal() != 0)
    {
        addNormalUniforms(*slot, p.normal, "povN");
        if (p.normal.pattern.needsNoise())
        {
            bindNoise(*slot, "povN");
        }
        if (p.normal.pattern.kind == PatternParams::Kind::Image && p.normal.pattern.image)
        {
            bindImage(*slot, p.normal.pattern, "povN"); // a bump_map's picture
        }
    }
    return slot.get();
}

void MaterialLibrary::applyMaterial(osg::Geometry& geometry, const MaterialParams& params)
{
    geometry.setStateSet(getOrCreateMaterialStateSet(params));
    if (!keyFor(params).has(MaterialKey::Transparent))
    {
        geometry.setDrawCallback(nullptr); // a copy of a see-through drawable may carry one
        return;
    }
    if (!_bothSidesDraw)
    {
        osg::ref_ptr<BehindCopy> copy = new BehindCopy(behindUnit);
        _bothSidesDraw = new TransparencyDraw(copy.get(), true);
        _frontLayerDraw = new TransparencyDraw(copy.get(), false);
    }
    geometry.setDrawCallback(params.layer == 0 ? _bothSidesDraw.get() : _frontLayerDraw.get());
}

} // namespace osgPovMaterial
