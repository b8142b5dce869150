// SPDX-License-Identifier: MIT
#include "PovviewOptions.h"

#include "scene/NumberText.h"
#include "sdl/ParseLimits.h"

namespace osgPov::povview
{

namespace
{

bool parseCount(const std::string& text, int minimum, int& value)
{
    double v = 0.0;
    if (!scene::parseNumber(text, v) || v < minimum || v > 65536 || v != static_cast<int>(v))
    {
        return false;
    }
    value = static_cast<int>(v);
    return true;
}

bool parseDeclare(const std::string& text, PovviewOptions& options, std::string& error)
{
    const std::size_t eq = text.find('=');
    double value = 0.0;
    if (eq == std::string::npos || eq == 0 || !scene::parseNumber(text.substr(eq + 1), value))
    {
        error = "declare expects NAME=NUMBER, not '" + text + "'";
        return false;
    }
    options.declares.emplace_back(text.substr(0, eq), value);
    return true;
}

bool startsWith(const std::string& s, const char* prefix)
{
    return s.rfind(prefix, 0) == 0;
}

/// After "-D", NAME=VALUE is our declare; anything else leaves "-D" as POV-Ray's "no display".
bool isDeclareValue(const std::string& next)
{
    return next.find('=') != std::string::npos && !startsWith(next, "Declare=") &&
           !startsWith(next, "+") && !startsWith(next, "-");
}

} // namespace

const char* povviewUsage()
{
    return "usage: povview SCENE.pov [-o OUT.png] [-W WIDTH] [-H HEIGHT] [--frames N]\n"
           "               [--stats STATS.json] [-D NAME=VALUE]... [-L DIR]...\n"
           "               [--backend osmesa|egl] [--parse-only] [--limit NAME=VALUE]...\n"
           "               [--shadows on|off|dynamic] [--shadow-map-size N]\n"
           "               [--shadow-area-samples N] [--shadow-area-method grid|filtered]\n"
           "               [--radiosity-probes N]\n"
           "               [--tessellation-tolerance PX] [--projection-texels N]\n"
           "               [--sphere-impostors on|off]\n"
           "               [--raw] [--float-check]\n"
           "               [--uber]\n"
           "       POV-Ray spelling: +Iscene.pov +Oout.png +W320 +H240 +Ldir Declare=NAME=VALUE\n";
}

bool parsePovviewOptions(const std::vector<std::string>& args, PovviewOptions& options,
                         std::string& error)
{
    for (std::size_t i = 0; i < args.size(); ++i)
    {
        const std::string& a = args[i];
        auto value = [&](std::string& out)
        {
            if (i + 1 >= args.size())
            {
                error = "option " + a + " needs a value";
                return false;
            }
            out = args[++i];
            return true;
        };
        std::string v;
        if (a == "-h" || a == "--help")
        {
            options.help = true;
        }
        else if (a == "--limit")
        {
            if (!value(v))
                return false;
            const std::size_t eq = v.find('=');
            double number = 0.0;
            const bool isNumber =
                eq != std::string::npos && scene::parseNumber(v.substr(eq + 1), number);
            if (isNumber && v.substr(0, eq) == "csg_seconds" && number > 0.0)
            {
                options.csgSeconds = number; // a build limit, not a parse limit
            }
            else if (!isNumber || !sdl::setParseLimit(options.limits, v.substr(0, eq), number))
            {
                error = std::string("--limit expects NAME=NUMBER with NAME one of ") +
                        sdl::parseLimitNames() + ", csg_seconds";
                return false;
            }
        }
        else if (a == "--shadows")
        {
            if (!value(v))
                return false;
            if (v != "on" && v != "off" && v != "dynamic")
            {
                error = "--shadows expects on, off or dynamic";
                return false;
            }
            options.shadows = v != "off";
            options.shadowsEveryFrame = v == "dynamic";
        }
        else if (a == "--shadow-area-method")
        {
            if (!value(v))
                return false;
            if (v != "grid" && v != "filtered")
            {
                error = "--shadow-area-method expects grid or filtered";
                return false;
            }
            options.shadowAreaFiltered = v == "filtered";
        }
        else if (a == "--shadow-map-size" || a == "--shadow-area-samples" ||
                 a == "--radiosity-probes")
        {
            if (!value(v))
                return false;
            const bool mapSize = a == "--shadow-map-size";
            const bool probes = a == "--radiosity-probes";
            const double lo = mapSize ? 64 : 1;
            const double hi = mapSize ? 16384 : (probes ? 8 : 4096);
            double number = 0.0;
            if (!scene::parseNumber(v, number) || number < lo || number > hi)
            {
                error =
                    a + " expects " + std::to_string(int(lo)) + " to " + std::to_string(int(hi));
                return false;
            }
            (mapSize ? options.shadowMapSize
                     : (probes ? options.radiosityProbes : options.shadowAreaSamples)) =
                static_cast<unsigned>(number);
        }
        else if (a == "--tessellation-tolerance")
        {
            if (!value(v))
                return false;
            double number = 0.0;
            if (!scene::parseNumber(v, number) || !(number >= 1e-4 && number <= 100.0))
            {
                error = "--tessellation-tolerance expects 0.0001 to 100 (pixels)";
                return false;
            }
            options.tessellationTolerance = number;
        }
        else if (a == "--projection-texels")
        {
            if (!value(v))
                return false;
            double number = 0.0;
            if (!scene::parseNumber(v, number) || !(number >= 0.25 && number <= 16.0))
            {
                error = "--projection-texels expects 0.25 to 16 (cube texels per pixel)";
                return false;
            }
            options.projectionTexels = number;
        }
        else if (a == "--sphere-impostors")
        {
            if (!value(v))
                return false;
            if (v != "on" && v != "off")
            {
                error = "--sphere-impostors expects on or off";
                return false;
            }
            options.sphereImpostors = v == "on";
        }
        else if (a == "--raw")
        {
            options.raw = true;
        }
        else if (a == "--float-check")
        {
            options.floatCheck = true;
        }
        else if (a == "--uber")
        {
            options.uber = true;
        }
        else if (a == "--parse-only")
        {
            options.parseOnly = true;
        }
        else if (a == "-o" || a == "--output")
        {
            if (!value(options.output))
                return false;
        }
        else if (a == "-W" || a == "-H" || a == "--frames")
        {
            if (!value(v))
                return false;
            int& target = a == "-W" ? options.width : a == "-H" ? options.height : options.frames;
            if (!parseCount(v, a == "--frames" ? 0 : 1, target))
            {
                error = "option " + a + " expects a whole number, not '" + v + "'";
                return false;
            }
        }
        else if (a == "--stats")
        {
            if (!value(options.statsPath))
                return false;
        }
        else if (a == "-L")
        {
            if (!value(v))
                return false;
            options.libraryPaths.push_back(v);
        }
        else if (a == "--backend")
        {
            if (!value(v))
                return false;
            if (!headless::parseBackend(v, options.backend))
            {
                error = "unknown backend '" + v + "' (osmesa or egl)";
                return false;
            }
        }
        else if (a == "-D" && i + 1 < args.size() && isDeclareValue(args[i + 1]))
        {
            if (!parseDeclare(args[++i], options, error))
                return false;
        }
        else if (a == "-D" || a == "+D" || a == "-V" || a == "+V" || a == "-A" || a == "-GA" ||
                 startsWith(a, "+FN") || a == "-P")
        {
            // POV-Ray switches that mean nothing here: no display, no verbosity, no AA, PNG.
        }
        else if (startsWith(a, "Declare="))
        {
            if (!parseDeclare(a.substr(8), options, error))
                return false;
        }
        else if (a.size() > 2 && a[0] == '+' && (a[1] == 'W' || a[1] == 'H'))
        {
            int& target = a[1] == 'W' ? options.width : options.height;
            if (!parseCount(a.substr(2), 1, target))
            {
                error = "option " + a + " expects a whole number";
                return false;
            }
        }
        else if (a.size() > 2 && a[0] == '+' && a[1] == 'O')
        {
            options.output = a.substr(2);
        }
        else if (a.size() > 2 && a[0] == '+' && a[1] == 'L')
        {
            options.libraryPaths.push_back(a.substr(2));
        }
        else if (a.size() > 2 && a[0] == '+' && a[1] == 'I')
        {
            options.scene = a.substr(2);
        }
        else if (!a.empty() && a[0] != '-' && a[0] != '+' && options.scene.empty())
        {
            options.scene = a;
        }
        else
        {
            error = "unknown option '" + a + "'";
            return false;
        }
    }
    if (!options.help && options.scene.empty())
    {
        error = "no scene given";
        return false;
    }
    return true;
}

} // namespace osgPov::povview
