// SPDX-License-Identifier: MIT
#include "BenchRun.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>

namespace osgPov::bench
{

namespace
{

namespace fs = std::filesystem;

std::string runId(const std::string& label, const std::string& knob, const std::string& value)
{
    std::string id = fs::path(label).relative_path().replace_extension().string();
    for (char& c : id)
    {
        if (c == '/' || c == '\\')
        {
            c = '_';
        }
        else if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'))
        {
            c = '-';
        }
    }
    return knob.empty() ? id : id + "." + knob + "-" + value;
}

std::string clockText(double seconds)
{
    const long s = static_cast<long>(seconds + 0.5);
    char text[32];
    std::snprintf(text, sizeof(text), "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
    return text;
}

std::string firstLine(const std::string& text)
{
    const std::size_t end = text.find('\n');
    return end == std::string::npos ? text : text.substr(0, end);
}

/// Messages name the scene where the manifest has it, not its copy.
void replaceAll(std::string& text, const std::string& from, const std::string& to)
{
    for (std::size_t at = 0; !from.empty() && (at = text.find(from, at)) != std::string::npos;
         at += to.size())
    {
        text.replace(at, from.size(), to);
    }
}

/// A fresh copy of the folder holding `scene`; returns the copied scene's path.
std::string copySceneFolder(const std::string& scene, const fs::path& work)
{
    std::error_code ec;
    fs::remove_all(work, ec);
    fs::create_directories(work, ec);
    fs::copy(fs::path(scene).parent_path(), work,
             fs::copy_options::recursive | fs::copy_options::copy_symlinks, ec);
    return ec ? scene : (work / fs::path(scene).filename()).string();
}

} // namespace

const char* statusName(RunStatus status)
{
    switch (status)
    {
    case RunStatus::Rendered:
        return "rendered";
    case RunStatus::RenderedWithWarnings:
        return "rendered with warnings";
    case RunStatus::Diagnosed:
        return "diagnosed";
    case RunStatus::PovrayFailed:
        return "povray failed";
    case RunStatus::TimedOut:
        return "timed out";
    case RunStatus::Failed:
        return "failed";
    }
    return "failed";
}

bool wasCompared(const BenchRun& run)
{
    return run.status == RunStatus::Rendered || run.status == RunStatus::RenderedWithWarnings;
}

std::string fixed(double value, int digits)
{
    char text[64];
    std::snprintf(text, sizeof(text), "%.*f", digits, value);
    return text;
}

RunStatus classify(const compare::ComparisonReport& report, std::string& message)
{
    using compare::FailedStep;
    message.clear();
    if (report.ok)
    {
        const auto it = report.osgStats.find("not_rendered");
        const bool warned = it != report.osgStats.end() && it->is_object() && !it->empty();
        return warned ? RunStatus::RenderedWithWarnings : RunStatus::Rendered;
    }
    if (report.timedOut)
    {
        message = firstLine(report.error);
        return RunStatus::TimedOut;
    }
    if (report.failedStep == FailedStep::Povray)
    {
        message = report.diagnostic.empty() ? firstLine(report.error) : report.diagnostic;
        return RunStatus::PovrayFailed;
    }
    if (report.failedStep == FailedStep::Povview && !report.diagnostic.empty())
    {
        message = report.diagnostic;
        return RunStatus::Diagnosed;
    }
    message = firstLine(report.error);
    return RunStatus::Failed;
}

std::vector<BenchRun> runBench(const std::vector<ManifestEntry>& entries,
                               const BenchSettings& settings)
{
    std::size_t total = 0;
    for (const ManifestEntry& e : entries)
    {
        total += e.knob.empty() ? 1 : e.knobValues.size();
    }
    std::vector<BenchRun> runs;
    runs.reserve(total);
    const fs::path out = settings.outDir;
    const auto start = std::chrono::steady_clock::now();
    std::set<std::string> usedIds; // a scene listed twice gets "-2", "-3", ...
    for (const ManifestEntry& entry : entries)
    {
        const std::string baseId = runId(entry.label, "", "");
        const fs::path work = out / "work" / baseId;
        const std::string scene = copySceneFolder(entry.scene, work);
        const std::vector<std::string> values =
            entry.knob.empty() ? std::vector<std::string>{""} : entry.knobValues;
        std::string povrayImage; // a knob's later values reuse its first POV-Ray render
        double povrayMs = 0.0;
        for (const std::string& value : values)
        {
            BenchRun run;
            run.label = entry.label;
            run.scene = entry.scene;
            run.knob = entry.knob.empty() ? "" : entry.knob.substr(2);
            run.knobValue = value;
            run.id = runId(entry.label, run.knob, value);
            for (int n = 2; !usedIds.insert(run.id).second; ++n)
            {
                run.id = runId(entry.label, run.knob, value) + "-" + std::to_string(n);
            }

            compare::ComparisonRequest request;
            request.scene = scene;
            request.width = settings.width;
            request.height = settings.height;
            request.frames = settings.frames;
            request.outDir = (out / "scenes" / run.id).string();
            request.declares = entry.declares;
            request.libraryPaths = entry.libraryPaths;
            request.povviewExecutable = settings.povviewExecutable;
            request.povviewArgs = entry.povviewArgs;
            if (!entry.knob.empty())
            {
                request.povviewArgs.insert(request.povviewArgs.end(), {entry.knob, value});
            }
            request.timeoutSeconds = settings.timeoutSeconds;
            request.povrayImage = povrayImage;
            request.povrayImageMs = povrayMs;

            run.report = compare::runComparison(request);
            run.status = classify(run.report, run.message);
            replaceAll(run.message, fs::path(scene).parent_path().string(),
                       fs::path(entry.scene).parent_path().string());
            if (const auto it = run.report.osgStats.find("not_rendered");
                it != run.report.osgStats.end() && it->is_object())
            {
                run.notRendered = it->get<std::map<std::string, int>>();
            }
            if (!entry.knob.empty() && povrayImage.empty() && run.report.povrayMs > 0.0)
            {
                povrayImage = request.outDir + "/pov.png";
                povrayMs = run.report.povrayMs;
            }
            runs.push_back(std::move(run));

            const BenchRun& done = runs.back();
            const double elapsed =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            const double eta = elapsed / runs.size() * (total - runs.size());
            char figures[128] = "";
            if (done.report.ok)
            {
                std::snprintf(figures, sizeof(figures), ": %.2f dB, frame %.2f ms",
                              done.report.metrics.psnr, done.report.osgFrameMs);
            }
            std::cerr << '[' << runs.size() << '/' << total << "] " << done.id << ' '
                      << statusName(done.status) << figures << " | " << clockText(elapsed)
                      << " elapsed, ETA " << clockText(eta) << '\n';
        }
        std::error_code ec;
        fs::remove_all(work, ec);
    }
    std::error_code ec;
    fs::remove(out / "work", ec);
    return runs;
}

} // namespace osgPov::bench
