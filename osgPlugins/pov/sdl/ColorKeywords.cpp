// SPDX-License-Identifier: MIT
#include "ColorKeywords.h"

#include <cmath>

namespace osgPov::sdl
{

namespace
{
/// sRGB-encoded value → linear (for the srgb colour keywords, pov-model.md §3.1).
double srgbDecode(double v)
{
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}
} // namespace

bool isColorKeyword(Keyword keyword)
{
    return keyword == Keyword::Rgb || keyword == Keyword::Rgbf || keyword == Keyword::Rgbt ||
           keyword == Keyword::Rgbft || keyword == Keyword::Srgb || keyword == Keyword::Srgbf ||
           keyword == Keyword::Srgbt || keyword == Keyword::Srgbft;
}

int colorKeywordArity(Keyword keyword)
{
    switch (keyword)
    {
    case Keyword::Rgbft:
    case Keyword::Srgbft:
        return 5;
    case Keyword::Rgbf:
    case Keyword::Rgbt:
    case Keyword::Srgbf:
    case Keyword::Srgbt:
        return 4;
    default:
        return 3;
    }
}

/// Applies a colour keyword's promotion: rgb F → <F,F,F>, rgbf needs 4 values, the srgb forms
/// decode the colour (not filter and transmit) from sRGB.
Vector makeColorFromKeyword(Keyword keyword, const Vector& v, double workingGamma)
{
    Vector out;
    out.size = 5;
    out.isColor = true;
    const int needed = colorKeywordArity(keyword);
    for (int i = 0; i < needed; ++i)
    {
        out[i] = v[i];
    }
    if (keyword == Keyword::Rgbt || keyword == Keyword::Srgbt)
    {
        out[4] = v[3];
        out[3] = 0.0;
    }
    if (keyword == Keyword::Srgb || keyword == Keyword::Srgbf || keyword == Keyword::Srgbt ||
        keyword == Keyword::Srgbft)
    {
        for (int i = 0; i < 3; ++i)
        {
            out[i] = std::pow(srgbDecode(v[i]), 1.0 / workingGamma);
        }
    }
    return out;
}

} // namespace osgPov::sdl
