// SPDX-License-Identifier: MIT
#pragma once

// `text {}` as a closed triangle mesh: the glyph outlines of a TrueType font (FreeType), their
// inside triangulated (CGAL's constrained Delaunay triangulation), extruded along +z.

#include "Tessellate.h"

#include "scene/TextLayout.h"

#include <glm/vec2.hpp>

#include <array>
#include <string>
#include <vector>

namespace osgPov::builder
{

/// The text's mesh in its own coordinates, laid out as POV-Ray 3.7 lays it out: one unit to the
/// em, each glyph at the sum of the advances (with the font's kerning) before it plus `offset`
/// per glyph before it, the front face on z = 0 facing −z and the back on z = thickness.
/// Curves are flattened to `tessellation.sphereSegments / 12` segments each (at least 4).
/// Returns false with `error` set when the font cannot be read.
bool tessellateText(const scene::Text& text, const Tessellation& tessellation, TriangleMesh& mesh,
                    std::string& error);

/// The inside of closed 2D contours by the even-odd rule, as counter-clockwise triangles (CGAL's
/// constrained Delaunay triangulation): the faces of text and of prisms.
std::vector<std::array<glm::dvec2, 3>>
triangulateContours(const std::vector<scene::Contour>& contours);

} // namespace osgPov::builder
