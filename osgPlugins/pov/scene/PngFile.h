// SPDX-License-Identifier: MIT
#pragma once

// A PNG file's pixels through libpng, for the height fields and the image maps that read them.

#include "ImagePixels.h"

#include <string>

namespace osgPov::scene
{

/// False with `error` set when the file cannot be read, is no PNG, or is larger than 16384 along
/// a side.
bool readPngPixels(const std::string& path, PixelExpansion expansion, ImagePixels& pixels,
                   std::string& error);

} // namespace osgPov::scene
