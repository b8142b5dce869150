// SPDX-License-Identifier: MIT
#pragma once

#include "Comparison.h"
#include "Manifest.h"

#include <map>
#include <string>
#include <vector>

namespace osgPov::bench
{

/// How one run ended, from best to worst.
enum class RunStatus
{
    Rendered,             ///< compared, every feature drawn
    RenderedWithWarnings, ///< compared, with "not rendered yet: X" warnings
    Diagnosed,            ///< osgPov stopped with a scene diagnostic (file:line:column)
    PovrayFailed,         ///< POV-Ray itself stopped (nothing to compare with)
    TimedOut,             ///< a renderer ran past the time limit
    Failed,               ///< osgPov crashed or failed otherwise
};

const char* statusName(RunStatus status);

struct BenchRun;
/// Whether the run got both images compared (rendered, with or without warnings).
bool wasCompared(const BenchRun& run);

/// A number with `digits` decimals, as reports print them.
std::string fixed(double value, int digits);

/// One run of one manifest entry (one value of its knob, when it has one).
struct BenchRun
{
    std::string id; ///< its folder under OUT/scenes: the label, '/' as "__", and the knob value
    std::string label;
    std::string scene;
    std::string knob; ///< povview's option without dashes, "" for a plain run
    std::string knobValue;
    RunStatus status = RunStatus::Failed;
    std::string message; ///< the diagnostic or the error, one line; "" when rendered
    std::map<std::string, int> notRendered;
    compare::ComparisonReport report;
};

struct BenchSettings
{
    std::string outDir = "povbench";
    int width = 320;
    int height = 240;
    int frames = 10;
    double timeoutSeconds = 300.0; ///< per renderer and run
    std::string povviewExecutable; ///< "" finds povview beside povbench
};

/// Runs every entry (every knob value) through the side-by-side comparison, each from a copy
/// of its scene's folder (some scenes write files), with a progress line and ETA on stderr.
std::vector<BenchRun> runBench(const std::vector<ManifestEntry>& entries,
                               const BenchSettings& settings);

/// The status of a finished comparison, and its message.
RunStatus classify(const compare::ComparisonReport& report, std::string& message);

} // namespace osgPov::bench
