// SPDX-License-Identifier: MIT
#include "GifFile.h"

#include <gif_lib.h>

#include <memory>
#include <vector>

namespace osgPov::scene
{

namespace
{

struct GifCloser
{
    void operator()(GifFileType* gif) const
    {
        int error = 0;
        DGifCloseFile(gif, &error);
    }
};

} // namespace

int interlacedRow(int y, int height)
{
    const int start[4] = {0, 4, 2, 1};
    const int step[4] = {8, 8, 4, 2};
    int before = 0;
    for (int pass = 0; pass < 4; ++pass)
    {
        if (y >= start[pass] && (y - start[pass]) % step[pass] == 0)
        {
            return before + (y - start[pass]) / step[pass];
        }
        if (start[pass] < height)
        {
            before += (height - start[pass] + step[pass] - 1) / step[pass];
        }
    }
    return y;
}

bool readGifPixels(const std::string& path, PixelExpansion expansion, ImagePixels& pixels,
                   std::string& error)
{
    int status = 0;
    const std::unique_ptr<GifFileType, GifCloser> gif(DGifOpenFileName(path.c_str(), &status));
    if (!gif)
    {
        error = "cannot read '" + path + "' as a GIF image (" + GifErrorString(status) + ")";
        return false;
    }
    if (DGifSlurp(gif.get()) != GIF_OK || gif->ImageCount < 1)
    {
        error = "'" + path + "' is a damaged GIF image";
        return false;
    }
    const SavedImage& image = gif->SavedImages[0];
    const int width = image.ImageDesc.Width;
    const int height = image.ImageDesc.Height;
    if (width < 1 || height < 1 || width > 16384 || height > 16384 || !image.RasterBits)
    {
        error = "'" + path + "' is " + std::to_string(width) + " × " + std::to_string(height) +
                " pixels: at most 16384 along each side are read";
        return false;
    }
    const ColorMapObject* colours =
        image.ImageDesc.ColorMap ? image.ImageDesc.ColorMap : gif->SColorMap;
    GraphicsControlBlock control{};
    control.TransparentColor = NO_TRANSPARENT_COLOR;
    DGifSavedExtensionToGCB(gif.get(), 0, &control);
    const bool indices = expansion == PixelExpansion::Indices;
    pixels.palette = true;
    pixels.paletteSize = colours ? colours->ColorCount : 0;
    pixels.hasAlpha = control.TransparentColor != NO_TRANSPARENT_COLOR;
    pixels.fileGamma = 0.0; // sRGB
    pixels.allocate(width, height, indices ? 1 : 4, false);
    // DGifSlurp puts interlaced rows in their places; POV-Ray shows them as stored: row y
    // shows the image row stored y-th.
    std::vector<int> shownRow(static_cast<std::size_t>(height));
    for (int r = 0; r < height; ++r)
    {
        shownRow[static_cast<std::size_t>(image.ImageDesc.Interlace ? interlacedRow(r, height)
                                                                    : r)] = r;
    }
    for (int y = 0; y < height; ++y)
    {
        const GifByteType* row =
            image.RasterBits + static_cast<std::size_t>(shownRow[static_cast<std::size_t>(y)]) *
                                   static_cast<std::size_t>(width);
        for (int x = 0; x < width; ++x)
        {
            const int index = row[x];
            if (indices)
            {
                pixels.set(x, y, 0, static_cast<unsigned>(index));
                continue;
            }
            if (colours && index < colours->ColorCount)
            {
                const GifColorType& c = colours->Colors[index];
                pixels.set(x, y, 0, c.Red);
                pixels.set(x, y, 1, c.Green);
                pixels.set(x, y, 2, c.Blue);
            }
            pixels.set(x, y, 3, index == control.TransparentColor ? 0u : 255u);
        }
    }
    return true;
}

} // namespace osgPov::scene
