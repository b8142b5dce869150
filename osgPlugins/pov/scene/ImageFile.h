// SPDX-License-Identifier: MIT
#pragma once

// An image file's pixels by its kind, as the SDL names it (png, gif, tga, ppm, pgm): the
// readers of each format behind one call.

#include "ImagePixels.h"

#include <string>

namespace osgPov::scene
{

/// The whole file in `bytes`; false with `error` set when it cannot be opened (the readers of
/// the formats without a library share it).
bool readFileBytes(const std::string& path, std::string& bytes, std::string& error);

/// Whether files of `kind` are read (png, gif, tga, ppm, pgm).
bool readsImageKind(const std::string& kind);

/// False with `error` set when the file cannot be read as an image of `kind`.
bool readImagePixels(const std::string& path, const std::string& kind, PixelExpansion expansion,
                     ImagePixels& pixels, std::string& error);

} // namespace osgPov::scene
