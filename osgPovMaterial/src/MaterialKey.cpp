// SPDX-License-Identifier: MIT
#include <osgPovMaterial/MaterialKey>

namespace osgPovMaterial
{

MaterialKey MaterialKey::fromParams(const MaterialParams& p)
{
    std::uint32_t bits = 0;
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
    if (p.doubleIlluminate)
    {
        bits |= DoubleIlluminate;
    }
    bits |= static_cast<std::uint32_t>(p.pattern.kind) << patternShift;
    return MaterialKey(bits);
}

MaterialKey MaterialKey::forLightCount(int lightCount) const
{
    return lightCount > 0 ? *this : MaterialKey(_bits & patternMask);
}

std::vector<std::string> MaterialKey::defines() const
{
    static const char* const names[] = {
        "POV_DIFFUSE",  "POV_BACK_DIFFUSE", "POV_BRILLIANCE",       "POV_PHONG",
        "POV_SPECULAR", "POV_METALLIC",     "POV_DOUBLE_ILLUMINATE"};
    std::vector<std::string> out;
    for (std::uint32_t i = 0; i < sizeof(names) / sizeof(names[0]); ++i)
    {
        if (_bits & (1u << i))
        {
            out.emplace_back(names[i]);
        }
    }
    // In PatternParams::Kind's order, after None.
    static const char* const patterns[] = {"POV_PATTERN_CHECKER",   "POV_PATTERN_HEXAGON",
                                           "POV_PATTERN_BRICK",     "POV_PATTERN_GRADIENT",
                                           "POV_PATTERN_RADIAL",    "POV_PATTERN_ONION",
                                           "POV_PATTERN_SPHERICAL", "POV_PATTERN_CYLINDRICAL",
                                           "POV_PATTERN_BOXED",     "POV_PATTERN_PLANAR"};
    const unsigned kind = pattern();
    if (kind > 0 && kind <= sizeof(patterns) / sizeof(patterns[0]))
    {
        out.emplace_back("POV_PATTERN");
        out.emplace_back(patterns[kind - 1]);
    }
    return out;
}

} // namespace osgPovMaterial
