// SPDX-License-Identifier: MIT
#include "RasterImage.h"

#include "ImageFile.h"

#include <cmath>

namespace osgPov::scene
{

namespace
{

double srgbToLinear(double v)
{
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

} // namespace

bool readImage(const std::string& path, const std::string& kind, const ImageDecoding& decoding,
               RasterImage& image, std::string& error)
{
    ImagePixels png;
    if (!readImagePixels(path, kind, PixelExpansion::Rgba, png, error))
    {
        return false;
    }
    // The file's encoding: a PNG's gAMA or sRGB chunk, else sRGB (POV-Ray 3.7's default).
    const double fileGamma = decoding.fileGammaGiven ? decoding.fileGamma : png.fileGamma;
    image.hasAlpha = png.hasAlpha;
    // A palette file's indices too, which a bump_map with use_index reads.
    if (png.palette)
    {
        ImagePixels indices;
        if (!readImagePixels(path, kind, PixelExpansion::Indices, indices, error))
        {
            return false;
        }
        image.paletteSize = png.paletteSize;
        image.indices.resize(static_cast<std::size_t>(indices.width) * indices.height);
        for (int y = 0; y < indices.height; ++y)
        {
            for (int x = 0; x < indices.width; ++x)
            {
                image.indices[static_cast<std::size_t>(y) * indices.width + x] =
                    static_cast<std::uint8_t>(indices.sample(x, y, 0));
            }
        }
    }
    image.width = png.width;
    image.height = png.height;
    image.rgba.assign(static_cast<std::size_t>(png.width) * png.height * 4, 0.0f);
    const double maxValue = png.sixteen ? 65535.0 : 255.0;
    const bool asStored = decoding.workingGamma <= 0.0 ||
                          (decoding.legacy && !decoding.fileGammaGiven && !png.encodingGiven);
    const auto decode = [&](double v)
    {
        if (asStored)
        {
            return v;
        }
        const double linear = fileGamma <= 0.0 ? srgbToLinear(v) : std::pow(v, fileGamma);
        return decoding.workingGamma == 1.0 ? linear
                                            : std::pow(linear, 1.0 / decoding.workingGamma);
    };
    for (int y = 0; y < png.height; ++y)
    {
        for (int x = 0; x < png.width; ++x)
        {
            float* out = &image.rgba[(static_cast<std::size_t>(y) * png.width + x) * 4];
            for (int k = 0; k < 4; ++k)
            {
                const double v = png.sample(x, y, k) / maxValue;
                out[k] = static_cast<float>(k < 3 ? decode(v) : v);
            }
        }
    }
    return true;
}

} // namespace osgPov::scene
