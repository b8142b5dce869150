// SPDX-License-Identifier: MIT
#pragma once

#include "ParseOptions.h"
#include "scene/Diagnostics.h"
#include "scene/Scene.h"
#include "scene/SceneSink.h"

#include <optional>
#include <string>

namespace osgPov::sdl
{

/// Runs the scene in file `fileId` (already in `sources`), handing items to `sink`. Every
/// problem goes to `diagnostics`; returns false when the scene had an error. Never throws for
/// bad input.
bool parse(std::uint32_t fileId, const ParseOptions& options, scene::SourceManager& sources,
           scene::DiagnosticSink& diagnostics, scene::SceneSink& sink);

/// Reads and runs a scene file; nullopt (with a diagnostic) when it cannot be read or has an
/// error.
std::optional<scene::Scene> parseSceneFile(const std::string& path, const ParseOptions& options,
                                           scene::SourceManager& sources,
                                           scene::DiagnosticSink& diagnostics);

/// The same for a scene held in memory; `name` is what diagnostics call it.
std::optional<scene::Scene> parseSceneText(const std::string& name, std::string text,
                                           const ParseOptions& options,
                                           scene::SourceManager& sources,
                                           scene::DiagnosticSink& diagnostics);

} // namespace osgPov::sdl
