// SPDX-License-Identifier: MIT
#include "TextLayout.h"

#include "Utf8.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include <algorithm>
#include <memory>

namespace osgPov::scene
{

namespace
{

/// Collects one glyph's outline as closed polygons, curves flattened.
struct OutlineWriter
{
    std::vector<Contour> contours;
    glm::dvec2 at{0.0};
    int curveSegments = 8;

    static glm::dvec2 point(const FT_Vector* v) { return {double(v->x), double(v->y)}; }
    static OutlineWriter& self(void* user) { return *static_cast<OutlineWriter*>(user); }

    static int moveTo(const FT_Vector* to, void* user)
    {
        OutlineWriter& w = self(user);
        w.contours.emplace_back();
        w.at = point(to);
        w.contours.back().push_back(w.at);
        return 0;
    }
    static int lineTo(const FT_Vector* to, void* user)
    {
        OutlineWriter& w = self(user);
        w.at = point(to);
        w.contours.back().push_back(w.at);
        return 0;
    }
    static int conicTo(const FT_Vector* control, const FT_Vector* to, void* user)
    {
        OutlineWriter& w = self(user);
        const glm::dvec2 p0 = w.at, p1 = point(control), p2 = point(to);
        for (int i = 1; i <= w.curveSegments; ++i)
        {
            const double t = double(i) / w.curveSegments;
            w.contours.back().push_back((1 - t) * (1 - t) * p0 + 2 * (1 - t) * t * p1 + t * t * p2);
        }
        w.at = p2;
        return 0;
    }
    static int cubicTo(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user)
    {
        OutlineWriter& w = self(user);
        const glm::dvec2 p0 = w.at, p1 = point(c1), p2 = point(c2), p3 = point(to);
        for (int i = 1; i <= w.curveSegments; ++i)
        {
            const double t = double(i) / w.curveSegments;
            const double u = 1 - t;
            w.contours.back().push_back(u * u * u * p0 + 3 * u * u * t * p1 + 3 * u * t * t * p2 +
                                        t * t * t * p3);
        }
        w.at = p3;
        return 0;
    }
};

struct FaceCloser
{
    void operator()(FT_Face face) const { FT_Done_Face(face); }
};
struct LibraryCloser
{
    void operator()(FT_Library library) const { FT_Done_FreeType(library); }
};

} // namespace

bool layoutText(const Text& text, int curveSegments, TextLayout& layout, std::string& error)
{
    FT_Library rawLibrary = nullptr;
    if (FT_Init_FreeType(&rawLibrary) != 0)
    {
        error = "FreeType cannot start";
        return false;
    }
    std::unique_ptr<FT_LibraryRec_, LibraryCloser> library(rawLibrary);
    FT_Face rawFace = nullptr;
    if (FT_New_Face(library.get(), text.fontPath.c_str(), 0, &rawFace) != 0)
    {
        error = "cannot read font file \"" + text.fontPath + "\"";
        return false;
    }
    std::unique_ptr<FT_FaceRec_, FaceCloser> face(rawFace);
    const double em = face->units_per_EM > 0 ? face->units_per_EM : 2048.0;
    const bool kerning = FT_HAS_KERNING(face.get());

    FT_Outline_Funcs funcs{};
    funcs.move_to = &OutlineWriter::moveTo;
    funcs.line_to = &OutlineWriter::lineTo;
    funcs.conic_to = &OutlineWriter::conicTo;
    funcs.cubic_to = &OutlineWriter::cubicTo;

    layout = TextLayout{};
    // POV-Ray starts the string at the first glyph's left edge, not at its pen position: the
    // first glyph's left side bearing is taken off every glyph (povray's min_extent.x is 0).
    glm::dvec2 pen(0.0);
    bool first = true;
    FT_UInt previous = 0;
    std::size_t index = 0;
    for (std::uint32_t code : decodeUtf8(text.string))
    {
        const FT_UInt glyph = FT_Get_Char_Index(face.get(), code);
        if (kerning && previous != 0 && glyph != 0)
        {
            FT_Vector kern{};
            if (FT_Get_Kerning(face.get(), previous, glyph, FT_KERNING_UNSCALED, &kern) == 0)
            {
                pen.x += kern.x / em;
            }
        }
        if (FT_Load_Glyph(face.get(), glyph, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING) == 0 &&
            face->glyph->format == FT_GLYPH_FORMAT_OUTLINE)
        {
            if (first && face->glyph->outline.n_points > 0)
            {
                FT_BBox box{};
                FT_Outline_Get_CBox(&face->glyph->outline, &box);
                pen.x -= box.xMin / em;
            }
            first = false;
            const glm::dvec2 origin =
                pen + double(index) * glm::dvec2(text.offset.x, text.offset.y);
            OutlineWriter writer;
            writer.curveSegments = std::max(1, curveSegments);
            FT_Outline_Decompose(&face->glyph->outline, &funcs, &writer);
            for (Contour& c : writer.contours)
            {
                // FreeType closes each contour back at its start: drop the repeated point.
                if (c.size() > 1 && c.front() == c.back())
                {
                    c.pop_back();
                }
                for (glm::dvec2& p : c)
                {
                    p = origin + p / em;
                }
            }
            if (face->glyph->outline.n_points > 0)
            {
                FT_BBox box{};
                FT_Outline_Get_CBox(&face->glyph->outline, &box);
                const glm::dvec2 lo = origin + glm::dvec2(box.xMin, box.yMin) / em;
                const glm::dvec2 hi = origin + glm::dvec2(box.xMax, box.yMax) / em;
                layout.min = layout.empty ? lo : glm::min(layout.min, lo);
                layout.max = layout.empty ? hi : glm::max(layout.max, hi);
                layout.empty = false;
            }
            layout.glyphs.push_back(std::move(writer.contours));
            pen.x += face->glyph->metrics.horiAdvance / em;
        }
        previous = glyph;
        ++index;
    }
    return true;
}

bool containsPoint(const Contour& c, const glm::dvec2& p)
{
    bool in = false;
    for (std::size_t i = 0, j = c.size() - 1; i < c.size(); j = i++)
    {
        if ((c[i].y > p.y) != (c[j].y > p.y) &&
            p.x < (c[j].x - c[i].x) * (p.y - c[i].y) / (c[j].y - c[i].y) + c[i].x)
        {
            in = !in;
        }
    }
    return in;
}

} // namespace osgPov::scene
