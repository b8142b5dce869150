// SPDX-License-Identifier: MIT
#pragma once

#include <osg/Node>

namespace osgPov::povview
{

/// Overrides every program below `root` with one that only transforms vertices and writes a
/// constant colour: the same triangles, depth test and fill, without POV-Ray's shading (a
/// sphere's box still casts its rays and writes their depth: what its visibility costs). Its
/// frame time is the raster cost the shaded frame is measured against (the paper's Table 3).
void useRawRasterProgram(osg::Node& root);

} // namespace osgPov::povview
