// SPDX-License-Identifier: MIT
#pragma once

// clipped_by on a tessellated surface: the triangles are cut where the clipping objects'
// inside test changes, and what lies outside them is dropped. The surface stays open there,
// as POV-Ray leaves a clipped surface.

#include "ImplicitSurface.h"
#include "Tessellate.h"

#include <glm/vec3.hpp>

#include <functional>

namespace osgPov::builder
{

/// Keeps the part of `mesh` where `keep` holds. Triangles longer than `maxEdge` are split
/// first, so that a clipping object smaller than a triangle still cuts it; a triangle that
/// `keep` holds at some corners and not at others is cut along its edges where `keep` changes
/// (found by bisection). The result is no longer `solid`.
void clipMesh(TriangleMesh& mesh, const std::function<bool(const glm::dvec3&)>& keep,
              double maxEdge);

/// The square of `plane` that covers the box lo..hi seen along the plane's normal: two triangles
/// facing along the normal, for clipped_by to cut.
TriangleMesh planePatch(const scene::Plane& plane, const GridBox& box);

} // namespace osgPov::builder
