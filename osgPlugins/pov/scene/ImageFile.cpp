// SPDX-License-Identifier: MIT
#include "ImageFile.h"
#include "GifFile.h"
#include "NetpbmFile.h"
#include "PngFile.h"
#include "TgaFile.h"

#include <fstream>
#include <iterator>

namespace osgPov::scene
{

bool readFileBytes(const std::string& path, std::string& bytes, std::string& error)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
    {
        error = "cannot open '" + path + "'";
        return false;
    }
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return true;
}

bool readsImageKind(const std::string& kind)
{
    return kind == "png" || kind == "gif" || kind == "tga" || kind == "ppm" || kind == "pgm";
}

bool readImagePixels(const std::string& path, const std::string& kind, PixelExpansion expansion,
                     ImagePixels& pixels, std::string& error)
{
    if (kind == "png")
    {
        return readPngPixels(path, expansion, pixels, error);
    }
    if (kind == "gif")
    {
        return readGifPixels(path, expansion, pixels, error);
    }
    if (kind == "tga")
    {
        return readTgaPixels(path, expansion, pixels, error);
    }
    if (kind == "ppm" || kind == "pgm")
    {
        return readNetpbmPixels(path, expansion, pixels, error);
    }
    error = kind + " images are not read (PNG, GIF, TGA, PPM and PGM are)";
    return false;
}

} // namespace osgPov::scene
