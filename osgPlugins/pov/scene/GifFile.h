// SPDX-License-Identifier: MIT
#pragma once

// A GIF file's first image through giflib: palette indices, or RGBA with the transparent index
// clear. Fractint's POT files (16-bit heights) are GIFs too.

#include "ImagePixels.h"

#include <string>

namespace osgPov::scene
{

/// Where an interlaced GIF stores image row `y` of `height`: every 8th row from 0 first, then
/// every 8th from 4, every 4th from 2, every 2nd from 1.
int interlacedRow(int y, int height);

/// False with `error` set when the file cannot be read, is no GIF, has no image, or is larger
/// than 16384 along a side. An interlaced GIF's rows come in the order stored, as POV-Ray 3.7
/// reads them (checked with povray: it does not put them back in place).
bool readGifPixels(const std::string& path, PixelExpansion expansion, ImagePixels& pixels,
                   std::string& error);

} // namespace osgPov::scene
