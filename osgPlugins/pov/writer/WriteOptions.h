// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace osgDB
{
class Options;
}

namespace osgPov::writer
{

/// The writer's plugin options (`-O "…"`), each listed by `osgconv --formats`.
struct WriteOptions
{
    /// `camera=` (or `Camera=`) `ex,ey,ez,cx,cy,cz,ux,uy,uz[,fovy]`: a look-at camera in the
    /// graph's own coordinates, fovy the vertical field of view in degrees (30, as osgviewer's).
    std::optional<std::vector<double>> camera;
    int imageWidth = 320; ///< `image_width=N`: with image_height, the aspect of a stock camera
    int imageHeight = 240;
    bool split = false;      ///< `split`: objects in NAME_geometry.inc, the view in NAME.pov
    bool viewOnly = false;   ///< `view_only`: with split, keep an existing geometry include
    bool copyImages = false; ///< `copy_images`: image maps' files copied beside the scene
    std::vector<std::string> errors;
};

WriteOptions parseWriteOptions(const osgDB::Options* options);

} // namespace osgPov::writer
