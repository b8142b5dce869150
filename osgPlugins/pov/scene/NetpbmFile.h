// SPDX-License-Identifier: MIT
#pragma once

// Netpbm's PGM and PPM files (P2, P3, P5, P6; up to 16 bits a channel): grey or RGB, or RGBA
// with opaque alpha. Their values are linear, as POV-Ray 3.7 reads them.

#include "ImagePixels.h"

#include <string>

namespace osgPov::scene
{

/// False with `error` set when the file cannot be read, is no PGM or PPM, is cut short, or is
/// larger than 16384 along a side.
bool readNetpbmPixels(const std::string& path, PixelExpansion expansion, ImagePixels& pixels,
                      std::string& error);

} // namespace osgPov::scene
