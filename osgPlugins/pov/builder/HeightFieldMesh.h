// SPDX-License-Identifier: MIT
#pragma once

#include "Tessellate.h"

#include "scene/Object.h"

namespace osgPov::builder
{

/// A height field's triangles as POV-Ray cuts its cells (scene/HeightFieldShape.h), in its own
/// space: shared vertices with POV-Ray's smoothed normals when `smooth`, else a vertex per
/// corner with its triangle's normal; cut at the water level, below which nothing is drawn.
TriangleMesh tessellateHeightField(const scene::HeightField& field);

} // namespace osgPov::builder
