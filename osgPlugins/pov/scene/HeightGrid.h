// SPDX-License-Identifier: MIT
#pragma once

// A height field's samples as POV-Ray 3.7 keeps them: 16-bit heights on a grid, row z = 0 the
// image's bottom row, read from an image file or sampled from a function.

#include <cstdint>
#include <string>
#include <vector>

namespace osgPov::scene
{

class FunctionCode;

struct HeightGrid
{
    int width = 0; ///< samples along x
    int depth = 0; ///< samples along z
    /// heights[z · width + x], 0 .. 65535 (the height field's y is the value / 65536).
    std::vector<std::uint16_t> heights;
    /// The lowest and highest sample, kept with them (every ray test and box reads them).
    std::uint16_t lowest = 0;
    std::uint16_t highest = 0;

    std::uint16_t at(int x, int z) const
    {
        return heights[static_cast<std::size_t>(z) * static_cast<std::size_t>(width) +
                       static_cast<std::size_t>(x)];
    }
};

/// The heights of an image of `kind` (png, gif, tga, ppm, pgm) as POV-Ray takes them: a palette
/// image's indices × 256, a grey image's value (8 bits: × 257), an 8-bit colour image's red ×
/// 255 + green, a 16-bit colour image's grey (0.297 r + 0.589 g + 0.114 b). False with `error`
/// set when the file cannot be read or is smaller than 2 × 2.
bool readImageHeights(const std::string& path, const std::string& kind, HeightGrid& grid,
                      std::string& error);
/// The heights of a Fractint POT file: a GIF twice as wide as the field, each sample's high
/// byte the palette index in the left half, its low byte the one as far in the right half
/// (checked with povray's trace()).
bool readPotHeights(const std::string& path, HeightGrid& grid, std::string& error);

/// The heights of a JPEG image, by the same rules (a grey image's value × 257, a colour
/// image's red × 255 + green). False with `error` set as readImageHeights. libjpeg's decoding
/// is not POV-Ray's to the last bit: a red one level off moves a height by 255 / 65536
/// (slopemt_dat_36.jpg: trace() within 0.004 of povray's).
bool readJpegHeights(const std::string& path, HeightGrid& grid, std::string& error);

/// `function W, H { F }`: the image pixel (i, j) is F(i / (W − 1), j / (H − 1), 0) (a colour
/// function's grey), stored as POV-Ray stores it: the integer part of F · 65535, wrapped to 16
/// bits (povray: 1.5 gives 32766, −0.2 gives 52429). W and H must be at least 2.
HeightGrid heightsFromFunction(const FunctionCode& function, int width, int height);

} // namespace osgPov::scene
