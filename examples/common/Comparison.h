// SPDX-License-Identifier: MIT
#pragma once

#include "ImageMetrics.h"

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace osgPov::compare
{

/// One side-by-side run: POV-Ray and osgPov render the same scene at the same size.
struct ComparisonRequest
{
    std::string scene;
    /// What osgPov renders, when it is not `scene` (tests render a deliberately wrong variant).
    std::string osgScene;
    int width = 320;
    int height = 240;
    std::string outDir = "out";
    std::vector<std::pair<std::string, double>> declares;
    std::vector<std::string> libraryPaths;
    int frames = 10;
    std::string backend = "osmesa";
    std::string povrayExecutable = "povray";
    std::string povviewExecutable;        ///< "" finds povview beside the running executable
    std::vector<std::string> povviewArgs; ///< more options for povview (--shadows off ...)
    int diffGain = 8;                     ///< diff.png shows |a − b| × gain
    double timeoutSeconds = 0.0;          ///< each renderer is killed after this long (0: never)
    /// A POV-Ray render of the same scene and size to compare with instead of running povray
    /// again (a sweep of an osgPov setting), and the wall time that render took.
    std::string povrayImage;
    double povrayImageMs = 0.0;
};

/// Which step of a comparison stopped it.
enum class FailedStep
{
    None,
    Povray,  ///< povray did not run, failed or ran past the time limit
    Povview, ///< povview stopped: a scene diagnostic (exit 1), a crash or the time limit
    Compare, ///< the images could not be read or compared
};

/// The figures of a run. Times are wall clock of whole processes unless named per frame.
struct ComparisonReport
{
    bool ok = false;
    std::string error;
    FailedStep failedStep = FailedStep::None;
    bool timedOut = false;
    /// The failing renderer's message about the scene: povview's first
    /// "file:line:column: error: ..." line, or POV-Ray's "File '...' line N: Parse Error: ...".
    std::string diagnostic;
    ImageMetrics metrics;
    /// LDR-FLIP (Flip.h) of osgPov's image against POV-Ray's: the mean and largest per-pixel
    /// perceptual error, 0 (alike) to 1.
    double flipMean = 0.0;
    double flipMax = 0.0;
    /// coverageDifference() of the two images: the silhouette error, for flat-colour scenes.
    double coverageDifference = 0.0;
    double povrayMs = 0.0;        ///< the whole povray process
    double osgProcessMs = 0.0;    ///< the whole povview process (cold start to exit)
    double osgFirstFrameMs = 0.0; ///< povview: process start to first finished frame
    double osgFrameMs = 0.0;      ///< povview: median steady frame
    nlohmann::json osgStats;      ///< povview's --stats
};

/// Runs both renderers and compares their images; writes DIR/pov.png, DIR/osg.png,
/// DIR/diff.png, DIR/report.json and the two logs.
ComparisonReport runComparison(const ComparisonRequest& request);

/// The one readable line povcompare prints.
std::string summaryLine(const ComparisonRequest& request, const ComparisonReport& report);

nlohmann::json reportJson(const ComparisonRequest& request, const ComparisonReport& report);

} // namespace osgPov::compare
