// SPDX-License-Identifier: MIT
#include "ParametricMesh.h"

#include "ClipMesh.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace osgPov::builder
{

namespace
{

bool finite(const glm::dvec3& p)
{
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

} // namespace

TriangleMesh tessellateParametric(const scene::Parametric& parametric,
                                  const Tessellation& tessellation)
{
    TriangleMesh mesh;
    if (!parametric.functions[0] || !parametric.functions[1] || !parametric.functions[2])
    {
        return mesh;
    }
    const int cells = std::max(2, 2 * tessellation.implicitCells);
    const glm::dvec2 lo = parametric.uvMin;
    const glm::dvec2 size = parametric.uvMax - parametric.uvMin;
    // The partial derivatives by central differences of a ten-thousandth of the range.
    const glm::dvec2 h = glm::max(glm::abs(size) * 1e-4, glm::dvec2(1e-9));
    std::vector<bool> usable;
    for (int j = 0; j <= cells; ++j)
    {
        for (int i = 0; i <= cells; ++i)
        {
            const double u = lo.x + size.x * i / cells;
            const double v = lo.y + size.y * j / cells;
            const glm::dvec3 p = parametric.at(u, v);
            const glm::dvec3 du = parametric.at(u + h.x, v) - parametric.at(u - h.x, v);
            const glm::dvec3 dv = parametric.at(u, v + h.y) - parametric.at(u, v - h.y);
            const glm::dvec3 n = glm::cross(du, dv);
            const double length = glm::length(n);
            mesh.positions.push_back(p);
            // A pole (where the derivatives are parallel) takes its faces' normals below.
            mesh.normals.push_back(length > 0.0 && std::isfinite(length) ? n / length
                                                                         : glm::dvec3(0.0));
            usable.push_back(finite(p));
        }
    }
    const auto index = [&](int i, int j)
    { return static_cast<std::uint32_t>(j * (cells + 1) + i); };
    std::vector<glm::dvec3> faceSums(mesh.positions.size(), glm::dvec3(0.0));
    const auto addTriangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c)
    {
        if (!usable[a] || !usable[b] || !usable[c])
        {
            return;
        }
        const glm::dvec3 n = glm::cross(mesh.positions[b] - mesh.positions[a],
                                        mesh.positions[c] - mesh.positions[a]);
        if (!(glm::dot(n, n) > 0.0))
        {
            return; // degenerate: a pole's collapsed cell
        }
        mesh.triangles.push_back({a, b, c});
        for (const std::uint32_t k : {a, b, c})
        {
            faceSums[k] += n;
        }
    };
    for (int j = 0; j < cells; ++j)
    {
        for (int i = 0; i < cells; ++i)
        {
            // Counter-clockwise about du × dv.
            addTriangle(index(i, j), index(i + 1, j), index(i + 1, j + 1));
            addTriangle(index(i, j), index(i + 1, j + 1), index(i, j + 1));
        }
    }
    for (std::size_t k = 0; k < mesh.normals.size(); ++k)
    {
        if (mesh.normals[k] == glm::dvec3(0.0) && glm::length(faceSums[k]) > 0.0)
        {
            mesh.normals[k] = glm::normalize(faceSums[k]);
        }
    }
    // POV-Ray keeps the part inside the container; cells are split to a 48th of its size
    // so that the cut follows a sphere closely.
    const scene::Container& container = parametric.container;
    const double extent =
        container.sphere ? 2.0 * container.radius : glm::length(container.hi - container.lo);
    clipMesh(
        mesh, [&](const glm::dvec3& p) { return container.contains(p); }, extent / 48.0);
    mesh.solid = false;
    return mesh;
}

} // namespace osgPov::builder
