// SPDX-License-Identifier: MIT
#include <osgPovMaterial/MaterialKey>

#include <utility>

namespace osgPovMaterial
{

namespace
{

/// Whether a pattern kind, as the key stores it (PatternParams::Kind's index), reads noise.
bool kindReadsNoise(unsigned kind)
{
    return PatternParams::readsNoise(static_cast<PatternParams::Kind>(kind));
}

} // namespace

MaterialKey MaterialKey::fromParams(const MaterialParams& p)
{
    std::uint64_t bits = 0;
    const bool diffuse = p.diffuse > 0.0f || p.backDiffuse > 0.0f;
    if (diffuse)
    {
        bits |= Diffuse;
        if (p.brilliance != 1.0f)
        {
            bits |= Brilliance;
        }
    }
    if (p.backDiffuse != 0.0f)
    {
        bits |= BackDiffuse;
    }
    if (p.phong > 0.0f)
    {
        bits |= Phong;
    }
    if (p.specular > 0.0f)
    {
        bits |= Specular;
    }
    if (p.metallic != 0.0f && (bits & (Phong | Specular)))
    {
        bits |= Metallic;
    }
    if (p.crand != 0.0f && (bits & Diffuse))
    {
        bits |= Crand;
    }
    if (p.irid > 0.0f)
    {
        bits |= Irid;
    }
    if (p.doubleIlluminate)
    {
        bits |= DoubleIlluminate;
    }
    using Kind = PatternParams::Kind;
    const Kind kind = p.pattern.kind == Kind::Spotted || p.pattern.kind == Kind::Bumps
                          ? Kind::Bozo // the same code
                          : p.pattern.kind;
    bits |= static_cast<std::uint64_t>(kind) << patternShift;
    if (p.pattern.displacedByTurbulence())
    {
        bits |= Turbulence;
    }
    if (p.pattern.colors.size() > PatternParams::shortMapEntries)
    {
        bits |= LongMap;
    }
    if (!p.pattern.pigmentMap.empty() && kind != Kind::None)
    {
        bits |= PigmentMap;
    }
    if (p.pattern.uvMapping && kind != Kind::None)
    {
        bits |= UvMapping;
    }
    if (p.normal.tilts())
    {
        bits |= static_cast<std::uint64_t>(p.normal.pattern.kind) << normalShift;
        if (p.normal.pattern.displacedByTurbulence())
        {
            bits |= NormalTurbulence;
        }
        if (!p.normal.map.empty())
        {
            bits |= NormalMap; // the pattern only picks the entries: no slope map of its own
        }
        else if (!p.normal.slopeMap.empty() && p.normal.takesSlope())
        {
            bits |= SlopeMap;
        }
    }
    if (p.mirror)
    {
        bits |= Reflection;
    }
    else if (p.mirrorCube && (p.reflectionMin != osg::Vec3() || p.reflectionMax != osg::Vec3()))
    {
        bits |= Reflection | ReflectionCube;
    }
    if (p.selectCell >= 0)
    {
        bits |= Select;
    }
    else if (p.selectMap.kind != Kind::None || p.selectWeight >= 0.0f)
    {
        bits |= Select | SelectMap;
    }
    if (p.seeThrough() || p.layer > 0)
    {
        bits |= Transparent;
        if (p.conserveEnergy && (bits & Reflection))
        {
            bits |= ConserveEnergy;
        }
        if (p.ior != 1.0f && p.insideCube && p.mirrorCube && p.layer == 0)
        {
            bits |= Refraction;
        }
    }
    return MaterialKey(bits);
}

bool MaterialKey::normalNeedsNoise() const
{
    return has(NormalTurbulence) || kindReadsNoise(normal());
}

bool MaterialKey::needsNoise() const
{
    return has(Turbulence) || kindReadsNoise(pattern());
}

MaterialKey MaterialKey::forLightCount(int lightCount) const
{
    return lightCount > 0
               ? *this
               : MaterialKey(_bits & (patternMask | Turbulence | LongMap | PigmentMap | UvMapping |
                                      Reflection | ReflectionCube | Transparent | Refraction |
                                      Select | ConserveEnergy | SelectMap | Irid));
}

std::vector<std::string> MaterialKey::defines() const
{
    static const char* const names[] = {
        "POV_DIFFUSE",  "POV_BACK_DIFFUSE", "POV_BRILLIANCE",       "POV_PHONG",
        "POV_SPECULAR", "POV_METALLIC",     "POV_DOUBLE_ILLUMINATE"};
    std::vector<std::string> out;
    for (std::uint32_t i = 0; i < sizeof(names) / sizeof(names[0]); ++i)
    {
        if (_bits & (1ull << i))
        {
            out.emplace_back(names[i]);
        }
    }
    // In PatternParams::Kind's order, after None.
    static const char* const patterns[] = {
        "POV_PATTERN_CHECKER",   "POV_PATTERN_HEXAGON",     "POV_PATTERN_BRICK",
        "POV_PATTERN_GRADIENT",  "POV_PATTERN_RADIAL",      "POV_PATTERN_ONION",
        "POV_PATTERN_SPHERICAL", "POV_PATTERN_CYLINDRICAL", "POV_PATTERN_BOXED",
        "POV_PATTERN_PLANAR",    "POV_PATTERN_BOZO",        "POV_PATTERN_BOZO",
        "POV_PATTERN_BOZO",      "POV_PATTERN_DENTS",       "POV_PATTERN_GRANITE",
        "POV_PATTERN_LEOPARD",   "POV_PATTERN_MARBLE",      "POV_PATTERN_WOOD",
        "POV_PATTERN_AGATE",     "POV_PATTERN_WRINKLES",    "POV_PATTERN_RIPPLES",
        "POV_PATTERN_WAVES",     "POV_PATTERN_CRACKLE",     "POV_PATTERN_AVERAGE",
        "POV_PATTERN_FUNCTION",  "POV_PATTERN_IMAGE",       "POV_PATTERN_SPIRAL1",
        "POV_PATTERN_SPIRAL2",   "POV_PATTERN_QUILTED",     "POV_PATTERN_MANDEL",
        "POV_PATTERN_JULIA",     "POV_PATTERN_SLOPE"};
    const unsigned kind = pattern();
    if (kind > 0 && kind <= sizeof(patterns) / sizeof(patterns[0]) && *patterns[kind - 1])
    {
        out.emplace_back("POV_PATTERN");
        out.emplace_back(patterns[kind - 1]);
    }
    if (needsNoise())
    {
        out.emplace_back("POV_NOISE");
    }
    // The features that are one bit and one define each.
    static const std::pair<Bit, const char*> switches[] = {{Turbulence, "POV_TURBULENCE"},
                                                           {Reflection, "POV_REFLECTION"},
                                                           {ReflectionCube, "POV_REFLECTION_CUBE"},
                                                           {Refraction, "POV_REFRACTION"},
                                                           {Select, "POV_SELECT"},
                                                           {SelectMap, "POV_SELECT_MAP"},
                                                           {Transparent, "POV_TRANSPARENT"},
                                                           {Crand, "POV_CRAND"},
                                                           {LongMap, "POV_LONG_MAP"},
                                                           {PigmentMap, "POV_PIGMENT_MAP"},
                                                           {UvMapping, "POV_UV_MAPPING"},
                                                           {ConserveEnergy, "POV_CONSERVE_ENERGY"},
                                                           {Irid, "POV_IRID"}};
    for (const auto& [bit, name] : switches)
    {
        if (has(bit))
        {
            out.emplace_back(name);
        }
    }
    // The normal's pattern, in the POVN_ copy of the pattern code (bumps is its own here).
    static const char* const normals[] = {
        "CHECKER",     "HEXAGON", "BRICK",   "GRADIENT", "RADIAL", "ONION",    "SPHERICAL",
        "CYLINDRICAL", "BOXED",   "PLANAR",  "BOZO",     "BOZO",   "BUMPS",    "DENTS",
        "GRANITE",     "LEOPARD", "MARBLE",  "WOOD",     "AGATE",  "WRINKLES", "RIPPLES",
        "WAVES",       "CRACKLE", "AVERAGE", "FUNCTION", "IMAGE",  "SPIRAL1",  "SPIRAL2",
        "QUILTED",     "MANDEL",  "JULIA",   "SLOPE"}; // IMAGE: a bump_map
    const unsigned n = normal();
    if (n > 0 && n <= sizeof(normals) / sizeof(normals[0]) && *normals[n - 1])
    {
        out.emplace_back("POV_NORMAL");
        out.emplace_back("POVN_PATTERN");
        out.emplace_back(std::string("POVN_PATTERN_") + normals[n - 1]);
        if (normalNeedsNoise())
        {
            out.emplace_back("POVN_NOISE");
        }
        if (has(NormalTurbulence))
        {
            out.emplace_back("POVN_TURBULENCE");
        }
        if (has(SlopeMap))
        {
            out.emplace_back("POVN_SLOPE_MAP");
        }
        if (has(NormalMap))
        {
            out.emplace_back("POVN_NORMAL_MAP");
        }
    }
    return out;
}

} // namespace osgPovMaterial
