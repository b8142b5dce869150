// SPDX-License-Identifier: MIT
#include "Object.h"

#include "Overloaded.h"

namespace osgPov::scene
{

const char* shapeKeyword(const Shape& shape)
{
    return std::visit(
        Overloaded{[](const Sphere&) { return "sphere"; },
                   [](const Box&) { return "box"; },
                   [](const Plane&) { return "plane"; },
                   [](const Cylinder&) { return "cylinder"; },
                   [](const Cone&) { return "cone"; },
                   [](const Torus&) { return "torus"; },
                   [](const Disc&) { return "disc"; },
                   [](const Triangle& t) { return t.smooth ? "smooth_triangle" : "triangle"; },
                   [](const Text&) { return "text"; },
                   [](const Csg& c)
                   {
                       switch (c.kind)
                       {
                       case CsgKind::Union:
                           return "union";
                       case CsgKind::Merge:
                           return "merge";
                       case CsgKind::Intersection:
                           return "intersection";
                       default:
                           return "difference";
                       }
                   },
                   [](const Mesh& m) { return m.data && m.data->mesh2 ? "mesh2" : "mesh"; },
                   [](const Polynomial& p) { return p.keyword.c_str(); },
                   [](const Superellipsoid&) { return "superellipsoid"; },
                   [](const Blob&) { return "blob"; },
                   [](const Lathe&) { return "lathe"; },
                   [](const Prism&) { return "prism"; },
                   [](const Sor&) { return "sor"; },
                   [](const Polygon&) { return "polygon"; },
                   [](const Isosurface&) { return "isosurface"; },
                   [](const HeightField&) { return "height_field"; },
                   [](const JuliaFractal&) { return "julia_fractal"; },
                   [](const UnrenderedShape& u)
                   { return u.item ? u.item->keyword.c_str() : "object"; }},
        shape);
}

} // namespace osgPov::scene
