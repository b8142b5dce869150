// SPDX-License-Identifier: MIT
#include "TextMesh.h"

#include "scene/TextLayout.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <algorithm>
#include <cmath>
#include <list>
#include <memory>
#include <vector>

namespace osgPov::builder
{

namespace
{

using scene::Contour;

// The triangulation: a face knows how many contours enclose it (odd: inside the glyph).
struct FaceInfo
{
    int nesting = -1;
    bool inside() const { return nesting % 2 == 1; }
};
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_2<Kernel>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>;
using Fb = CGAL::Constrained_triangulation_face_base_2<Kernel, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;

/// Floods the faces reachable from `start` without crossing a constraint with `nesting`; the
/// constrained edges met start the next level.
void markFrom(Cdt& cdt, Cdt::Face_handle start, int nesting, std::list<Cdt::Edge>& border)
{
    if (start->info().nesting != -1)
    {
        return;
    }
    std::list<Cdt::Face_handle> queue{start};
    while (!queue.empty())
    {
        Cdt::Face_handle f = queue.front();
        queue.pop_front();
        if (f->info().nesting != -1)
        {
            continue;
        }
        f->info().nesting = nesting;
        for (int i = 0; i < 3; ++i)
        {
            const Cdt::Edge e(f, i);
            Cdt::Face_handle n = f->neighbor(i);
            if (n->info().nesting == -1)
            {
                (cdt.is_constrained(e) ? border.push_back(e) : queue.push_back(n));
            }
        }
    }
}

void markNesting(Cdt& cdt)
{
    std::list<Cdt::Edge> border;
    markFrom(cdt, cdt.infinite_face(), 0, border);
    while (!border.empty())
    {
        const Cdt::Edge e = border.front();
        border.pop_front();
        Cdt::Face_handle n = e.first->neighbor(e.second);
        if (n->info().nesting == -1)
        {
            markFrom(cdt, n, e.first->info().nesting + 1, border);
        }
    }
}

double signedArea(const Contour& c)
{
    double a = 0.0;
    for (std::size_t i = 0; i < c.size(); ++i)
    {
        const glm::dvec2& p = c[i];
        const glm::dvec2& q = c[(i + 1) % c.size()];
        a += p.x * q.y - q.x * p.y;
    }
    return 0.5 * a;
}

} // namespace

std::vector<std::array<glm::dvec2, 3>> triangulateContours(const std::vector<Contour>& contours)
{
    Cdt cdt;
    for (const Contour& c : contours)
    {
        for (std::size_t i = 0; i < c.size(); ++i)
        {
            const glm::dvec2& p = c[i];
            const glm::dvec2& q = c[(i + 1) % c.size()];
            if (p != q)
            {
                cdt.insert_constraint(Kernel::Point_2(p.x, p.y), Kernel::Point_2(q.x, q.y));
            }
        }
    }
    std::vector<std::array<glm::dvec2, 3>> triangles;
    if (cdt.dimension() < 2)
    {
        return triangles; // a space, or an outline without area
    }
    markNesting(cdt);
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    {
        if (!f->info().inside())
        {
            continue;
        }
        std::array<glm::dvec2, 3> t;
        for (int i = 0; i < 3; ++i)
        {
            const Kernel::Point_2& q = f->vertex(i)->point();
            t[i] = {q.x(), q.y()};
        }
        triangles.push_back(t); // CGAL's faces are counter-clockwise
    }
    return triangles;
}

namespace
{

/// One glyph's contours (already placed and in units of the em) into `mesh`.
void extrudeGlyph(const std::vector<Contour>& contours, double thickness, TriangleMesh& mesh)
{
    auto vertex = [&mesh](const glm::dvec3& p, const glm::dvec3& n)
    {
        mesh.positions.push_back(p);
        mesh.normals.push_back(n);
        return static_cast<std::uint32_t>(mesh.positions.size() - 1);
    };
    // Front (z = 0, facing −z) and back (z = thickness, facing +z).
    for (const std::array<glm::dvec2, 3>& p : triangulateContours(contours))
    {
        const std::uint32_t b0 = vertex({p[0], thickness}, {0, 0, 1});
        const std::uint32_t b1 = vertex({p[1], thickness}, {0, 0, 1});
        const std::uint32_t b2 = vertex({p[2], thickness}, {0, 0, 1});
        mesh.triangles.push_back({b0, b1, b2});
        const std::uint32_t f0 = vertex({p[0], 0.0}, {0, 0, -1});
        const std::uint32_t f1 = vertex({p[1], 0.0}, {0, 0, -1});
        const std::uint32_t f2 = vertex({p[2], 0.0}, {0, 0, -1});
        mesh.triangles.push_back({f0, f2, f1});
    }
    // Side walls, facing away from the filled side of each contour.
    for (std::size_t k = 0; k < contours.size(); ++k)
    {
        const Contour& c = contours[k];
        if (c.size() < 2)
        {
            continue;
        }
        int depth = 0;
        for (std::size_t other = 0; other < contours.size(); ++other)
        {
            depth += other != k && scene::containsPoint(contours[other], c[0]) ? 1 : 0;
        }
        // An outer contour (even depth) turning counter-clockwise has the glyph on its left.
        const bool ccw = signedArea(c) > 0.0;
        const bool outwardOnRight = ccw == (depth % 2 == 0);
        for (std::size_t i = 0; i < c.size(); ++i)
        {
            const glm::dvec2 p = c[i];
            const glm::dvec2 q = c[(i + 1) % c.size()];
            const glm::dvec2 d = q - p;
            const double length = glm::length(d);
            if (!(length > 0.0))
            {
                continue;
            }
            const glm::dvec2 right(d.y / length, -d.x / length);
            const glm::dvec3 n(outwardOnRight ? right : -right, 0.0);
            const std::uint32_t a = vertex({p, 0.0}, n);
            const std::uint32_t b = vertex({q, 0.0}, n);
            const std::uint32_t e = vertex({q, thickness}, n);
            const std::uint32_t g = vertex({p, thickness}, n);
            if (outwardOnRight)
            {
                mesh.triangles.push_back({a, b, e});
                mesh.triangles.push_back({a, e, g});
            }
            else
            {
                mesh.triangles.push_back({a, e, b});
                mesh.triangles.push_back({a, g, e});
            }
        }
    }
}

} // namespace

bool tessellateText(const scene::Text& text, const Tessellation& tessellation, TriangleMesh& mesh,
                    std::string& error)
{
    scene::TextLayout layout;
    if (!scene::layoutText(text, std::max(4, tessellation.sphereSegments / 12), layout, error))
    {
        return false;
    }
    for (const std::vector<Contour>& glyph : layout.glyphs)
    {
        extrudeGlyph(glyph, text.thickness, mesh);
    }
    mesh.solid = !mesh.triangles.empty();
    return true;
}

} // namespace osgPov::builder
