// SPDX-License-Identifier: MIT
#pragma once

// Truevision Targa files (types 1, 2, 3 and their run-length forms 9, 10, 11): palette
// indices, grey or colour of 15, 16, 24 or 32 bits, or RGBA.

#include "ImagePixels.h"

#include <string>

namespace osgPov::scene
{

/// False with `error` set when the file cannot be read, is no Targa image of those types, is
/// cut short, or is larger than 16384 along a side.
bool readTgaPixels(const std::string& path, PixelExpansion expansion, ImagePixels& pixels,
                   std::string& error);

} // namespace osgPov::scene
