// SPDX-License-Identifier: MIT
#pragma once

// A height field's geometry as POV-Ray 3.7 has it, in its own space (x and z over the unit
// square, y = sample / 65536): the two triangles of each grid cell, its smoothed normals, ray
// hits and the inside test. The builder's mesh and trace()/inside() share these.

#include "Object.h"

#include <glm/vec3.hpp>

#include <vector>

namespace osgPov::scene
{

/// The grid's sample (x, z) as a point of the height field's own space.
glm::dvec3 heightFieldPoint(const HeightGrid& grid, int x, int z);

/// POV-Ray's smoothed normal at sample (x, z): the sum of the unit normals of the four
/// triangles around it (those inside the grid), each turned upwards, computed in grid units
/// and stored in 16 bits as POV-Ray stores it; returned in the height field's own space, of
/// unit length.
glm::dvec3 heightFieldVertexNormal(const HeightGrid& grid, int x, int z);

/// The lowest and highest height, in the field's own y (the water level raises the lowest).
void heightFieldRange(const HeightField& field, double& lo, double& hi);

struct HeightFieldHit
{
    double t = 0.0;
    glm::dvec3 normal{0.0}; ///< in the field's own space, not normalised
};

/// The hits of the ray o + t·d (own space, t ≥ 0) with the field's triangles above the water
/// level, by walking the cells the ray crosses; normals flat or, `smooth`, blended from the
/// cell's four vertex normals as POV-Ray blends them.
std::vector<HeightFieldHit> heightFieldHits(const HeightField& field, const glm::dvec3& o,
                                            const glm::dvec3& d);

/// POV-Ray's inside test: below the surface (or the water level) over the grid.
bool insideHeightField(const HeightField& field, const glm::dvec3& p);

} // namespace osgPov::scene
