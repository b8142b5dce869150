// SPDX-License-Identifier: MIT
// povview: renders a POV-Ray scene with osgPov, headless, with the scene's own camera.
// Exit codes: 0 rendered, 1 scene error (file:line:column: error: message), 2 usage error.

#include "HeadlessContext.h"
#include "OffscreenRenderer.h"
#include "PovviewOptions.h"
#include "RawRaster.h"
#include "ProcessClock.h"
#include "builder/SceneBuilder.h"
#include "sdl/Parse.h"

#include <osgPovMaterial/ProgramStats>

#include <osgDB/FileNameUtils>
#include <osgDB/WriteFile>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <fstream>
#include <map>
#include <set>
#include <iostream>

namespace
{

using namespace osgPov;

/// Prints every diagnostic to stderr as it arrives, and counts the warnings and the features
/// the builder could not draw (its "not rendered yet: X" warnings) for --stats.
class StderrSink : public scene::DiagnosticSink
{
public:
    explicit StderrSink(const scene::SourceManager& sources) : _sources(sources) {}
    void report(const scene::Diagnostic& d) override
    {
        std::cerr << scene::formatDiagnostic(_sources, d) << '\n';
        if (d.severity == scene::Severity::Warning)
        {
            ++warnings;
            const std::string prefix = "not rendered yet: ";
            if (d.message.rfind(prefix, 0) == 0)
            {
                ++notRendered[d.message.substr(prefix.size())];
            }
        }
    }

    int warnings = 0;
    std::map<std::string, int> notRendered;

private:
    const scene::SourceManager& _sources;
};

double millisecondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

/// --parse-only: what the scene model holds, by kind, and how long the parse took.
int reportParse(const povview::PovviewOptions& options, const scene::Scene& scene, double parseMs)
{
    std::map<std::string, int> objects;
    for (const scene::Object& o : scene.objects)
    {
        ++objects[scene::shapeKeyword(o.shape)];
    }
    std::map<std::string, int> unrendered;
    for (const scene::GenericItemRef& item : scene.unrendered)
    {
        ++unrendered[item->keyword];
    }
    nlohmann::json stats = {{"scene", options.scene},
                            {"parse_ms", parseMs},
                            {"objects", objects},
                            {"unrendered", unrendered},
                            {"lights", scene.lights.size()},
                            {"camera", scene.camera.has_value()}};
    std::cout << "parsed " << options.scene << " in " << parseMs << " ms: ";
    for (const auto& [kind, n] : objects)
    {
        std::cout << n << ' ' << kind << ", ";
    }
    std::cout << scene.lights.size() << " lights, " << scene.unrendered.size()
              << " statements not rendered yet";
    for (const auto& [kind, n] : unrendered)
    {
        std::cout << (kind == unrendered.begin()->first ? " (" : ", ") << n << ' ' << kind;
    }
    std::cout << (unrendered.empty() ? "" : ")") << '\n';
    if (!options.statsPath.empty())
    {
        std::ofstream(options.statsPath) << stats.dump(2) << '\n';
    }
    return 0;
}

/// --float-check's figures: how many colour values are not finite, and the finite range.
nlohmann::json floatStats(const osg::Image& image)
{
    const auto* v = reinterpret_cast<const float*>(image.data());
    const int n = image.s() * image.t();
    int nonFinite = 0;
    float lo = std::numeric_limits<float>::infinity();
    float hi = -std::numeric_limits<float>::infinity();
    for (int i = 0; i < n; ++i)
    {
        for (int c = 0; c < 3; ++c)
        {
            const float x = v[4 * i + c];
            if (!std::isfinite(x))
            {
                ++nonFinite;
                continue;
            }
            lo = std::min(lo, x);
            hi = std::max(hi, x);
        }
    }
    return {{"non_finite", nonFinite}, {"min", lo}, {"max", hi}, {"values", 3 * n}};
}

int run(const povview::PovviewOptions& options)
{
    scene::SourceManager sources;
    StderrSink sink(sources);

    sdl::ParseOptions parseOptions;
    parseOptions.sceneFolder = osgDB::getFilePath(options.scene);
    parseOptions.libraryPaths = options.libraryPaths;
    parseOptions.limits = options.limits;
    parseOptions.declares = options.declares;
    parseOptions.imageWidth = options.width;
    parseOptions.imageHeight = options.height;

    const auto parseStart = std::chrono::steady_clock::now();
    std::optional<scene::Scene> scene =
        sdl::parseSceneFile(options.scene, parseOptions, sources, sink);
    const double parseMs = millisecondsSince(parseStart);
    if (!scene)
    {
        return 1;
    }
    if (options.parseOnly)
    {
        return reportParse(options, *scene, parseMs);
    }

    const auto buildStart = std::chrono::steady_clock::now();
    builder::BuildOptions buildOptions;
    buildOptions.imageWidth = options.width;
    buildOptions.imageHeight = options.height;
    buildOptions.csgSeconds = options.csgSeconds;
    buildOptions.shadows = options.shadows && !options.raw;
    buildOptions.tessellationTolerancePixels = options.tessellationTolerance;
    buildOptions.projectionTexelsPerPixel = options.projectionTexels;
    buildOptions.sphereImpostors = options.sphereImpostors;
    buildOptions.shadowsEveryFrame = options.shadowsEveryFrame;
    buildOptions.shadowMapSize = options.shadowMapSize;
    buildOptions.maxAreaSamples = options.shadowAreaSamples;
    buildOptions.radiosityProbes = static_cast<int>(options.radiosityProbes);
    buildOptions.filteredLargeAreas = options.shadowAreaFiltered;
    buildOptions.rawOutput = options.floatCheck;
    builder::SceneBuilder builder(buildOptions, sink);
    builder::BuildResult built = builder.build(*scene);
    const double buildMs = millisecondsSince(buildStart);
    if (options.raw)
    {
        povview::useRawRasterProgram(*built.root);
    }
    if (options.uber)
    {
        // Defines on the root reach every program below it: each optional finish term and
        // light type is compiled everywhere; zero uniforms keep each image as it was.
        for (const char* define : {"POV_DIFFUSE", "POV_BACK_DIFFUSE", "POV_BRILLIANCE", "POV_PHONG",
                                   "POV_SPECULAR", "POV_METALLIC", "POV_LIGHT_PARALLEL",
                                   "POV_LIGHT_SPOT", "POV_LIGHT_CYLINDER", "POV_LIGHT_FADE"})
        {
            built.root->getOrCreateStateSet()->setDefine(define);
        }
    }

    headless::RenderRequest request;
    request.scene = built.root;
    request.view = built.camera.view;
    request.projection = built.camera.projection;
    request.width = options.width;
    request.height = options.height;
    request.frames = options.frames;
    request.backend = options.backend;
    request.floatTarget = options.floatCheck;
    double firstFrameMs = 0.0;
    headless::RenderOutput out = headless::renderOffscreen(
        request, [&] { firstFrameMs = compare::millisecondsSinceProcessStart(); });
    if (!out.image)
    {
        std::cerr << "povview: " << out.error << '\n';
        return 1;
    }
    if (!osgDB::writeImageFile(*out.image, options.output))
    {
        std::cerr << "povview: cannot write " << options.output << '\n';
        return 1;
    }

    if (!options.statsPath.empty())
    {
        nlohmann::json stats = {
            {"scene", options.scene},
            {"width", options.width},
            {"height", options.height},
            {"backend", headless::backendName(options.backend)},
            {"parse_ms", parseMs},
            {"build_ms", buildMs},
            {"first_frame_ms", firstFrameMs},
            {"first_frame_render_ms", out.firstFrameMs},
            {"frame_ms", out.medianFrameMs},
            {"frames", options.frames},
            {"triangles", built.triangles},
            {"lights", built.lights},
            {"programs", osgPovMaterial::countProgramVariants(*built.root)},
            {"glsl_bytes", osgPovMaterial::variantGlslBytes(*built.root)},
            {"uber", options.uber},
            {"raw", options.raw},
            {"warnings", sink.warnings},
            {"not_rendered", sink.notRendered},
        };
        if (out.floatImage)
        {
            stats["float"] = floatStats(*out.floatImage);
        }
        std::ofstream file(options.statsPath);
        file << stats.dump(2) << '\n';
        if (!file)
        {
            std::cerr << "povview: cannot write " << options.statsPath << '\n';
            return 1;
        }
    }
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    osgPov::headless::applyRendererMallocSettings();
    osgPov::povview::PovviewOptions options;
    std::string error;
    if (!osgPov::povview::parsePovviewOptions(std::vector<std::string>(argv + 1, argv + argc),
                                              options, error))
    {
        std::cerr << "povview: " << error << '\n' << osgPov::povview::povviewUsage();
        return 2;
    }
    if (options.help)
    {
        std::cout << osgPov::povview::povviewUsage();
        return 0;
    }
    try
    {
        return run(options);
    }
    catch (const std::exception& e)
    {
        std::cerr << "povview: internal error: " << e.what() << '\n';
        return 1;
    }
}
