// SPDX-License-Identifier: MIT
#pragma once

// An image file's pixels as stored (PNG, GIF, Targa, Netpbm): what the height fields and image
// maps read, each by its own rules.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace osgPov::scene
{

struct ImagePixels
{
    int width = 0;
    int height = 0;
    int channels = 0;
    bool sixteen = false; ///< 16 bits a channel, else 8
    bool palette = false; ///< the file's colours are palette indices (however expanded)
    int paletteSize = 0;  ///< the palette's entries (0 without one)
    bool hasAlpha = false;
    /// The decoding exponent its gAMA chunk gives (1 / stored gamma); 0 without one or with an
    /// sRGB chunk (sRGB).
    double fileGamma = 0.0;
    /// The file says its encoding (a PNG's gAMA or sRGB chunk).
    bool encodingGiven = false;
    std::size_t rowBytes = 0;
    std::vector<std::uint8_t> data;

    /// Sized for `w` × `h` pixels of `channelCount` channels, all 0.
    void allocate(int w, int h, int channelCount, bool sixteenBits)
    {
        width = w;
        height = h;
        channels = channelCount;
        sixteen = sixteenBits;
        rowBytes = static_cast<std::size_t>(w) * static_cast<std::size_t>(channelCount) *
                   (sixteenBits ? 2 : 1);
        data.assign(rowBytes * static_cast<std::size_t>(h), 0);
    }
    /// Stores channel k of pixel (x, y): 0 .. 255, or 65535 with 16 bits.
    void set(int x, int y, int k, unsigned v)
    {
        std::uint8_t* p = data.data() + static_cast<std::size_t>(y) * rowBytes +
                          static_cast<std::size_t>(x * channels + k) * (sixteen ? 2 : 1);
        if (sixteen)
        {
            p[0] = static_cast<std::uint8_t>(v >> 8);
            p[1] = static_cast<std::uint8_t>(v & 0xFF);
        }
        else
        {
            p[0] = static_cast<std::uint8_t>(v);
        }
    }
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
enum class PixelExpansion
{
    Indices,
    Rgba,
};

} // namespace osgPov::scene
