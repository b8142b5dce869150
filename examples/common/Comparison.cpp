// SPDX-License-Identifier: MIT
#include "Comparison.h"

#include "ImageFiles.h"
#include "Process.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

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

ProcessResult runPovray(const ComparisonRequest& r, const std::string& image)
{
    namespace fs = std::filesystem;
    std::vector<std::string> argv = {r.povrayExecutable,
                                     "+I" + r.scene,
                                     "+O" + image,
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
        argv.push_back("+L" + dir);
    }
    for (const auto& [name, value] : r.declares)
    {
        argv.push_back("Declare=" + name + "=" + numberText(value));
    }
    const std::string log = r.outDir + "/povray.log";
    std::remove(log.c_str());
    return runProcess(argv, log);
}

ProcessResult runPovview(const ComparisonRequest& r, const std::string& image,
                         const std::string& stats)
{
    const std::string povview =
        r.povviewExecutable.empty() ? executableDirectory() + "/povview" : r.povviewExecutable;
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
    return runProcess(argv, log);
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

    const ProcessResult pov = runPovray(r, povImage);
    if (!pov.started || pov.exitCode != 0)
    {
        report.error = pov.started ? "povray failed:\n" + tailOf(r.outDir + "/povray.log", 2000)
                                   : "cannot run '" + r.povrayExecutable + "'";
        return report;
    }
    report.povrayMs = pov.wallMs;

    const ProcessResult osg = runPovview(r, osgImage, statsPath);
    if (!osg.started || osg.exitCode != 0)
    {
        report.error = osg.started ? "povview failed:\n" + tailOf(r.outDir + "/povview.log", 2000)
                                   : "cannot run povview";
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
        report.error = std::string("cannot read povview's stats: ") + e.what();
        return report;
    }

    const std::optional<RgbImage> a = readRgbImage(povImage);
    const std::optional<RgbImage> b = readRgbImage(osgImage);
    if (!a || !b)
    {
        report.error = "cannot read " + (a ? osgImage : povImage);
        return report;
    }
    try
    {
        report.metrics = compareImages(*a, *b);
        report.coverageDifference = coverageDifference(*a, *b);
        writeRgbImage(differenceImage(*a, *b, r.diffGain), r.outDir + "/diff.png");
    }
    catch (const std::exception& e)
    {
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
                  "%s %dx%d: PSNR %.2f dB, RMSE %.2f, MAE %.2f, max %d, >8/255 %.2f%% | "
                  "POV-Ray %.0f ms | osgPov process %.0f ms, first frame %.0f ms, frame %.2f ms | "
                  "speed-up %.1fx cold, %.0fx per frame | coverage differs on %.4f%%",
                  std::filesystem::path(r.scene).filename().c_str(), r.width, r.height, m.psnr,
                  m.rmse, m.meanAbsError, m.maxAbsError, 100.0 * m.shareOver8, report.povrayMs,
                  report.osgProcessMs, report.osgFirstFrameMs, report.osgFrameMs,
                  report.osgProcessMs > 0 ? report.povrayMs / report.osgProcessMs : 0.0,
                  report.osgFrameMs > 0 ? report.povrayMs / report.osgFrameMs : 0.0,
                  100.0 * report.coverageDifference);
    return line;
}

} // namespace osgPov::compare
