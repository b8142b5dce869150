// SPDX-License-Identifier: MIT
// povbench: the error against run time of every scene of a manifest (povcompare over a list),
// as report.json, report.md, a gallery (index.html) and plots; and the paper's Table 3.
// Exit codes: 0 report written, 1 a run or a file failed, 2 usage error.

#include "BenchReport.h"
#include "BenchRun.h"
#include "Manifest.h"
#include "Plots.h"
#include "Table3.h"
#include "scene/NumberText.h"

#include <filesystem>
#include <iostream>

namespace
{

const char* usage()
{
    return "usage: povbench MANIFEST [--out DIR] [-W WIDTH] [-H HEIGHT] [--frames N]\n"
           "                [--timeout SECONDS]\n"
           "       povbench --table3 [--out DIR] [-W WIDTH] [-H HEIGHT] [--frames N]\n"
           "                [--triangles N]      (default 1440x1050, 83,000 triangles)\n";
}

struct Arguments
{
    std::string manifest;
    bool table3 = false;
    int triangles = 83000;
    bool sizeGiven = false;
    osgPov::bench::BenchSettings settings;
};

bool parseArgs(int argc, char** argv, Arguments& args, std::string& error)
{
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        const bool hasValue = i + 1 < argc;
        double number = 0.0;
        if ((a == "-W" || a == "-H" || a == "--frames" || a == "--triangles" || a == "--timeout") &&
            hasValue)
        {
            const std::string v = argv[++i];
            const double lowest = a == "--frames" ? 1 : a == "--triangles" ? 100 : 1;
            if (!osgPov::scene::parseNumber(v, number) || number < lowest || number > 1e7)
            {
                error = a + " expects a positive number, not '" + v + "'";
                return false;
            }
            if (a == "--timeout")
            {
                args.settings.timeoutSeconds = number;
                continue;
            }
            const int n = static_cast<int>(number);
            if (a == "-W" || a == "-H")
            {
                (a == "-W" ? args.settings.width : args.settings.height) = n;
                args.sizeGiven = true;
            }
            else
            {
                (a == "--frames" ? args.settings.frames : args.triangles) = n;
            }
        }
        else if (a == "--out" && hasValue)
        {
            args.settings.outDir = argv[++i];
        }
        else if (a == "--table3")
        {
            args.table3 = true;
        }
        else if (!a.empty() && a[0] != '-' && args.manifest.empty())
        {
            args.manifest = a;
        }
        else
        {
            error = "unknown or incomplete option '" + a + "'";
            return false;
        }
    }
    if (args.table3 == !args.manifest.empty())
    {
        error = args.table3 ? "--table3 takes no manifest" : "no manifest given";
        return false;
    }
    return true;
}

} // namespace

int main(int argc, char** argv)
{
    using namespace osgPov::bench;
    Arguments args;
    std::string error;
    if (!parseArgs(argc, argv, args, error))
    {
        std::cerr << "povbench: " << error << '\n' << usage();
        return 2;
    }
    std::error_code ec;
    std::filesystem::create_directories(args.settings.outDir, ec);
    if (args.table3)
    {
        if (!args.sizeGiven)
        {
            args.settings.width = 1440;
            args.settings.height = 1050;
        }
        return runTable3(args.settings, args.triangles);
    }

    std::vector<ManifestEntry> entries;
    if (!readManifest(args.manifest, entries, error))
    {
        std::cerr << "povbench: " << error << '\n';
        return 2;
    }
    const std::vector<BenchRun> runs = runBench(entries, args.settings);
    ReportContext context{args.manifest, args.settings, {}};
    std::string warning;
    context.plots = drawPlots(runs, args.settings, warning);
    if (!warning.empty())
    {
        std::cerr << "povbench: " << warning << '\n';
    }
    if (!writeReport(runs, context, error))
    {
        std::cerr << "povbench: " << error << '\n';
        return 1;
    }
    const nlohmann::json summary = reportJson(runs, context).at("summary");
    std::cout << runs.size() << " runs:";
    for (const auto& [status, n] : summary.at("by_status").items())
    {
        if (n.get<int>() > 0)
        {
            std::cout << ' ' << n.get<int>() << ' ' << status << ',';
        }
    }
    std::cout << " median PSNR " << summary.at("psnr_db").at("median").get<double>()
              << " dB, median speed-up per frame "
              << summary.at("speedup_frame").at("median").get<double>() << "x\n"
              << "report in " << args.settings.outDir << "/index.html, report.md, report.json\n";
    return 0;
}
