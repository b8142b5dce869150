// SPDX-License-Identifier: MIT
#pragma once

// `text {}`'s glyphs as POV-Ray 3.7 lays them out, read from the TrueType font with FreeType:
// shared by the builder (which triangulates and extrudes them) and the SDL's min_extent.

#include "Object.h"

#include <glm/vec2.hpp>

#include <string>
#include <vector>

namespace osgPov::scene
{

/// A closed polygon (the last point joins the first), curves flattened.
using Contour = std::vector<glm::dvec2>;

struct TextLayout
{
    /// Each glyph's contours, placed, in units of the em (y up, baseline y = 0).
    std::vector<std::vector<Contour>> glyphs;
    /// The glyphs' control boxes, placed: the x-y extent POV-Ray reports.
    glm::dvec2 min{0.0};
    glm::dvec2 max{0.0};
    bool empty = true;
};

/// Lays `text` out: one unit to the em, each glyph at the sum of the advances (and the font's
/// kerning) before it, plus `offset` once per glyph before it, less the first glyph's left
/// side bearing (checked against povray's min_extent/max_extent). Curves become `curveSegments`
/// segments each. False with `error` set when the font cannot be read.
/// Whether `p` lies inside the closed contour `c` (even-odd crossing test).
bool containsPoint(const Contour& c, const glm::dvec2& p);

bool layoutText(const Text& text, int curveSegments, TextLayout& layout, std::string& error);

} // namespace osgPov::scene
