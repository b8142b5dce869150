// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace osgPov::bench
{

/// One scene of a manifest, with the options it is rendered with.
struct ManifestEntry
{
    std::string scene; ///< the .pov file, absolute
    std::string label; ///< its name in the report: the path as written, or below a listed folder
    std::vector<std::pair<std::string, double>> declares; ///< -D NAME=VALUE (both renderers)
    std::vector<std::string> libraryPaths;                ///< -L DIR (both renderers)
    std::vector<std::string> povviewArgs; ///< osgPov-only options (--shadows off, ...)
    /// --knob NAME=V1,V2,...: one run per value of povview's option --NAME, drawn as a curve
    /// of error against frame time. Empty when the entry is a single run.
    std::string knob;
    std::vector<std::string> knobValues;
    std::string where; ///< manifest:line, for messages
};

/// A manifest: one line per scene, `#` comments, blank lines ignored.
///
///     PATH [OPTION]...     a scene; relative PATHs start from the manifest's folder
///     DIR/ [OPTION]...     every .pov file below DIR, sorted, each with the OPTIONs
///
/// OPTIONs: -D NAME=VALUE, -L DIR, the osgPov options --shadows on|off|dynamic,
/// --shadow-map-size N, --shadow-area-samples N, --shadow-area-method grid|filtered,
/// --tessellation-tolerance PX, and --knob NAME=V1,V2,... where NAME is one of those osgPov
/// options without its dashes. Returns false with `error` as "manifest:line: message".
bool readManifest(const std::string& path, std::vector<ManifestEntry>& entries, std::string& error);

/// The same from text, with `folder` for relative paths and `name` for messages.
bool parseManifest(const std::string& text, const std::string& folder, const std::string& name,
                   std::vector<ManifestEntry>& entries, std::string& error);

} // namespace osgPov::bench
