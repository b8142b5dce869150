// SPDX-License-Identifier: MIT
#include "Object.h"

#include "Overloaded.h"

namespace osgPov::scene
{

bool Container::contains(const glm::dvec3& p) const
{
    if (sphere)
    {
        const glm::dvec3 d = p - center;
        return d.x * d.x + d.y * d.y + d.z * d.z <= radius * radius;
    }
    return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
}

glm::dvec3 Parametric::at(double u, double v) const
{
    const double uv[3] = {u, v, 0.0};
    return {functions[0]->evaluate(uv), functions[1]->evaluate(uv), functions[2]->evaluate(uv)};
}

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
                   [](const Parametric&) { return "parametric"; },
                   [](const SphereSweep&) { return "sphere_sweep"; },
                   [](const Ovus&) { return "ovus"; },
                   [](const UnrenderedShape& u)
                   { return u.item ? u.item->keyword.c_str() : "object"; }},
        shape);
}

} // namespace osgPov::scene
