// SPDX-License-Identifier: MIT
#include "Plots.h"

#include "Process.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace osgPov::bench
{

namespace
{

namespace fs = std::filesystem;

/// gnuplot strings are in double quotes: keep labels free of quotes and backslashes.
std::string plain(std::string text)
{
    for (char& c : text)
    {
        if (c == '"' || c == '\\')
        {
            c = '\'';
        }
        else if (c == '_')
        {
            c = '-'; // not an enhanced-text subscript
        }
    }
    return text;
}

const char* header = "set terminal pngcairo size 960,640 font 'sans,10'\n"
                     "set grid\nset logscale x\nset key bottom right box opaque\n"
                     "set xlabel 'osgPov frame time (ms, log scale)'\n";

/// Error against frame time, a point per plain run: `column` 2 is PSNR, 3 is FLIP.
void writeScatter(const fs::path& plots, const std::vector<BenchRun>& runs, const char* name,
                  int column, const char* ylabel)
{
    const fs::path data = plots / "runs.dat";
    {
        std::ofstream out(data);
        out << "# frame_ms psnr_db flip_mean label\n";
        for (const BenchRun& r : runs)
        {
            if (wasCompared(r) && r.knob.empty() && r.report.osgFrameMs > 0)
            {
                out << r.report.osgFrameMs << ' ' << r.report.metrics.psnr << ' '
                    << r.report.flipMean << " \"" << plain(r.label) << "\"\n";
            }
        }
    }
    std::ofstream gp(plots / (std::string(name) + ".gp"));
    gp << header << "set output '" << (plots.parent_path() / (std::string(name) + ".png")).string()
       << "'\nset ylabel '" << ylabel << "'\nset title 'Error against frame time, per scene'\n"
       << "unset key\nplot '" << data.string() << "' using 1:" << column
       << " with points pointtype 7 pointsize 1, '' using 1:" << column
       << ":4 with labels offset 0.8,0.4 left font 'sans,7'\n";
}

/// One curve per scene: the knob's values in manifest order.
void writeKnob(const fs::path& plots, const std::vector<BenchRun>& runs, const std::string& knob)
{
    std::map<std::string, std::vector<const BenchRun*>> curves;
    for (const BenchRun& r : runs)
    {
        if (r.knob == knob && wasCompared(r))
        {
            curves[r.label].push_back(&r);
        }
    }
    const std::string name = "knob-" + knob;
    std::ofstream gp(plots / (name + ".gp"));
    gp << header << "set output '" << (plots.parent_path() / (name + ".png")).string()
       << "'\nset ylabel 'PSNR against POV-Ray (dB)'\nset title 'Error against frame time: " << knob
       << "'\nplot ";
    int index = 0;
    for (const auto& [label, points] : curves)
    {
        const fs::path data = plots / (name + "-" + std::to_string(index) + ".dat");
        std::ofstream out(data);
        for (const BenchRun* r : points)
        {
            out << r->report.osgFrameMs << ' ' << r->report.metrics.psnr << " \""
                << plain(r->knobValue) << "\"\n";
        }
        gp << (index ? ", " : "") << "'" << data.string()
           << "' using 1:2 with linespoints pointtype 7 title \"" << plain(label)
           << "\", '' using 1:2:3 with labels offset 0.6,0.6 left notitle";
        ++index;
    }
    gp << '\n';
}

} // namespace

std::vector<std::string> drawPlots(const std::vector<BenchRun>& runs, const BenchSettings& settings,
                                   std::string& warning)
{
    const fs::path out = fs::absolute(settings.outDir);
    const fs::path plots = out / "plots";
    std::error_code ec;
    fs::create_directories(plots, ec);

    std::vector<std::string> names;
    bool anyPlain = false;
    std::set<std::string> knobs;
    for (const BenchRun& r : runs)
    {
        anyPlain |= wasCompared(r) && r.knob.empty();
        if (!r.knob.empty() && wasCompared(r))
        {
            knobs.insert(r.knob);
        }
    }
    if (anyPlain)
    {
        writeScatter(plots, runs, "error_vs_time", 2, "PSNR against POV-Ray (dB)");
        writeScatter(plots, runs, "flip_vs_time", 3, "mean LDR-FLIP against POV-Ray");
        names = {"error_vs_time", "flip_vs_time"};
    }
    for (const std::string& knob : knobs)
    {
        writeKnob(plots, runs, knob);
        names.push_back("knob-" + knob);
    }

    std::vector<std::string> pngs;
    for (const std::string& name : names)
    {
        const compare::ProcessResult r = compare::runProcess(
            {"gnuplot", (plots / (name + ".gp")).string()}, (plots / "gnuplot.log").string(), 60);
        if (!r.started)
        {
            warning = "gnuplot not found (Debian package gnuplot-nox): no plots";
            return {};
        }
        if (r.exitCode != 0 || !fs::exists(out / (name + ".png"), ec))
        {
            warning = "gnuplot failed on " + name + ".gp (see plots/gnuplot.log)";
            continue;
        }
        pngs.push_back(name + ".png");
    }
    return pngs;
}

} // namespace osgPov::bench
