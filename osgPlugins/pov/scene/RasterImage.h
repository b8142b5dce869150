// SPDX-License-Identifier: MIT
#pragma once

// An image_map's picture as POV-Ray 3.7 reads it: RGBA, each channel 0 .. 1, the colour
// decoded from the file's gamma to the scene's working gamma, row 0 the image's top row.

#include <cstdint>
#include <string>
#include <vector>

namespace osgPov::scene
{

struct RasterImage
{
    int width = 0;
    int height = 0;
    /// rgba[(row · width + column) · 4 + channel]; alpha 1 is opaque (POV-Ray's transmit is
    /// 1 − alpha).
    std::vector<float> rgba;
    bool hasAlpha = false;
    /// A palette file's index of each pixel (row · width + column); empty for other files.
    std::vector<std::uint8_t> indices;
    /// A palette file's number of entries (0 for other files).
    int paletteSize = 0;
};

/// How an image's stored values become the scene's: decoded from the file's encoding (the PNG's
/// own gAMA or sRGB chunk, sRGB when it has neither, or `fileGamma` when the scene gives one;
/// a gamma ≤ 0 is sRGB), then encoded to `workingGamma` (0: left as stored, POV-Ray's rule for
/// legacy scenes without assumed_gamma).
struct ImageDecoding
{
    double fileGamma = 0.0;
    bool fileGammaGiven = false;
    double workingGamma = 1.0;
    /// A scene before 3.7: a picture that does not say its encoding (no `gamma`, no gAMA or
    /// sRGB chunk: GIF, Targa, Netpbm, most palette PNGs) holds working values as stored,
    /// whatever the assumed_gamma (checked with povray: with #version 3.6 and assumed_gamma
    /// 1.5, a stored 85 of a GIF, a Targa and a chunkless PNG shows as the working 1/3).
    bool legacy = false;
};

/// An image file of `kind` (scene/ImageFile.h: PNG of any bit depth, grey, palette, alpha;
/// GIF, Targa, PPM, PGM). False with `error` set when it cannot be read.
bool readImage(const std::string& path, const std::string& kind, const ImageDecoding& decoding,
               RasterImage& image, std::string& error);

} // namespace osgPov::scene
