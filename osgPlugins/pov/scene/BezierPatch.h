// SPDX-License-Identifier: MIT
#pragma once

// `bicubic_patch`: POV-Ray 3.7 renders a Bezier patch as triangles, not as the exact surface:
// it halves the patch (de Casteljau) until a piece is flat enough or the steps are used up,
// and draws each piece as two triangles between its corners, their normals the patch's own at
// the corners. Made here as a mesh of those triangles, it is what POV-Ray draws, and every
// later stage (the builder, trace(), the writer) takes it as any mesh.

#include "Mesh.h"

#include <glm/vec3.hpp>

#include <array>
#include <memory>

namespace osgPov::scene
{

/// The 16 control points, row by row: points[4 · i + j] is POV-Ray's Control_Points[i][j], i
/// along u and j along v.
using BezierControlPoints = std::array<glm::dvec3, 16>;

/// The patch's point and unit normal (dP/du × dP/dv; <1, 0, 0> where it is degenerate, as in
/// POV-Ray) at (u, v).
void bezierValue(const BezierControlPoints& points, double u, double v, glm::dvec3& point,
                 glm::dvec3& normal);

/// POV-Ray's triangles of the patch: a piece is halved along u while fewer than `uSteps`
/// halvings lie above it and along v while fewer than `vSteps`, unless its control points lie
/// within `flatness` of the plane through three of its corners. Smooth triangles with uv.
std::shared_ptr<const MeshData> bicubicPatchMesh(const BezierControlPoints& points, int uSteps,
                                                 int vSteps, double flatness);

} // namespace osgPov::scene
