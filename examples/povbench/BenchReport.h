// SPDX-License-Identifier: MIT
#pragma once

#include "BenchRun.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace osgPov::bench
{

/// What a report says about where it came from.
struct ReportContext
{
    std::string manifest;
    BenchSettings settings;
    std::vector<std::string> plots; ///< PNG files beside the report (Plots.h)
};

/// A distribution's figures (nearest rank); all zero when empty.
struct Distribution
{
    std::size_t count = 0;
    double min = 0, p10 = 0, median = 0, p90 = 0, max = 0;
};

Distribution distributionOf(std::vector<double> values);

/// The runs compared (rendered, with or without warnings), lowest PSNR first.
std::vector<const BenchRun*> byError(const std::vector<BenchRun>& runs);

/// OUT/report.json: every run and the summary.
nlohmann::json reportJson(const std::vector<BenchRun>& runs, const ReportContext& context);
/// OUT/report.md: the summary, the largest errors and why, every run.
std::string reportMarkdown(const std::vector<BenchRun>& runs, const ReportContext& context);
/// OUT/index.html: a gallery, a row per run: POV-Ray | osgPov | difference | FLIP.
std::string reportHtml(const std::vector<BenchRun>& runs, const ReportContext& context);

/// Writes the three files into context.settings.outDir; false with `error` when one fails.
bool writeReport(const std::vector<BenchRun>& runs, const ReportContext& context,
                 std::string& error);

} // namespace osgPov::bench
