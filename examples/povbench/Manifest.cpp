// SPDX-License-Identifier: MIT
#include "Manifest.h"

#include "scene/NumberText.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace osgPov::bench
{

namespace
{

namespace fs = std::filesystem;

/// The osgPov options a manifest may give (they go to povview only), and the values each takes.
bool isOsgPovOption(const std::string& name)
{
    static const std::set<std::string> names = {"--shadows",
                                                "--shadow-map-size",
                                                "--shadow-area-samples",
                                                "--shadow-area-method",
                                                "--tessellation-tolerance",
                                                "--projection-texels",
                                                "--sphere-impostors"};
    return names.count(name) != 0;
}

std::vector<std::string> splitWords(const std::string& line)
{
    std::istringstream in(line);
    std::vector<std::string> words;
    std::string w;
    while (in >> w)
    {
        words.push_back(w);
    }
    return words;
}

std::vector<std::string> splitCommas(const std::string& text)
{
    std::vector<std::string> parts;
    std::string part;
    std::istringstream in(text);
    while (std::getline(in, part, ','))
    {
        parts.push_back(part);
    }
    return parts;
}

/// Reads the OPTIONs after a path into `entry`; false with `error` set.
bool parseOptions(const std::vector<std::string>& words, const std::string& folder,
                  ManifestEntry& entry, std::string& error)
{
    for (std::size_t i = 1; i < words.size(); ++i)
    {
        const std::string& option = words[i];
        if (i + 1 >= words.size())
        {
            error = "option " + option + " needs a value";
            return false;
        }
        const std::string& value = words[++i];
        if (option == "-D")
        {
            const std::size_t eq = value.find('=');
            double number = 0.0;
            if (eq == std::string::npos || eq == 0 ||
                !scene::parseNumber(value.substr(eq + 1), number))
            {
                error = "-D expects NAME=NUMBER, not '" + value + "'";
                return false;
            }
            entry.declares.emplace_back(value.substr(0, eq), number);
        }
        else if (option == "-L")
        {
            entry.libraryPaths.push_back((fs::path(folder) / value).lexically_normal().string());
        }
        else if (option == "--knob")
        {
            const std::size_t eq = value.find('=');
            const std::string name = "--" + value.substr(0, eq);
            if (eq == std::string::npos || !isOsgPovOption(name) || !entry.knob.empty())
            {
                error = entry.knob.empty()
                            ? "--knob expects NAME=V1,V2,... with NAME an osgPov option such "
                              "as shadow-map-size, not '" +
                                  value + "'"
                            : "one --knob per line";
                return false;
            }
            entry.knob = name;
            entry.knobValues = splitCommas(value.substr(eq + 1));
            const bool empty = std::any_of(entry.knobValues.begin(), entry.knobValues.end(),
                                           [](const std::string& v) { return v.empty(); });
            if (entry.knobValues.empty() || empty)
            {
                error = "--knob " + value + " has an empty value";
                return false;
            }
        }
        else if (isOsgPovOption(option))
        {
            entry.povviewArgs.insert(entry.povviewArgs.end(), {option, value});
        }
        else
        {
            error = "unknown option '" + option + "'";
            return false;
        }
    }
    return true;
}

/// Every .pov file below `dir`, sorted, so that a listed folder always runs in one order.
std::vector<fs::path> scenesBelow(const fs::path& dir)
{
    std::vector<fs::path> scenes;
    std::error_code ec;
    for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    {
        if (it->is_regular_file(ec) && it->path().extension() == ".pov")
        {
            scenes.push_back(it->path());
        }
    }
    std::sort(scenes.begin(), scenes.end());
    return scenes;
}

} // namespace

bool parseManifest(const std::string& text, const std::string& folder, const std::string& name,
                   std::vector<ManifestEntry>& entries, std::string& error)
{
    std::istringstream in(text);
    std::string line;
    for (int lineNumber = 1; std::getline(in, line); ++lineNumber)
    {
        const std::string where = name + ":" + std::to_string(lineNumber);
        const std::size_t hash = line.find('#');
        const std::vector<std::string> words =
            splitWords(hash == std::string::npos ? line : line.substr(0, hash));
        if (words.empty())
        {
            continue;
        }
        ManifestEntry entry;
        entry.where = where;
        if (!parseOptions(words, folder, entry, error))
        {
            error = where + ": " + error;
            return false;
        }
        const fs::path written = words[0];
        const fs::path path = (fs::path(folder) / written).lexically_normal();
        std::error_code ec;
        if (fs::is_directory(path, ec))
        {
            const std::vector<fs::path> scenes = scenesBelow(path);
            if (scenes.empty())
            {
                error = where + ": no .pov file below " + path.string();
                return false;
            }
            for (const fs::path& scene : scenes)
            {
                ManifestEntry e = entry;
                e.scene = fs::absolute(scene).string();
                e.label = scene.lexically_relative(path).string();
                entries.push_back(std::move(e));
            }
        }
        else if (fs::is_regular_file(path, ec))
        {
            entry.scene = fs::absolute(path).string();
            entry.label = written.string();
            entries.push_back(std::move(entry));
        }
        else
        {
            error = where + ": no scene or folder " + path.string();
            return false;
        }
    }
    return true;
}

bool readManifest(const std::string& path, std::vector<ManifestEntry>& entries, std::string& error)
{
    std::ifstream in(path);
    if (!in)
    {
        error = "cannot read manifest " + path;
        return false;
    }
    std::stringstream text;
    text << in.rdbuf();
    return parseManifest(text.str(), fs::path(path).parent_path().string(), path, entries, error);
}

} // namespace osgPov::bench
