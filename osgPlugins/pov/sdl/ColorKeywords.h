// SPDX-License-Identifier: MIT
#pragma once

#include "Token.h"
#include "Value.h"

namespace osgPov::sdl
{

/// rgb, rgbf, rgbt, rgbft, srgb: the keywords that make a colour from a vector.
bool isColorKeyword(Keyword keyword);
/// How many components the keyword reads from its vector (rgb 3, rgbf/rgbt 4, rgbft 5).
int colorKeywordArity(Keyword keyword);
/// The colour `keyword v` denotes: components placed as the keyword says, srgb decoded from
/// sRGB into the working space of assumed gamma `workingGamma`.
Vector makeColorFromKeyword(Keyword keyword, const Vector& v, double workingGamma);

} // namespace osgPov::sdl
