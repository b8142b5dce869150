// SPDX-License-Identifier: MIT
#pragma once

// What the camera ray tests share: povray renders a sky_sphere whose colour is the ray's
// direction (rgb = (d + 1) / 2, 16 bits a channel, no gamma) through a camera, and the test
// reads the image back to compare each pixel with the rays osgPov computes.

#include "scene/PngFile.h"

#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

namespace osgPov::sdltest
{

/// The scene's start: the sky whose colour is the direction.
inline const char* const directionSky =
    "#version 3.7;\n"
    "global_settings { assumed_gamma 1.0 }\n"
    "sky_sphere { pigment { average pigment_map {\n"
    "  [1 function { x * 0.5 + 0.5 } color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]\n"
    "  [1 function { y * 0.5 + 0.5 } color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]\n"
    "  [1 function { z * 0.5 + 0.5 } color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }] } } }\n";

/// `sdl` rendered by povray at width × height in build/tests/FOLDER/NAME; nothing (and a test
/// failure) when povray fails or the image is not that size.
inline std::optional<scene::ImagePixels> renderDirectionProbe(const std::string& folder,
                                                              const std::string& name,
                                                              const std::string& sdl, int width,
                                                              int height)
{
    const std::filesystem::path dir =
        std::filesystem::path(OSGPOV_BINARY_DIR) / "tests" / folder / name;
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "probe.pov") << sdl;
    const std::string command = "cd '" + dir.string() +
                                "' && povray -D -GA +Iprobe.pov +Oprobe.png +FN16 File_Gamma=1.0 "
                                "+W" +
                                std::to_string(width) + " +H" + std::to_string(height) +
                                " > povray.log 2>&1";
    if (std::system(command.c_str()) != 0)
    {
        ADD_FAILURE() << "povray failed: see " << dir / "povray.log";
        return std::nullopt;
    }
    scene::ImagePixels pov;
    std::string error;
    if (!scene::readPngPixels((dir / "probe.png").string(), scene::PixelExpansion::Rgba, pov,
                              error))
    {
        ADD_FAILURE() << error;
        return std::nullopt;
    }
    if (pov.width != width || pov.height != height)
    {
        ADD_FAILURE() << "povray's image is " << pov.width << " × " << pov.height;
        return std::nullopt;
    }
    return pov;
}

/// Pixel (column, row) of the probe as a colour in 0 .. 1.
inline glm::dvec3 probeColour(const scene::ImagePixels& pov, int column, int row)
{
    const double scale = pov.sixteen ? 65535.0 : 255.0;
    return {pov.sample(column, row, 0) / scale, pov.sample(column, row, 1) / scale,
            pov.sample(column, row, 2) / scale};
}

} // namespace osgPov::sdltest
