// SPDX-License-Identifier: MIT
#pragma once

#include "builder/SceneBuilder.h"
#include "scene/Diagnostics.h"
#include "sdl/ParseOptions.h"

#include <osgDB/Options>

namespace osgPov
{

/// Everything osgdb_pov reads from osgDB::Options, parsed once.
struct ReadOptions
{
    sdl::ParseOptions parse;     ///< library_path, declare, image_width, image_height
    builder::BuildOptions build; ///< sphere_segments, and the image size again
};

/// Parses the option string (space-separated `key=value`) and the database path list. Unknown
/// keys belong to other plugins and are ignored; bad values of ours are warned about.
ReadOptions parseReadOptions(const osgDB::Options* options, scene::DiagnosticSink& diagnostics);

} // namespace osgPov
