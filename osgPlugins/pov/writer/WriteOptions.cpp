// SPDX-License-Identifier: MIT
#include "WriteOptions.h"

#include <osgDB/Options>

#include <cstdlib>
#include <sstream>

namespace osgPov::writer
{

namespace
{

std::optional<std::vector<double>> numbersOf(const std::string& text)
{
    std::vector<double> values;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ','))
    {
        char* end = nullptr;
        const double v = std::strtod(item.c_str(), &end);
        if (item.empty() || *end != '\0')
        {
            return std::nullopt;
        }
        values.push_back(v);
    }
    return values;
}

} // namespace

WriteOptions parseWriteOptions(const osgDB::Options* options)
{
    WriteOptions o;
    if (!options)
    {
        return o;
    }
    std::stringstream in(options->getOptionString());
    std::string token;
    while (in >> token)
    {
        const std::size_t eq = token.find('=');
        const std::string key = token.substr(0, eq);
        const std::string value = eq == std::string::npos ? std::string() : token.substr(eq + 1);
        if (key == "camera" || key == "Camera") // the and POV-Ray's INI spelling
        {
            o.camera = numbersOf(value);
            if (!o.camera || (o.camera->size() != 9 && o.camera->size() != 10))
            {
                o.errors.push_back("camera= needs 9 or 10 numbers separated by commas, not '" +
                                   value + "'");
                o.camera.reset();
            }
        }
        else if (key == "image_width" || key == "image_height")
        {
            const int n = std::atoi(value.c_str());
            if (n <= 0)
            {
                o.errors.push_back(key + "= needs a positive whole number, not '" + value + "'");
            }
            else
            {
                (key == "image_width" ? o.imageWidth : o.imageHeight) = n;
            }
        }
        else if (key == "split")
        {
            o.split = true;
        }
        else if (key == "view_only")
        {
            o.split = true;
            o.viewOnly = true;
        }
        else if (key == "copy_images")
        {
            o.copyImages = true;
        }
        // Other keys belong to the reader (the same Options often serve both).
    }
    return o;
}

} // namespace osgPov::writer
