// SPDX-License-Identifier: MIT
#include "Table3.h"

#include "BenchReport.h"
#include "Plots.h"
#include "Process.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace osgPov::bench
{

namespace
{

namespace fs = std::filesystem;
constexpr double pi = 3.14159265358979323846;

/// A torus with ripples, so that the mesh has real silhouettes, self-shadowing and a shadow on
/// the floor. u runs around the ring, v around the tube.
struct RippledTorus
{
    double major = 1.2;
    double minor = 0.42;

    void point(double u, double v, double p[3]) const
    {
        const double r = minor * (1.0 + 0.12 * std::sin(9.0 * u) * std::sin(5.0 * v));
        const double ring = major + r * std::cos(v);
        p[0] = ring * std::cos(u);
        p[1] = r * std::sin(v);
        p[2] = ring * std::sin(u);
    }

    /// The outward normal from the cross product of the two tangents (central differences).
    void normal(double u, double v, double n[3]) const
    {
        const double h = 1e-5;
        double a[3], b[3], c[3], d[3];
        point(u + h, v, a);
        point(u - h, v, b);
        point(u, v + h, c);
        point(u, v - h, d);
        const double du[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
        const double dv[3] = {c[0] - d[0], c[1] - d[1], c[2] - d[2]};
        n[0] = dv[1] * du[2] - dv[2] * du[1];
        n[1] = dv[2] * du[0] - dv[0] * du[2];
        n[2] = dv[0] * du[1] - dv[1] * du[0];
        const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (int i = 0; i < 3; ++i)
        {
            n[i] = len > 0 ? n[i] / len : 0.0;
        }
    }
};

int writeMesh(const fs::path& path, int triangles)
{
    // 2·ring·tube triangles with ring = 2·tube: tube = sqrt(triangles / 4).
    const int tube = std::max(3, static_cast<int>(std::lround(std::sqrt(triangles / 4.0))));
    const int ring = 2 * tube;
    const RippledTorus torus;
    std::ofstream out(path);
    out.imbue(std::locale::classic());
    char line[160];
    // One vector per grid point, of the surface's points or its normals.
    auto writeVectors =
        [&](const char* block, void (RippledTorus::*at)(double, double, double*) const)
    {
        out << "\n  " << block << " { " << ring * tube;
        for (int i = 0; i < ring; ++i)
        {
            for (int j = 0; j < tube; ++j)
            {
                double v[3];
                (torus.*at)(2 * pi * i / ring, 2 * pi * j / tube, v);
                std::snprintf(line, sizeof(line), ",\n    <%.6f, %.6f, %.6f>", v[0], v[1], v[2]);
                out << line;
            }
        }
        out << "\n  }";
    };
    out << "// " << 2 * ring * tube << " triangles, written by povbench --table3\n"
        << "#declare Table3_Mesh = mesh2 {";
    writeVectors("vertex_vectors", &RippledTorus::point);
    writeVectors("normal_vectors", &RippledTorus::normal);
    out << "\n  face_indices { " << 2 * ring * tube;
    for (int i = 0; i < ring; ++i)
    {
        for (int j = 0; j < tube; ++j)
        {
            const int a = i * tube + j;
            const int b = ((i + 1) % ring) * tube + j;
            const int c = ((i + 1) % ring) * tube + (j + 1) % tube;
            const int d = i * tube + (j + 1) % tube;
            std::snprintf(line, sizeof(line), ",\n    <%d, %d, %d>, <%d, %d, %d>", a, b, c, a, c,
                          d);
            out << line;
        }
    }
    out << "\n  }\n}\n";
    return 2 * ring * tube;
}

void writeLevel(const fs::path& path, int level)
{
    std::ofstream out(path);
    out << "// The paper's Table 3 scene, level " << level << ", written by povbench --table3\n"
        << "#version 3.7;\n"
        << "global_settings { assumed_gamma 1.0 max_trace_level 5 }\n"
        << "#include \"table3_mesh.inc\"\n"
        << "camera { location <0, 2.6, -4.4> look_at <0, 0.45, 0> angle 52\n"
        << "         right x * image_width / image_height }\n";
    if (level >= 1)
    {
        out << "light_source { <3, 6, -3> color rgb 1 } // omnidirectional, casts shadows\n";
    }
    out << "plane { y, 0\n  pigment { rgb <0.75, 0.75, 0.8> }\n  finish { ambient 0.2 diffuse "
           "0.7"
        << (level >= 2 ? " reflection 0.35" : "") << " }\n}\n"
        << "object { Table3_Mesh\n  pigment { rgb <0.9, 0.55, 0.25> }\n"
        << "  finish { ambient 0.2 diffuse 0.7 phong 0.4 phong_size 30 }\n"
        << "  rotate x * -28 translate y * 0.95\n}\n";
}

struct PaperRow
{
    double povraySeconds;
    double openglMs; ///< 0 where the paper has none (level 2)
};

/// The paper's figures on an i7-920 with a GeForce GTX 260 (its Table 3, first row).
const PaperRow paper[3] = {{4, 2.2}, {14, 4.4}, {21, 0}};

} // namespace

int writeTable3Scenes(const std::string& dir, int triangles)
{
    std::error_code ec;
    fs::create_directories(dir, ec);
    const int written = writeMesh(fs::path(dir) / "table3_mesh.inc", triangles);
    for (int level = 0; level < 3; ++level)
    {
        writeLevel(fs::path(dir) / ("level" + std::to_string(level) + ".pov"), level);
    }
    return written;
}

int runTable3(const BenchSettings& settings, int triangles)
{
    const fs::path out = settings.outDir;
    const fs::path scenes = out / "table3";
    const int meshTriangles = writeTable3Scenes(scenes.string(), triangles);
    const std::string povview = compare::povviewExecutable(settings.povviewExecutable);

    std::cerr << "povbench --table3: " << meshTriangles << " mesh triangles at " << settings.width
              << "x" << settings.height << '\n';
    // The three levels as a manifest (also written, to run them again with other options),
    // so they get the report and gallery of any manifest.
    const std::string manifestText = "level0.pov\nlevel1.pov\nlevel2.pov\n";
    std::ofstream(scenes / "table3.manifest") << manifestText;
    std::vector<ManifestEntry> entries;
    std::string error;
    if (!parseManifest(manifestText, scenes.string(), "table3.manifest", entries, error))
    {
        std::cerr << "povbench: " << error << '\n';
        return 1;
    }
    const std::vector<BenchRun> runs = runBench(entries, settings);
    for (const BenchRun& run : runs)
    {
        if (!run.report.ok)
        {
            std::cerr << "povbench: " << run.label << ": " << run.report.error << '\n';
            return 1;
        }
    }
    nlohmann::json levels = nlohmann::json::array();
    // The raster cost of the same triangles: povview --raw on the level-1 scene (no shadows,
    // one trivial program).
    const fs::path rawDir = out / "raw";
    fs::create_directories(rawDir);
    const compare::ProcessResult raw = compare::runProcess(
        {povview, (scenes / "level1.pov").string(), "--raw", "-o", (rawDir / "raw.png").string(),
         "-W", std::to_string(settings.width), "-H", std::to_string(settings.height), "--frames",
         std::to_string(settings.frames), "--stats", (rawDir / "stats.json").string()},
        (rawDir / "povview.log").string(), settings.timeoutSeconds);
    double rawMs = 0.0;
    try
    {
        std::ifstream stats(rawDir / "stats.json");
        rawMs = nlohmann::json::parse(stats).at("frame_ms").get<double>();
    }
    catch (const std::exception&)
    {
    }
    std::cerr << "raw raster " << (raw.exitCode == 0 && rawMs > 0 ? "measured" : "failed") << '\n';
    if (raw.exitCode != 0 || !(rawMs > 0))
    {
        std::cerr << "povbench: povview --raw failed (see " << (rawDir / "povview.log").string()
                  << ")\n";
        return 1;
    }

    std::ostringstream md;
    md << "# The paper's Table 3 on this machine\n\n"
       << settings.width << "×" << settings.height << ", " << meshTriangles
       << " mesh triangles and a floor, one omnidirectional light; osgPov frame = median of "
       << settings.frames
       << " frames, cold = its whole process. One run: compare rows with "
          "each other.\n\n"
       << "| level | POV-Ray | osgPov frame | osgPov cold | speed-up per frame | speed-up cold | "
          "PSNR dB | FLIP | frame / raw raster | paper (i7-920, GTX 260) |\n"
       << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (int level = 0; level < 3; ++level)
    {
        const compare::ComparisonReport& r = runs[static_cast<std::size_t>(level)].report;
        const PaperRow& p = paper[level];
        const std::string paperText =
            p.openglMs > 0 ? fixed(p.povraySeconds, 0) + " s / " + fixed(p.openglMs, 1) +
                                 " ms = " + fixed(p.povraySeconds * 1000 / p.openglMs, 0) + "×"
                           : fixed(p.povraySeconds, 0) + " s (no OpenGL figure)";
        md << "| " << level << " | " << fixed(r.povrayMs / 1000, 2) << " s | "
           << fixed(r.osgFrameMs, 2) << " ms | " << fixed(r.osgProcessMs, 0) << " ms | "
           << fixed(r.povrayMs / r.osgFrameMs, 0) << "× | " << fixed(r.povrayMs / r.osgProcessMs, 1)
           << "× | " << fixed(r.metrics.psnr, 2) << " | " << fixed(r.flipMean, 4) << " | "
           << fixed(r.osgFrameMs / rawMs, 2) << " | " << paperText << " |\n";
        levels.push_back({{"level", level},
                          {"povray_ms", r.povrayMs},
                          {"osgpov_frame_ms", r.osgFrameMs},
                          {"osgpov_process_ms", r.osgProcessMs},
                          {"osgpov_first_frame_ms", r.osgFirstFrameMs},
                          {"speedup_frame", r.povrayMs / r.osgFrameMs},
                          {"speedup_cold", r.povrayMs / r.osgProcessMs},
                          {"psnr_db", r.metrics.psnr},
                          {"flip_mean", r.flipMean},
                          {"frame_over_raw", r.osgFrameMs / rawMs},
                          {"not_rendered", r.osgStats.value("not_rendered", nlohmann::json{})},
                          {"paper_povray_s", p.povraySeconds},
                          {"paper_opengl_ms", p.openglMs}});
    }
    const double ratio0 = runs[0].report.osgFrameMs / rawMs;
    const double ratio1 = runs[1].report.osgFrameMs / rawMs;
    md << "\nRaw raster cost of the same triangles (`povview --raw`: one trivial program, no "
          "shadows): "
       << fixed(rawMs, 2) << " ms per frame.\n\n"
       << "- level 0 / raw = " << fixed(ratio0, 2)
       << " (goal ≤ 1.1: " << (ratio0 <= 1.1 ? "met" : "not met") << ")\n"
       << "- level 1 / raw = " << fixed(ratio1, 2)
       << " (goal ≤ 2: " << (ratio1 <= 2.0 ? "met" : "not met") << ")\n";
    const nlohmann::json json = {{"width", settings.width},    {"height", settings.height},
                                 {"triangles", meshTriangles}, {"frames", settings.frames},
                                 {"raw_frame_ms", rawMs},      {"levels", levels}};
    std::ofstream(out / "table3.json") << json.dump(2) << '\n';
    std::ofstream(out / "table3.md") << md.str();
    std::cout << md.str();

    ReportContext context{"table3/table3.manifest", settings, {}};
    std::string warning;
    context.plots = drawPlots(runs, settings, warning);
    if (!writeReport(runs, context, error))
    {
        std::cerr << "povbench: " << error << '\n';
        return 1;
    }
    std::cout << "\nreport in " << settings.outDir << "/table3.md, index.html, report.md\n";
    return 0;
}

} // namespace osgPov::bench
