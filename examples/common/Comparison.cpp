// SPDX-License-Identifier: MIT
#include "Comparison.h"

#include "Flip.h"
#include "ImageFiles.h"
#include "Process.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace osgPov::compare
{

namespace
{

std::string numberText(double v)
{
    std::ostringstream out;
    out.imbue(std::locale::classic());
    out.precision(17);
    out << v;
    return out.str();
}

std::string tailOf(const std::string& path, std::size_t maxChars)
{
    std::ifstream in(path);
    std::stringstream all;
    all << in.rdbuf();
    const std::string text = all.str();
    return text.size() <= maxChars ? text : text.substr(text.size() - maxChars);
}

/// The first "file:line:column: error: message" line of a povview log, "" when none.
std::string firstErrorLine(const std::string& path)
{
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line))
    {
        if (line.find(": error: ") != std::string::npos)
        {
            return line;
        }
    }
    return {};
}

/// POV-Ray's message on a scene it stopped on, "" when none. Its log wraps lines at 80
/// columns, so the lines from "File '...'" to the one saying "Error" are joined again.
std::string povrayErrorLine(const std::string& path)
{
    std::ifstream in(path);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);)
    {
        lines.push_back(line);
    }
    for (std::size_t i = 0; i < lines.size(); ++i)
    {
        // "Possible Parse Error" is POV-Ray's word for a warning.
        const bool error =
            lines[i].find("Error") != std::string::npos || lines[i].rfind("Fatal error", 0) == 0;
        if (!error || lines[i].find("Possible") != std::string::npos ||
            (i > 0 && lines[i - 1].find("Possible") != std::string::npos))
        {
            continue;
        }
        std::size_t first = i;
        for (std::size_t back = 1; back <= 3 && back <= i; ++back)
        {
            if (lines[i - back].rfind("File '", 0) == 0)
            {
                first = i - back;
            }
        }
        std::string joined;
        for (std::size_t k = first; k <= i; ++k)
        {
            joined += lines[k];
        }
        return joined;
    }
    return {};
}

ProcessResult runPovray(const ComparisonRequest& r, const std::string& image)
{
    namespace fs = std::filesystem;
    std::vector<std::string> argv = {r.povrayExecutable,
                                     "+I" + fs::absolute(r.scene).string(),
                                     "+O" + fs::absolute(image).string(),
                                     "+W" + std::to_string(r.width),
                                     "+H" + std::to_string(r.height),
                                     "-D", // no display
                                     "-A", // no anti-aliasing: one ray through each pixel centre
                                     "+FN8",
                                     "-P"};
    const fs::path sceneDir = fs::absolute(r.scene).parent_path();
    argv.push_back("+L" + sceneDir.string());
    for (const std::string& dir : r.libraryPaths)
    {
        argv.push_back("+L" + fs::absolute(dir).string());
    }
    for (const auto& [name, value] : r.declares)
    {
        argv.push_back("Declare=" + name + "=" + numberText(value));
    }
    const std::string log = r.outDir + "/povray.log";
    std::remove(log.c_str());
    // In the output folder: files a scene #writes (portfolio's .html, mesh_camera's .inc) stay
    // there, not in the caller's folder; includes and #read come from the +L folders.
    return runProcess(argv, log, r.timeoutSeconds, fs::absolute(r.outDir).string());
}

ProcessResult runPovview(const ComparisonRequest& r, const std::string& image,
                         const std::string& stats)
{
    const std::string povview = povviewExecutable(r.povviewExecutable);
    std::vector<std::string> argv = {povview,     r.osgScene.empty() ? r.scene : r.osgScene,
                                     "-o",        image,
                                     "-W",        std::to_string(r.width),
                                     "-H",        std::to_string(r.height),
                                     "--frames",  std::to_string(r.frames),
                                     "--stats",   stats,
                                     "--backend", r.backend};
    for (const std::string& dir : r.libraryPaths)
    {
        argv.insert(argv.end(), {"-L", dir});
    }
    for (const auto& [name, value] : r.declares)
    {
        argv.insert(argv.end(), {"-D", name + "=" + numberText(value)});
    }
    argv.insert(argv.end(), r.povviewArgs.begin(), r.povviewArgs.end());
    const std::string log = r.outDir + "/povview.log";
    std::remove(log.c_str());
    return runProcess(argv, log, r.timeoutSeconds);
}

} // namespace

ComparisonReport runComparison(const ComparisonRequest& r)
{
    ComparisonReport report;
    std::error_code ec;
    std::filesystem::create_directories(r.outDir, ec);
    const std::string povImage = r.outDir + "/pov.png";
    const std::string osgImage = r.outDir + "/osg.png";
    const std::string statsPath = r.outDir + "/osg-stats.json";

    if (!r.povrayImage.empty())
    {
        std::filesystem::copy_file(r.povrayImage, povImage,
                                   std::filesystem::copy_options::overwrite_existing, ec);
        if (ec)
        {
            report.failedStep = FailedStep::Povray;
            report.error = "cannot copy " + r.povrayImage + ": " + ec.message();
            return report;
        }
        report.povrayMs = r.povrayImageMs;
    }
    else
    {
        const ProcessResult pov = runPovray(r, povImage);
        if (!pov.started || pov.exitCode != 0)
        {
            report.failedStep = FailedStep::Povray;
            report.timedOut = pov.timedOut;
            report.diagnostic = povrayErrorLine(r.outDir + "/povray.log");
            report.error = !pov.started ? "cannot run '" + r.povrayExecutable + "'"
                           : pov.timedOut
                               ? "povray ran past " + numberText(r.timeoutSeconds) + " s"
                               : "povray failed:\n" + tailOf(r.outDir + "/povray.log", 2000);
            return report;
        }
        report.povrayMs = pov.wallMs;
    }

    const ProcessResult osg = runPovview(r, osgImage, statsPath);
    if (!osg.started || osg.exitCode != 0)
    {
        report.failedStep = FailedStep::Povview;
        report.timedOut = osg.timedOut;
        const std::string log = r.outDir + "/povview.log";
        report.diagnostic = firstErrorLine(log);
        report.error = !osg.started   ? "cannot run povview"
                       : osg.timedOut ? "povview ran past " + numberText(r.timeoutSeconds) + " s"
                       : osg.signal != 0
                           ? "povview crashed (signal " + std::to_string(osg.signal) + ")"
                           : "povview failed:\n" + tailOf(log, 2000);
        return report;
    }
    report.osgProcessMs = osg.wallMs;
    try
    {
        std::ifstream statsFile(statsPath);
        report.osgStats = nlohmann::json::parse(statsFile);
        report.osgFirstFrameMs = report.osgStats.at("first_frame_ms").get<double>();
        report.osgFrameMs = report.osgStats.at("frame_ms").get<double>();
    }
    catch (const std::exception& e)
    {
        report.failedStep = FailedStep::Compare;
        report.error = std::string("cannot read povview's stats: ") + e.what();
        return report;
    }

    const std::optional<RgbImage> a = readRgbImage(povImage);
    const std::optional<RgbImage> b = readRgbImage(osgImage);
    if (!a || !b)
    {
        report.failedStep = FailedStep::Compare;
        report.error = "cannot read " + (a ? osgImage : povImage);
        return report;
    }
    try
    {
        report.metrics = compareImages(*a, *b);
        report.coverageDifference = coverageDifference(*a, *b);
        writeRgbImage(differenceImage(*a, *b, r.diffGain), r.outDir + "/diff.png");
        const FlipResult flip = computeFlip(*a, *b);
        report.flipMean = flip.mean;
        report.flipMax = flip.max;
        writeRgbImage(flipHeatMap(flip), r.outDir + "/flip.png");
    }
    catch (const std::exception& e)
    {
        report.failedStep = FailedStep::Compare;
        report.error = e.what();
        return report;
    }
    report.ok = true;
    std::ofstream(r.outDir + "/report.json") << reportJson(r, report).dump(2) << '\n';
    return report;
}

nlohmann::json reportJson(const ComparisonRequest& r, const ComparisonReport& report)
{
    const ImageMetrics& m = report.metrics;
    return {
        {"scene", r.scene},
        {"width", r.width},
        {"height", r.height},
        {"psnr_db", m.psnr},
        {"psnr_cap_db", ImageMetrics::maxPsnr},
        {"rmse", m.rmse},
        {"mean_abs_error", m.meanAbsError},
        {"max_abs_error", m.maxAbsError},
        {"share_over_8", m.shareOver8},
        {"flip_mean", report.flipMean},
        {"flip_max", report.flipMax},
        {"coverage_difference", report.coverageDifference},
        {"error_units", "8-bit levels (0-255), RGB"},
        {"povray_ms", report.povrayMs},
        {"osgpov_process_ms", report.osgProcessMs},
        {"osgpov_first_frame_ms", report.osgFirstFrameMs},
        {"osgpov_frame_ms", report.osgFrameMs},
        {"speedup_cold", report.osgProcessMs > 0 ? report.povrayMs / report.osgProcessMs : 0.0},
        {"speedup_frame", report.osgFrameMs > 0 ? report.povrayMs / report.osgFrameMs : 0.0},
        {"diff_gain", r.diffGain},
        {"osgpov_stats", report.osgStats},
    };
}

std::string summaryLine(const ComparisonRequest& r, const ComparisonReport& report)
{
    const ImageMetrics& m = report.metrics;
    char line[512];
    std::snprintf(line, sizeof(line),
                  "%s %dx%d: PSNR %.2f dB, FLIP %.4f, RMSE %.2f, MAE %.2f, max %d, >8/255 %.2f%% | "
                  "POV-Ray %.0f ms | osgPov process %.0f ms, first frame %.0f ms, frame %.2f ms | "
                  "speed-up %.1fx cold, %.0fx per frame | coverage differs on %.4f%%",
                  std::filesystem::path(r.scene).filename().c_str(), r.width, r.height, m.psnr,
                  report.flipMean, m.rmse, m.meanAbsError, m.maxAbsError, 100.0 * m.shareOver8,
                  report.povrayMs, report.osgProcessMs, report.osgFirstFrameMs, report.osgFrameMs,
                  report.osgProcessMs > 0 ? report.povrayMs / report.osgProcessMs : 0.0,
                  report.osgFrameMs > 0 ? report.povrayMs / report.osgFrameMs : 0.0,
                  100.0 * report.coverageDifference);
    return line;
}

} // namespace osgPov::compare
