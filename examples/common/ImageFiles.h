// SPDX-License-Identifier: MIT
#pragma once

#include "ImageMetrics.h"

#include <osg/Image>

#include <optional>
#include <string>

namespace osgPov::compare
{

/// Any 8- or 16-bit image OSG reads (grey, RGB, RGBA) as 8-bit RGB in OSG's row order;
/// alpha is dropped (POV-Ray writes RGB, OSG RGBA: only RGB is compared).
std::optional<RgbImage> toRgbImage(const osg::Image& image);
std::optional<RgbImage> readRgbImage(const std::string& path);
bool writeRgbImage(const RgbImage& image, const std::string& path);

} // namespace osgPov::compare
