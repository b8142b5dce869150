// SPDX-License-Identifier: MIT
#include "PngFile.h"

#include <png.h>

#include <cstdio>
#include <memory>

namespace osgPov::scene
{

namespace
{

struct PngReader
{
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~PngReader() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
};

} // namespace

bool readPngPixels(const std::string& path, PixelExpansion expansion, ImagePixels& pixels,
                   std::string& error)
{
    const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                               &std::fclose);
    if (!file)
    {
        error = "cannot open '" + path + "'";
        return false;
    }
    unsigned char signature[8];
    if (std::fread(signature, 1, 8, file.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0)
    {
        error = "'" + path + "' is no PNG image";
        return false;
    }
    PngReader r;
    r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    r.info = r.png ? png_create_info_struct(r.png) : nullptr;
    if (!r.info)
    {
        error = "out of memory reading '" + path + "'";
        return false;
    }
    std::vector<png_bytep> rows;
    // libpng reports errors by longjmp: nothing with a destructor is created past this point.
    if (setjmp(png_jmpbuf(r.png)))
    {
        error = "'" + path + "' is a damaged PNG image";
        return false;
    }
    png_init_io(r.png, file.get());
    png_set_sig_bytes(r.png, 8);
    png_read_info(r.png, r.info);
    const png_uint_32 width = png_get_image_width(r.png, r.info);
    const png_uint_32 height = png_get_image_height(r.png, r.info);
    if (width < 1 || height < 1 || width > 16384 || height > 16384)
    {
        error = "'" + path + "' is " + std::to_string(width) + " × " + std::to_string(height) +
                " pixels: at most 16384 along each side are read";
        return false;
    }
    const int colorType = png_get_color_type(r.png, r.info);
    pixels.palette = colorType == PNG_COLOR_TYPE_PALETTE;
    pixels.paletteSize = 0;
    png_colorp entries = nullptr;
    if (pixels.palette && png_get_PLTE(r.png, r.info, &entries, &pixels.paletteSize) == 0)
    {
        pixels.paletteSize = 0;
    }
    pixels.hasAlpha =
        (colorType & PNG_COLOR_MASK_ALPHA) != 0 || png_get_valid(r.png, r.info, PNG_INFO_tRNS) != 0;
    int intent = 0;
    double stored = 0.0;
    pixels.fileGamma = 0.0;
    const bool srgb = png_get_sRGB(r.png, r.info, &intent) != 0;
    if (!srgb && png_get_gAMA(r.png, r.info, &stored) && stored > 0.0)
    {
        pixels.fileGamma = 1.0 / stored;
    }
    pixels.encodingGiven = srgb || pixels.fileGamma > 0.0;
    if (expansion == PixelExpansion::Rgba)
    {
        png_set_expand(r.png); // palette → RGB, grey < 8 bits → 8 bits, tRNS → alpha
        png_set_gray_to_rgb(r.png);
        png_set_add_alpha(r.png, 0xFFFF, PNG_FILLER_AFTER);
    }
    else if (png_get_bit_depth(r.png, r.info) < 8)
    {
        if (pixels.palette)
        {
            png_set_packing(r.png); // one index a byte
        }
        else
        {
            png_set_expand_gray_1_2_4_to_8(r.png);
        }
    }
    png_read_update_info(r.png, r.info);
    pixels.width = static_cast<int>(width);
    pixels.height = static_cast<int>(height);
    pixels.channels = png_get_channels(r.png, r.info);
    pixels.sixteen = png_get_bit_depth(r.png, r.info) == 16;
    pixels.rowBytes = png_get_rowbytes(r.png, r.info);
    pixels.data.resize(pixels.rowBytes * height);
    rows.resize(height);
    for (png_uint_32 y = 0; y < height; ++y)
    {
        rows[y] = pixels.data.data() + y * pixels.rowBytes;
    }
    png_read_image(r.png, rows.data());
    return true;
}

} // namespace osgPov::scene
