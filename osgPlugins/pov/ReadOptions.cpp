// SPDX-License-Identifier: MIT
#include "ReadOptions.h"

#include "OptionKeys.h"
#include "scene/NumberText.h"
#include "sdl/ParseLimits.h"

#include <sstream>

namespace osgPov
{

namespace
{

void warn(scene::DiagnosticSink& diagnostics, const std::string& message)
{
    diagnostics.report(scene::Diagnostic{scene::Severity::Warning, {}, message, {}});
}

} // namespace

ReadOptions parseReadOptions(const osgDB::Options* options, scene::DiagnosticSink& diagnostics)
{
    ReadOptions out;
    if (!options)
    {
        return out;
    }
    for (const std::string& dir : options->getDatabasePathList())
    {
        out.parse.libraryPaths.push_back(dir);
    }
    std::istringstream words(options->getOptionString());
    std::string word;
    while (words >> word)
    {
        const std::size_t eq = word.find('=');
        if (eq == std::string::npos)
        {
            continue;
        }
        const std::string key = word.substr(0, eq);
        const std::string value = word.substr(eq + 1);
        double number = 0.0;
        // The value is one of two words, or a number in [lo, hi]; else a warning names both.
        auto oneOf = [&](const char* a, const char* b)
        {
            const bool ok = value == a || value == b;
            if (!ok)
            {
                warn(diagnostics,
                     "osgdb_pov: ignoring " + word + " (" + a + " or " + b + " expected)");
            }
            return ok;
        };
        auto inRange = [&](int lo, int hi)
        {
            const bool ok = scene::parseNumber(value, number) && number >= lo && number <= hi;
            if (!ok)
            {
                warn(diagnostics, "osgdb_pov: ignoring " + word + " (" + std::to_string(lo) +
                                      " to " + std::to_string(hi) + " expected)");
            }
            return ok;
        };
        if (key == optionKeys::libraryPath)
        {
            out.parse.libraryPaths.push_back(value);
        }
        else if (key == optionKeys::declare)
        {
            const std::size_t eq2 = value.find('=');
            if (eq2 == std::string::npos || !scene::parseNumber(value.substr(eq2 + 1), number))
            {
                warn(diagnostics,
                     "osgdb_pov: ignoring declare=" + value + " (NAME=NUMBER expected)");
                continue;
            }
            out.parse.declares.emplace_back(value.substr(0, eq2), number);
        }
        else if (key == optionKeys::limit)
        {
            const std::size_t eq2 = value.find('=');
            if (eq2 == std::string::npos || !scene::parseNumber(value.substr(eq2 + 1), number) ||
                !sdl::setParseLimit(out.parse.limits, value.substr(0, eq2), number))
            {
                warn(diagnostics, "osgdb_pov: ignoring limit=" + value +
                                      " (NAME=NUMBER with NAME one of " + sdl::parseLimitNames() +
                                      ")");
            }
        }
        else if (key == optionKeys::csgSeconds)
        {
            if (!scene::parseNumber(value, number) || !(number > 0.0))
            {
                warn(diagnostics, "osgdb_pov: ignoring " + word + " (a positive number expected)");
                continue;
            }
            out.build.csgSeconds = number;
        }
        else if (key == optionKeys::mediaSteps)
        {
            if (!scene::parseNumber(value, number) || !(number >= 1.0 && number <= 4096.0))
            {
                warn(diagnostics, "osgdb_pov: ignoring " + word + " (1 to 4096 expected)");
                continue;
            }
            out.build.mediaSteps = static_cast<int>(number);
        }
        else if (key == optionKeys::tessellationTolerance)
        {
            if (!scene::parseNumber(value, number) || !(number >= 1e-4 && number <= 100.0))
            {
                warn(diagnostics, "osgdb_pov: ignoring " + word + " (0.0001 to 100 expected)");
                continue;
            }
            out.build.tessellationTolerancePixels = number;
        }
        else if (key == optionKeys::projectionTexels)
        {
            if (!scene::parseNumber(value, number) || !(number >= 0.25 && number <= 16.0))
            {
                warn(diagnostics, "osgdb_pov: ignoring " + word + " (0.25 to 16 expected)");
                continue;
            }
            out.build.projectionTexelsPerPixel = number;
        }
        else if (key == optionKeys::shadows)
        {
            if (oneOf("on", "off"))
            {
                out.build.shadows = value == "on";
            }
        }
        else if (key == optionKeys::sphereImpostors)
        {
            if (oneOf("on", "off"))
            {
                out.build.sphereImpostors = value == "on";
            }
        }
        else if (key == optionKeys::shadowMapSize)
        {
            if (inRange(64, 16384))
            {
                out.build.shadowMapSize = static_cast<unsigned>(number);
            }
        }
        else if (key == optionKeys::shadowAreaMethod)
        {
            if (oneOf("grid", "filtered"))
            {
                out.build.filteredLargeAreas = value == "filtered";
            }
        }
        else if (key == optionKeys::radiosityProbes)
        {
            if (inRange(1, 8))
            {
                out.build.radiosityProbes = static_cast<int>(number);
            }
        }
        else if (key == optionKeys::shadowAreaSamples)
        {
            if (inRange(1, 4096))
            {
                out.build.maxAreaSamples = static_cast<unsigned>(number);
            }
        }
        else if (key == optionKeys::imageWidth || key == optionKeys::imageHeight ||
                 key == optionKeys::sphereSegments)
        {
            if (!scene::parseNumber(value, number) || number < 1 || number > 1e6)
            {
                warn(diagnostics, "osgdb_pov: ignoring " + word + " (a positive integer expected)");
                continue;
            }
            const int n = static_cast<int>(number);
            if (key == optionKeys::imageWidth)
            {
                out.parse.imageWidth = out.build.imageWidth = n;
            }
            else if (key == optionKeys::imageHeight)
            {
                out.parse.imageHeight = out.build.imageHeight = n;
            }
            else
            {
                out.build.tessellation.sphereSegments = n;
            }
        }
    }
    return out;
}

} // namespace osgPov
