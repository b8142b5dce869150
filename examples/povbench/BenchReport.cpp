// SPDX-License-Identifier: MIT
#include "BenchReport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace osgPov::bench
{

namespace
{

double speedupCold(const BenchRun& r)
{
    return r.report.osgProcessMs > 0 ? r.report.povrayMs / r.report.osgProcessMs : 0.0;
}

double speedupFrame(const BenchRun& r)
{
    return r.report.osgFrameMs > 0 ? r.report.povrayMs / r.report.osgFrameMs : 0.0;
}

/// "3 sky_sphere, 1 fog": what the builder did not draw, as the reason for an error.
std::string notRenderedText(const BenchRun& r)
{
    std::string text;
    for (const auto& [feature, n] : r.notRendered)
    {
        text += (text.empty() ? "" : ", ") + (n > 1 ? std::to_string(n) + " " : "") + feature;
    }
    return text;
}

/// A count from povview's --stats, 0 when it has none.
long statsCount(const BenchRun& r, const char* key)
{
    const nlohmann::json& stats = r.report.osgStats;
    return stats.is_object() && stats.contains(key) && stats[key].is_number()
               ? stats[key].get<long>()
               : 0;
}

std::string runName(const BenchRun& r)
{
    return r.knob.empty() ? r.label : r.label + " (" + r.knob + " " + r.knobValue + ")";
}

std::string imagePath(const BenchRun& r, const char* file)
{
    return "scenes/" + r.id + "/" + file;
}

std::string escapeHtml(const std::string& text)
{
    std::string out;
    for (char c : text)
    {
        switch (c)
        {
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '&':
            out += "&amp;";
            break;
        case '"':
            out += "&quot;";
            break;
        default:
            out += c;
        }
    }
    return out;
}

/// Markdown table cells must not hold '|' or line breaks.
std::string cell(std::string text)
{
    for (char& c : text)
    {
        if (c == '|' || c == '\n')
        {
            c = c == '|' ? '/' : ' ';
        }
    }
    return text;
}

/// Runs per status, best status first.
std::vector<std::pair<std::string, int>> statusCounts(const std::vector<BenchRun>& runs)
{
    std::vector<std::pair<std::string, int>> counts;
    for (RunStatus s : {RunStatus::Rendered, RunStatus::RenderedWithWarnings, RunStatus::Diagnosed,
                        RunStatus::PovrayFailed, RunStatus::TimedOut, RunStatus::Failed})
    {
        const auto n = std::count_if(runs.begin(), runs.end(),
                                     [s](const BenchRun& r) { return r.status == s; });
        counts.emplace_back(statusName(s), static_cast<int>(n));
    }
    return counts;
}

template <typename F> Distribution distributionOver(const std::vector<BenchRun>& runs, F value)
{
    std::vector<double> values;
    for (const BenchRun& r : runs)
    {
        if (wasCompared(r))
        {
            values.push_back(value(r));
        }
    }
    return distributionOf(std::move(values));
}

nlohmann::json distributionJson(const Distribution& d)
{
    return {{"count", d.count},   {"min", d.min}, {"p10", d.p10},
            {"median", d.median}, {"p90", d.p90}, {"max", d.max}};
}

/// PSNR bins of the summary: the share of scenes at each level of likeness.
const std::vector<std::pair<double, double>>& psnrBins()
{
    static const std::vector<std::pair<double, double>> bins = {
        {0, 15}, {15, 20}, {20, 25}, {25, 30}, {30, 35}, {35, 40}, {40, 1000}};
    return bins;
}

std::vector<int> psnrHistogram(const std::vector<BenchRun>& runs)
{
    std::vector<int> counts(psnrBins().size(), 0);
    for (const BenchRun& r : runs)
    {
        for (std::size_t i = 0; wasCompared(r) && i < psnrBins().size(); ++i)
        {
            if (r.report.metrics.psnr >= psnrBins()[i].first &&
                r.report.metrics.psnr < psnrBins()[i].second)
            {
                ++counts[i];
            }
        }
    }
    return counts;
}

std::string binName(std::size_t i)
{
    const auto [lo, hi] = psnrBins()[i];
    return hi >= 1000 ? "≥ " + fixed(lo, 0) + " dB" : fixed(lo, 0) + "–" + fixed(hi, 0) + " dB";
}

constexpr std::size_t largestErrorCount = 15;

} // namespace

Distribution distributionOf(std::vector<double> values)
{
    Distribution d;
    d.count = values.size();
    if (values.empty())
    {
        return d;
    }
    std::sort(values.begin(), values.end());
    auto rank = [&](double q)
    {
        const std::size_t i =
            static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
        return values[std::clamp<std::size_t>(i, 1, values.size()) - 1];
    };
    d.min = values.front();
    d.p10 = rank(0.1);
    d.median = rank(0.5);
    d.p90 = rank(0.9);
    d.max = values.back();
    return d;
}

std::vector<const BenchRun*> byError(const std::vector<BenchRun>& runs)
{
    std::vector<const BenchRun*> sorted;
    for (const BenchRun& r : runs)
    {
        if (wasCompared(r))
        {
            sorted.push_back(&r);
        }
    }
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const BenchRun* a, const BenchRun* b)
                     { return a->report.metrics.psnr < b->report.metrics.psnr; });
    return sorted;
}

nlohmann::json reportJson(const std::vector<BenchRun>& runs, const ReportContext& context)
{
    nlohmann::json list = nlohmann::json::array();
    for (const BenchRun& r : runs)
    {
        nlohmann::json j = {{"id", r.id},           {"label", r.label},
                            {"scene", r.scene},     {"status", statusName(r.status)},
                            {"message", r.message}, {"not_rendered", r.notRendered}};
        if (!r.knob.empty())
        {
            j["knob"] = r.knob;
            j["knob_value"] = r.knobValue;
        }
        if (wasCompared(r))
        {
            const compare::ImageMetrics& m = r.report.metrics;
            j.update({{"psnr_db", m.psnr},
                      {"flip_mean", r.report.flipMean},
                      {"flip_max", r.report.flipMax},
                      {"mean_abs_error", m.meanAbsError},
                      {"share_over_8", m.shareOver8},
                      {"povray_ms", r.report.povrayMs},
                      {"osgpov_process_ms", r.report.osgProcessMs},
                      {"osgpov_first_frame_ms", r.report.osgFirstFrameMs},
                      {"osgpov_frame_ms", r.report.osgFrameMs},
                      {"speedup_cold", speedupCold(r)},
                      {"speedup_frame", speedupFrame(r)},
                      {"triangles", statsCount(r, "triangles")},
                      {"programs", statsCount(r, "programs")},
                      {"images",
                       {{"povray", imagePath(r, "pov.png")},
                        {"osgpov", imagePath(r, "osg.png")},
                        {"difference", imagePath(r, "diff.png")},
                        {"flip", imagePath(r, "flip.png")}}}});
        }
        list.push_back(std::move(j));
    }
    nlohmann::json histogram = nlohmann::json::array();
    const std::vector<int> counts = psnrHistogram(runs);
    for (std::size_t i = 0; i < counts.size(); ++i)
    {
        histogram.push_back({{"bin", binName(i)}, {"count", counts[i]}});
    }
    nlohmann::json largest = nlohmann::json::array();
    const std::vector<const BenchRun*> sorted = byError(runs);
    for (std::size_t i = 0; i < sorted.size() && i < largestErrorCount; ++i)
    {
        largest.push_back(sorted[i]->id);
    }
    nlohmann::json byStatus = nlohmann::json::object();
    for (const auto& [status, n] : statusCounts(runs))
    {
        byStatus[status] = n;
    }
    const BenchSettings& s = context.settings;
    return {
        {"manifest", context.manifest},
        {"width", s.width},
        {"height", s.height},
        {"frames", s.frames},
        {"timeout_s", s.timeoutSeconds},
        {"error_units", "PSNR in dB over 8-bit RGB; FLIP 0 (alike) to 1; MAE in 8-bit levels"},
        {"summary",
         {{"runs", runs.size()},
          {"by_status", byStatus},
          {"psnr_db", distributionJson(distributionOver(runs, [](const BenchRun& r)
                                                        { return r.report.metrics.psnr; }))},
          {"flip_mean", distributionJson(distributionOver(runs, [](const BenchRun& r)
                                                          { return r.report.flipMean; }))},
          {"speedup_cold", distributionJson(distributionOver(runs, speedupCold))},
          {"speedup_frame", distributionJson(distributionOver(runs, speedupFrame))},
          {"psnr_histogram", histogram},
          {"largest_errors", largest}}},
        {"plots", context.plots},
        {"runs", list},
    };
}

std::string reportMarkdown(const std::vector<BenchRun>& runs, const ReportContext& context)
{
    std::ostringstream md;
    const BenchSettings& s = context.settings;
    md << "# povbench: error against run time\n\n"
       << "Manifest `" << context.manifest << "`, " << runs.size() << " runs at " << s.width << "×"
       << s.height << ", osgPov's frame the median of " << s.frames
       << " frames. POV-Ray time is its whole process (no anti-aliasing); cold is osgPov's whole "
          "process; the speed-ups are POV-Ray over each. Times come from one run on a shared "
          "machine: compare rows with each other, not with another run.\n\n";

    md << "## Summary\n\n| status | runs |\n|---|---|\n";
    for (const auto& [status, n] : statusCounts(runs))
    {
        md << "| " << status << " | " << n << " |\n";
    }
    auto line = [&](const char* name, const Distribution& d, int digits, const char* unit)
    {
        md << "| " << name << " | " << fixed(d.min, digits) << " | " << fixed(d.p10, digits)
           << " | " << fixed(d.median, digits) << " | " << fixed(d.p90, digits) << " | "
           << fixed(d.max, digits) << unit << " |\n";
    };
    md << "\n| over the compared runs | min | 10 % | median | 90 % | max "
          "|\n|---|---|---|---|---|---|\n";
    line("PSNR (dB)",
         distributionOver(runs, [](const BenchRun& r) { return r.report.metrics.psnr; }), 2, "");
    line("mean LDR-FLIP",
         distributionOver(runs, [](const BenchRun& r) { return r.report.flipMean; }), 4, "");
    line("speed-up, cold start", distributionOver(runs, speedupCold), 1, "×");
    line("speed-up, per frame", distributionOver(runs, speedupFrame), 0, "×");

    md << "\n| PSNR | runs |\n|---|---|\n";
    const std::vector<int> counts = psnrHistogram(runs);
    for (std::size_t i = 0; i < counts.size(); ++i)
    {
        md << "| " << binName(i) << " | " << counts[i] << " |\n";
    }
    for (const std::string& plot : context.plots)
    {
        md << "\n![" << plot << "](" << plot << ")\n";
    }

    md << "\n## Largest errors, and why\n\n"
          "The features listed are those osgPov reported as not rendered yet.\n\n"
          "| run | PSNR dB | FLIP | >8/255 | not rendered |\n|---|---|---|---|---|\n";
    const std::vector<const BenchRun*> sorted = byError(runs);
    for (std::size_t i = 0; i < sorted.size() && i < largestErrorCount; ++i)
    {
        const BenchRun& r = *sorted[i];
        const std::string why = notRenderedText(r);
        md << "| " << cell(runName(r)) << " | " << fixed(r.report.metrics.psnr, 2) << " | "
           << fixed(r.report.flipMean, 4) << " | " << fixed(100.0 * r.report.metrics.shareOver8, 2)
           << " % | " << (why.empty() ? "—" : cell(why)) << " |\n";
    }

    bool anyStopped = false;
    for (const BenchRun& r : runs)
    {
        if (wasCompared(r))
        {
            continue;
        }
        if (!anyStopped)
        {
            md << "\n## Not compared\n\n| run | status | message |\n|---|---|---|\n";
            anyStopped = true;
        }
        md << "| " << cell(runName(r)) << " | " << statusName(r.status) << " | "
           << cell(r.message.substr(0, 300)) << " |\n";
    }

    md << "\n## Every run\n\n"
          "| run | status | PSNR dB | FLIP | MAE | >8/255 | POV-Ray ms | osgPov cold ms | "
          "frame ms | speed-up cold | speed-up frame | triangles |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const BenchRun& r : runs)
    {
        md << "| " << cell(runName(r)) << " | " << statusName(r.status);
        if (wasCompared(r))
        {
            const compare::ImageMetrics& m = r.report.metrics;
            md << " | " << fixed(m.psnr, 2) << " | " << fixed(r.report.flipMean, 4) << " | "
               << fixed(m.meanAbsError, 2) << " | " << fixed(100.0 * m.shareOver8, 2) << " % | "
               << fixed(r.report.povrayMs, 0) << " | " << fixed(r.report.osgProcessMs, 0) << " | "
               << fixed(r.report.osgFrameMs, 2) << " | " << fixed(speedupCold(r), 1) << "× | "
               << fixed(speedupFrame(r), 0) << "× | " << statsCount(r, "triangles") << " |\n";
        }
        else
        {
            md << " | | | | | | | | | | |\n";
        }
    }
    return md.str();
}

std::string reportHtml(const std::vector<BenchRun>& runs, const ReportContext& context)
{
    std::ostringstream html;
    const BenchSettings& s = context.settings;
    html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
         << "<title>povbench: " << escapeHtml(context.manifest) << "</title>\n"
         << "<style>body{font-family:sans-serif;margin:1em;background:#fafafa}"
            "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:4px;"
            "vertical-align:top}img{image-rendering:pixelated;width:"
         << std::min(s.width, 320)
         << "px}.bad{color:#a00}.fig{font-size:90%;white-space:nowrap}</style></head><body>\n"
         << "<h1>povbench: error against run time</h1>\n<p>Manifest <code>"
         << escapeHtml(context.manifest) << "</code>, " << runs.size() << " runs at " << s.width
         << "×" << s.height
         << ". The difference image is |POV-Ray − osgPov| × 8; FLIP is LDR-FLIP's error map "
            "(dark: alike, bright: different). Summary and tables: <a href=\"report.md\">"
            "report.md</a>, <a href=\"report.json\">report.json</a>.</p>\n";
    for (const std::string& plot : context.plots)
    {
        html << "<img style=\"width:640px\" src=\"" << escapeHtml(plot) << "\" alt=\""
             << escapeHtml(plot) << "\">\n";
    }
    html << "<table>\n<tr><th>scene</th><th>POV-Ray</th><th>osgPov</th><th>difference</th>"
            "<th>FLIP</th></tr>\n";
    for (const BenchRun& r : runs)
    {
        html << "<tr><td class=\"fig\"><b>" << escapeHtml(runName(r)) << "</b><br>"
             << statusName(r.status) << "<br>";
        if (wasCompared(r))
        {
            const compare::ImageMetrics& m = r.report.metrics;
            html << "PSNR " << fixed(m.psnr, 2) << " dB<br>FLIP " << fixed(r.report.flipMean, 4)
                 << "<br>&gt;8/255 " << fixed(100.0 * m.shareOver8, 2) << " %<br>POV-Ray "
                 << fixed(r.report.povrayMs, 0) << " ms<br>osgPov cold "
                 << fixed(r.report.osgProcessMs, 0) << " ms<br>frame "
                 << fixed(r.report.osgFrameMs, 2) << " ms<br>speed-up " << fixed(speedupFrame(r), 0)
                 << "× per frame";
            const std::string why = notRenderedText(r);
            if (!why.empty())
            {
                html << "<br><span class=\"bad\">not rendered: " << escapeHtml(why) << "</span>";
            }
            html << "</td>";
            for (const char* file : {"pov.png", "osg.png", "diff.png", "flip.png"})
            {
                html << "<td><img loading=\"lazy\" src=\"" << escapeHtml(imagePath(r, file))
                     << "\" alt=\"" << file << "\"></td>";
            }
        }
        else
        {
            html << "<span class=\"bad\">" << escapeHtml(r.message.substr(0, 300))
                 << "</span></td><td colspan=\"4\"></td>";
        }
        html << "</tr>\n";
    }
    html << "</table>\n</body></html>\n";
    return html.str();
}

bool writeReport(const std::vector<BenchRun>& runs, const ReportContext& context,
                 std::string& error)
{
    const std::string dir = context.settings.outDir;
    const std::vector<std::pair<std::string, std::string>> files = {
        {dir + "/report.json", reportJson(runs, context).dump(2) + "\n"},
        {dir + "/report.md", reportMarkdown(runs, context)},
        {dir + "/index.html", reportHtml(runs, context)},
    };
    for (const auto& [path, text] : files)
    {
        std::ofstream out(path);
        out << text;
        if (!out)
        {
            error = "cannot write " + path;
            return false;
        }
    }
    return true;
}

} // namespace osgPov::bench
