// SPDX-License-Identifier: MIT
#pragma once

// Checks shared by the builder's mesh tests.

#include "builder/Tessellate.h"

#include <array>
#include <map>

namespace osgPov::buildertest
{

/// Every edge of a solid, with equal positions welded, is used once in each direction: the mesh
/// is closed and consistently wound.
inline bool closesUp(const builder::TriangleMesh& mesh)
{
    std::map<std::array<double, 3>, int> ids;
    auto id = [&](std::uint32_t i)
    {
        const glm::dvec3& p = mesh.positions[i];
        return ids.try_emplace({p.x, p.y, p.z}, int(ids.size())).first->second;
    };
    std::map<std::pair<int, int>, int> edges;
    for (const auto& t : mesh.triangles)
    {
        for (int k = 0; k < 3; ++k)
        {
            ++edges[{id(t[k]), id(t[(k + 1) % 3])}];
        }
    }
    for (const auto& [edge, count] : edges)
    {
        if (count != 1 || edges.count({edge.second, edge.first}) == 0)
        {
            return false;
        }
    }
    return !edges.empty();
}

} // namespace osgPov::buildertest
