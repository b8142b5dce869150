// SPDX-License-Identifier: MIT
// povcompare: renders a scene with POV-Ray and with osgPov, side by side: the error between the
// images and both run times. Exit codes: 0 compared, 1 a renderer failed, 2 usage error.

#include "Comparison.h"
#include "scene/NumberText.h"

#include <iostream>

namespace
{

const char* usage()
{
    return "usage: povcompare SCENE.pov [-W WIDTH] [-H HEIGHT] [--out DIR] [-D NAME=VALUE]...\n"
           "                  [-L DIR]... [--frames N] [--backend osmesa|egl]\n"
           "                  [--shadows on|off|dynamic] [--shadow-map-size N]\n"
           "                  [--shadow-area-samples N] [--shadow-area-method grid|filtered]\n"
           "                  [--projection-texels N] [--sphere-impostors on|off]\n";
}

bool parseArgs(int argc, char** argv, osgPov::compare::ComparisonRequest& r, std::string& error)
{
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        const bool hasValue = i + 1 < argc;
        double number = 0.0;
        if ((a == "-W" || a == "-H" || a == "--frames") && hasValue)
        {
            const std::string v = argv[++i];
            if (!osgPov::scene::parseNumber(v, number) || number < (a == "--frames" ? 0 : 1) ||
                number > 65536)
            {
                error = a + " expects a whole number, not '" + v + "'";
                return false;
            }
            (a == "-W" ? r.width : a == "-H" ? r.height : r.frames) = static_cast<int>(number);
        }
        else if (a == "--out" && hasValue)
        {
            r.outDir = argv[++i];
        }
        else if (a == "-L" && hasValue)
        {
            r.libraryPaths.push_back(argv[++i]);
        }
        else if ((a == "--shadows" || a == "--shadow-map-size" || a == "--shadow-area-samples" ||
                  a == "--shadow-area-method" || a == "--projection-texels" ||
                  a == "--sphere-impostors") &&
                 hasValue)
        {
            r.povviewArgs.insert(r.povviewArgs.end(), {a, argv[++i]});
        }
        else if (a == "--backend" && hasValue)
        {
            r.backend = argv[++i];
        }
        else if (a == "-D" && hasValue)
        {
            const std::string v = argv[++i];
            const std::size_t eq = v.find('=');
            if (eq == std::string::npos || eq == 0 ||
                !osgPov::scene::parseNumber(v.substr(eq + 1), number))
            {
                error = "-D expects NAME=NUMBER, not '" + v + "'";
                return false;
            }
            r.declares.emplace_back(v.substr(0, eq), number);
        }
        else if (!a.empty() && a[0] != '-' && r.scene.empty())
        {
            r.scene = a;
        }
        else
        {
            error = "unknown or incomplete option '" + a + "'";
            return false;
        }
    }
    if (r.scene.empty())
    {
        error = "no scene given";
        return false;
    }
    return true;
}

} // namespace

int main(int argc, char** argv)
{
    osgPov::compare::ComparisonRequest request;
    std::string error;
    if (!parseArgs(argc, argv, request, error))
    {
        std::cerr << "povcompare: " << error << '\n' << usage();
        return 2;
    }
    const osgPov::compare::ComparisonReport report = osgPov::compare::runComparison(request);
    if (!report.ok)
    {
        std::cerr << "povcompare: " << report.error << '\n';
        return 1;
    }
    std::cout << osgPov::compare::summaryLine(request, report) << '\n'
              << "images and report.json in " << request.outDir << '\n';
    return 0;
}
