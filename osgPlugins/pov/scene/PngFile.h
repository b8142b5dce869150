// SPDX-License-Identifier: MIT
#pragma once

// A PNG file's pixels through libpng, for the height fields and the image maps that read them.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace osgPov::scene
{

struct PngPixels
{
    int width = 0;
    int height = 0;
    int channels = 0;
    bool sixteen = false; ///< 16 bits a channel, else 8
    bool palette = false; ///< the file's colours are palette indices
    bool hasAlpha = false;
    /// The decoding exponent its gAMA chunk gives (1 / stored gamma); 0 without one or with an
    /// sRGB chunk (sRGB).
    double fileGamma = 0.0;
    std::size_t rowBytes = 0;
    std::vector<std::uint8_t> data;

    /// Channel k of pixel (x, y), row 0 the file's first (top) row, 0 .. 255 or 65535.
    unsigned sample(int x, int y, int k) const
    {
        const std::uint8_t* p = data.data() + static_cast<std::size_t>(y) * rowBytes +
                                static_cast<std::size_t>(x * channels + k) * (sixteen ? 2 : 1);
        return sixteen ? (unsigned(p[0]) << 8) | p[1] : p[0];
    }
};

/// What the reader turns the file into: palette indices and grey as stored (one byte per index,
/// low-depth grey widened to 8 bits), or RGBA (palette, grey and tRNS expanded, opaque alpha
/// added where there is none).
enum class PngExpansion
{
    Indices,
    Rgba,
};

/// False with `error` set when the file cannot be read, is no PNG, or is larger than 16384 along
/// a side.
bool readPngPixels(const std::string& path, PngExpansion expansion, PngPixels& pixels,
                   std::string& error);

} // namespace osgPov::scene
