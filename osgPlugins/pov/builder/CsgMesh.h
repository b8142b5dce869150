// SPDX-License-Identifier: MIT
#pragma once

// Intersection and difference as exact booleans of the children's triangle meshes (CGAL's
// corefinement). Union needs none: it is drawn as a group of its children.

#include "Tessellate.h"

#include "scene/Object.h"

#include <chrono>
#include <string>
#include <vector>

namespace osgPov::builder
{

/// The surface one object contributes to a CSG result: its triangles, in the CSG's own
/// coordinates, drawn with that object's texture.
struct CsgPart
{
    const scene::Object* object = nullptr;
    const scene::Texture* texture = nullptr;
    /// The space of the object wearing the texture (its patterns' reference) → the CSG's.
    glm::dmat4 textureToCsg{1.0};
    TriangleMesh mesh;
};

struct CsgResult
{
    std::vector<CsgPart> parts;
    /// Why the result is not exact: shapes that have no solid mesh yet, a boolean that failed.
    /// Each entry is a feature for a "not rendered yet" warning, with the place it is written.
    std::vector<std::pair<std::string, scene::SourceLoc>> problems;
};

/// Evaluates `csg` (the shape of `object`, an intersection or difference) in the object's own
/// coordinates. `texture` is what the object's untextured children wear (its own, or what it
/// inherited). Infinite planes become half-space boxes large enough to hold the finite children.
/// After `deadline` no further boolean is computed (each one left out is reported), so that no
/// scene takes unbounded time to build.
CsgResult evaluateCsg(
    const scene::Object& object, const scene::Texture& texture, const Tessellation& tessellation,
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max());

} // namespace osgPov::builder
