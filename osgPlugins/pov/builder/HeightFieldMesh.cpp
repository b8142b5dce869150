// SPDX-License-Identifier: MIT
#include "HeightFieldMesh.h"

#include "ClipMesh.h"

#include "scene/HeightFieldShape.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace osgPov::builder
{

TriangleMesh tessellateHeightField(const scene::HeightField& field)
{
    TriangleMesh mesh;
    if (!field.grid)
    {
        return mesh;
    }
    const scene::HeightGrid& g = *field.grid;
    const auto index = [&](int x, int z) { return static_cast<std::uint32_t>(z * g.width + x); };
    if (field.smooth)
    {
        for (int z = 0; z < g.depth; ++z)
        {
            for (int x = 0; x < g.width; ++x)
            {
                mesh.positions.push_back(scene::heightFieldPoint(g, x, z));
                mesh.normals.push_back(scene::heightFieldVertexNormal(g, x, z));
            }
        }
    }
    for (int z = 0; z + 1 < g.depth; ++z)
    {
        for (int x = 0; x + 1 < g.width; ++x)
        {
            // The lower triangle (x, z), (x + 1, z), (x, z + 1) and the upper one, each wound
            // to face up.
            const std::array<std::array<int, 6>, 2> corners = {
                {{x, z, x, z + 1, x + 1, z}, {x + 1, z + 1, x + 1, z, x, z + 1}}};
            for (const auto& c : corners)
            {
                if (field.smooth)
                {
                    mesh.triangles.push_back(
                        {index(c[0], c[1]), index(c[2], c[3]), index(c[4], c[5])});
                    continue;
                }
                const glm::dvec3 a = scene::heightFieldPoint(g, c[0], c[1]);
                const glm::dvec3 b = scene::heightFieldPoint(g, c[2], c[3]);
                const glm::dvec3 d = scene::heightFieldPoint(g, c[4], c[5]);
                const glm::dvec3 n = glm::normalize(glm::cross(b - a, d - a));
                const auto first = static_cast<std::uint32_t>(mesh.positions.size());
                for (const glm::dvec3& p : {a, b, d})
                {
                    mesh.positions.push_back(p);
                    mesh.normals.push_back(n);
                }
                mesh.triangles.push_back({first, first + 1, first + 2});
            }
        }
    }
    if (field.waterLevel > g.lowest / 65536.0)
    {
        // The plane cuts every triangle straight: no need to split them first.
        clipMesh(
            mesh, [&](const glm::dvec3& p) { return p.y >= field.waterLevel; }, HUGE_VAL);
    }
    return mesh;
}

} // namespace osgPov::builder
